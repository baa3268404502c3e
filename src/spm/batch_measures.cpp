// What a pose's K_C gives beyond itself (docs/model.md, M22 and M28): the stiffness indices and
// the deflection at the requested point, and the kinematic conditioning on either path.
#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/SVD>
#include <array>
#include <vector>

#include "batch_kernel.hpp"
#include "msa/spatial.hpp"

namespace msa::spm::batch_detail {

namespace {

// The kinematic conditioning (M28) from the joint axes at the pose (unit vectors in B). Row i of
// J^-1 = B^-1 A is n_i^T / (a_i . n_i), n_i = p_i x q_i the cross product of leg i's passive axes
// and a_i its actuated one (base actuation: a = u, passive w and v; middle: a = w, passive u and
// v). The result is sigma_min / sigma_max of that N x 3 matrix: for 3 legs the ratio of J's
// singular values (their reciprocals), for N > 3 that of the least-squares J = (J^-1)^+, for
// N < 3 zero (rank < 3). J^-1 is decomposed, never inverted, so a parallel singularity (A
// singular) gives sigma_min = 0 to rounding; a serial one (a_i . n_i = 0, J^-1 unbounded) gives
// 0. Fixed-size storage: no heap allocation.
double conditioning_of_axes(const BatchPlan& plan, const std::array<Vector3d, kMaxBatchLegs>& w,
                            const std::array<Vector3d, kMaxBatchLegs>& v) {
  if (plan.legs < 3) {
    return 0.0;
  }
  Eigen::Matrix<double, Eigen::Dynamic, 3, 0, kMaxBatchLegs, 3> inverse_jacobian(plan.legs, 3);
  for (int i = 0; i < plan.legs; ++i) {
    const Vector3d& u = plan.axes[i].u;
    const bool base = plan.base_actuated[i];
    const Vector3d n = actuation_normal(base ? Actuation::base : Actuation::middle, u, w[i], v[i]);
    const double along = (base ? u : w[i]).dot(n);  // +-det[u_i, w_i, v_i]
    if (!(along != 0.0)) {
      return 0.0;
    }
    inverse_jacobian.row(i) = n.transpose() / along;
  }
  if (!inverse_jacobian.allFinite()) {
    return 0.0;
  }
  const auto ratio = [](const auto& sigma) { return sigma(0) > 0.0 ? sigma(2) / sigma(0) : 0.0; };
  if (plan.legs == 3) {
    const Matrix3d square = inverse_jacobian;
    const Eigen::JacobiSVD<Matrix3d> svd(square);
    return ratio(svd.singularValues());
  }
  const Eigen::JacobiSVD<decltype(inverse_jacobian)> svd(inverse_jacobian);
  return ratio(svd.singularValues());
}

}  // namespace

// The conditioning on the fast path: w_i and v_i by the kernel's formulas (M18, no trigonometric
// calls) in scalar arithmetic, not read from the lanes, so that a pose gets the same bits in a
// SIMD lane of evaluate_batch() as in evaluate_pose(). For a reachable pose.
double fast_conditioning(const BatchPlan& plan, const Matrix3d& Q, const WorkingMode& mode) {
  const std::array<double, 9> q = row_major(Q);
  std::array<Vector3d, kMaxBatchLegs> w, v;
  for (int i = 0; i < plan.legs; ++i) {
    const LegAxes& axes = plan.axes[i];
    const V3<double> vi = platform_axis(q, axes.v_platform);
    const LegAngle<double> angle = leg_angle(plan, axes, vi, mode[i] > 0 ? 1.0 : -1.0);
    const V3<double> wi = middle_axis(plan, axes, angle.cos_theta, angle.sin_theta);
    v[i] = Vector3d(vi.x, vi.y, vi.z);
    w[i] = Vector3d(wi.x, wi.y, wi.z);
  }
  return conditioning_of_axes(plan, w, v);
}

// The reference path's conditioning: w_i from the angles of inverse_kinematics() by
// intermediate_axis(), v_i = Q v_i^P.
double engine_conditioning(const BatchPlan& plan, const Matrix3d& Q,
                           const std::vector<double>& theta) {
  std::array<Vector3d, kMaxBatchLegs> w, v;
  for (int i = 0; i < plan.legs; ++i) {
    w[i] = intermediate_axis(plan.design, i, theta[i]);
    v[i] = Q * plan.axes[i].v_platform;
  }
  return conditioning_of_axes(plan, w, v);
}

}  // namespace msa::spm::batch_detail
