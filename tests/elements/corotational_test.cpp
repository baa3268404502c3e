// The co-rotational element (M40-M43): its limits (at rest it is the linear element, a rigid
// motion strains nothing), its identities (self-equilibrated forces) and its derivatives against
// central finite differences, a different code path from the automatic differentiation.
#include "msa/elements/corotational.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include "elements/corotational_kinematics.hpp"
#include "support/nested_autodiff.hpp"

#include "msa/constants.hpp"
#include "msa/elements/curved_beam.hpp"
#include "msa/elements/flexible_link.hpp"
#include "msa/elements/straight_beam.hpp"
#include "msa/errors.hpp"
#include "msa/spatial.hpp"
#include "support/matchers.hpp"
#include "support/spatial_increment.hpp"

namespace msa {
namespace corotational_test {

struct Case {
  CorotationalElement element;
  Matrix12d global_stiffness;
  Vector3d p_i;
  Vector3d p_j;
};

// A Timoshenko steel beam 0.4 m long along an oblique direction.
Case straight_case() {
  const Vector3d p_i(0.1, -0.2, 0.05);
  const Vector3d p_j = p_i + Vector3d(0.2, 0.3, -0.2);
  const StraightBeam beam = make_straight_beam((p_j - p_i).norm(), rectangle_section(0.02, 0.008),
                                               make_material(210e9, 0.3), BeamTheory::timoshenko);
  const Matrix12d K =
      straight_beam_global_stiffness(beam, straight_beam_frame(p_i, p_j, Vector3d::UnitZ()));
  return {make_corotational_element(K, p_i, p_j, Vector3d::UnitZ()), K, p_i, p_j};
}

// A 60 deg aluminium arc of radius 0.1 m, its exact stiffness (eq. 3 through M10): the element
// need not be straight.
Case curved_case() {
  const CurvedBeam arc = make_curved_beam(0.1, kPi / 3.0, rectangle_section(0.02, 0.006),
                                          make_material(70e9, 0.33), BeamTheory::timoshenko);
  ArcPlacement placement;
  placement.start_direction = Vector3d(1.0, 0.0, 0.0);
  placement.normal = Vector3d(0.0, 0.6, 0.8);
  const Vector3d p_i = arc_start_point(arc, placement);
  const Vector3d p_j = arc_tip_point(arc, placement);
  const Matrix12d K =
      flexible_link_stiffness(curved_beam_global_tip_compliance(arc, placement), p_j - p_i);
  return {make_corotational_element(K, p_i, p_j, placement.normal), K, p_i, p_j};
}

// A compliant mount of no length (M41a): a 6 x 6 compliance with every coupling between
// translations and rotations, its two ends at one point.
Case mount_case() {
  Matrix6d A;
  A << 3, 1, 0, 0.5, 0, 0.2, 0, 2, 1, 0, 0.3, 0, 1, 0, 4, 0.1, 0, 0.4, 0, 0.2, 0, 1, 0.1, 0, 0.3, 0,
      0.1, 0, 2, 0.2, 0, 0.4, 0, 0.3, 0, 1;
  Matrix6d K22 = A * A.transpose();
  K22.topLeftCorner<3, 3>() *= 1e6;   // N/m
  K22.topRightCorner<3, 3>() *= 1e4;  // N/rad
  K22.bottomLeftCorner<3, 3>() *= 1e4;
  K22.bottomRightCorner<3, 3>() *= 1e2;  // N m/rad
  const Vector3d p(0.1, -0.2, 0.05);
  const Matrix12d K = flexible_link_stiffness(Matrix6d(K22.inverse()), Vector3d::Zero());
  return {make_point_spring_element(K, Vector3d::Zero()), K, p, p};
}

NodeState at(const Vector3d& p, const Vector3d& rotation = Vector3d::Zero()) {
  return {p, rotation_matrix(rotation)};
}

// A deformed state far from rest: both ends moved and turned by tens of degrees.
std::pair<NodeState, NodeState> deformed(const Case& c) {
  return {at(c.p_i + Vector3d(0.01, -0.02, 0.015), Vector3d(0.3, -0.2, 0.5)),
          at(c.p_j + Vector3d(-0.03, 0.04, 0.02), Vector3d(-0.1, 0.6, 0.2))};
}

// The state after a spatial increment h e_k: positions add, rotations turn as exp([h e]x) R.
std::pair<NodeState, NodeState> incremented(std::pair<NodeState, NodeState> s, int k, double h) {
  test::increment_spatially(k < 6 ? s.first : s.second, k % 6, h);
  return s;
}

TEST(Corotational, AtRestTheTangentIsTheLinearStiffness) {
  for (const Case& c : {straight_case(), curved_case(), mount_case()}) {
    const CorotationalResponse r = corotational_response(c.element, at(c.p_i), at(c.p_j));
    // Zero up to the rounding of the rest frame (1e-16 rad) times stiffnesses up to 1e9.
    EXPECT_LT(r.energy, 1e-20);
    EXPECT_LT(r.internal_force.norm(), 1e-6);
    // Exact up to the rounding of the rotations to local axes and back (entries up to 1e9).
    EXPECT_TRUE(test::near_max_relative(r.tangent, c.global_stiffness, 1e-12));
  }
}

TEST(Corotational, ARigidMotionStrainsNothing) {
  for (const Case& c : {straight_case(), curved_case(), mount_case()}) {
    // 100 deg about an oblique axis through a point off the element, and a translation.
    const Matrix3d Q = rotation_matrix(Vector3d(0.9, -1.1, 0.8) * (100.0 * kPi / 180.0) /
                                       Vector3d(0.9, -1.1, 0.8).norm());
    const Vector3d a(0.3, 0.1, -0.2);
    const Vector3d shift(0.05, -0.4, 0.7);
    const NodeState i{a + Q * (c.p_i - a) + shift, Q};
    const NodeState j{a + Q * (c.p_j - a) + shift, Q};
    const CorotationalResponse r = corotational_response(c.element, i, j);
    // Rounding: rotations of unit vectors (1e-16) times stiffnesses of 1e9 N/m over 0.4 m.
    EXPECT_LT(r.internal_force.norm(), 1e-5);
    EXPECT_LT(r.energy, 1e-15);
    EXPECT_LT(r.largest_local_rotation, 1e-13);
    // The tangent of the turned element is the linear stiffness turned with it.
    Matrix12d T = Matrix12d::Zero();
    for (int b = 0; b < 4; ++b) {
      T.block<3, 3>(3 * b, 3 * b) = Q;
    }
    EXPECT_TRUE(test::near_max_relative(r.tangent, T * c.global_stiffness * T.transpose(), 1e-11));
  }
}

TEST(Corotational, InternalForcesAreSelfEquilibrated) {
  for (const Case& c : {straight_case(), curved_case(), mount_case()}) {
    const auto [i, j] = deformed(c);
    const CorotationalResponse r = corotational_response(c.element, i, j);
    const Vector3d F_i = r.internal_force.segment<3>(0);
    const Vector3d F_j = r.internal_force.segment<3>(6);
    const Vector3d moment = r.internal_force.segment<3>(3) + r.internal_force.segment<3>(9) +
                            i.position.cross(F_i) + j.position.cross(F_j);
    const double scale = r.internal_force.norm();
    EXPECT_GT(scale, 1e3);  // far from rest: the identity is not 0 = 0
    // The energy is invariant under rigid motions, so its gradient has no resultant (M41).
    EXPECT_LT((F_i + F_j).norm(), 1e-12 * scale);
    EXPECT_LT(moment.norm(), 1e-12 * scale);
  }
}

TEST(Corotational, ForceAndTangentAreTheDerivativesOfEnergyAndForce) {
  for (const Case& c : {straight_case(), curved_case(), mount_case()}) {
    const auto state = deformed(c);
    const CorotationalResponse r = corotational_response(c.element, state.first, state.second);
    // Central differences with h = 1e-6 (m, rad): truncation h^2 |f'''| ~ 1e-12 relative,
    // rounding eps |E| / h ~ 1e-10 relative; 1e-6 leaves a margin for both.
    const double h = 1e-6;
    Vector12d force;
    Matrix12d tangent;
    for (int k = 0; k < 12; ++k) {
      const auto plus = incremented(state, k, h);
      const auto minus = incremented(state, k, -h);
      const CorotationalResponse rp = corotational_response(c.element, plus.first, plus.second);
      const CorotationalResponse rm = corotational_response(c.element, minus.first, minus.second);
      force(k) = (rp.energy - rm.energy) / (2.0 * h);
      tangent.col(k) = (rp.internal_force - rm.internal_force) / (2.0 * h);
    }
    EXPECT_TRUE(test::near_max_relative(r.internal_force, force, 1e-6));
    EXPECT_TRUE(test::near_max_relative(r.tangent, tangent, 1e-6));
    // Away from rest the geometric part matters: the tangent is not the rest stiffness turned.
    EXPECT_FALSE(test::near_max_relative(
        r.tangent, corotational_response(c.element, at(c.p_i), at(c.p_j)).tangent, 1e-3));
  }
}

// The oracle of the closed-form derivatives (M42a, M43a): the same deformations differentiated
// twice by nested forward AutoDiff at R <- (I + [delta]x)(I + [Delta]x) R, with no closed form
// of B and no equivariance, then B^T K7 B + sum_k (K7 d)_k d^2 d_k.
CorotationalResponse nested_autodiff_response(const CorotationalElement& element, const BodyEnd& i,
                                              const BodyEnd& j) {
  using detail::Outer;
  const detail::SecondOrder<7> d =
      detail::differentiate<7>(i, j, [&](const detail::PerturbedEnds<Outer>& ends) {
        return detail::corotational_kinematics(element, ends.x_i, ends.R_i, ends.x_j, ends.R_j).d;
      });
  const Eigen::Matrix<double, 7, 7> K7 = detail::corotational_stiffness7(element);
  const Eigen::Matrix<double, 7, 1> f = K7 * d.value;
  CorotationalResponse response;
  response.energy = 0.5 * d.value.dot(f);
  response.internal_force = d.jacobian.transpose() * f;
  response.tangent = d.jacobian.transpose() * K7 * d.jacobian;
  for (int k = 0; k < 7; ++k) {
    response.tangent += f(k) * d.mixed[static_cast<std::size_t>(k)];
  }
  return response;
}

TEST(Corotational, ClosedFormDerivativesMatchTheNestedAutoDiffOfTheDeformations) {
  for (const Case& c : {straight_case(), curved_case()}) {
    const auto [i, j] = deformed(c);
    // The ends on rigid bodies too (M44): references 5 cm away, so the offsets' own curvature
    // enters the tangent.
    const Vector3d offset_i(0.05, -0.02, 0.01);
    const Vector3d offset_j(-0.01, 0.03, 0.04);
    const std::array<std::pair<BodyEnd, BodyEnd>, 3> states{{
        {BodyEnd{at(c.p_i), Vector3d::Zero()}, BodyEnd{at(c.p_j), Vector3d::Zero()}},
        {BodyEnd{i, Vector3d::Zero()}, BodyEnd{j, Vector3d::Zero()}},
        {BodyEnd{{i.position - i.rotation * offset_i, i.rotation}, offset_i},
         BodyEnd{{j.position - j.rotation * offset_j, j.rotation}, offset_j}},
    }};
    for (const auto& [end_i, end_j] : states) {
      const CorotationalResponse fast = corotational_response(c.element, end_i, end_j);
      const CorotationalResponse oracle = nested_autodiff_response(c.element, end_i, end_j);
      // Two exact computations of the same derivatives: they differ by rounding, a few eps of
      // the largest entries (stiffnesses to 1e9 N/m, forces to 1e4 N), so 1e-11 relative.
      EXPECT_NEAR(fast.energy, oracle.energy, 1e-12 * (1.0 + oracle.energy));
      // At rest the forces are rounding (1e-7 N), compared against the forces' scale, K l.
      const double scale = std::max(oracle.internal_force.cwiseAbs().maxCoeff(),
                                    oracle.tangent.cwiseAbs().maxCoeff() * 0.1);
      EXPECT_LT((fast.internal_force - oracle.internal_force).cwiseAbs().maxCoeff(), 1e-11 * scale);
      EXPECT_TRUE(test::near_max_relative(fast.tangent, oracle.tangent, 1e-11));
    }
  }
}

TEST(Corotational, RotationVectorInvertsRodrigues) {
  for (const Vector3d& phi : {Vector3d(1e-9, -2e-9, 0.5e-9), Vector3d(0.3, -0.2, 0.1),
                              Vector3d(0.0, 2.0, -1.0), Vector3d(2.9, 0.5, 0.2)}) {
    EXPECT_LT((rotation_vector(rotation_matrix(phi)) - phi).norm(), 1e-14 * (1.0 + phi.norm()))
        << phi.transpose();
  }
  EXPECT_EQ(rotation_vector(Matrix3d::Identity()).norm(), 0.0);
  // Exactly 180 deg: finite, pi long, about the axis (either sign is the same rotation).
  const Vector3d half_turn = rotation_vector(Vector3d(1.0, -1.0, -1.0).asDiagonal());
  EXPECT_NEAR(half_turn.norm(), kPi, 1e-15);
  EXPECT_NEAR(std::abs(half_turn.x()), kPi, 1e-15);
}

TEST(Corotational, AnEndTurnedTooFarIsRefusedNamingTheRemedy) {
  // Both ends turned by 170 deg about an axis normal to the chord, the ends not moved: the
  // element's frame follows the chord, so each end is turned by about 170 deg in it.
  const Case c = straight_case();
  const Vector3d turn =
      (c.p_j - c.p_i).cross(Vector3d::UnitZ()).normalized() * (170.0 * kPi / 180.0);
  try {
    corotational_response(c.element, at(c.p_i, turn), at(c.p_j, turn));
    FAIL() << "expected InvalidInput";
  } catch (const InvalidInput& error) {
    EXPECT_NE(std::string(error.what()).find("split the element"), std::string::npos);
  }
}

}  // namespace corotational_test
}  // namespace msa
