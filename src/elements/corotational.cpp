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
#include <unsupported/Eigen/AutoDiff>

#include "msa/constants.hpp"
#include "msa/elements/straight_beam.hpp"
#include "msa/errors.hpp"

namespace msa {

namespace {

using Inner = Eigen::AutoDiffScalar<Vector12d>;
using InnerVector = Eigen::Matrix<Inner, 12, 1>;
using Outer = Eigen::AutoDiffScalar<InnerVector>;

double plain(double x) {
  return x;
}
double plain(const Outer& x) {
  return x.value().value();
}

template <class S>
using Vec3 = Eigen::Matrix<S, 3, 1>;
template <class S>
using Mat3 = Eigen::Matrix<S, 3, 3>;

template <class S>
Mat3<S> skew_of(const Vec3<S>& v) {
  Mat3<S> m;
  m << S(0.0), -v.z(), v.y(), v.z(), S(0.0), -v.x(), -v.y(), v.x(), S(0.0);
  return m;
}

// The rotation vector of R (M42): w = vee(R - R^T)/2 = sin(theta) a and cos(theta) =
// (tr R - 1)/2 give theta a = (theta / sin theta) w. theta / sin theta = asin(x)/x with
// x^2 = |w|^2 is expanded in |w|^2 near 0 (the closed form is 0/0 at rest, where the element
// starts), so that every derivative is exact there too.
template <class S>
Vec3<S> log_of(const Mat3<S>& R) {
  Vec3<S> w(R(2, 1) - R(1, 2), R(0, 2) - R(2, 0), R(1, 0) - R(0, 1));
  w *= S(0.5);
  const S s = w.squaredNorm();
  const S c = (R(0, 0) + R(1, 1) + R(2, 2) - 1.0) * 0.5;
  S factor;
  if (plain(s) < 1e-8 && plain(c) > 0.0) {
    // asin(x)/x = 1 + x^2/6 + 3x^4/40 + 5x^6/112 + O(x^8): below 1e-32 here.
    factor = 1.0 + s * (1.0 / 6.0 + s * (3.0 / 40.0 + s * (5.0 / 112.0)));
  } else {
    using std::atan2;
    using std::sqrt;
    const S sine = sqrt(s);
    factor = atan2(sine, c) / sine;
  }
  return factor * w;
}

// The deformations of M41 at the state perturbed by `delta` (12 entries, (dp_i; dphi_i; dp_j;
// dphi_j)): the end rotations in the element's frame and the chord's stretch.
template <class S>
Eigen::Matrix<S, 7, 1> deformations(const CorotationalElement& e, const NodeState& i,
                                    const NodeState& j, const Eigen::Matrix<S, 12, 1>& delta,
                                    const Eigen::Matrix<S, 12, 1>& second) {
  const Mat3<S> I = Mat3<S>::Identity();
  const auto rotated = [&](const Matrix3d& R, int at) {
    const Vec3<S> a = delta.template segment<3>(at);
    const Vec3<S> b = second.template segment<3>(at);
    return Mat3<S>((I + skew_of(a)) * (I + skew_of(b)) * R.cast<S>());
  };
  const Vec3<S> x_i =
      i.position.cast<S>() + delta.template segment<3>(0) + second.template segment<3>(0);
  const Vec3<S> x_j =
      j.position.cast<S>() + delta.template segment<3>(6) + second.template segment<3>(6);
  const Mat3<S> R_i = rotated(i.rotation, 3);
  const Mat3<S> R_j = rotated(j.rotation, 9);
  // The element's frame (M40): x along the current chord; y from the mean of the ends' rotated
  // rest y axes, made normal to x.
  const Vec3<S> chord = x_j - x_i;
  using std::sqrt;
  const S length = sqrt(chord.squaredNorm());
  const Vec3<S> e1 = chord / length;
  const Vec3<S> rest_y = e.rest_frame.col(1).cast<S>();
  const Vec3<S> q = (R_i * rest_y + R_j * rest_y) * S(0.5);
  Vec3<S> e3 = e1.cross(q);
  e3 /= sqrt(e3.squaredNorm());
  const Vec3<S> e2 = e3.cross(e1);
  Mat3<S> frame;
  frame.col(0) = e1;
  frame.col(1) = e2;
  frame.col(2) = e3;
  const Mat3<S> rest = e.rest_frame.cast<S>();
  Eigen::Matrix<S, 7, 1> d;
  d.template segment<3>(0) = log_of(Mat3<S>(frame.transpose() * R_i * rest));
  d(3) = length - e.rest_length;
  d.template segment<3>(4) = log_of(Mat3<S>(frame.transpose() * R_j * rest));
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
  // Seeds: the inner derivatives follow delta, the outer ones Delta (see the file comment).
  Eigen::Matrix<Outer, 12, 1> delta;
  Eigen::Matrix<Outer, 12, 1> second;
  for (int k = 0; k < 12; ++k) {
    delta(k) = Outer(Inner(0.0, Vector12d::Unit(k)), InnerVector::Constant(Inner(0.0)));
    InnerVector unit = InnerVector::Constant(Inner(0.0, Vector12d::Zero()));
    unit(k) = Inner(1.0, Vector12d::Zero());
    second(k) = Outer(Inner(0.0, Vector12d::Zero()), unit);
  }
  const Eigen::Matrix<Outer, 7, 1> d = deformations(element, i, j, delta, second);
  Eigen::Matrix<double, 7, 1> value;
  Eigen::Matrix<double, 7, 12> B;      // dd / d(delta) (M42)
  std::array<Matrix12d, 7> curvature;  // d^2 d_k / d(Delta) d(delta) (M43)
  for (int k = 0; k < 7; ++k) {
    value(k) = d(k).value().value();
    B.row(k) = d(k).value().derivatives().transpose();
    for (int b = 0; b < 12; ++b) {
      curvature[k].col(b) = d(k).derivatives()(b).derivatives();
    }
  }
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
  return log_of<double>(R);
}

Matrix3d rotation_matrix(const Vector3d& phi) {
  const double angle = phi.norm();
  if (angle == 0.0) {
    return Matrix3d::Identity();
  }
  return Eigen::AngleAxisd(angle, phi / angle).toRotationMatrix();
}

}  // namespace msa
