#pragma once
// Internal to src/spm (the batch kernel's files): the fast kernel's interface (M23) and the
// per-leg formulas it shares with the conditioning of the fast path (batch_measures.cpp), and the
// entry points the batch files call in each other. Public API: msa/spm/batch.hpp.
//
//   batch_plan.cpp      the pose-independent BatchPlan (make_batch_plan), PoseStatus names
//   batch_lanes.hpp     the SIMD lanes: element-wise operations on double or Lane, V3<T>
//   batch_kernel.cpp    fast_kernel<T>: K_C of one pose (double) or kLanes poses (Lane)
//   batch_measures.cpp  the stiffness indices, deflection and kinematic conditioning of a pose
//   batch_unpack.cpp    kernel output -> PoseResult; evaluate_pose, the reference (engine) path
//   batch_threads.cpp   evaluate_batch: blocks of poses over threads, errors, progress

#include <array>
#include <cstddef>
#include <vector>

#include "batch_lanes.hpp"
#include "msa/spm/batch.hpp"

namespace msa::spm::batch_detail {

template <class T>
struct KernelOutput {
  std::array<T, 21> K;  // upper triangle of K_C, row by row
  std::array<T, kMaxBatchLegs> cos_theta, sin_theta;
  T serial, parallel;
  Mask<T> unreachable, singular;
};

// Upper-triangle index of (r, c), r <= c, in a 6x6.
constexpr int upper(int r, int c) {
  return r * 6 - r * (r - 1) / 2 + (c - r);
}

// v_i = Q v_i^P, Q row-major.
template <class T>
EIGEN_STRONG_INLINE V3<T> platform_axis(const std::array<T, 9>& Q, const Vector3d& p) {
  return {Q[0] * p.x() + Q[1] * p.y() + Q[2] * p.z(), Q[3] * p.x() + Q[4] * p.y() + Q[5] * p.z(),
          Q[6] * p.x() + Q[7] * p.y() + Q[8] * p.z()};
}

// Inverse kinematics of one leg without trigonometric calls (M18): theta = phi -+ gamma from the
// cosines and sines of phi = atan2(B, A) and gamma = acos(C / rho); rho2 = A^2 + B^2 and C for
// the reachability test |C| <= rho. sign = +1 or -1, the leg's working mode.
template <class T>
struct LegAngle {
  T rho2, C, cos_theta, sin_theta;
};
template <class T>
EIGEN_STRONG_INLINE LegAngle<T> leg_angle(const BatchPlan& plan, const LegAxes& axes,
                                          const V3<T>& v, double sign) {
  const T A = plan.sin_alpha1 * dot(axes.a, v);
  const T B = plan.sin_alpha1 * dot(axes.b, v);
  const T C = plan.cos_alpha2 - plan.cos_alpha1 * dot(axes.u, v);
  const T rho2 = A * A + B * B;
  const T inverse_rho = 1.0 / lane_sqrt(rho2);
  const T cos_phi = A * inverse_rho, sin_phi = B * inverse_rho;
  const T cos_gamma = lane_clamp(C * inverse_rho);
  const T sin_gamma = lane_sqrt(lane_positive(1.0 - cos_gamma * cos_gamma));
  // theta = phi - sign * gamma
  return {rho2, C, cos_phi * cos_gamma + sign * (sin_phi * sin_gamma),
          sin_phi * cos_gamma - sign * (cos_phi * sin_gamma)};
}

// w_i = cos alpha1 u_i + sin alpha1 (cos theta a_i + sin theta b_i).
template <class T>
EIGEN_STRONG_INLINE V3<T> middle_axis(const BatchPlan& plan, const LegAxes& axes,
                                      const T& cos_theta, const T& sin_theta) {
  return scaled(T(plan.cos_alpha1), constant<T>(axes.u)) +
         scaled(T(plan.sin_alpha1),
                scaled(cos_theta, constant<T>(axes.a)) + scaled(sin_theta, constant<T>(axes.b)));
}

/// K_C's upper triangle, the actuated angles' cosines and sines, the singularity measures and
/// the unreachable / singular verdicts of one pose (T = double) or kLanes poses (T = Lane); Q
/// row-major. No heap allocation.
template <class T>
void fast_kernel(const BatchPlan& plan, const std::array<T, 9>& Q, const WorkingMode& mode,
                 double threshold, KernelOutput<T>& out);
extern template void fast_kernel<double>(const BatchPlan&, const std::array<double, 9>&,
                                         const WorkingMode&, double, KernelOutput<double>&);
extern template void fast_kernel<Lane>(const BatchPlan&, const std::array<Lane, 9>&,
                                       const WorkingMode&, double, KernelOutput<Lane>&);

std::array<double, 9> row_major(const Matrix3d& Q);

// batch_measures.cpp
/// The kinematic conditioning (M28) on the fast path, by the kernel's formulas.
double fast_conditioning(const BatchPlan& plan, const Matrix3d& Q, const WorkingMode& mode);
/// The kinematic conditioning (M28) on the reference path, from inverse_kinematics()' angles.
double engine_conditioning(const BatchPlan& plan, const Matrix3d& Q,
                           const std::vector<double>& theta);

// batch_unpack.cpp
/// Poses [first, first + count) of `zyx` (count <= kLanes) through the vectorised kernel.
void evaluate_lanes(const BatchPlan& plan, const std::vector<Vector3d>& zyx, std::size_t first,
                    std::size_t count, const WorkingMode& mode, const robot::BatchRequest& request,
                    std::vector<robot::PoseResult>& results);

}  // namespace msa::spm::batch_detail
