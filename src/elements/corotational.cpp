// The co-rotational element (docs/model.md, section 8: M40-M43).
//
// The seven deformations d = (theta_i; u; theta_j) of M41 are computed once, generically in the
// scalar type, and evaluated with nested forward automatic differentiation (Eigen's AutoDiff) at
// the state perturbed as R <- (I + [delta]x)(I + [Delta]x) R, p <- p + delta + Delta: the value
// gives d, the inner derivatives B = dd/d(delta), the mixed second derivatives the geometric
// part (M43). The energy is the linear element's, so only d needs differentiating, and the
// derivatives are exact to rounding (no step size), which tests/elements/corotational_test.cpp
// checks against finite differences.
#include "msa/elements/corotational.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "msa/constants.hpp"
#include "msa/elements/straight_beam.hpp"
#include "msa/errors.hpp"
#include "perturbed_ends.hpp"

namespace msa {

namespace {

using namespace detail;  // NOLINT(google-build-using-namespace): the AutoDiff helpers

// The deformations of M41 at perturbed ends: the end rotations in the element's frame and the
// chord's stretch.
template <class S>
Eigen::Matrix<S, 7, 1> deformations(const CorotationalElement& e, const PerturbedEnds<S>& ends) {
  // The element's frame (M40): the ends' mean rotation R_m = R_i exp(log(R_i^T R_j) / 2), turned
  // by the smallest rotation that takes the rest chord it carries onto the current chord. It
  // follows the element whatever local axes were chosen at rest, so the response does not
  // depend on them (the mean of two turned y axes would: by 1e-5 at tens of degrees).
  const Mat3<S> I = Mat3<S>::Identity();
  const Mat3<S> rest = e.rest_frame.cast<S>();
  const Vec3<S> chord = ends.x_j - ends.x_i;
  using std::sqrt;
  const S length = sqrt(chord.squaredNorm());
  const Vec3<S> e1 = chord / length;
  const Vec3<S> half = log_of(Mat3<S>(ends.R_i.transpose() * ends.R_j)) * S(0.5);
  const Mat3<S> mean = ends.R_i * exp_of(half);
  const Vec3<S> carried = mean * rest.col(0);
  const Mat3<S> V = skew_of(Vec3<S>(carried.cross(e1)));
  const Mat3<S> align = I + V + V * V / (1.0 + carried.dot(e1));
  const Mat3<S> frame = align * mean * rest;
  Eigen::Matrix<S, 7, 1> d;
  d.template segment<3>(0) = log_of(Mat3<S>(frame.transpose() * ends.R_i * rest));
  d(3) = length - e.rest_length;
  d.template segment<3>(4) = log_of(Mat3<S>(frame.transpose() * ends.R_j * rest));
  return d;
}

// The local degrees of freedom of the seven deformations: the first end's rotation, the second
// end's axial translation and rotation (the first end is the frame's origin, M41).
constexpr std::array<int, 7> kLocalDof{3, 4, 5, 6, 9, 10, 11};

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

CorotationalResponse corotational_response(const CorotationalElement& element, const NodeState& i,
                                           const NodeState& j) {
  return corotational_response(element, BodyEnd{i, Vector3d::Zero()}, BodyEnd{j, Vector3d::Zero()});
}

CorotationalResponse corotational_response(const CorotationalElement& element, const BodyEnd& i,
                                           const BodyEnd& j) {
  const SecondOrder<7> d = differentiate<7>(
      i, j, [&](const PerturbedEnds<Outer>& ends) { return deformations(element, ends); });
  const Eigen::Matrix<double, 7, 1>& value = d.value;
  const Eigen::Matrix<double, 7, 12>& B = d.jacobian;   // dd / d(delta) (M42)
  const std::array<Matrix12d, 7>& curvature = d.mixed;  // d^2 d_k / d(delta) d(Delta) (M43)
  Eigen::Matrix<double, 7, 7> K7;
  for (int r = 0; r < 7; ++r) {
    for (int c = 0; c < 7; ++c) {
      K7(r, c) = element.local_stiffness(kLocalDof[r], kLocalDof[c]);
    }
  }
  const Eigen::Matrix<double, 7, 1> f = K7 * value;  // the local end forces of M41
  CorotationalResponse response;
  response.energy = 0.5 * value.dot(f);
  response.internal_force = B.transpose() * f;
  // M43: material part B^T K B, geometric part sum_k f_k d^2 d_k (row: delta, column: Delta).
  response.tangent = B.transpose() * K7 * B;
  for (int k = 0; k < 7; ++k) {
    response.tangent += f(k) * curvature[k];
  }
  response.largest_local_rotation =
      std::max(value.segment<3>(0).norm(), value.segment<3>(4).norm());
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
