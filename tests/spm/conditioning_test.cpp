// The kinematic conditioning index (docs/model.md, M28) against finite differences of the
// inverse kinematics, at singular and symmetric poses, and across solvers and batch paths.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <cstring>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "msa/constants.hpp"
#include "msa/spm/batch.hpp"
#include "msa/spm/kinematics.hpp"
#include "support/examples.hpp"
#include "support/random.hpp"

namespace msa::spm {
namespace {
using test::example_designs;

// The actuated joint variable of leg i at Q, from the geometry alone (not from the Jacobian's
// formulas): base actuation, theta_i of the inverse kinematics; middle actuation, the angle of the
// distal link relative to the proximal one about w_i, i.e. the angle from the plane (u_i, w_i) to
// the plane (w_i, v_i) measured about w_i (normals u x w and w x v). A common rotation of both
// links about u_i leaves it unchanged, so its rate is the middle joint's rate alone.
double actuated_variable(const Design& design, int leg, const Matrix3d& Q, int sigma) {
  const double theta = leg_inverse_kinematics(design, leg, Q, sigma).value();
  if (design.actuation[leg] == Actuation::base) {
    return theta;
  }
  const LegAxes axes = leg_axes(design, leg);
  const Vector3d w = intermediate_axis(design, leg, theta);
  const Vector3d v = Q * axes.v_platform;
  const Vector3d proximal = axes.u.cross(w), distal = w.cross(v);
  return std::atan2(w.dot(proximal.cross(distal)), proximal.dot(distal));
}

// J^-1 (legs x 3, theta_dot = J^-1 omega) by central differences: column k from the platform
// turned by -h and +h about the base axis e_k, Q(+-h) = exp(+-h [e_k]x) Q (omega in B).
MatrixXd inverse_jacobian_by_differences(const Design& design, const Matrix3d& Q,
                                         const WorkingMode& mode, double h) {
  MatrixXd M(design.legs, 3);
  for (int k = 0; k < 3; ++k) {
    const Matrix3d turn = Eigen::AngleAxisd(h, Vector3d::Unit(k)).toRotationMatrix();
    const Matrix3d plus = turn * Q, minus = turn.transpose() * Q;
    for (int i = 0; i < design.legs; ++i) {
      const double difference = wrap_angle(actuated_variable(design, i, plus, mode[i]) -
                                           actuated_variable(design, i, minus, mode[i]));
      M(i, k) = difference / (2.0 * h);
    }
  }
  return M;
}

std::string scientific(double x) {
  std::ostringstream text;
  text.precision(3);
  text << std::scientific << x;
  return text.str();
}

double singular_value_ratio(const MatrixXd& M) {
  const Eigen::VectorXd s = Eigen::JacobiSVD<MatrixXd>(M).singularValues();
  return s.size() < 3 ? 0.0 : s(2) / s(0);
}

// Every example (base: wrist-rehab, agile-eye; middle: middle-actuated; mixed: non-symmetric) and
// a 4-leg wrist design with alternating actuation (J^-1 is 4 x 3; the index is the ratio of its
// singular values, those of the least-squares J = (J^-1)^+ inverted).
std::vector<Design> designs_to_check() {
  std::vector<Design> designs = example_designs();
  Design four = designs[0];
  four.name = "four-legs";
  four.legs = 4;
  four.actuation = {Actuation::base, Actuation::middle, Actuation::base, Actuation::middle};
  designs.push_back(four);
  return designs;
}

// The index against finite differences at random reachable, non-singular poses. Step h = 1e-5
// rad: the central difference's error is truncation, h^2 / 6 |q'''| (measured to scale as h^2:
// at the worst pose, on the non-symmetric design with a serial measure of 0.06, 8e-4, 8e-6, 8e-8
// for h = 1e-3, 1e-4, 1e-5), well above its rounding error eps |q| / h ~ 1e-11 and far below the
// 1e-6 bar, which leaves room for poses nearer a singularity, where q''' grows
// (acos' = -1 / sin gamma near the edge of a leg's reach).
TEST(Conditioning, AgreesWithFiniteDifferencesOfTheInverseKinematics) {
  std::mt19937 rng(29);
  std::uniform_real_distribution<double> angle(-30 * kDegree, 30 * kDegree);
  double max_error = 0.0;
  int total = 0;
  for (const Design& design : designs_to_check()) {
    const BatchPlan plan = make_batch_plan(design);
    robot::BatchRequest request;
    request.indices = true;
    request.conditioning = true;
    int checked = 0;
    for (int trial = 0; trial < 60; ++trial) {
      const Matrix3d Q = test::random_orientation(angle, rng);
      WorkingMode mode = default_mode(design);
      mode[1] = trial % 2 == 0 ? 1 : -1;
      robot::PoseResult result;
      evaluate_pose(plan, Q, mode, request, result);
      if (result.status != robot::PoseStatus::ok) {
        continue;
      }
      const double expected =
          singular_value_ratio(inverse_jacobian_by_differences(design, Q, mode, 1e-5));
      EXPECT_NEAR(result.conditioning, expected, 1e-6)
          << design.name << " trial " << trial << " mode " << to_string(mode);
      max_error = std::max(max_error, std::abs(result.conditioning - expected));
      ++checked;
    }
    EXPECT_GT(checked, 10) << design.name;
    total += checked;
  }
  RecordProperty("poses", total);
  RecordProperty("max_fd_error", scientific(max_error));
}

TEST(Conditioning, IsInTheUnitIntervalAndTheSameForBothSolvers) {
  std::mt19937 rng(31);
  std::uniform_real_distribution<double> angle(-40 * kDegree, 40 * kDegree);
  double max_difference = 0.0;
  for (const Design& design : designs_to_check()) {
    const BatchPlan plan = make_batch_plan(design);
    int compared = 0;
    for (int trial = 0; trial < 80; ++trial) {
      const Matrix3d Q = test::random_orientation(angle, rng);
      const WorkingMode mode = default_mode(design);
      robot::BatchRequest fast, dense;
      fast.indices = dense.indices = true;
      dense.solver = engine::Solver::dense;
      robot::PoseResult f, d;
      evaluate_pose(plan, Q, mode, fast, f);
      evaluate_pose(plan, Q, mode, dense, d);
      ASSERT_EQ(f.status, d.status) << design.name << " trial " << trial;
      if (f.status == robot::PoseStatus::unreachable) {
        EXPECT_EQ(f.conditioning, 0.0);
        EXPECT_EQ(d.conditioning, 0.0);
        continue;
      }
      EXPECT_GE(f.conditioning, 0.0);
      EXPECT_LE(f.conditioning, 1.0);
      // The dense path's w_i come from the angles of inverse_kinematics() (atan2, acos, then
      // intermediate_axis()), the fast path's from the kernel's trigonometry-free formulas.
      EXPECT_NEAR(f.conditioning, d.conditioning, 1e-12) << design.name << " trial " << trial;
      max_difference = std::max(max_difference, std::abs(f.conditioning - d.conditioning));
      ++compared;
      // Not computed unless asked for.
      robot::PoseResult plain;
      evaluate_pose(plan, Q, mode, robot::BatchRequest{}, plain);
      EXPECT_EQ(plain.conditioning, 0.0);
    }
    EXPECT_GT(compared, 10) << design.name;
  }
  RecordProperty("max_fast_dense_difference", scientific(max_difference));
}

// A parallel singularity (A singular) of each actuation: base actuation with alpha1 = 90 deg and
// coaxial motors at home (all w_i x v_i vertical); the middle-actuated example at home (u_i and
// v_i in leg i's vertical plane, so all u_i x v_i horizontal). Both are singular poses, for which
// the index is filled too.
TEST(Conditioning, IsZeroAtParallelSingularities) {
  Design flat = example_designs()[0];
  flat.alpha1 = 90 * kDegree;
  const Design middle = example_designs()[2];
  for (const Design& design : {flat, middle}) {
    const BatchPlan plan = make_batch_plan(design);
    for (const engine::Solver solver : {engine::Solver::fast, engine::Solver::dense}) {
      robot::BatchRequest request;
      request.indices = true;
      request.conditioning = true;
      request.solver = solver;
      robot::PoseResult result;
      evaluate_pose(plan, Matrix3d::Identity(), default_mode(design), request, result);
      EXPECT_EQ(result.status, robot::PoseStatus::singular) << design.name;
      EXPECT_LT(result.conditioning, 1e-9) << design.name << " " << engine::to_string(solver);
    }
    // Just off the singular pose the index is small but not zero (it is computed, not a default).
    // (A turn about y alone would not do for the middle-actuated design: it keeps the design's
    // mirror symmetry about the xz plane, and the pose stays singular.)
    robot::BatchRequest request;
    request.indices = true;
    request.conditioning = true;
    request.singularity_threshold = 0.0;
    robot::PoseResult near;
    evaluate_pose(plan, orientation_from_zyx(1e-3, 2e-3, -1e-3), default_mode(design), request,
                  near);
    EXPECT_GT(near.conditioning, 1e-6) << design.name;
    EXPECT_LT(near.conditioning, 1e-2) << design.name;
  }
}

// A serial singularity (B singular): the wrist design flexed about y until a leg reaches the edge
// of its reach, |C| = rho of M18, where det[u_i, w_i, v_i] = 0. The angle is bisected to the
// middle of the inverse kinematics' 1e-12 rounding slack (|C| / rho = 1 + 5e-13, still reachable,
// gamma clamped to 0), so that the determinant is zero to rounding.
TEST(Conditioning, IsZeroAtASerialSingularity) {
  const Design design = example_designs()[0];
  const WorkingMode mode = default_mode(design);
  const auto excess = [&](double t) {  // max_i |C_i| / rho_i - 1
    const Matrix3d Q = orientation_from_zyx(0.0, t, 0.0);
    double worst = -1.0;
    for (int i = 0; i < design.legs; ++i) {
      const LegAxes axes = leg_axes(design, i);
      const Vector3d v = Q * axes.v_platform;
      const double A = std::sin(design.alpha1) * axes.a.dot(v);
      const double B = std::sin(design.alpha1) * axes.b.dot(v);
      const double C = std::cos(design.alpha2) - std::cos(design.alpha1) * axes.u.dot(v);
      worst = std::max(worst, std::abs(C) / std::hypot(A, B) - 1.0);
    }
    return worst - 5e-13;
  };
  double lo = 0.0, hi = 0.0;
  for (double t = 0.0; t < 180 * kDegree; t += kDegree) {
    if (excess(t) > 0.0) {
      hi = t;
      break;
    }
    lo = t;
  }
  ASSERT_GT(hi, 0.0);
  for (int step = 0; step < 200 && hi - lo > 0.0; ++step) {
    const double mid = 0.5 * (lo + hi);
    if (mid == lo || mid == hi) {
      break;
    }
    (excess(mid) > 0.0 ? hi : lo) = mid;
  }
  const Matrix3d Q = orientation_from_zyx(0.0, lo, 0.0);
  ASSERT_TRUE(inverse_kinematics(design, Q, mode).all_reachable());
  const BatchPlan plan = make_batch_plan(design);
  for (const engine::Solver solver : {engine::Solver::fast, engine::Solver::dense}) {
    robot::BatchRequest request;
    request.indices = true;
    request.conditioning = true;
    request.solver = solver;
    robot::PoseResult result;
    evaluate_pose(plan, Q, mode, request, result);
    EXPECT_EQ(result.status, robot::PoseStatus::singular);
    EXPECT_LT(result.conditioning, 1e-9) << engine::to_string(solver);
  }
  robot::BatchRequest request;
  request.indices = true;
  request.conditioning = true;
  robot::PoseResult fast;
  evaluate_pose(plan, Q, mode, request, fast);
  EXPECT_LT(fast.singularity.serial, 1e-9);  // the premise: a serial singularity
  // Inside the reach the index grows from 0 with det[u_i, w_i, v_i] (~ sqrt of the distance to
  // the edge): computed, not a default.
  robot::PoseResult inside;
  evaluate_pose(plan, orientation_from_zyx(0.0, lo - 1e-6, 0.0), mode, request, inside);
  EXPECT_GT(inside.conditioning, 1e-5);
  EXPECT_LT(inside.conditioning, 1e-2);
  RecordProperty("conditioning_inside", scientific(inside.conditioning));
  RecordProperty("flexion_deg", scientific(lo / kDegree));
  RecordProperty("conditioning_fast", scientific(fast.conditioning));
  RecordProperty("serial_measure", scientific(fast.singularity.serial));
}

// A design with 3-fold symmetry at home: the rows of J^-1 are r, R r, R^2 r (R the 120 deg turn
// about z), so (J^-1)^T J^-1 = sum_k R^k r r^T R^-k = diag(3/2 |r_xy|^2, 3/2 |r_xy|^2, 3 r_z^2):
// two equal singular values sqrt(3/2) |r_xy| and sqrt(3) |r_z|, and J is a multiple of an
// orthogonal matrix only if they are equal. They are not for the examples (measured: wrist-rehab
// 0.593, agile-eye 0.5; the Agile Eye's home Q = I is not its isotropic pose, u_i . v_i = 1/3).
TEST(Conditioning, SymmetricDesignsAtHome) {
  for (const Design& design : {example_designs()[0], example_designs()[1]}) {
    const double theta = leg_inverse_kinematics(design, 0, Matrix3d::Identity(), 1).value();
    const LegAxes axes = leg_axes(design, 0);
    const Vector3d w = intermediate_axis(design, 0, theta);
    const Vector3d v = axes.v_platform;
    const Vector3d r = w.cross(v) / axes.u.dot(w.cross(v));  // base actuation
    const double in_plane = std::sqrt(1.5) * std::hypot(r.x(), r.y());
    const double axial = std::sqrt(3.0) * std::abs(r.z());
    const double expected = std::min(in_plane, axial) / std::max(in_plane, axial);
    robot::BatchRequest request;
    request.indices = true;
    request.conditioning = true;
    robot::PoseResult result;
    evaluate_pose(make_batch_plan(design), Matrix3d::Identity(), default_mode(design), request,
                  result);
    ASSERT_EQ(result.status, robot::PoseStatus::ok) << design.name;
    EXPECT_NEAR(result.conditioning, expected, 1e-12) << design.name;
    EXPECT_LT(result.conditioning, 0.99) << design.name;
    RecordProperty("home_" + design.name, std::to_string(result.conditioning));
  }
}

// The Agile Eye's isotropic pose: with mutually orthogonal base axes u_i and platform axes v_i^P
// (beta1 = beta2 = atan(sqrt 2), alpha1 = alpha2 = 90 deg), the platform turned so that
// v_i = -u_{i-1} (Q = -sum_i u_{i-1} v_i^P^T, a rotation: the two triads have opposite
// handedness) leaves w_i = +-u_{i+1} in either working mode, so n_i = w_i x v_i = +-u_i and
// a_i . n_i = +-1: J^-1 is a signed permutation of an orthonormal basis, J is orthogonal, and the
// index is 1.
TEST(Conditioning, IsOneAtTheAgileEyesIsotropicPose) {
  Design agile = example_designs()[1];
  agile.beta1 = agile.beta2 = std::atan(std::sqrt(2.0));
  Matrix3d Q = Matrix3d::Zero();
  for (int i = 0; i < 3; ++i) {
    Q -= leg_axes(agile, (i + 2) % 3).u * leg_axes(agile, i).v_platform.transpose();
  }
  ASSERT_NEAR((Q * Q.transpose() - Matrix3d::Identity()).norm(), 0.0, 1e-14);
  ASSERT_NEAR(Q.determinant(), 1.0, 1e-14);
  const BatchPlan plan = make_batch_plan(agile);
  for (const WorkingMode& mode : {WorkingMode{1, 1, 1}, WorkingMode{-1, 1, -1}}) {
    for (const engine::Solver solver : {engine::Solver::fast, engine::Solver::dense}) {
      robot::BatchRequest request;
      request.indices = true;
      request.conditioning = true;
      request.solver = solver;
      robot::PoseResult result;
      evaluate_pose(plan, Q, mode, request, result);
      ASSERT_NE(result.status, robot::PoseStatus::unreachable);
      EXPECT_NEAR(result.conditioning, 1.0, 1e-12) << to_string(mode);
    }
  }
}

// The SIMD lanes of evaluate_batch() against evaluate_pose(), bit for bit, on every example and
// the 4-leg design (mixed and middle actuation, singular poses included), for any thread count.
TEST(Conditioning, BatchEqualsSinglePoseBitForBit) {
  std::mt19937 rng(37);
  std::uniform_real_distribution<double> angle(-35 * kDegree, 35 * kDegree);
  std::vector<Vector3d> poses;
  for (int k = 0; k < 203; ++k) {
    poses.push_back(test::draw_three(angle, rng));
  }
  poses.emplace_back(0.0, 0.0, 0.0);  // singular for middle-actuated
  for (const Design& design : designs_to_check()) {
    const BatchPlan plan = make_batch_plan(design);
    robot::BatchRequest request;
    request.indices = true;
    request.conditioning = true;
    std::vector<robot::PoseResult> one, three;
    evaluate_batch(plan, poses, default_mode(design), request, 1, one);
    evaluate_batch(plan, poses, default_mode(design), request, 3, three);
    int filled = 0;
    for (std::size_t k = 0; k < poses.size(); ++k) {
      robot::PoseResult single;
      evaluate_pose(plan, orientation_from_zyx(poses[k](0), poses[k](1), poses[k](2)),
                    default_mode(design), request, single);
      ASSERT_EQ(single.status, one[k].status) << design.name << " " << k;
      EXPECT_EQ(std::memcmp(&single.conditioning, &one[k].conditioning, sizeof(double)), 0)
          << design.name << " " << k;
      EXPECT_EQ(std::memcmp(&three[k].conditioning, &one[k].conditioning, sizeof(double)), 0)
          << design.name << " " << k;
      filled += one[k].conditioning > 0.0 ? 1 : 0;
    }
    EXPECT_GT(filled, 40) << design.name;
  }
}

TEST(Conditioning, IsInTheIndexTableAfterTheSingularityMeasures) {
  const std::vector<robot::PoseIndex>& table = robot::pose_indices();
  const robot::PoseIndex* index = robot::find_pose_index("conditioning");
  ASSERT_NE(index, nullptr);
  ASSERT_GT(index - table.data(), 0);
  EXPECT_STREQ((index - 1)->name, "parallel-singularity");
  EXPECT_STREQ(index->unit, "-");
  EXPECT_TRUE(index->needs_indices);
  robot::PoseResult r;
  r.conditioning = 0.25;
  EXPECT_EQ(index->value(r), 0.25);
}

}  // namespace
}  // namespace msa::spm
