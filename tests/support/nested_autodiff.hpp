#pragma once
// The oracle of the large-displacement derivatives (docs/model.md, M43): exact first and mixed
// second derivatives of a function of two bodies' states by nested forward automatic
// differentiation (Eigen's AutoDiff), with no closed form.
//
// A function f of the ends' states (positions x, rotations R) is evaluated at the bodies' states
// perturbed as R <- (I + [delta]x)(I + [Delta]x) R, x <- x + delta + Delta, each end at its offset
// from its body's reference (x_end = x_ref + R_ref d0, R_end = R_ref): the value gives f, the
// inner derivatives df/d(delta) (12 columns: dp_i, dphi_i, dp_j, dphi_j), the outer derivatives
// of those the mixed second derivatives. The perturbation has the same first and mixed second
// derivatives as exp(delta) exp(Delta) R, so the results are those of spatial increments.

#include <array>

#include "elements/rotations.hpp"
#include "msa/elements/corotational.hpp"

namespace msa::detail {

using Inner = Eigen::AutoDiffScalar<Vector12d>;
using InnerVector = Eigen::Matrix<Inner, 12, 1>;
using Outer = Eigen::AutoDiffScalar<InnerVector>;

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
