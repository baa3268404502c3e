// The generic parallel robot's kinematics and stiffness at a pose (msa/parallel/kinematics.hpp),
// each against an independent computation.

#include "msa/parallel/kinematics.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <random>

#include <gtest/gtest.h>
#include <Eigen/Eigenvalues>

#include "msa/constants.hpp"
#include "msa/errors.hpp"
#include "msa/io/mechanism_yaml.hpp"
#include "parallel/test_robots.hpp"
#include "support/cli_runner.hpp"

namespace msa::parallel {
namespace {

double relative(const MatrixXd& a, const MatrixXd& b) {
  return (a - b).norm() / b.norm();
}

Pose chosen_of(const Design& d, const FullPose& full) {
  Pose p(static_cast<Eigen::Index>(d.pose.chosen.size()));
  for (std::size_t k = 0; k < d.pose.chosen.size(); ++k) {
    p(static_cast<Eigen::Index>(k)) = full(static_cast<int>(d.pose.chosen[k]));
  }
  return p;
}

/// A random hexapod pose: P within 0.1 m of the reference sideways, 0.1 m up or down, each angle
/// within 15 deg.
FullPose random_hexapod_pose(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  FullPose pose;
  pose << 0.1 * u(rng), 0.1 * u(rng), 0.8 + 0.1 * u(rng), 15 * kDegree * u(rng),
      15 * kDegree * u(rng), 15 * kDegree * u(rng);
  return pose;
}

/// Gosselin (1990): K = J^T diag(k) J, J's rows (u_i; a_i x u_i), u_i the unit leg direction
/// and a_i the platform joint relative to P, all from the pose alone (not from the IK).
Matrix6d hexapod_closed_form(const FullPose& pose, const VectorXd& k) {
  const test::HexapodGeometry g = test::hexapod_geometry();
  const Matrix3d Q = orientation(pose(3), pose(4), pose(5));
  const Vector3d P = pose.head<3>();
  Matrix6d K = Matrix6d::Zero();
  for (int i = 0; i < 6; ++i) {
    const Vector3d a = Q * (g.platform[i] - g.point);
    const Vector3d u = (P + a - g.base[i]).normalized();
    Vector6d j;
    j << u, a.cross(u);
    K += k(i) * j * j.transpose();
  }
  return K;
}

TEST(ParallelPose, EulerAnglesRoundTripAndFullPose) {
  const Matrix3d Q = orientation(0.3, -0.4, 2.5);
  EXPECT_NEAR((orientation(euler_angles(Q)(0), euler_angles(Q)(1), euler_angles(Q)(2)) - Q).norm(),
              0.0, 1e-15);
  EXPECT_NEAR((euler_angles(Q) - Vector3d(0.3, -0.4, 2.5)).norm(), 0.0, 1e-15);
  const Design d = test::delta(30 * kDegree);
  Pose chosen(3);
  chosen << 0.01, 0.02, -0.4;
  const FullPose full = full_pose(d.pose, chosen);
  EXPECT_EQ(full(0), 0.01);
  EXPECT_EQ(full(2), -0.4);
  EXPECT_EQ(full(5), 0.0);  // kept at the reference
  EXPECT_EQ(to_string(Coordinate::pitch), "pitch");
  EXPECT_TRUE(is_angle(Coordinate::roll));
  EXPECT_FALSE(is_angle(Coordinate::z));
}

TEST(ParallelPose, ValidationNamesTheKey) {
  Design d = test::three_prs();
  d.pose.chosen.push_back(Coordinate::z);
  try {
    validate(d);
    FAIL() << "a repeated coordinate was accepted";
  } catch (const InvalidInput& e) {
    EXPECT_EQ(e.quantity(), "pose.coordinates");
  }
  Design kept = test::three_prs();
  kept.pose.role[0] = CoordinateRole::chosen;  // x marked chosen but not in pose.coordinates
  EXPECT_THROW(validate(kept), InvalidInput);
}

/// The analytic Jacobian of every equation (joints, platform coordinates, actuators) against
/// central differences of the residuals, at an assembly off the solution (every body moved at
/// random).
TEST(ParallelKinematics, JacobianMatchesCentralDifferences) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-0.2, 0.2);
  for (const Design& d : {test::hexapod(1e7), test::delta(20 * kDegree), test::three_prs()}) {
    const KinematicModel m = kinematic_model(d);
    std::vector<BodyMotion> bodies(m.body_count);
    for (int b = 0; b < m.body_count; ++b) {
      if (b != m.ground) {
        const Vector3d w(u(rng), u(rng), u(rng));
        bodies[b].rotation = Eigen::AngleAxisd(w.norm(), w.normalized()).toRotationMatrix();
        bodies[b].translation = Vector3d(u(rng), u(rng), u(rng)) * 0.1;
      }
    }
    const FullPose target = d.pose.reference + FullPose::Constant(0.01);
    const VectorXd actuators =
        VectorXd::Constant(static_cast<Eigen::Index>(d.actuators.size()), 0.01);
    VectorXd r;
    MatrixXd J;
    loop_equations(d, m, bodies, target, r, J, &actuators);
    // h = 1e-6: truncation h^2 ~ 1e-12 and rounding 1e-16 / h ~ 1e-10 on O(1) entries.
    const double h = 1e-6;
    MatrixXd fd(J.rows(), J.cols());
    int column = 0;
    for (int b = 0; b < m.body_count; ++b) {
      if (b == m.ground) {
        continue;
      }
      for (int k = 0; k < 6; ++k, ++column) {
        VectorXd rp, rm;
        MatrixXd unused;
        for (const double s : {1.0, -1.0}) {
          std::vector<BodyMotion> moved = bodies;
          if (k < 3) {
            moved[b].translation += s * h * m.size * Vector3d::Unit(k);
          } else {
            const Matrix3d turn(Eigen::AngleAxisd(s * h, Vector3d::Unit(k - 3)));
            moved[b].rotation = turn * moved[b].rotation;
            moved[b].translation = turn * moved[b].translation;
          }
          loop_equations(d, m, moved, target, s > 0 ? rp : rm, unused, &actuators);
        }
        fd.col(column) = (rp - rm) / (2 * h);
      }
    }
    EXPECT_LT((J - fd).cwiseAbs().maxCoeff(), 1e-7) << d.legs.size() << " legs";
  }
}

TEST(ParallelKinematics, ReferencePoseGivesTheReferenceStructureExactly) {
  for (const Design& d : {test::hexapod(1e7, true), test::delta(10 * kDegree), test::three_prs()}) {
    const KinematicModel m = kinematic_model(d);
    KinematicsWork work;
    const Assembly a = inverse_kinematics(d, m, chosen_of(d, d.pose.reference), work);
    engine::StructureData data;
    const Matrix6d K = stiffness_at(d, m, a, data);
    engine::StructureData reference_data;
    EXPECT_EQ(K, engine::output_stiffness(d.reference, reference_data));
    for (std::size_t k = 0; k < d.actuators.size(); ++k) {
      EXPECT_EQ(a.actuators(static_cast<Eigen::Index>(k)), d.actuators[k].reference_value);
    }
  }
}

TEST(ParallelKinematics, MovedStructureRefusesAnotherTopology) {
  const Design d = test::delta(10 * kDegree);
  std::vector<Vector3d> positions(static_cast<std::size_t>(d.reference.node_count()));
  std::vector<engine::StructureElementKind> kinds;
  for (int k = 0; k < d.reference.element_count(); ++k) {
    kinds.push_back(d.reference.element(k).kind);
  }
  EXPECT_NO_THROW(engine::moved_structure(d.reference, positions, kinds));
  std::swap(kinds.front(), kinds.back());  // a joint where a rigid link was
  EXPECT_THROW(engine::moved_structure(d.reference, positions, kinds), InvalidInput);
  positions.pop_back();
  EXPECT_THROW(engine::moved_structure(d.reference, positions, kinds), InvalidInput);
}

TEST(ParallelKinematics, PoseOutOfTheWorkspaceIsUnreachable) {
  // A Delta's rods have a fixed length: nothing reaches 10 m away. (A 6-UPS hexapod's passive
  // prismatic joints have no stroke limit here: it reaches any pose its legs' joints pass.)
  const Design d = test::delta(10 * kDegree);
  const KinematicModel m = kinematic_model(d);
  KinematicsWork work;
  Pose far(3);
  far << 10.0, 0.0, -0.45;
  try {
    inverse_kinematics(d, m, far, work);
    FAIL() << "a pose 10 m away was reached";
  } catch (const Unreachable& e) {
    EXPECT_NE(std::string(e.what()).find("(x, y, z) = (10000 mm, 0 mm, -450 mm) is out of reach"),
              std::string::npos)
        << e.what();
  }
}

/// A hexapod leg whose direction passes through its universal joint's first axis u1 (fixed to
/// the base) crosses a serial singularity (the joint's gimbal lock, where its two angles jump
/// to the joint's other solution): a platform translation t with a_1 + t = b_1 + s u1 halfway.
TEST(ParallelKinematics, CrossingALegsSingularityIsUnreachableInTheWorkingMode) {
  const Design d = test::hexapod(1e7);
  const KinematicModel m = kinematic_model(d);
  KinematicsWork work;
  const test::HexapodGeometry g = test::hexapod_geometry();
  const Vector3d u = (g.platform[0] - g.base[0]).normalized();
  const Vector3d u1 = u.cross(Vector3d::UnitZ()).normalized();
  const Vector3d t = g.base[0] + 0.4 * u1 - g.platform[0];
  FullPose pose = d.pose.reference;
  pose.head<3>() += 2.0 * t;
  try {
    inverse_kinematics(d, m, chosen_of(d, pose), work);
    FAIL() << "the leg's singularity was crossed unnoticed";
  } catch (const Unreachable& e) {
    EXPECT_NE(std::string(e.what()).find("leg 'leg 1' crosses a serial singularity"),
              std::string::npos)
        << e.what();
  }
  // Short of the singularity, the same path is reachable.
  pose.head<3>() = d.pose.reference.head<3>() + 0.8 * t;
  EXPECT_NO_THROW(inverse_kinematics(d, m, chosen_of(d, pose), work));
}

/// Rigid legs and elastic actuators: K = J^T diag(k) J to 1e-10 (the condensation's rounding
/// on a system of some 100 unknowns is ~1e-13 relative).
TEST(ParallelHexapod, StiffnessIsGosselinsClosedForm) {
  const double k = 2e7;
  const Design d = test::hexapod(k);
  const KinematicModel m = kinematic_model(d);
  KinematicsWork work;
  engine::StructureData data;
  std::mt19937 rng(1);
  const int poses = test::sanitized() ? 3 : 20;
  for (int n = 0; n < poses; ++n) {
    const FullPose pose = random_hexapod_pose(rng);
    const Assembly a = inverse_kinematics(d, m, chosen_of(d, pose), work);
    EXPECT_LT((a.pose - pose).cwiseAbs().maxCoeff(), 1e-11);
    if (n < 3) {  // the forward kinematics of the leg lengths: the same pose (its branch)
      EXPECT_LT((forward_kinematics(d, m, a.actuators, work).pose - pose).cwiseAbs().maxCoeff(),
                1e-11);
    }
    const test::HexapodGeometry g = test::hexapod_geometry();
    const Matrix3d Q = orientation(pose(3), pose(4), pose(5));
    for (int i = 0; i < 6; ++i) {
      // The actuator's value is the leg length |b_i - a_i| (its reference value + the slide).
      const double length = (pose.head<3>() + Q * (g.platform[i] - g.point) - g.base[i]).norm();
      EXPECT_NEAR(a.actuators(i), length, 1e-12);
    }
    EXPECT_LT(
        relative(stiffness_at(d, m, a, data), hexapod_closed_form(pose, VectorXd::Constant(6, k))),
        1e-10);
  }
}

/// Elastic steel legs between ideal joints: each leg is a two-force member, its axial stiffness
/// the actuator's in series with the rod's, 1/k = 1/k_act + L/(EA) (L the rod, half the leg).
TEST(ParallelHexapod, BeamLegsAddTheirAxialComplianceInSeries) {
  const double k = 2e7;
  const Design d = test::hexapod(k, true);
  const KinematicModel m = kinematic_model(d);
  KinematicsWork work;
  engine::StructureData data;
  const test::HexapodGeometry g = test::hexapod_geometry();
  const double EA = 210e9 * tube_section(0.040, 0.003).area;
  std::mt19937 rng(2);
  for (int n = 0; n < (test::sanitized() ? 2 : 10); ++n) {
    const FullPose pose = random_hexapod_pose(rng);
    const Assembly a = inverse_kinematics(d, m, chosen_of(d, pose), work);
    VectorXd series(6);
    for (int i = 0; i < 6; ++i) {
      const double rod = 0.5 * (g.platform[i] - g.base[i]).norm();
      series(i) = 1.0 / (1.0 / k + rod / EA);
    }
    EXPECT_LT(relative(stiffness_at(d, m, a, data), hexapod_closed_form(pose, series)), 1e-10);
  }
}

/// The Delta's motor angles against the closed form: the elbow E(theta) = B + a (cos theta e_r -
/// sin theta e_z) lies at the rod's length L from the foot F = P + r_p e_r, i.e.
/// A cos theta + B sin theta = C, a quadratic in tan(theta / 2) whose root of the reference
/// branch (arms outward) is theta.
TEST(ParallelDelta, MotorAnglesAreTheClosedForm) {
  const test::DeltaGeometry g;
  const Design d = test::delta(10 * kDegree);
  const KinematicModel m = kinematic_model(d);
  KinematicsWork work;
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int checked = 0;
  for (int n = 0; n < (test::sanitized() ? 5 : 40); ++n) {
    const Vector3d P(0.12 * u(rng), 0.12 * u(rng), -0.45 + 0.08 * u(rng));
    Pose pose(3);
    pose << P;
    const Assembly a = inverse_kinematics(d, m, pose, work);
    for (int i = 0; i < 3; ++i) {
      const Vector3d f = P + g.platform * g.radial(i) - g.base * g.radial(i);
      const double A = -2 * g.arm * f.dot(g.radial(i));
      const double B = 2 * g.arm * f.z();
      const double C = g.rod * g.rod - g.arm * g.arm - f.squaredNorm();
      // (C + A) tau^2 - 2 B tau + (C - A) = 0; the branch with the elbow outward: the root
      // with the larger tau's minus sign (checked at the reference below).
      const double root = std::sqrt(B * B + A * A - C * C);
      const double theta = 2 * std::atan((B + root) / (C + A));
      EXPECT_NEAR(a.actuators(i), theta, 1e-11) << P.transpose();
      ++checked;
    }
    EXPECT_LT((a.pose.tail<3>()).cwiseAbs().maxCoeff(), 1e-12);  // the orientation is kept
    // The forward kinematics of these motor angles (all bodies unknown, the parallelograms
    // keeping the orientation) gives the pose back.
    const Assembly back = forward_kinematics(d, m, a.actuators, work);
    EXPECT_LT((back.pose - a.pose).cwiseAbs().maxCoeff(), 1e-11);
  }
  EXPECT_GT(checked, 0);
}

/// K at the home pose (arms 30 deg down), reached from a reference with the arms 10 deg down,
/// against the mechanism file of the same robot at that pose (a different code path: the
/// file reader's elements at their place), to 1e-9.
TEST(ParallelDelta, StiffnessAtHomeIsTheMechanismFiles) {
  const Design d = test::delta(10 * kDegree);
  const KinematicModel m = kinematic_model(d);
  KinematicsWork work;
  Pose home(3);
  home << 0.0, 0.0, -0.4651074752429988;
  const Assembly a = inverse_kinematics(d, m, home, work);
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(a.actuators(i), 30 * kDegree, 1e-12);
  }
  engine::StructureData data;
  const Matrix6d K = stiffness_at(d, m, a, data);
  const io::Mechanism mechanism =
      io::load_mechanism(std::string(MSA_SOURCE_DIR) + "/examples/mechanisms/delta.yaml");
  engine::StructureData file_data;
  const Matrix6d expected = engine::output_stiffness(mechanism.structure, file_data);
  EXPECT_LT(relative(K, expected), 1e-9) << K << "\n\n" << expected;
}

/// The 3-PRS: the inverse kinematics finds x, y and yaw with every joint's equation held to
/// 1e-12; the forward kinematics of its actuator values gives the pose back; K symmetric
/// positive definite.
TEST(ParallelThreePrs, InverseForwardRoundTripAndStiffness) {
  const Design d = test::three_prs();
  const KinematicModel m = kinematic_model(d);
  KinematicsWork work;
  engine::StructureData data;
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int n = 0; n < (test::sanitized() ? 2 : 10); ++n) {
    Pose pose(3);
    pose << 0.5 + 0.05 * u(rng), 12 * kDegree * u(rng), 12 * kDegree * u(rng);
    const Assembly a = inverse_kinematics(d, m, pose, work);
    EXPECT_NEAR(a.pose(2), pose(0), 1e-12);
    EXPECT_NEAR(a.pose(3), pose(1), 1e-12);
    EXPECT_NEAR(a.pose(4), pose(2), 1e-12);
    VectorXd r;
    MatrixXd J;
    loop_equations(d, m, a.bodies, a.pose, r, J);
    EXPECT_LT(r.cwiseAbs().maxCoeff(), 1e-12);
    const Assembly back = forward_kinematics(d, m, a.actuators, work);
    EXPECT_LT((back.pose - a.pose).cwiseAbs().maxCoeff(), 1e-11);
    const Matrix6d K = stiffness_at(d, m, a, data);
    EXPECT_LT((K - K.transpose()).norm(), 1e-12 * K.norm());
    EXPECT_GT(Eigen::SelfAdjointEigenSolver<Matrix6d>(K).eigenvalues().minCoeff(), 0.0);
  }
}

/// Not a test: the cost of one pose (IK + structure + K), printed. Run with
/// --gtest_also_run_disabled_tests --gtest_filter='ParallelSpeed.*'.
TEST(ParallelSpeed, DISABLED_CostOfOnePose) {
  for (const bool hexapod : {true, false}) {
    const Design d = hexapod ? test::hexapod(2e7) : test::delta(10 * kDegree);
    const KinematicModel m = kinematic_model(d);
    KinematicsWork work;
    engine::StructureData data;
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    const int n = 2000;
    double ik = 0.0, build = 0.0, total = 0.0, sum = 0.0;
    for (int k = 0; k < n; ++k) {
      FullPose full = hexapod ? random_hexapod_pose(rng) : FullPose::Zero();
      if (!hexapod) {
        full.head<3>() << 0.12 * u(rng), 0.12 * u(rng), -0.45 + 0.08 * u(rng);
      }
      const Pose pose = chosen_of(d, full);
      const auto t0 = std::chrono::steady_clock::now();
      const Assembly a = inverse_kinematics(d, m, pose, work);
      const auto t1 = std::chrono::steady_clock::now();
      const engine::Structure s = structure_at(d, m, a);
      const auto t15 = std::chrono::steady_clock::now();
      sum += engine::output_stiffness(s, data)(2, 2);
      const auto t2 = std::chrono::steady_clock::now();
      build += std::chrono::duration<double>(t15 - t1).count();
      ik += std::chrono::duration<double>(t1 - t0).count();
      total += std::chrono::duration<double>(t2 - t0).count();
    }
    std::printf("%s: IK %.1f us, structure %.1f us, IK + structure + K %.1f us per pose (%g)\n",
                hexapod ? "hexapod" : "Delta", 1e6 * ik / n, 1e6 * build / n, 1e6 * total / n, sum);
  }
}

}  // namespace
}  // namespace msa::parallel
