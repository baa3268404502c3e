// The bounds of every count and size a command accepts (docs/reliability.md, "Bounds"): at the
// largest value each accepts, the command finishes within the documented time and peak memory.
// The large-displacement commands' bounds are in budget_nonlinear_test.cpp; batch streams any
// number of poses in bounded memory (Reliability.BoundedReadsAndStreamingMemory). Each bound is
// three times the figure measured on the project's 2-core machine (the table's), for CI machines
// and the other tests running beside; the designs are the cheapest (one pose), so that what is
// measured is the count itself. Sanitized builds skip them: ten times slower, other memory
// figures; the same code paths run in the smaller tests.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "msa/robot/pose_grid.hpp"
#include "msa/study/study.hpp"
#include "support/cli_runner.hpp"
#include "support/examples.hpp"

namespace msa {
namespace {

using test::kExamples;

// A study of the default design at one pose, two variables, `objectives` and `extra` keys.
std::filesystem::path one_pose_study(const std::filesystem::path& dir,
                                     const std::string& objectives, const std::string& extra) {
  const std::filesystem::path path = dir / "study.yaml";
  std::ofstream(path) << "design: " << kExamples << "wrist-rehab.yaml\n"
                      << "workspace: {poses: [[0, 0, 0]]}\n"
                      << "variables:\n  angles.alpha1: [40, 80]\n  angles.alpha2: [60, 120]\n"
                      << "objectives:\n"
                      << objectives << extra;
  return path;
}

const std::string kStiffness = "  - {maximize: effective-rot-stiffness, over: min}\n";

class Budget : public ::testing::Test {
 protected:
  void SetUp() override {
    if (test::sanitized()) {
      GTEST_SKIP() << "the bounds are the ordinary build's";
    }
    dir_ = test::scratch_directory();
  }
  void TearDown() override {
    if (!dir_.empty()) {
      std::filesystem::remove_all(dir_);
    }
  }
  // Runs and checks the documented figures (measured: seconds, MiB) with the margin of three.
  void expect_within(const std::vector<std::string>& arguments, double seconds, double mib,
                     int status = 0) const {
    const test::Measured m = test::run_measured(arguments);
    std::printf("%s: %.2f s, %.0f MiB\n", arguments.front().c_str(), m.seconds, m.peak_mib);
    EXPECT_EQ(m.status, status);
    EXPECT_LT(m.seconds, 3.0 * seconds) << "measured " << m.seconds << " s";
    EXPECT_LT(m.peak_mib, 3.0 * mib) << "measured " << m.peak_mib << " MiB";
  }
  std::filesystem::path dir_;
};

// sweep at kMaxSweepDesigns (a Latin hypercube of 1e6 designs): designs streamed in blocks, the
// picture reads one design in ten. Measured 7 s, 160 MiB.
TEST_F(Budget, SweepOfTheMostDesigns) {
  const auto study = one_pose_study(
      dir_, kStiffness,
      "sweep: {method: lhs, samples: " + std::to_string(study::kMaxSweepDesigns) + ", seed: 1}\n");
  expect_within({"sweep", study.string(), "--out", (dir_ / "out").string(), "--quiet"}, 7.0, 160.0);
}

// optimize at kMaxEvaluations, one objective (DIRECT-L and COBYLA) and two (NSGA-II, whose front
// is kept as designs arrive). Measured 1.8 s, 115 MiB and 7.5 s, 175 MiB.
TEST_F(Budget, OptimizeWithTheLargestBudget) {
  const std::string budget =
      "optimize: {evaluations: " + std::to_string(study::kMaxEvaluations) + "}\n";
  const auto one = one_pose_study(dir_, kStiffness, budget);
  expect_within({"optimize", one.string(), "--out", (dir_ / "one").string(), "--quiet"}, 1.8,
                115.0);
  const auto two = one_pose_study(dir_, kStiffness + "  - {minimize: mass}\n", budget);
  expect_within({"optimize", two.string(), "--out", (dir_ / "two").string(), "--quiet"}, 7.5,
                175.0);
}

// compare over the largest workspace evaluated as a whole (robot::kMaxWorkspacePoses), in
// chunks. Measured 1.6 s, 120 MiB with 3-vector poses; 160 MiB since a pose is a robot::Pose (up
// to six coordinates inline, 56 bytes: the million poses hold 32 MB more), 3.0 s on a loaded
// machine (load 3 on 2 cores).
TEST_F(Budget, CompareOverTheLargestWorkspace) {
  static_assert(robot::kMaxWorkspacePoses == 1000u * 1000u);
  expect_within(
      {"compare", kExamples + "wrist-rehab.yaml", "--workspace", "y:-30:30:1000,x:-20:20:1000",
       "--index", "effective-rot-stiffness,deflection", "--wrench", "1,0,0,0,0,0"},
      1.6, 160.0);
}

// map over the largest grid (kMaxGridCount squared, 1.6e7 poses): streamed, the picture drawn
// from one value in four of each axis. Measured 34 s, 225 MiB.
TEST_F(Budget, MapOfTheLargestGrid) {
  const std::string count = std::to_string(robot::kMaxGridCount);
  expect_within(
      {"map", kExamples + "wrist-rehab.yaml", "--grid", "y:-60:60:" + count + ",x:-60:60:" + count,
       "--index", "effective-rot-stiffness", "--out", (dir_ / "map").string(), "--quiet"},
      34.0, 225.0);
}

// The most threads any command accepts (1024), on a small batch. Measured 0.5 s, 65 MiB.
TEST_F(Budget, TheMostThreads) {
  std::ofstream poses(dir_ / "poses.csv");
  poses << "z,y,x\n";
  for (int k = 0; k < 5000; ++k) {
    poses << "0," << (k % 50) << "," << (k % 40) - 20 << "\n";
  }
  poses.close();
  expect_within({"batch", kExamples + "wrist-rehab.yaml", "--poses", (dir_ / "poses.csv").string(),
                 "--out", (dir_ / "k.csv").string(), "--threads", "1024"},
                0.5, 65.0);
}

}  // namespace
}  // namespace msa
