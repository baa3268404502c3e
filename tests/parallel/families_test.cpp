// The hand-coded robot families written as `robot: parallel` files (examples/parallel/): the
// generic family's inverse kinematics (maximal coordinates, Gauss-Newton from the reference
// assembly) and its stiffness (the general structure carried rigidly to the pose) against the
// spherical 3-RRR's closed-form IK and chain solvers, and the planar 3-RRR's, at 100 random
// poses each: two code paths that share only the element formulas.
#include <gtest/gtest.h>

#include <random>

#include "msa/constants.hpp"
#include "msa/io/design_yaml.hpp"
#include "msa/io/parallel_design_yaml.hpp"
#include "msa/io/planar_design_yaml.hpp"
#include "msa/parallel/kinematics.hpp"
#include "msa/planar/stiffness.hpp"
#include "msa/spm/stiffness.hpp"
#include "support/examples.hpp"

namespace msa::parallel {
namespace {

using msa::test::kExamples;

// An angle difference wrapped to (-pi, pi].
double angle_difference(double a, double b) {
  return std::remainder(a - b, 2.0 * kPi);
}

struct Generic {
  Design design;
  KinematicModel model;
  KinematicsWork work;
  engine::StructureData data;
  explicit Generic(const std::string& file)
      : design(io::load_parallel_design(kExamples + file)), model(kinematic_model(design)) {}
};

// Tolerances: both IKs converge to machine precision (the closed form exactly, Newton to 1e-12
// of the robot's size), so the actuated angles agree to 1e-9 rad with margin; the two K_C come
// from the same element compliances, rotated here (C' = R C R^T) and recomputed at the pose
// there: rounding of 1e-15 amplified by K's condition number (about 1e4 for these designs) stays
// below 1e-9 relative.
constexpr double kAngleTolerance = 1e-9;
constexpr double kStiffnessTolerance = 1e-9;

TEST(ParallelFamilies, SphericalRobotAsAParallelFileGivesTheSameIkAndStiffness) {
  const spm::Design spm_design = io::load_design(kExamples + "wrist-rehab.yaml");
  Generic generic("parallel/spherical-3rrr.yaml");
  ASSERT_EQ(generic.design.actuators.size(), 3u);
  std::mt19937 rng(28);
  // Within the wrist's range around the reference assembly (home): the continuation from there
  // stays on the +++ branch the hand-coded robot is asked for.
  std::uniform_real_distribution<double> angle(-30.0 * kDegree, 30.0 * kDegree);
  int compared = 0;
  for (int trial = 0; trial < 100; ++trial) {
    const double Z = angle(rng), Y = angle(rng), X = angle(rng);
    const Matrix3d Q = orientation(X, Y, Z);
    spm::RobotStiffness expected;
    try {
      expected =
          spm::robot_stiffness(spm_design, Q, spm::WorkingMode{1, 1, 1}, engine::Solver::fast);
    } catch (const spm::Unreachable&) {
      continue;
    }
    Pose pose(3);
    pose << Z, Y, X;  // the file's coordinates: [yaw, pitch, roll]
    const Assembly assembly = inverse_kinematics(generic.design, generic.model, pose, generic.work);
    for (int leg = 0; leg < 3; ++leg) {
      EXPECT_LT(std::abs(angle_difference(assembly.actuators(leg),
                                          expected.theta[static_cast<std::size_t>(leg)])),
                kAngleTolerance)
          << "leg " << leg + 1 << " at " << Z / kDegree << ", " << Y / kDegree << ", "
          << X / kDegree;
    }
    const Matrix6d K = stiffness_at(generic.design, generic.model, assembly, generic.data);
    EXPECT_LT((K - expected.K).norm(), kStiffnessTolerance * expected.K.norm());
    ++compared;
  }
  EXPECT_GE(compared, 90);  // the wrist's range is reachable almost everywhere
}

TEST(ParallelFamilies, PlanarRobotAsAParallelFileGivesTheSameIkAndStiffness) {
  const planar::Design planar_design = io::load_planar_design(kExamples + "planar-3rrr.yaml");
  Generic generic("parallel/planar-3rrr.yaml");
  ASSERT_EQ(generic.design.actuators.size(), 3u);
  std::mt19937 rng(29);
  std::uniform_real_distribution<double> offset(-0.03, 0.03);
  std::uniform_real_distribution<double> turn(-15.0 * kDegree, 15.0 * kDegree);
  int compared = 0;
  for (int trial = 0; trial < 100; ++trial) {
    const planar::Pose planar_pose(offset(rng), offset(rng), turn(rng));
    planar::RobotStiffness expected;
    try {
      expected = planar::robot_stiffness(planar_design, planar_pose, planar_design.working_mode,
                                         engine::Solver::fast);
    } catch (const planar::Unreachable&) {
      continue;
    }
    Pose pose(3);
    pose << planar_pose.x(), planar_pose.y(), planar_pose.z();  // [x, y, yaw]
    const Assembly assembly = inverse_kinematics(generic.design, generic.model, pose, generic.work);
    for (int leg = 0; leg < 3; ++leg) {
      EXPECT_LT(std::abs(angle_difference(assembly.actuators(leg), expected.actuated(leg))),
                kAngleTolerance)
          << "leg " << leg + 1;
    }
    const Matrix6d K = stiffness_at(generic.design, generic.model, assembly, generic.data);
    EXPECT_LT((K - expected.K).norm(), kStiffnessTolerance * expected.K.norm());
    ++compared;
  }
  EXPECT_GE(compared, 90);
}

}  // namespace
}  // namespace msa::parallel
