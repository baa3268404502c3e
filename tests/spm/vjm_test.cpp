// The virtual joint method model (M24) against the MSA model.
#include "msa/spm/vjm.hpp"
#include "msa/constants.hpp"

#include <gtest/gtest.h>

#include <random>
#include <sstream>

#include "msa/io/design_yaml.hpp"
#include "support/examples.hpp"
#include "support/matchers.hpp"
#include "support/random.hpp"

namespace msa::spm {
namespace {
TEST(Vjm, AgreesWithMsaOnRandomPosesOfEveryExampleDesign) {
  // Every example design, including non-symmetric (R1 != R2, a middle-actuated leg).
  const std::vector<Design> designs = test::example_designs();
  std::mt19937 rng(23);
  std::uniform_real_distribution<double> angle(-35 * kDegree, 35 * kDegree);
  double worst = 0.0;
  for (const Design& design : designs) {
    int checked = 0;
    for (int trial = 0; trial < 80 && checked < 30; ++trial) {
      const Matrix3d Q = test::random_orientation(angle, rng);
      const WorkingMode mode{1, trial % 2 ? -1 : 1, 1};
      if (!inverse_kinematics(design, Q, mode).all_reachable()) {
        continue;
      }
      const RobotStiffness msa = robot_stiffness(design, Q, mode, engine::Solver::dense, 1e-6);
      const RobotStiffness vjm = robot_stiffness_vjm(design, Q, mode, 1e-6);
      const double error = (vjm.K - msa.K).cwiseAbs().maxCoeff() / msa.K.cwiseAbs().maxCoeff();
      worst = std::max(worst, error);
      // The bar 1e-9; both are exact, so this is rounding in systems of condition ~1e7.
      EXPECT_TRUE(test::near_max_relative(vjm.K, msa.K, 1e-9)) << design.name;
      for (int i = 0; i < 3; ++i) {
        EXPECT_EQ(vjm.legs[i].rank, 4);
      }
      ++checked;
    }
    EXPECT_GE(checked, 20) << design.name;
  }
  std::ostringstream text;
  text << worst;
  RecordProperty("worst_relative_difference", text.str());
}

}  // namespace
}  // namespace msa::spm
