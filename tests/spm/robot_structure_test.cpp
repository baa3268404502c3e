// The spherical robot as one general structure (M33) against the chain solvers' sum of legs
// (eq. 10), for every example design, random orientations and every working mode.
#include "msa/spm/robot_structure.hpp"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <random>

#include "msa/errors.hpp"
#include "msa/spm/stiffness.hpp"
#include "support/examples.hpp"
#include "support/random.hpp"

namespace msa::spm {
namespace {

std::vector<WorkingMode> every_mode(int legs) {
  std::vector<WorkingMode> modes;
  for (int bits = 0; bits < (1 << legs); ++bits) {
    WorkingMode mode(legs);
    for (int leg = 0; leg < legs; ++leg) {
      mode[leg] = (bits >> leg) & 1 ? -1 : 1;
    }
    modes.push_back(mode);
  }
  return modes;
}

// The structure model solves the whole robot at once (the platform one body, the legs' bodies
// and joint multipliers in one sparse system); the dense chain solver solves each leg's 84
// unknowns and the legs are summed. Different unknowns and factorisations, the same equations:
// agreement to rounding, 1e-10 relative (the bar; measured below 1e-12).
TEST(RobotStructure, EqualsTheSumOfTheLegsForEveryExampleAndMode) {
  std::mt19937 rng(12);
  std::uniform_real_distribution<double> angle(-0.6, 0.6);
  int compared = 0;
  double worst = 0.0;
  for (const Design& design : test::example_designs()) {
    for (const WorkingMode& mode : every_mode(design.legs)) {
      for (int trial = 0; trial < 6; ++trial) {
        const Matrix3d Q = trial == 0 ? Matrix3d::Identity() : test::random_orientation(angle, rng);
        RobotStiffness chains;
        try {
          chains = robot_stiffness(design, Q, mode, engine::Solver::dense, 1e-3);
        } catch (const Unreachable&) {
          continue;
        } catch (const SingularConfiguration&) {
          continue;
        }
        engine::StructureData data;
        const Matrix6d K = engine::output_stiffness(robot_structure(design, Q, chains.theta), data);
        const double difference = (K - chains.K).norm() / chains.K.norm();
        worst = std::max(worst, difference);
        EXPECT_LT(difference, 1e-10) << design.name << " mode " << to_string(mode);
        ++compared;
      }
    }
  }
  EXPECT_GT(compared, 60);
  RecordProperty("worst_relative_difference", std::to_string(worst));
}

// Without actuators (k = 0: every joint passive) the structure is not mobile inside (each leg's
// three independent axes lock it once the platform is held), but the platform turns freely
// about O: the rotations about O are K_C's null space, its translations are resisted.
TEST(RobotStructure, UnactuatedRobotTurnsFreelyAboutTheCentre) {
  Design design = test::example_designs().front();
  design.actuator_stiffness = 0.0;
  const InverseKinematics ik =
      inverse_kinematics(design, Matrix3d::Identity(), default_mode(design));
  engine::StructureData data;
  const Matrix6d K =
      engine::output_stiffness(robot_structure(design, Matrix3d::Identity(), ik.theta), data);
  Eigen::SelfAdjointEigenSolver<Matrix3d> translational(K.topLeftCorner<3, 3>());
  EXPECT_GT(translational.eigenvalues().minCoeff(), 0.0);
  // A rotation about O costs nothing: rounding of the translational stiffness (1e-9 relative).
  const double length = design.proximal.radius;  // N/rad against N/m: one length
  EXPECT_LT((K.rightCols<3>().norm()), (1e-9 * length * K.topLeftCorner<3, 3>().norm()));
}

}  // namespace
}  // namespace msa::spm
