// The work bound of the large-displacement commands (docs/commands.md, deflection; docs/
// reliability.md, "Work and time"): at the largest accepted --steps and --link-segments, with a
// wrench the robot carries and one it does not, and the map's indices under a wrench no pose
// carries, the program finishes within the documented time and memory. Each child is timed
// (wall clock) and its peak resident memory read from wait4 (the child's own, with the children it
// waited for, e.g. the map's picture), so other tests' children do not enter it.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdlib>
#include <string>
#include <vector>

#include "msa/engine/nonlinear.hpp"
#include "support/cli_runner.hpp"
#include "support/examples.hpp"

namespace msa {
namespace budget_nonlinear_test {

using test::Measured;
using test::sanitized;

Measured run_measured(const std::vector<std::string>& arguments) {
  return test::run_measured(arguments);
}

// The documented bounds (docs/commands.md, deflection) with a margin of three for CI machines:
// measured on the 2-core development machine, release build, at --steps 100 --link-segments 32:
// 0.6 s and 47 MiB carried, 0.35 s uncarried (worst case, the whole budget of 1,400 Newton
// iterations: 2 s). Sanitized builds (ASan + UBSan at -O1, about ten times slower) run the same
// paths at 4 arcs per link instead of 32 (expect_within below).
constexpr double kSecondsBound = 3.0 * 2.0;
constexpr double kPeakMibBound = 3.0 * 50.0;

// Sanitized, each run is about ten times slower and ASan's shadow memory dwarfs the program's: the
// time bound is ten times wider there and the memory is not compared.
void expect_within(const Measured& m, double seconds, double mib) {
  EXPECT_LT(m.seconds, (sanitized() ? 10.0 : 1.0) * seconds);
  if (!sanitized()) {
    EXPECT_LT(m.peak_mib, mib);
  }
}

std::vector<std::string> deflection_at_maxima(const std::string& wrench) {
  return {"deflection",
          test::kExamples + "wrist-rehab.yaml",
          "--orientation",
          "0,0,0",
          "--wrench",
          wrench,
          "--nonlinear",
          "--steps",
          std::to_string(engine::kMaxLoadSteps),
          "--link-segments",
          sanitized() ? "4" : "32"};
}

TEST(BudgetNonlinear, TheLargestStepsAndSegmentsFinishWithinTheBoundForACarriedLoad) {
  // 10 N sideways and 1.2 N m (the handle's load at O): carried, 100 load steps.
  const Measured m = run_measured(deflection_at_maxima("10,0,0,0,1.2,0"));
  EXPECT_EQ(m.status, 0);
  expect_within(m, kSecondsBound, kPeakMibBound);
}

TEST(BudgetNonlinear, TheLargestStepsAndSegmentsFinishWithinTheBoundForALoadNotCarried) {
  // 50 N m about z: a limit point at about a quarter of it, exit 3 naming the load factor.
  const Measured m = run_measured(deflection_at_maxima("0,0,0,0,0,50"));
  EXPECT_EQ(m.status, 3);
  expect_within(m, kSecondsBound, kPeakMibBound);
}

TEST(BudgetNonlinear, AMapWhereNoPoseCarriesTheLoadFinishesWithinItsBound) {
  // 50 N m about z over a wrist grid of 3 x 3 (2 x 2 sanitized) poses: every reachable pose is
  // singular. Documented: at most 410 Newton iterations a pose (about 0.1 s at 4 arcs per link),
  // measured 10 to 20 ms a pose; the picture (Python, matplotlib) takes about 1 s and 100 MiB.
  const std::string out = (test::scratch_directory() / "map").string();
  const Measured m = run_measured({"map", test::kExamples + "wrist-rehab.yaml", "--grid",
                                   sanitized() ? "y:-70:80:2,x:-20:30:2" : "y:-70:80:3,x:-20:30:3",
                                   "--index", "linear-error", "--wrench", "0,0,0,0,0,50", "--out",
                                   out, "--quiet", "--threads", "1"});
  EXPECT_EQ(m.status, 0);
  // 9 poses x 0.1 s at worst, and the picture; the picture's Python dominates the memory.
  expect_within(m, 3.0 * 2.0, 3.0 * 150.0);
}

}  // namespace budget_nonlinear_test
}  // namespace msa
