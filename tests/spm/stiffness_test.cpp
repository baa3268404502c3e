// The spherical manipulator's stiffness model against an independent whole-mechanism frame model,
// limits and identities.
#include "msa/spm/stiffness.hpp"
#include "msa/constants.hpp"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <random>
#include <sstream>

#include "msa/spatial.hpp"
#include "support/matchers.hpp"
#include "support/mechanism_frame_model.hpp"
#include "support/random.hpp"

namespace msa::spm {
namespace {
Design make_design(double alpha1, double alpha2, double beta1, double beta2) {
  Design d;
  d.name = "test";
  d.alpha1 = alpha1 * kDegree;
  d.alpha2 = alpha2 * kDegree;
  d.beta1 = beta1 * kDegree;
  d.beta2 = beta2 * kDegree;
  d.proximal = {0.12, rectangle_section(0.008, 0.020), make_material(70e9, 0.33)};
  d.distal = {0.10, rectangle_section(0.010, 0.016), make_material(70e9, 0.33)};
  d.actuator_stiffness = 1e4;
  d.actuation.assign(3, Actuation::base);
  validate_design(d);
  return d;
}

Design agile_eye() {
  Design d = make_design(90, 90, 54.7356103, 54.7356103);
  d.name = "agile-eye";
  d.distal = d.proximal;
  return d;
}

// The non-symmetric design of issue 3, with R1 != R2 and middle actuation on leg 2.
Design non_symmetric() {
  Design d = make_design(50, 75, 40, 30);
  d.name = "non-symmetric";
  d.actuation[1] = Actuation::middle;
  return d;
}

using test::frame_model_stiffness;

TEST(SpmStiffness, LegsHaveRankFourWithPassiveNullSpace) {
  for (const Design& design : {agile_eye(), non_symmetric()}) {
    const Matrix3d Q = orientation_from_zyx(10 * kDegree, -5 * kDegree, 8 * kDegree);
    const RobotStiffness result =
        robot_stiffness(design, Q, default_mode(design), engine::Solver::dense);
    for (int i = 0; i < design.legs; ++i) {
      EXPECT_EQ(result.legs[i].rank, 4) << design.name << " leg " << i + 1;
      const Vector3d w = intermediate_axis(design, i, result.theta[i]);
      const Vector3d v = Q * leg_axes(design, i).v_platform;
      const Matrix6d& K = result.legs[i].K;
      Vector6d about_w = Vector6d::Zero(), about_v = Vector6d::Zero();
      about_w.tail<3>() = w;
      about_v.tail<3>() = v;
      // Rotations about w_i and v_i through O cost no energy (passive joints 3-4 and 5-6, the
      // actuated joint being 1-2) — for middle actuation the null space is about u_i and v_i.
      const Vector3d first_free =
          design.actuation[i] == Actuation::base ? w : leg_axes(design, i).u;
      about_w.tail<3>() = first_free;
      EXPECT_LT((K * about_w).norm(), 1e-9 * K.norm()) << "leg " << i + 1;
      EXPECT_LT((K * about_v).norm(), 1e-9 * K.norm()) << "leg " << i + 1;
      // The reported null space spans exactly these two pure rotations.
      const Matrix6Xd& N = result.legs[i].null_space;
      ASSERT_EQ(N.cols(), 2);
      EXPECT_LT(N.topRows<3>().cwiseAbs().maxCoeff(), 1e-9);
      for (const Vector6d& twist : {about_w, about_v}) {
        const Vector6d projected = N * (N.transpose() * N).inverse() * N.transpose() * twist;
        EXPECT_LT((projected - twist).norm(), 1e-8);
      }
    }
    EXPECT_EQ(engine::stiffness_rank(result.K), 6);
    EXPECT_LT((result.K - result.K.transpose()).cwiseAbs().maxCoeff(), 1e-9 * result.K.norm());
    Eigen::SelfAdjointEigenSolver<Matrix6d> eigen(result.K);
    EXPECT_GT(eigen.eigenvalues().minCoeff(), 0.0);
  }
}

TEST(SpmStiffness, WholeMechanismFrameModelAgreesAndConverges) {
  // Same beam theory on both sides. The chord polygon converges at second order: the error (max
  // abs entry difference over max abs entry) must fall by 4 from 32 to 64 elements per link.
  // Measured at 64: 1.7e-4 for the Agile Eye (its slender 90 deg arcs carry translations partly
  // in membrane action, which chords approximate worst), 6.4e-5 for the non-symmetric design:
  // the 1e-4 at 64 holds for the latter only, so the bound at 64 is 2e-4, 1e-4 is
  // required at 128, and the tight check is on the Richardson extrapolation
  // (4 K_64 - K_32) / 3, whose O(N^-4) error must be below 1e-6.
  for (const Design& design : {agile_eye(), non_symmetric()}) {
    const Matrix3d Q = orientation_from_zyx(15 * kDegree, 10 * kDegree, -5 * kDegree);
    const Matrix6d msa = robot_stiffness(design, Q, default_mode(design), engine::Solver::dense).K;
    const Matrix6d K32 = frame_model_stiffness(design, Q, 32);
    const Matrix6d K64 = frame_model_stiffness(design, Q, 64);
    ASSERT_TRUE(msa.allFinite() && K32.allFinite() && K64.allFinite());
    const auto error = [&](const Matrix6d& K) {
      return (K - msa).cwiseAbs().maxCoeff() / msa.cwiseAbs().maxCoeff();
    };
    const double e32 = error(K32);
    const double e64 = error(K64);
    const double e128 = error(frame_model_stiffness(design, Q, 128));
    const double extrapolated = error((4.0 * K64 - K32) / 3.0);
    std::ostringstream text;
    text << e64 << " (128: " << e128 << ", Richardson " << extrapolated << ")";
    RecordProperty(design.name + "_error_64", text.str());
    EXPECT_LT(e64, 2e-4) << design.name;
    EXPECT_LT(e128, 1e-4) << design.name;
    EXPECT_GT(e32 / e64, 3.6) << design.name;
    EXPECT_LT(e32 / e64, 4.4) << design.name;
    EXPECT_LT(extrapolated, 1e-6) << design.name;
  }
}

TEST(SpmStiffness, DenseAndFastAgreeOnRandomPoses) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> angle(-20 * kDegree, 20 * kDegree);
  int evaluated = 0;
  for (const Design& design : {agile_eye(), non_symmetric()}) {
    for (int trial = 0; trial < 50; ++trial) {
      const Matrix3d Q = test::random_orientation(angle, rng);
      if (!inverse_kinematics(design, Q, default_mode(design)).all_reachable()) {
        continue;
      }
      ++evaluated;
      const Matrix6d dense =
          robot_stiffness(design, Q, default_mode(design), engine::Solver::dense).K;
      const Matrix6d fast =
          robot_stiffness(design, Q, default_mode(design), engine::Solver::fast).K;
      EXPECT_TRUE(test::near_max_relative(fast, dense, 1e-10)) << trial;
    }
  }
  EXPECT_GT(evaluated, 60);
}

TEST(SpmStiffness, RigidLinkLimitIsTheActuatorStiffness) {
  // E (and so G) scaled by 1e6: the rotational block tends to J^T diag(K_act) J, the stiffness the
  // actuators give a mechanism of rigid links, with a relative error of order 1e-6 (the link
  // compliance left); the translational block grows with E. J follows the actuation (M19): the
  // mixed non-symmetric design and an all-middle one check its middle-actuated rows against MSA.
  Design middle = make_design(60, 80, 30, 45);
  middle.actuation.assign(3, Actuation::middle);
  for (Design design : {agile_eye(), make_design(50, 75, 40, 30), non_symmetric(), middle}) {
    const Matrix3d Q = orientation_from_zyx(5 * kDegree, -10 * kDegree, 12 * kDegree);
    const RobotStiffness flexible =
        robot_stiffness(design, Q, default_mode(design), engine::Solver::dense);
    for (LinkDesign* link : {&design.proximal, &design.distal}) {
      link->material =
          make_material(link->material.youngs_modulus * 1e6, link->material.poisson_ratio);
    }
    const RobotStiffness stiff =
        robot_stiffness(design, Q, default_mode(design), engine::Solver::dense);
    const MatrixXd J = velocity_jacobian(design, Q, stiff.theta);
    const Matrix3d expected = design.actuator_stiffness * J.transpose() * J;
    EXPECT_TRUE(test::near_max_relative(stiff.K.bottomRightCorner<3, 3>(), expected, 1e-4));
    Eigen::SelfAdjointEigenSolver<Matrix3d> before(flexible.K.topLeftCorner<3, 3>());
    Eigen::SelfAdjointEigenSolver<Matrix3d> after(stiff.K.topLeftCorner<3, 3>());
    EXPECT_GT(after.eigenvalues().minCoeff(), 1e5 * before.eigenvalues().minCoeff());
  }
}

TEST(SpmStiffness, IndicesMatchTheirDefinitions) {
  // Worst-case deflections against a brute-force search over unit loads; block eigenvalues.
  const Design design = non_symmetric();
  const Matrix6d K = robot_stiffness(design, orientation_from_zyx(0.1, 0.2, -0.1),
                                     default_mode(design), engine::Solver::fast)
                         .K;
  const engine::StiffnessIndices indices = engine::stiffness_indices(K);
  const Matrix6d C = K.inverse();
  double worst_force = 0.0, worst_moment = 0.0;
  std::mt19937 rng(1);
  std::normal_distribution<double> normal(0.0, 1.0);
  for (int k = 0; k < 20000; ++k) {
    const Vector3d d = test::draw_three(normal, rng).normalized();
    worst_force = std::max(worst_force, (C.topLeftCorner<3, 3>() * d).norm());
    worst_moment = std::max(worst_moment, (C.bottomRightCorner<3, 3>() * d).norm());
  }
  // Random search approaches the maximum from below, quadratically: within 1e-3 with 2e4 samples.
  EXPECT_GE(indices.worst_force_deflection, worst_force * (1 - 1e-12));
  EXPECT_NEAR(indices.worst_force_deflection / worst_force, 1.0, 1e-3);
  EXPECT_GE(indices.worst_moment_deflection, worst_moment * (1 - 1e-12));
  EXPECT_NEAR(indices.worst_moment_deflection / worst_moment, 1.0, 1e-3);
  for (int k = 0; k < 3; ++k) {
    const Vector3d d = indices.translational_directions.col(k);
    EXPECT_NEAR(d.dot(K.topLeftCorner<3, 3>() * d), indices.translational_eigenvalues(k),
                1e-9 * indices.translational_eigenvalues(2));
  }
  EXPECT_THROW(engine::stiffness_indices(Matrix6d::Zero()), SingularConfiguration);
}

TEST(SpmStiffness, ThreeFoldSymmetry) {
  // For a symmetric design, the pose Rz(120) Q Rz(120)^T is the pose Q seen after relabelling the
  // legs, so K_C maps as diag(Rz, Rz) K_C diag(Rz, Rz)^T.
  const Design design = agile_eye();
  const Matrix3d Q = orientation_from_zyx(12 * kDegree, 7 * kDegree, -9 * kDegree);
  const Matrix3d Rz = rotation_z(120 * kDegree);
  const Matrix6d K = robot_stiffness(design, Q, {1, 1, 1}, engine::Solver::fast).K;
  const Matrix6d K_rotated =
      robot_stiffness(design, Rz * Q * Rz.transpose(), {1, 1, 1}, engine::Solver::fast).K;
  EXPECT_TRUE(test::near_max_relative(K_rotated, rotate_6x6(K, Rz), 1e-12));
}

}  // namespace
}  // namespace msa::spm
