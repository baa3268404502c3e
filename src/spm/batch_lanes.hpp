#pragma once
// Internal to src/spm (the batch kernel's files): the SIMD lanes. The fast kernel (M23) is
// written once for a scalar `double` and for Eigen arrays of kLanes poses (Lane), so that one
// code path serves single poses and vectorised batches; these are the element-wise operations
// and the 3-vector of either that it is written with. The small vector helpers are forced
// inline: left as calls they cost a tenth of the kernel (callgrind).

#include <Eigen/Core>
#include <algorithm>
#include <cmath>

#include "msa/types.hpp"

namespace msa::spm::batch_detail {

constexpr int kLanes = 8;
using Lane = Eigen::Array<double, kLanes, 1>;
using LaneMask = Eigen::Array<bool, kLanes, 1>;

template <class T>
struct MaskOf;
template <>
struct MaskOf<double> {
  using type = bool;
};
template <>
struct MaskOf<Lane> {
  using type = LaneMask;
};
template <class T>
using Mask = typename MaskOf<T>::type;

inline double lane_sqrt(double x) {
  return std::sqrt(x);
}
inline Lane lane_sqrt(const Lane& x) {
  return x.sqrt();
}
inline double lane_abs(double x) {
  return std::abs(x);
}
inline Lane lane_abs(const Lane& x) {
  return x.abs();
}
inline double lane_min(double a, double b) {
  return std::min(a, b);
}
inline Lane lane_min(const Lane& a, const Lane& b) {
  return a.min(b);
}
inline double lane_clamp(double x) {
  return std::min(1.0, std::max(-1.0, x));
}
inline Lane lane_clamp(const Lane& x) {
  return x.max(-1.0).min(1.0);
}
inline double lane_positive(double x) {
  return std::max(0.0, x);
}
inline Lane lane_positive(const Lane& x) {
  return x.max(0.0);
}
// a > b that is false for NaN.
inline bool greater(double a, double b) {
  return a > b;
}
inline LaneMask greater(const Lane& a, const Lane& b) {
  return a > b;
}
inline bool either(bool a, bool b) {
  return a || b;
}
inline LaneMask either(const LaneMask& a, const LaneMask& b) {
  return a || b;
}
inline bool negate(bool a) {
  return !a;
}
inline LaneMask negate(const LaneMask& a) {
  return a == false;
}

template <class T>
struct V3 {
  T x, y, z;
};
template <class T>
EIGEN_STRONG_INLINE V3<T> operator+(const V3<T>& a, const V3<T>& b) {
  return {a.x + b.x, a.y + b.y, a.z + b.z};
}
template <class T, class S>
EIGEN_STRONG_INLINE V3<T> scaled(const S& k, const V3<T>& a) {
  return {k * a.x, k * a.y, k * a.z};
}
template <class T>
EIGEN_STRONG_INLINE V3<T> cross(const V3<T>& a, const V3<T>& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
template <class T>
EIGEN_STRONG_INLINE T dot(const V3<T>& a, const V3<T>& b) {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}
// Dot with a constant (design) vector.
template <class T>
EIGEN_STRONG_INLINE T dot(const Vector3d& a, const V3<T>& b) {
  return a.x() * b.x + a.y() * b.y + a.z() * b.z;
}
template <class T>
EIGEN_STRONG_INLINE V3<T> constant(const Vector3d& a) {
  return {T(a.x()), T(a.y()), T(a.z())};
}
template <class T>
EIGEN_STRONG_INLINE const T& component(const V3<T>& a, int i) {
  return i == 0 ? a.x : (i == 1 ? a.y : a.z);
}

}  // namespace msa::spm::batch_detail
