// The joints' exact constraints and springs for large motions (M47, M47a): their closed-form
// gradients and forward-differentiated curvatures against central finite differences of the
// values, a different code path, at a state far from rest with the ends on rigid bodies.
#include "msa/elements/joint_constraints.hpp"

#include <gtest/gtest.h>

#include <utility>

#include "msa/errors.hpp"
#include "support/matchers.hpp"
#include "support/spatial_increment.hpp"

namespace msa {
namespace joint_constraints_test {

using Ends = std::pair<BodyEnd, BodyEnd>;

// Two bodies turned by tens of degrees whose ends are 3 to 5 cm from their references and
// slightly apart (a state Newton passes through, where the constraints are not yet met).
Ends deformed() {
  const NodeState body_i{Vector3d(0.10, -0.05, 0.20), rotation_matrix(Vector3d(0.3, -0.4, 0.2))};
  const NodeState body_j{Vector3d(0.12, -0.01, 0.17), rotation_matrix(Vector3d(-0.2, 0.5, 0.6))};
  return {BodyEnd{body_i, Vector3d(0.02, 0.03, -0.01)},
          BodyEnd{body_j, Vector3d(-0.01, -0.02, 0.04)}};
}

// The state after a spatial increment h e_k: positions add, rotations turn as exp([h e]x) R.
Ends incremented(Ends s, int k, double h) {
  test::increment_spatially(k < 6 ? s.first.body : s.second.body, k % 6, h);
  return s;
}

void expect_finite_difference_derivatives(const Joint& joint) {
  const Ends state = deformed();
  const JointResponse r = joint_response(joint, state.first, state.second);
  EXPECT_EQ(r.count, 6 - joint.free_count());
  // Central differences with h = 1e-6 (m, rad): truncation h^2 |g'''| ~ 1e-12, rounding
  // eps |g| / h ~ 1e-10 of the entries (of order 1 and 0.1 m); 1e-7 absolute leaves a margin.
  const double h = 1e-6;
  Eigen::Matrix<double, 6, 12> jacobian;
  std::array<Matrix12d, 6> curvature;
  Vector12d spring_force;
  Matrix12d spring_tangent;
  for (int k = 0; k < 12; ++k) {
    const Ends plus = incremented(state, k, h);
    const Ends minus = incremented(state, k, -h);
    const JointResponse rp = joint_response(joint, plus.first, plus.second);
    const JointResponse rm = joint_response(joint, minus.first, minus.second);
    jacobian.col(k) = (rp.value - rm.value) / (2.0 * h);
    for (int c = 0; c < r.count; ++c) {
      curvature[static_cast<std::size_t>(c)].col(k) =
          (rp.jacobian.row(c) - rm.jacobian.row(c)).transpose() / (2.0 * h);
    }
    spring_force(k) = (rp.energy - rm.energy) / (2.0 * h);
    spring_tangent.col(k) = (rp.spring_force - rm.spring_force) / (2.0 * h);
  }
  for (int c = 0; c < r.count; ++c) {
    EXPECT_LT((r.jacobian.row(c) - jacobian.row(c)).cwiseAbs().maxCoeff(), 1e-7)
        << to_string(joint.kind) << " constraint " << c;
    EXPECT_LT((r.curvature[static_cast<std::size_t>(c)] - curvature[static_cast<std::size_t>(c)])
                  .cwiseAbs()
                  .maxCoeff(),
              1e-7)
        << to_string(joint.kind) << " constraint " << c;
  }
  // The spring (50 N m/rad turned by about a radian, 5e4 N/m slid by 1 cm): relative to its
  // scale.
  const double scale = 1.0 + r.spring_tangent.cwiseAbs().maxCoeff();
  EXPECT_LT((r.spring_force - spring_force).cwiseAbs().maxCoeff(), 1e-7 * scale);
  EXPECT_LT((r.spring_tangent - spring_tangent).cwiseAbs().maxCoeff(), 1e-7 * scale);
  if (joint.is_elastic()) {
    EXPECT_GT(r.energy, 1e-3);  // the spring is loaded: the check is not 0 = 0
  }
}

TEST(JointConstraints, DerivativesAreTheFiniteDifferencesOfTheValues) {
  const Vector3d axis = Vector3d(1.0, 2.0, 2.0) / 3.0;
  expect_finite_difference_derivatives(rigid_joint());
  expect_finite_difference_derivatives(revolute_joint(axis));
  expect_finite_difference_derivatives(revolute_joint(axis, 50.0));
  expect_finite_difference_derivatives(prismatic_joint(axis, 5e4));
  expect_finite_difference_derivatives(universal_joint(axis, Vector3d::UnitX()));
  expect_finite_difference_derivatives(spherical_joint());
}

TEST(JointConstraints, AtRestTheConstraintsHoldAndTheSpringIsRelaxed) {
  const NodeState body{Vector3d(0.1, 0.2, 0.3), Matrix3d::Identity()};
  const BodyEnd end{body, Vector3d::Zero()};
  for (const Joint& joint :
       {rigid_joint(), revolute_joint(Vector3d::UnitZ(), 50.0),
        prismatic_joint(Vector3d::UnitY(), 50.0),
        universal_joint(Vector3d::UnitX(), Vector3d::UnitZ()), spherical_joint()}) {
    const JointResponse r = joint_response(joint, end, end);
    EXPECT_LT(r.value.head(r.count).cwiseAbs().maxCoeff(), 1e-15) << to_string(joint.kind);
    EXPECT_EQ(r.energy, 0.0) << to_string(joint.kind);
    EXPECT_LT(r.spring_force.cwiseAbs().maxCoeff(), 1e-15) << to_string(joint.kind);
  }
}

TEST(JointConstraints, AnElasticJointWithoutASpringLawIsRefused) {
  Joint joint = spherical_joint();
  joint.stiffness = Matrix3d::Identity() * 10.0;
  const BodyEnd end{NodeState{}, Vector3d::Zero()};
  EXPECT_THROW(joint_response(joint, end, end), InvalidInput);
}

}  // namespace joint_constraints_test
}  // namespace msa
