#pragma once
// Exact first and mixed second derivatives of functions of two bodies' states, by nested forward
// automatic differentiation (Eigen's AutoDiff), for the large-displacement elements and joints
// (docs/model.md, M43 and M47). Private to src/elements.
//
// A function f of the ends' states (positions x, rotations R) is evaluated at the bodies' states
// perturbed as R <- (I + [delta]x)(I + [Delta]x) R, x <- x + delta + Delta, each end at its offset
// from its body's reference (x_end = x_ref + R_ref d0, R_end = R_ref): the value gives f, the
// inner derivatives df/d(delta) (12 columns: dp_i, dphi_i, dp_j, dphi_j), the outer derivatives
// of those the mixed second derivatives. The perturbation has the same first and mixed second
// derivatives as exp(delta) exp(Delta) R, so the results are those of spatial increments.

#include <array>
#include <cmath>
#include <unsupported/Eigen/AutoDiff>

#include "msa/elements/corotational.hpp"

namespace msa::detail {

using Inner = Eigen::AutoDiffScalar<Vector12d>;
using InnerVector = Eigen::Matrix<Inner, 12, 1>;
using Outer = Eigen::AutoDiffScalar<InnerVector>;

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

// Rodrigues' formula exp([phi]x) = I + a [phi]x + b [phi]x^2, a = sin(t)/t, b = (1 - cos t)/t^2,
// t = |phi|, with a and b expanded in t^2 near 0 (0/0 in closed form), so every derivative is
// exact there too.
template <class S>
Mat3<S> exp_of(const Vec3<S>& phi) {
  const S s = phi.squaredNorm();
  S a;
  S b;
  if (plain(s) < 1e-8) {
    // Truncation below s^3 / 5040, 1e-28.
    a = 1.0 - s * (1.0 / 6.0 - s * (1.0 / 120.0));
    b = 0.5 - s * (1.0 / 24.0 - s * (1.0 / 720.0));
  } else {
    using std::cos;
    using std::sin;
    using std::sqrt;
    const S t = sqrt(s);
    a = sin(t) / t;
    b = (1.0 - cos(t)) / s;
  }
  const Mat3<S> K = skew_of(phi);
  return Mat3<S>(Mat3<S>::Identity() + a * K + b * (K * K));
}

// The left Jacobian of SO(3) (M42a): exp([psi + dpsi]x) = exp([J_l(psi) dpsi]x) exp([psi]x) to
// first order, J_l = I + b [psi]x + c [psi]x^2 with b = (1 - cos t)/t^2, c = (t - sin t)/t^3, t =
// |psi|, b and c expanded in t^2 near 0 (0/0 in closed form).
template <class S>
Mat3<S> left_jacobian(const Vec3<S>& psi) {
  const S s = psi.squaredNorm();
  S b;
  S c;
  if (plain(s) < 1e-4) {
    // Truncation below s^3 / 40320 and s^3 / 362880: 1e-17.
    b = 0.5 - s * (1.0 / 24.0 - s * (1.0 / 720.0));
    c = 1.0 / 6.0 - s * (1.0 / 120.0 - s * (1.0 / 5040.0));
  } else {
    using std::cos;
    using std::sin;
    using std::sqrt;
    const S t = sqrt(s);
    b = (1.0 - cos(t)) / s;
    c = (t - sin(t)) / (s * t);
  }
  const Mat3<S> K = skew_of(psi);
  return Mat3<S>(Mat3<S>::Identity() + K * b + (K * K) * c);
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
  const Mat3<S> K = skew_of(psi);
  return Mat3<S>(Mat3<S>::Identity() - K * S(0.5) + (K * K) * e);
}

// A constant matrix in products with S: as it is where Eigen multiplies S by double (double, and
// AutoDiff over doubles), cast where it does not (nested AutoDiff).
template <class S>
struct ConstantIn {
  static const Matrix3d& of(const Matrix3d& m) { return m; }
};
template <>
struct ConstantIn<Outer> {
  static Mat3<Outer> of(const Matrix3d& m) { return m.cast<Outer>(); }
};

/// The two ends' perturbed states.
template <class S>
struct PerturbedEnds {
  Vec3<S> x_i;
  Mat3<S> R_i;
  Vec3<S> x_j;
  Mat3<S> R_j;
};

template <int N>
struct SecondOrder {
  Eigen::Matrix<double, N, 1> value;
  Eigen::Matrix<double, N, 12> jacobian;  ///< d value / d(delta)
  std::array<Matrix12d, N> mixed;         ///< d^2 value_k / d(delta) d(Delta): row delta
};

/// f(const PerturbedEnds<Outer>&) -> Eigen::Matrix<Outer, N, 1>.
template <int N, class F>
SecondOrder<N> differentiate(const BodyEnd& i, const BodyEnd& j, const F& f) {
  Eigen::Matrix<Outer, 12, 1> delta;
  Eigen::Matrix<Outer, 12, 1> second;
  for (int k = 0; k < 12; ++k) {
    delta(k) = Outer(Inner(0.0, Vector12d::Unit(k)), InnerVector::Constant(Inner(0.0)));
    InnerVector unit = InnerVector::Constant(Inner(0.0, Vector12d::Zero()));
    unit(k) = Inner(1.0, Vector12d::Zero());
    second(k) = Outer(Inner(0.0, Vector12d::Zero()), unit);
  }
  const Mat3<Outer> I = Mat3<Outer>::Identity();
  const auto place = [&](const BodyEnd& end, int at, Vec3<Outer>& x, Mat3<Outer>& R) {
    const Vec3<Outer> a = delta.template segment<3>(at + 3);
    const Vec3<Outer> b = second.template segment<3>(at + 3);
    R = (I + skew_of(a)) * (I + skew_of(b)) * end.body.rotation.cast<Outer>();
    x = end.body.position.cast<Outer>() + delta.template segment<3>(at) +
        second.template segment<3>(at) + R * end.offset.cast<Outer>();
  };
  PerturbedEnds<Outer> ends;
  place(i, 0, ends.x_i, ends.R_i);
  place(j, 6, ends.x_j, ends.R_j);
  const Eigen::Matrix<Outer, N, 1> values = f(ends);
  SecondOrder<N> result;
  for (int k = 0; k < N; ++k) {
    result.value(k) = values(k).value().value();
    result.jacobian.row(k) = values(k).value().derivatives().transpose();
    for (int b = 0; b < 12; ++b) {
      result.mixed[k].col(b) = values(k).derivatives()(b).derivatives();
    }
  }
  return result;
}

}  // namespace msa::detail
