#pragma once
/// @file
/// A joint's exact constraints and spring for large motions (docs/model.md, M47): what the
/// linear joint (M14) becomes when its bodies turn by large angles.

#include <array>

#include "msa/elements/corotational.hpp"
#include "msa/elements/joint.hpp"

namespace msa {

/// The constraints g(q) = 0 between two ends (6 - p of them), their derivatives, and the
/// spring's energy and derivatives, at the ends' states. Derivatives are with respect to the
/// spatial increments of the two bodies' states (dp_i; dphi_i; dp_j; dphi_j).
struct JointResponse {
  int count = 0;  ///< the number of constraints, 6 - p
  Eigen::Matrix<double, 6, 1> value = Eigen::Matrix<double, 6, 1>::Zero();  ///< first `count`
  Eigen::Matrix<double, 6, 12> jacobian = Eigen::Matrix<double, 6, 12>::Zero();
  /// d^2 g_k / d(delta) d(Delta), row delta (M43's convention).
  std::array<Matrix12d, 6> curvature{};
  double energy = 0.0;                         ///< the spring's, J
  Vector12d spring_force = Vector12d::Zero();  ///< its generalised forces
  Matrix12d spring_tangent = Matrix12d::Zero();
};

/// The joint as given at rest (free twists in global axes at the joint's point) between two
/// ends at that point. The constraints, with body-fixed unit vectors u (the axis) and v, w
/// normal to it, and d = x_j - x_i:
/// - weld: d = 0, (R_i u).(R_j v) = (R_i v).(R_j w) = (R_i w).(R_j u) = 0;
/// - revolute about u: d = 0, (R_i u).(R_j v) = (R_i u).(R_j w) = 0; spring k phi^2 / 2, phi the
///   turn about u;
/// - prismatic along u: the weld's three rotation constraints, d.(R_i v) = d.(R_i w) = 0; spring
///   k s^2 / 2, s = d.(R_i u);
/// - universal with axis a1 on the first body and a2 on the second: d = 0,
///   (R_i a1).(R_j a2) = a1.a2;
/// - spherical: d = 0.
/// At rest the constraints' gradients span the linear joint's lambda_r (M14), so the two models
/// agree there. Throws InvalidInput for an elastic universal or spherical joint (no spring law).
JointResponse joint_response(const Joint& joint, const BodyEnd& i, const BodyEnd& j);

}  // namespace msa
