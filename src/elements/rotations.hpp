#pragma once
// Rotations generic in the scalar type (double, or Eigen's AutoDiff for derivatives): the
// logarithm and exponential of SO(3), its left Jacobian and inverse, each exact to rounding at
// and near rest, for the large-displacement elements and joints (docs/model.md, M42-M43, M47).
// Private to src/elements and to the tests' oracle (tests/support/nested_autodiff.hpp).

#include <array>
#include <cmath>
#include <unsupported/Eigen/AutoDiff>

#include "msa/elements/corotational.hpp"

namespace msa::detail {

// The plain value of a (possibly nested) automatic-differentiation scalar, for branches.
inline double plain(double x) {
  return x;
}
template <class D>
double plain(const Eigen::AutoDiffScalar<D>& x) {
  return plain(x.value());
}

// atan2 that keeps the derivatives' fixed size (Eigen's AutoDiff atan2 returns dynamic-size
// derivatives, a heap allocation per call): d atan2(y, x) = (x dy - y dx) / (x^2 + y^2).
inline double atan2_of(double y, double x) {
  return std::atan2(y, x);
}
template <class D>
Eigen::AutoDiffScalar<D> atan2_of(const Eigen::AutoDiffScalar<D>& y,
                                  const Eigen::AutoDiffScalar<D>& x) {
  using Real = typename Eigen::AutoDiffScalar<D>::Real;
  const Real r2 = y.value() * y.value() + x.value() * x.value();
  return Eigen::AutoDiffScalar<D>(
      atan2_of(y.value(), x.value()),
      D((y.derivatives() * x.value() - x.derivatives() * y.value()) / r2));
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
    using std::sqrt;
    const S sine = sqrt(s);
    factor = atan2_of(sine, c) / sine;
  }
  return factor * w;
}

// The coefficients of exp and of its left Jacobian at t^2 = s: sin(t)/t, (1 - cos t)/t^2 and
// (t - sin t)/t^3, expanded in s near 0 (0/0 in closed form), so every derivative is exact
// there too; truncation below s^4 / 362880 there, 3e-22.
template <class S>
struct RodriguesCoefficients {
  S sine;    // sin(t)/t
  S cosine;  // (1 - cos t)/t^2
  S third;   // (t - sin t)/t^3
};

template <class S>
RodriguesCoefficients<S> rodrigues_coefficients(const S& s) {
  if (plain(s) < 1e-4) {
    return {1.0 - s * (1.0 / 6.0 - s * (1.0 / 120.0 - s * (1.0 / 5040.0))),
            0.5 - s * (1.0 / 24.0 - s * (1.0 / 720.0 - s * (1.0 / 40320.0))),
            1.0 / 6.0 - s * (1.0 / 120.0 - s * (1.0 / 5040.0 - s * (1.0 / 362880.0)))};
  }
  using std::cos;
  using std::sin;
  using std::sqrt;
  const S t = sqrt(s);
  const S sine = sin(t) / t;
  return {sine, (1.0 - cos(t)) / s, (1.0 - sine) / s};
}

// I + first [v]x + second [v]x^2, the shape of exp, J_l and J_l^-1.
template <class S>
Mat3<S> identity_plus(const Vec3<S>& v, const S& first, const S& second) {
  const Mat3<S> K = skew_of(v);
  return Mat3<S>(Mat3<S>::Identity() + K * first + (K * K) * second);
}

// Rodrigues' formula exp([phi]x) = I + sin(t)/t [phi]x + (1 - cos t)/t^2 [phi]x^2, t = |phi|.
template <class S>
Mat3<S> exp_of(const Vec3<S>& phi) {
  const RodriguesCoefficients<S> k = rodrigues_coefficients(S(phi.squaredNorm()));
  return identity_plus(phi, k.sine, k.cosine);
}

// The left Jacobian of SO(3) (M42a): exp([psi + dpsi]x) = exp([J_l(psi) dpsi]x) exp([psi]x) to
// first order, J_l = I + (1 - cos t)/t^2 [psi]x + (t - sin t)/t^3 [psi]x^2, t = |psi|.
template <class S>
Mat3<S> left_jacobian(const Vec3<S>& psi) {
  const RodriguesCoefficients<S> k = rodrigues_coefficients(S(psi.squaredNorm()));
  return identity_plus(psi, k.cosine, k.third);
}

// Its inverse: a left increment w of exp([psi]x) changes psi by J_l^-1(psi) w (M42a).
// J_l^-1 = I - [psi]x / 2 + e [psi]x^2, e = (1 - (t/2) cot(t/2)) / t^2, expanded in t^2 near 0.
template <class S>
Mat3<S> left_jacobian_inverse(const Vec3<S>& psi) {
  const S s = psi.squaredNorm();
  S e;
  if (plain(s) < 1e-4) {
    // 1/12 + t^2/720 + t^4/30240 + t^6/1209600: truncation below 1e-18.
    e = 1.0 / 12.0 + s * (1.0 / 720.0 + s * (1.0 / 30240.0));
  } else {
    using std::sqrt;
    using std::tan;
    const S t = sqrt(s);
    e = (1.0 - 0.5 * t / tan(0.5 * t)) / s;
  }
  return identity_plus(psi, S(-0.5), e);
}

// A constant matrix in products with S: as it is where Eigen multiplies S by double (double, and
// AutoDiff over doubles), cast where it does not (nested AutoDiff: the tests' oracle specialises
// it, tests/support/nested_autodiff.hpp).
template <class S>
struct ConstantIn {
  static const Matrix3d& of(const Matrix3d& m) { return m; }
};

}  // namespace msa::detail
