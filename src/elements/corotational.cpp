// The co-rotational element (docs/model.md, section 8: M40-M43).
//
// The deformations d = (theta_i; u; theta_j) of M41 and their first derivatives B are in closed
// form (corotational_kinematics.hpp, M42a), generic in the scalar type. The internal forces
// f = B^T K7 d are then differentiated once by forward automatic differentiation (Eigen's
// AutoDiff) along the spatial increments of the second body's state, and the tangent's other
// six columns follow from the forces' equivariance under rigid motions (M43a). The derivatives
// are exact to rounding (no step size): tests/elements/corotational_test.cpp checks them against
// finite differences and against the nested AutoDiff of the same deformations.
#include "msa/elements/corotational.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "corotational_kinematics.hpp"
#include "msa/constants.hpp"
#include "msa/elements/straight_beam.hpp"
#include "msa/errors.hpp"
#include "msa/spatial.hpp"

namespace msa {

namespace {

using namespace detail;  // NOLINT(google-build-using-namespace): the rotation helpers

using CorotationalJet = Eigen::AutoDiffScalar<Vector6d>;

// The generalised forces on the two bodies (F; M about each reference node, M42) and, through
// the scalar type, their derivatives along the second body's increments; the deformations too.
template <int N>
struct BodyForces {
  Eigen::Matrix<CorotationalJet, 12, 1> force;
  Eigen::Matrix<double, N, 1> deformations;
};

// `kinematics(x_i, R_i, x_j, R_j)` gives the N deformations and their B (M42a, M41a).
// Flattened: GCC otherwise calls, rather than inlines, the AutoDiff scalars' 6-vector operations
// (most of the time went into those calls).
template <int N, class Kinematics>
[[gnu::flatten]] BodyForces<N> body_forces(const Eigen::Matrix<double, N, N>& K, const BodyEnd& i,
                                           const BodyEnd& j, const Kinematics& kinematics) {
  // The second body perturbed as R <- (I + [Delta]x) R, x <- x + Delta (first order is all one
  // derivative needs); the first one held.
  Vec3<CorotationalJet> delta_p;
  Vec3<CorotationalJet> delta_phi;
  for (int k = 0; k < 3; ++k) {
    delta_p(k) = CorotationalJet(0.0, Vector6d::Unit(k));
    delta_phi(k) = CorotationalJet(0.0, Vector6d::Unit(3 + k));
  }
  const Mat3<CorotationalJet> R_i = i.body.rotation.cast<CorotationalJet>();
  const Mat3<CorotationalJet> R_j =
      Mat3<CorotationalJet>(Mat3<CorotationalJet>::Identity() + skew_of(delta_phi)) *
      j.body.rotation;
  const Vec3<CorotationalJet> r_i =
      R_i * i.offset;  // the ends' offsets from the references, turned
  const Vec3<CorotationalJet> r_j = R_j * j.offset;
  const Vec3<CorotationalJet> x_i = i.body.position.cast<CorotationalJet>() + r_i;
  const Vec3<CorotationalJet> x_j = j.body.position + delta_p + r_j;
  const ElementKinematics<CorotationalJet, N> k = kinematics(x_i, R_i, x_j, R_j);
  // An end at offset r moves by dx_ref - [r]x dphi_ref (M44): B on the bodies' increments.
  Eigen::Matrix<CorotationalJet, N, 12> B = k.B;
  B.template middleCols<3>(3) -= k.B.template leftCols<3>() * skew_of(r_i);
  B.template middleCols<3>(9) -= k.B.template middleCols<3>(6) * skew_of(r_j);
  const Eigen::Matrix<CorotationalJet, N, 1> local = K * k.d;  // the local end forces of M41
  BodyForces<N> forces;
  forces.force = B.transpose() * local;
  for (int r = 0; r < N; ++r) {
    forces.deformations(r) = k.d(r).value();
  }
  return forces;
}

// The response from the forces and their second body's derivatives (M43a): the columns of the
// second body are the forces' derivatives. The energy does not change under rigid motions, so
// the forces turn with the element and do not change when it translates: K_xi = -K_xj, and a
// rigid turn w (dx = w x x_ref, dphi = w at both bodies) turns every force and moment,
// K_phi_i = -[f]x + K_xj [x_j - x_i]x - K_phi_j.
template <int N>
CorotationalResponse response_of(const BodyForces<N>& forces, const Eigen::Matrix<double, N, N>& K,
                                 const BodyEnd& i, const BodyEnd& j) {
  const Eigen::Matrix<double, N, 1>& d = forces.deformations;
  CorotationalResponse response;
  response.energy = 0.5 * d.dot(K * d);
  Eigen::Matrix<double, 12, 6> second;
  for (int r = 0; r < 12; ++r) {
    response.internal_force(r) = forces.force(r).value();
    second.row(r) = forces.force(r).derivatives().transpose();
  }
  const Eigen::Matrix<double, 12, 3> K_xj = second.leftCols<3>();
  const Eigen::Matrix<double, 12, 3> K_phij = second.rightCols<3>();
  Eigen::Matrix<double, 12, 3> turned;
  for (int b = 0; b < 4; ++b) {
    turned.middleRows<3>(3 * b) = skew(response.internal_force.segment<3>(3 * b));
  }
  response.tangent.leftCols<3>() = -K_xj;
  response.tangent.middleCols<3>(3) =
      -turned + K_xj * skew(Vector3d(j.body.position - i.body.position)) - K_phij;
  response.tangent.rightCols<6>() = second;
  return response;
}

}  // namespace

CorotationalElement make_corotational_element(const Matrix12d& global_stiffness,
                                              const Vector3d& p_i, const Vector3d& p_j,
                                              const Vector3d& y_hint) {
  const Matrix3d frame = straight_beam_frame(p_i, p_j, y_hint);
  Matrix12d T = Matrix12d::Zero();  // local = T global
  for (int block = 0; block < 4; ++block) {
    T.block<3, 3>(3 * block, 3 * block) = frame.transpose();
  }
  CorotationalElement element;
  element.local_stiffness = T * global_stiffness * T.transpose();
  element.rest_frame = frame;
  element.rest_length = (p_j - p_i).norm();
  return element;
}

CorotationalElement make_point_spring_element(const Matrix12d& global_stiffness,
                                              const Vector3d& chord) {
  // M41a: d = (u; psi) is, at rest, B0 t with the rigid motions as its null space, so
  // K = B0^T K6 B0; with the first end held (dp_i = dphi_i = 0) d = (dp_j + [c0]x dphi_j / 2;
  // dphi_j), whose inverse E (dp_j = u - [c0]x psi / 2, dphi_j = psi) gives K6 = E^T K_jj E.
  Matrix6d E = Matrix6d::Identity();
  E.topRightCorner<3, 3>() = -0.5 * skew(chord);
  CorotationalElement element;
  element.zero_length = true;
  element.point_stiffness = E.transpose() * global_stiffness.bottomRightCorner<6, 6>() * E;
  element.local_stiffness = global_stiffness;
  element.rest_frame = Matrix3d::Identity();
  element.rest_length = chord.norm();
  element.rest_chord = chord;
  return element;
}

CorotationalResponse corotational_response(const CorotationalElement& element, const NodeState& i,
                                           const NodeState& j) {
  return corotational_response(element, BodyEnd{i, Vector3d::Zero()}, BodyEnd{j, Vector3d::Zero()});
}

CorotationalResponse corotational_response(const CorotationalElement& element, const BodyEnd& i,
                                           const BodyEnd& j) {
  CorotationalResponse response;
  if (element.zero_length) {
    const auto kinematics = [&](const auto& x_i, const auto& R_i, const auto& x_j,
                                const auto& R_j) {
      return point_spring_kinematics(element, x_i, R_i, x_j, R_j);
    };
    const BodyForces<6> forces = body_forces(element.point_stiffness, i, j, kinematics);
    response = response_of(forces, element.point_stiffness, i, j);
    // Each end turns by half the relative rotation from the mean frame; the relative rotation
    // itself is kept below 150 deg, where its logarithm and J_l^-1 stay accurate (M42).
    response.largest_local_rotation = forces.deformations.tail<3>().norm();
  } else {
    const Eigen::Matrix<double, 7, 7> K7 = corotational_stiffness7(element);
    const auto kinematics = [&](const auto& x_i, const auto& R_i, const auto& x_j,
                                const auto& R_j) {
      return corotational_kinematics(element, x_i, R_i, x_j, R_j);
    };
    const BodyForces<7> forces = body_forces(K7, i, j, kinematics);
    response = response_of(forces, K7, i, j);
    const Eigen::Matrix<double, 7, 1>& d = forces.deformations;
    response.largest_local_rotation = std::max(d.segment<3>(0).norm(), d.segment<3>(4).norm());
  }
  constexpr double kLargestLocalRotation = 150.0 * kPi / 180.0;
  if (!(response.largest_local_rotation <= kLargestLocalRotation) ||
      !response.tangent.allFinite()) {
    throw InvalidInput("co-rotational element",
                       "end rotations relative to the element's frame below 150 deg (split the "
                       "element into more)",
                       std::to_string(response.largest_local_rotation * 180.0 / kPi) + " deg");
  }
  return response;
}

Vector3d rotation_vector(const Matrix3d& R) {
  // Through the quaternion, which stays accurate up to and at 180 deg (where the closed form of
  // log_of divides by sin = 0); angles in [0, 180] deg.
  const Eigen::AngleAxisd turn(R);
  return turn.angle() * turn.axis();
}

Matrix3d rotation_matrix(const Vector3d& phi) {
  const double angle = phi.norm();
  if (angle == 0.0) {
    return Matrix3d::Identity();
  }
  return Eigen::AngleAxisd(angle, phi / angle).toRotationMatrix();
}

}  // namespace msa
