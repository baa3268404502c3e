// Many poses of the planar 3-RRR (msa/planar/batch.hpp) against robot_stiffness pose by pose, the
// statuses, the thread count, and the conditioning against finite differences of the inverse
// kinematics (an independent Jacobian).
#include "msa/planar/batch.hpp"

#include <gtest/gtest.h>

#include <Eigen/SVD>
#include <cmath>
#include <random>
#include <vector>

#include "msa/constants.hpp"
#include "msa/errors.hpp"
#include "support/planar_designs.hpp"

namespace msa::planar {
namespace {

using test::actuation_schemes;

std::vector<Pose> batch_poses(int count, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> position(-0.15, 0.15);
  std::uniform_real_distribution<double> angle(-0.8, 0.8);
  std::vector<Pose> poses;
  for (int k = 0; k < count; ++k) {
    poses.emplace_back(position(rng), position(rng), angle(rng));
  }
  poses.emplace_back(5.0, 0.0, 0.0);  // out of reach of every leg
  return poses;
}

// Each pose's K, angles and measures are robot_stiffness's, bit for bit (the same code), and its
// status is what robot_stiffness's exceptions say.
TEST(PlanarBatch, EveryPoseIsRobotStiffnessPoseByPose) {
  const std::vector<Pose> poses = batch_poses(60, 11);
  robot::BatchRequest request;
  request.singularity_threshold = 0.05;  // some random poses are near a singularity
  int counts[3] = {0, 0, 0};
  for (const Design& design : actuation_schemes()) {
    for (const WorkingMode& mode : {WorkingMode{1, 1, 1}, WorkingMode{1, -1, 1}}) {
      std::vector<robot::PoseResult> results;
      evaluate_batch(design, poses, mode, request, 1, results);
      ASSERT_EQ(results.size(), poses.size());
      for (std::size_t k = 0; k < poses.size(); ++k) {
        ++counts[static_cast<int>(results[k].status)];
        try {
          const RobotStiffness expected =
              robot_stiffness(design, poses[k], mode, engine::Solver::fast, 0.05);
          ASSERT_EQ(results[k].status, robot::PoseStatus::ok) << k;
          EXPECT_EQ(results[k].K, expected.K) << k;
          for (int i = 0; i < kLegs; ++i) {
            EXPECT_EQ(results[k].theta[i], expected.actuated(i));
          }
          EXPECT_EQ(results[k].singularity.serial, expected.measures.serial);
          EXPECT_EQ(results[k].singularity.parallel, expected.measures.parallel);
        } catch (const Unreachable&) {
          EXPECT_EQ(results[k].status, robot::PoseStatus::unreachable) << k;
        } catch (const SingularConfiguration&) {
          EXPECT_EQ(results[k].status, robot::PoseStatus::singular) << k;
        }
      }
    }
  }
  // The sample exercises all three statuses.
  EXPECT_GT(counts[0], 100);
  EXPECT_GT(counts[1], 0);
  EXPECT_GT(counts[2], 0);
}

// robot_stiffness sums the legs' stiffnesses as the engine's parallel_stiffness does (eq. 10: the
// chains end at one point, P; from zero, in leg order): the same bits.
TEST(PlanarBatch, RobotStiffnessIsTheEnginesParallelSum) {
  const std::vector<Pose> poses = batch_poses(30, 14);
  for (const Design& design : actuation_schemes()) {
    for (const Pose& pose : poses) {
      const InverseKinematics ik = inverse_kinematics(design, pose, design.working_mode);
      if (!ik.all_reachable()) {
        continue;
      }
      RobotStiffness robot;
      try {
        robot = robot_stiffness(design, pose, design.working_mode, engine::Solver::fast, 1e-3,
                                LegDetail::none);
      } catch (const SingularConfiguration&) {
        continue;
      }
      std::vector<engine::Model> chains;
      for (int i = 0; i < kLegs; ++i) {
        chains.push_back(leg_model(design, i, pose, ik.legs[i]));
      }
      std::vector<engine::Data> data;
      for (const engine::Model& chain : chains) {
        data.emplace_back(chain);
      }
      EXPECT_EQ(robot.K, engine::parallel_stiffness(chains, data, engine::Solver::fast));
      EXPECT_EQ(robot.legs[0].rank, -1);  // not computed with LegDetail::none
    }
  }
}

TEST(PlanarBatch, ResultsDoNotDependOnTheThreadCount) {
  const std::vector<Pose> poses = batch_poses(200, 12);
  const Design design = default_design();
  robot::BatchRequest request;
  request.indices = true;
  request.conditioning = true;
  request.deflection = true;
  request.wrench << 100.0, -50.0, 10.0, 1.0, -2.0, 3.0;
  std::vector<robot::PoseResult> one, many;
  evaluate_batch(design, poses, design.working_mode, request, 1, one);
  for (const int threads : {2, 3}) {
    evaluate_batch(design, poses, design.working_mode, request, threads, many);
    ASSERT_EQ(many.size(), one.size());
    for (std::size_t k = 0; k < one.size(); ++k) {
      EXPECT_EQ(many[k].status, one[k].status);
      EXPECT_EQ(many[k].K, one[k].K);
      EXPECT_EQ(many[k].worst_force_deflection, one[k].worst_force_deflection);
      EXPECT_EQ(many[k].deflection_magnitude, one[k].deflection_magnitude);
      EXPECT_EQ(many[k].conditioning, one[k].conditioning);
    }
  }
}

// The deflection index solves K dt = W at P.
TEST(PlanarBatch, DeflectionSolvesKAtP) {
  const Design design = default_design();
  robot::BatchRequest request;
  request.deflection = true;
  request.wrench << 100.0, -50.0, 10.0, 1.0, -2.0, 3.0;
  robot::PoseResult r;
  evaluate_pose(design, Pose(0.02, -0.01, 0.1), design.working_mode, request, r);
  ASSERT_EQ(r.status, robot::PoseStatus::ok);
  const Vector6d dt = r.K.ldlt().solve(request.wrench);
  EXPECT_NEAR(r.deflection_magnitude, dt.head<3>().norm(), 1e-12 * dt.head<3>().norm());
  EXPECT_NEAR(r.rotation_magnitude, dt.tail<3>().norm(), 1e-12 * dt.tail<3>().norm());
  // Loads act at P: another point is refused.
  request.point = Vector3d(0.0, 0.0, 0.1);
  EXPECT_THROW(evaluate_pose(design, Pose::Zero(), design.working_mode, request, r), InvalidInput);
}

// The Jacobian theta_dot = J x_dot by central differences of the inverse kinematics (h = 1e-6 m
// or rad: truncation ~h^2 = 1e-12 relative, rounding ~1e-16 / h = 1e-10), then sigma_min /
// sigma_max of J S, S = diag(1, 1, 1 / r_p): conditioning() from the Jacobian matrices A and B
// agrees to 1e-7, far above both errors.
TEST(PlanarBatch, ConditioningIsThatOfTheFiniteDifferenceJacobian) {
  std::mt19937 rng(13);
  std::uniform_real_distribution<double> position(-0.1, 0.1);
  std::uniform_real_distribution<double> angle(-0.5, 0.5);
  int checked = 0;
  for (const Design& design : actuation_schemes()) {
    for (int attempt = 0; attempt < 40; ++attempt) {
      const Pose pose(position(rng), position(rng), angle(rng));
      const WorkingMode mode = design.working_mode;
      const InverseKinematics ik = inverse_kinematics(design, pose, mode);
      if (!ik.all_reachable() || singularity_measures(design, pose, ik).serial < 0.05) {
        continue;
      }
      Matrix3d J;
      const double h = 1e-6;
      bool reachable = true;
      for (int c = 0; c < 3 && reachable; ++c) {
        Pose plus = pose, minus = pose;
        plus(c) += h;
        minus(c) -= h;
        const InverseKinematics a = inverse_kinematics(design, plus, mode);
        const InverseKinematics b = inverse_kinematics(design, minus, mode);
        reachable = a.all_reachable() && b.all_reachable();
        if (reachable) {
          const Vector3d qa = actuated_angles(design, a), qb = actuated_angles(design, b);
          for (int r = 0; r < 3; ++r) {
            J(r, c) = wrap_angle(qa(r) - qb(r)) / (2 * h);
          }
        }
      }
      if (!reachable) {
        continue;
      }
      J.col(2) /= design.platform_radius;
      const Vector3d sigma = Eigen::JacobiSVD<Matrix3d>(J).singularValues();
      EXPECT_NEAR(conditioning(design, pose, ik), sigma(2) / sigma(0), 1e-7);
      ++checked;
    }
  }
  EXPECT_GT(checked, 80);
}

// At a threshold above every measure, every reachable pose is singular, and its conditioning is
// still reported; near a stretched leg (a serial singularity) the conditioning vanishes with
// the serial measure.
TEST(PlanarBatch, SingularPosesKeepTheirConditioning) {
  const Design design = default_design();
  robot::BatchRequest request;
  request.indices = true;
  request.conditioning = true;
  request.singularity_threshold = 1.5;
  robot::PoseResult r;
  evaluate_pose(design, Pose(0.01, 0.02, 0.1), design.working_mode, request, r);
  EXPECT_EQ(r.status, robot::PoseStatus::singular);
  EXPECT_GT(r.conditioning, 0.1);
  // Leg 1 nearly stretched (C_1 at 1 - 1e-8 of l1 + l2 from A_1, toward the base centre): the
  // serial measure |sin q_1| ~ sqrt(2e-8) = 1.4e-4, and J S's largest singular value grows as its
  // reciprocal, so the conditioning falls to the same order.
  const Vector3d A = base_point(design, 0);
  const double reach = (1.0 - 1e-8) * (design.proximal.length + design.distal.length);
  const Vector3d C = A - reach * A.normalized();
  const Vector3d c_local = platform_point_local(design, 0);
  const Pose stretched(C.x() - c_local.x(), C.y() - c_local.y(), 0.0);
  const InverseKinematics ik = inverse_kinematics(design, stretched, design.working_mode);
  ASSERT_TRUE(ik.all_reachable());
  EXPECT_LT(singularity_measures(design, stretched, ik).serial, 1e-3);
  EXPECT_LT(conditioning(design, stretched, ik), 1e-2);
}

}  // namespace
}  // namespace msa::planar
