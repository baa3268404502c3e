// The planar 3-RRR stiffness model (docs/planar-3rrr.md, section 6) against an independent frame
// model, the rigid-link limit, and its invariances.
#include "msa/planar/stiffness.hpp"

#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <iomanip>
#include <random>
#include <sstream>

#include "msa/errors.hpp"
#include "msa/spatial.hpp"
#include "support/frame_fem.hpp"
#include "support/matchers.hpp"
#include "support/planar_designs.hpp"

namespace msa::planar {
namespace {

using test::near_diagonal_scaled;

using test::actuation_schemes;
using test::with_actuation;

std::string scientific(double value) {
  std::ostringstream out;
  out << std::scientific << std::setprecision(2) << value;
  return out.str();
}

struct Case {
  Design design;
  Pose pose;
  WorkingMode mode;
};

// Reachable poses in several working modes, at least 0.05 from both singularities, for every
// actuation scheme (draws in a fixed order).
std::vector<Case> cases(int per_scheme, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> position(-0.12, 0.12);
  std::uniform_real_distribution<double> angle(-0.6, 0.6);
  std::uniform_int_distribution<int> mode_index(0, 7);
  std::vector<Case> result;
  for (const Design& design : actuation_schemes()) {
    int found = 0;
    for (int attempt = 0; attempt < 1000 && found < per_scheme; ++attempt) {
      const double x = position(rng);
      const double y = position(rng);
      const double phi = angle(rng);
      const WorkingMode mode = all_working_modes()[mode_index(rng)];
      const Pose pose(x, y, phi);
      const InverseKinematics ik = inverse_kinematics(design, pose, mode);
      if (!ik.all_reachable()) {
        continue;
      }
      const robot::SingularityMeasures m = singularity_measures(design, pose, ik);
      if (m.serial > 0.05 && m.parallel > 0.05) {
        result.push_back({design, pose, mode});
        ++found;
      }
    }
    EXPECT_EQ(found, per_scheme);
  }
  return result;
}

// The twist at P of a unit rotation about z through the point X: (z x (P - X); z).
Vector6d rotation_about_z_through(const Vector3d& X, const Pose& pose) {
  Vector6d t;
  t.head<3>() = Vector3d::UnitZ().cross(Vector3d(pose.x(), pose.y(), 0.0) - X);
  t.tail<3>() = Vector3d::UnitZ();
  return t;
}

TEST(PlanarStiffness, SymmetricPositiveDefiniteWithRankFourLegs) {
  for (const Case& c : cases(8, 1)) {
    const RobotStiffness r = robot_stiffness(c.design, c.pose, c.mode, engine::Solver::dense);
    const Matrix6d& K = r.K;
    EXPECT_LT((K - K.transpose()).cwiseAbs().maxCoeff(), 1e-12 * K.cwiseAbs().maxCoeff());
    EXPECT_EQ(Eigen::LLT<Matrix6d>(K).info(), Eigen::Success);
    EXPECT_EQ(engine::stiffness_rank(K), 6);
    for (int i = 0; i < kLegs; ++i) {
      const LegConfiguration& leg = r.ik.legs[i];
      EXPECT_EQ(r.legs[i].rank, 4) << "leg " << i + 1;
      // The null space: rotations about z through the two passive joints (A or B, and C).
      const Vector3d first_passive = c.design.actuation[i] == Actuation::base ? leg.B : leg.A;
      for (const Vector3d& X : {first_passive, leg.C}) {
        const Vector6d t = rotation_about_z_through(X, c.pose);
        EXPECT_LT((r.legs[i].K * t).norm(), 1e-9 * r.legs[i].K.norm() * t.norm());
      }
    }
    // The plane z = 0 is a plane of symmetry: in-plane and out-of-plane motions decouple.
    const int in[3] = {0, 1, 5};
    const int out[3] = {2, 3, 4};
    for (const int a : in) {
      for (const int b : out) {
        EXPECT_LT(std::abs(K(a, b)), 1e-12 * std::sqrt(K(a, a) * K(b, b)));
      }
    }
  }
}

TEST(PlanarStiffness, DenseAndFastSolversAgree) {
  double worst = 0.0;
  for (const Case& c : cases(8, 2)) {
    const Matrix6d dense = robot_stiffness(c.design, c.pose, c.mode, engine::Solver::dense).K;
    const Matrix6d fast = robot_stiffness(c.design, c.pose, c.mode, engine::Solver::fast).K;
    EXPECT_TRUE(near_diagonal_scaled(fast, dense, 1e-10));
    worst = std::max(worst, test::diagonal_scaled_error(fast, dense));
  }
  RecordProperty("worst_diagonal_scaled_error", scientific(worst));
}

// The same legs as an independent frame model (tests/support/frame_fem: direct stiffness method,
// hinges by constraint elimination, condensation onto P). Each link is one straight Timoshenko
// element, exact in both models, so they differ only by rounding: the condensation's conditioning
// (stiffness ratios up to ~1e7 between the links' axial and the actuators' directions) times
// 1e-16 stays well below the 1e-9 asked.
Matrix6d frame_model_stiffness(const Design& design, const Pose& pose, const WorkingMode& mode) {
  test::FrameModel model;
  const InverseKinematics ik = inverse_kinematics(design, pose, mode);
  const int platform = model.add_node(Vector3d(pose.x(), pose.y(), 0.0));
  const auto hinge = [&](int leader, int follower, double stiffness) {
    Matrix6Xd S = Matrix6Xd::Zero(6, 1);
    S(5, 0) = 1.0;
    model.add_hinge(leader, follower, S, MatrixUpTo6d::Constant(1, 1, stiffness));
  };
  const Vector3d z = Vector3d::UnitZ();
  for (int i = 0; i < kLegs; ++i) {
    const LegConfiguration& leg = ik.legs[i];
    const bool base = design.actuation[i] == Actuation::base;
    const double k = design.actuator_stiffness;
    const int ground = model.add_node(leg.A);
    model.clamp(ground);
    const int proximal_start = model.add_node(leg.A);
    hinge(ground, proximal_start, base ? k : 0.0);
    const int proximal_end = model.add_node(leg.B);
    model.add_beam(proximal_start, proximal_end, proximal_beam(design), z.cross(leg.B - leg.A));
    const int distal_start = model.add_node(leg.B);
    hinge(proximal_end, distal_start, base ? 0.0 : k);
    const int distal_end = model.add_node(leg.C);
    model.add_beam(distal_start, distal_end, distal_beam(design), z.cross(leg.C - leg.B));
    const int platform_point = model.add_node(leg.C);
    model.add_rigid_tie(platform, platform_point);
    hinge(platform_point, distal_end, 0.0);
  }
  return model.condensed_stiffness(platform);
}

TEST(PlanarStiffness, IndependentFrameModelAgrees) {
  double worst = 0.0;
  for (const Case& c : cases(5, 3)) {
    const Matrix6d msa = robot_stiffness(c.design, c.pose, c.mode, engine::Solver::fast).K;
    const Matrix6d frame = frame_model_stiffness(c.design, c.pose, c.mode);
    EXPECT_TRUE(near_diagonal_scaled(msa, frame, 1e-9)) << to_string(c.mode);
    worst = std::max(worst, test::diagonal_scaled_error(msa, frame));
  }
  RecordProperty("worst_diagonal_scaled_error", scientific(worst));
}

// Rigid links: the in-plane block of K_C tends to J^T diag(k) J, the actuators' stiffness seen
// through the kinematics; the error is the ratio of the links' compliance to the actuators', so
// it falls in proportion to 1/E.
TEST(PlanarStiffness, RigidLinksTendToActuatorOnlyStiffness) {
  for (const Case& c : cases(4, 4)) {
    const auto error_at = [&](double factor) {
      Design design = c.design;
      design.proximal.material.youngs_modulus *= factor;
      design.distal.material.youngs_modulus *= factor;
      const RobotStiffness r = robot_stiffness(design, c.pose, c.mode, engine::Solver::fast);
      const Matrix3d expected = actuator_only_stiffness(design, c.pose, r.ik);
      return test::diagonal_scaled_error(in_plane_block(r.K), expected);
    };
    const double soft = error_at(1e3);
    const double stiff = error_at(1e6);
    EXPECT_LT(stiff, 1e-5);
    EXPECT_LT(stiff, 3e-3 * soft);  // ~1e-3: linear in 1/E
    RecordProperty("error_E_x1e3", scientific(soft));
    RecordProperty("error_E_x1e6", scientific(stiff));
    // Real links are softer: K_C lies below the actuator-only stiffness.
    const RobotStiffness r = robot_stiffness(c.design, c.pose, c.mode, engine::Solver::fast);
    const Matrix3d difference =
        actuator_only_stiffness(c.design, c.pose, r.ik) - in_plane_block(r.K);
    EXPECT_GT(Eigen::SelfAdjointEigenSolver<Matrix3d>(difference).eigenvalues().minCoeff(),
              -1e-9 * difference.norm());
  }
}

TEST(PlanarStiffness, RotatingTheRobotRotatesKc) {
  for (const Case& c : cases(3, 5)) {
    const Matrix6d K = robot_stiffness(c.design, c.pose, c.mode, engine::Solver::fast).K;
    for (const double alpha : {0.3, -1.2, 2.5}) {
      // Rotating the base points by alpha and the pose (P -> Rz P, phi -> phi + alpha) rotates
      // every point of the mechanism; the platform points stay in the platform frame.
      Design rotated = c.design;
      for (double& a : rotated.base_angles) {
        a += alpha;
      }
      const Matrix3d R = rotation_z(alpha);
      const Vector3d P = R * Vector3d(c.pose.x(), c.pose.y(), 0.0);
      const Pose pose(P.x(), P.y(), c.pose.z() + alpha);
      const Matrix6d K_rotated = robot_stiffness(rotated, pose, c.mode, engine::Solver::fast).K;
      EXPECT_TRUE(near_diagonal_scaled(K_rotated, rotate_6x6(K, R), 1e-10));
    }
  }
}

TEST(PlanarStiffness, ElasticPassiveJointsGiveFullRankLegs) {
  Design design = default_design();
  design.passive_joint_stiffness = 1e3;
  const Pose pose(0.03, -0.02, 0.1);
  const RobotStiffness r = robot_stiffness(design, pose, {1, 1, 1}, engine::Solver::dense);
  for (const LegStiffness& leg : r.legs) {
    EXPECT_EQ(leg.rank, 6);
  }
  const Matrix6d fast = robot_stiffness(design, pose, {1, 1, 1}, engine::Solver::fast).K;
  EXPECT_TRUE(near_diagonal_scaled(fast, r.K, 1e-10));
}

}  // namespace
}  // namespace msa::planar
