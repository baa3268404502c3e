#include "msa/spm/batch.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/SVD>
#include <array>
#include <atomic>
#include <chrono>
#include <cmath>
#include <exception>
#include <mutex>
#include <stdexcept>
#include <thread>
#include <vector>

#include "msa/errors.hpp"
#include "msa/spatial.hpp"

namespace msa::spm {

namespace {

// The compliance at O of an arc clamped at its base-side end, in its tip frame: the tip is at
// R e2, so O - tip = (0, -R, 0) there (eq. M3 with d = -R e2).
Matrix6d compliance_at_centre(const CurvedBeam& beam) {
  return transport_compliance(curved_beam_tip_compliance(beam), Vector3d(0.0, -beam.radius, 0.0));
}

BatchPlan::LinkAtCentre link_at_centre(const CurvedBeam& beam) {
  const Matrix6d C = compliance_at_centre(beam);
  BatchPlan::LinkAtCentre k{C(0, 0), C(0, 1), C(1, 1), C(2, 2), C(0, 5), C(1, 5),
                            C(2, 3), C(2, 4), C(3, 3), C(3, 4), C(4, 4), C(5, 5)};
  // The decoupling is exact (products with exact zeros), so the rebuilt matrix must match.
  Matrix6d rebuilt = Matrix6d::Zero();
  rebuilt(0, 0) = k.a;
  rebuilt(0, 1) = rebuilt(1, 0) = k.b;
  rebuilt(1, 1) = k.c;
  rebuilt(2, 2) = k.e;
  rebuilt(0, 5) = rebuilt(5, 0) = k.p;
  rebuilt(1, 5) = rebuilt(5, 1) = k.q;
  rebuilt(2, 3) = rebuilt(3, 2) = k.r;
  rebuilt(2, 4) = rebuilt(4, 2) = k.s;
  rebuilt(3, 3) = k.t;
  rebuilt(3, 4) = rebuilt(4, 3) = k.u;
  rebuilt(4, 4) = k.v;
  rebuilt(5, 5) = k.w;
  if (!(rebuilt == C)) {
    throw std::logic_error("curved link compliance at O lost its in-plane/out-of-plane structure");
  }
  return k;
}

void fill_indices(const BatchRequest& request, const Matrix3d& Q, PoseResult& result) {
  // At a tool point p (platform frame), K is transported there (M3): its block eigenvalues and
  // worst deflections are those of the point; K_C at O is transported congruently, so it is
  // positive definite exactly when K_C is.
  const Matrix6d K =
      request.point.isZero() ? result.K : transport_stiffness(result.K, Q * request.point);
  Eigen::LLT<Matrix6d> llt(K);
  if (llt.info() != Eigen::Success) {
    result.status = PoseStatus::singular;
    return;
  }
  if (request.indices) {
    // The iterative 3x3 solver, not computeDirect: the closed form loses up to 1e-8 relative on
    // blocks whose eigenvalues spread over decades.
    Eigen::SelfAdjointEigenSolver<Matrix3d> t(K.topLeftCorner<3, 3>(), Eigen::EigenvaluesOnly);
    Eigen::SelfAdjointEigenSolver<Matrix3d> r(K.bottomRightCorner<3, 3>(), Eigen::EigenvaluesOnly);
    result.translational_eigenvalues = t.eigenvalues();
    result.rotational_eigenvalues = r.eigenvalues();
    const Matrix6d C = llt.solve(Matrix6d::Identity());
    Eigen::SelfAdjointEigenSolver<Matrix3d> cf(C.topLeftCorner<3, 3>(), Eigen::EigenvaluesOnly);
    Eigen::SelfAdjointEigenSolver<Matrix3d> cm(C.bottomRightCorner<3, 3>(), Eigen::EigenvaluesOnly);
    result.worst_force_deflection = cf.eigenvalues()(2);
    result.worst_moment_deflection = cm.eigenvalues()(2);
  }
  if (request.deflection) {
    const Vector6d dt = llt.solve(request.wrench);
    result.deflection_magnitude = dt.head<3>().norm();
    result.rotation_magnitude = dt.tail<3>().norm();
  }
}

}  // namespace

std::string to_string(PoseStatus status) {
  switch (status) {
    case PoseStatus::ok:
      return "ok";
    case PoseStatus::unreachable:
      return "unreachable";
    case PoseStatus::singular:
      return "singular";
  }
  return "unknown";
}

BatchPlan make_batch_plan(const Design& design) {
  validate_design(design);
  if (design.legs > kMaxBatchLegs) {
    throw InvalidInput("legs", "at most " + std::to_string(kMaxBatchLegs) + " for batch evaluation",
                       std::to_string(design.legs));
  }
  BatchPlan plan;
  plan.design = design;
  plan.legs = design.legs;
  plan.cos_alpha1 = std::cos(design.alpha1);
  plan.sin_alpha1 = std::sin(design.alpha1);
  plan.cos_alpha2 = std::cos(design.alpha2);
  plan.sin_alpha2 = std::sin(design.alpha2);
  plan.inverse_sin_alpha1 = 1.0 / plan.sin_alpha1;
  plan.inverse_sin_alpha2 = 1.0 / plan.sin_alpha2;
  for (int i = 0; i < design.legs; ++i) {
    plan.axes[i] = leg_axes(design, i);
    plan.base_actuated[i] = design.actuation[i] == Actuation::base;
  }
  plan.actuator_compliance = 1.0 / design.actuator_stiffness;
  plan.proximal = link_at_centre(proximal_beam(design));
  plan.distal = link_at_centre(distal_beam(design));
  return plan;
}

namespace {

// The fast kernel (M23), written once for a scalar `double` and for Eigen arrays of poses
// (lanes), so that one code path serves single poses and vectorised batches. The small vector
// helpers are forced inline: left as calls they cost a tenth of the kernel (callgrind).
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

// Adds one link to the reduced compliance: C_ff += R ff R^T (as f1 e1^T + f2 e2^T + e e3 e3^T
// with f1 = a e1 + b e2, f2 = b e1 + c e2), c_fm += R fm R^T m, c_mm += m^T R mm R^T m.
template <class T>
EIGEN_STRONG_INLINE void add_link_lanes(const BatchPlan::LinkAtCentre& k, const V3<T>& e1,
                                        const V3<T>& e2, const V3<T>& e3, const V3<T>& m,
                                        std::array<T, 6>& C_ff, V3<T>& c_fm, T& c_mm) {
  const T m1 = dot(e1, m), m2 = dot(e2, m), m3 = dot(e3, m);
  const V3<T> f1 = scaled(k.a, e1) + scaled(k.b, e2);
  const V3<T> f2 = scaled(k.b, e1) + scaled(k.c, e2);
  const V3<T> f3 = scaled(k.e, e3);
  const auto entry = [&](int i, int j) {
    return component(f1, i) * component(e1, j) + component(f2, i) * component(e2, j) +
           component(f3, i) * component(e3, j);
  };
  C_ff[0] += entry(0, 0);
  C_ff[1] += entry(0, 1);
  C_ff[2] += entry(0, 2);
  C_ff[3] += entry(1, 1);
  C_ff[4] += entry(1, 2);
  C_ff[5] += entry(2, 2);
  c_fm =
      c_fm + scaled(T(k.p * m3), e1) + scaled(T(k.q * m3), e2) + scaled(T(k.r * m1 + k.s * m2), e3);
  c_mm += k.t * m1 * m1 + 2.0 * k.u * m1 * m2 + k.v * m2 * m2 + k.w * m3 * m3;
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

template <class T>
void fast_kernel(const BatchPlan& plan, const std::array<T, 9>& Q, const WorkingMode& mode,
                 double threshold, KernelOutput<T>& out) {
  out.K.fill(T(0.0));
  out.unreachable = Mask<T>(false);
  out.singular = Mask<T>(false);
  out.serial = T(1.0);
  std::array<V3<T>, 3> normals;
  for (int i = 0; i < plan.legs; ++i) {
    const LegAxes& axes = plan.axes[i];
    const V3<T> v = platform_axis(Q, axes.v_platform);
    const LegAngle<T> angle = leg_angle(plan, axes, v, mode[i] > 0 ? 1.0 : -1.0);
    const T& rho2 = angle.rho2;
    const T& C = angle.C;
    out.unreachable = either(out.unreachable, negate(greater(rho2 * (1.0 + 2e-12), C * C)));
    out.unreachable =
        either(out.unreachable, negate(greater(rho2, T(kDegenerateIk * kDegenerateIk))));
    const T& cos_theta = angle.cos_theta;
    const T& sin_theta = angle.sin_theta;
    out.cos_theta[i] = cos_theta;
    out.sin_theta[i] = sin_theta;
    const V3<T> u = constant<T>(axes.u);
    const V3<T> w = middle_axis(plan, axes, cos_theta, sin_theta);
    // Arc normals (unit: |u x w| = sin alpha1, |w x v| = sin alpha2): the tip frames' e3, and
    // the singularity measures, det[u, w, v] = sin alpha1 (n_proximal . v), rows n_distal.
    const V3<T> proximal_e3 = scaled(T(plan.inverse_sin_alpha1), cross(u, w));
    const V3<T> distal_e3 = scaled(T(plan.inverse_sin_alpha2), cross(w, v));
    out.serial = lane_min(out.serial, lane_abs(plan.sin_alpha1 * dot(proximal_e3, v)));
    if (i < 3) {
      normals[i] = distal_e3;
    }
    // m spans the moments the two passive joints let through: their axes' cross product.
    V3<T> m = plan.base_actuated[i] ? distal_e3 : cross(u, v);
    const T m_norm2 = dot(m, m);
    out.singular = either(out.singular, negate(greater(m_norm2, T(1e-24))));
    m = scaled(T(1.0 / lane_sqrt(m_norm2)), m);
    std::array<T, 6> C_ff;
    C_ff.fill(T(0.0));
    V3<T> c_fm{T(0.0), T(0.0), T(0.0)};
    T c_mm = T(0.0);
    add_link_lanes(plan.proximal, cross(w, proximal_e3), w, proximal_e3, m, C_ff, c_fm, c_mm);
    add_link_lanes(plan.distal, cross(v, distal_e3), v, distal_e3, m, C_ff, c_fm, c_mm);
    // The actuated joint: a pure rotation about its axis through O, compliance 1/K_act.
    const T m_dot_axis = plan.base_actuated[i] ? dot(axes.u, m) : dot(w, m);
    c_mm += m_dot_axis * m_dot_axis * plan.actuator_compliance;
    // (P C0 P^T)^-1 by blocks: G_ff = C_ff^-1 + g g^T / s, G_fm = -g / s, G_mm = 1 / s,
    // g = C_ff^-1 c_fm, s = c_mm - c_fm . g; C_ff^-1 by cofactors (symmetric 3x3).
    const T i00 = C_ff[3] * C_ff[5] - C_ff[4] * C_ff[4];
    const T i01 = C_ff[2] * C_ff[4] - C_ff[1] * C_ff[5];
    const T i02 = C_ff[1] * C_ff[4] - C_ff[2] * C_ff[3];
    const T i11 = C_ff[0] * C_ff[5] - C_ff[2] * C_ff[2];
    const T i12 = C_ff[1] * C_ff[2] - C_ff[0] * C_ff[4];
    const T i22 = C_ff[0] * C_ff[3] - C_ff[1] * C_ff[1];
    const T det = C_ff[0] * i00 + C_ff[1] * i01 + C_ff[2] * i02;
    out.singular = either(out.singular, negate(greater(det, T(0.0))));
    out.singular = either(out.singular, negate(greater(C_ff[0], T(0.0))));
    const T inverse_det = 1.0 / det;
    const std::array<T, 6> Ci{i00 * inverse_det, i01 * inverse_det, i02 * inverse_det,
                              i11 * inverse_det, i12 * inverse_det, i22 * inverse_det};
    const V3<T> g{Ci[0] * c_fm.x + Ci[1] * c_fm.y + Ci[2] * c_fm.z,
                  Ci[1] * c_fm.x + Ci[3] * c_fm.y + Ci[4] * c_fm.z,
                  Ci[2] * c_fm.x + Ci[4] * c_fm.y + Ci[5] * c_fm.z};
    const T s = c_mm - dot(c_fm, g);
    out.singular = either(out.singular, negate(greater(s, T(0.0))));
    const T inverse_s = 1.0 / s;
    const int sym[3][3] = {{0, 1, 2}, {1, 3, 4}, {2, 4, 5}};
    for (int r = 0; r < 3; ++r) {
      for (int c = r; c < 3; ++c) {
        out.K[upper(r, c)] += Ci[sym[r][c]] + inverse_s * component(g, r) * component(g, c);
        out.K[upper(3 + r, 3 + c)] += inverse_s * component(m, r) * component(m, c);
      }
      for (int c = 0; c < 3; ++c) {
        out.K[upper(r, 3 + c)] -= inverse_s * component(g, r) * component(m, c);
      }
    }
  }
  if (plan.legs == 3) {
    const V3<T>& a = normals[0];
    out.parallel = lane_abs(dot(a, cross(normals[1], normals[2])));
  } else {
    out.parallel = T(1.0);  // set by the caller from singularity_measures()
  }
  out.singular = either(out.singular, negate(greater(out.serial, T(threshold))));
  out.singular = either(out.singular, negate(greater(out.serial, T(0.0))));
  if (plan.legs == 3) {
    out.singular = either(out.singular, negate(greater(out.parallel, T(threshold))));
    out.singular = either(out.singular, negate(greater(out.parallel, T(0.0))));
  }
}

std::array<double, 9> row_major(const Matrix3d& Q) {
  return {Q(0, 0), Q(0, 1), Q(0, 2), Q(1, 0), Q(1, 1), Q(1, 2), Q(2, 0), Q(2, 1), Q(2, 2)};
}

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
    const Vector3d n = base ? w[i].cross(v[i]) : u.cross(v[i]);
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

// Unpacks one lane (or the scalar) of the kernel's output into a PoseResult.
template <class Get>
void finish_pose(const BatchPlan& plan, const Matrix3d& Q, const WorkingMode& mode,
                 const BatchRequest& request, bool unreachable, bool singular, Get&& get,
                 PoseResult& result) {
  result.status = PoseStatus::ok;
  if (unreachable) {
    result.status = PoseStatus::unreachable;
    return;
  }
  for (int i = 0; i < plan.legs; ++i) {
    if (request.theta || plan.legs != 3) {
      const double theta = std::atan2(get.sin_theta(i), get.cos_theta(i));
      result.theta[i] = theta == -3.14159265358979323846 ? -theta : theta;
    }
  }
  if (request.indices && request.conditioning) {
    result.conditioning = fast_conditioning(plan, Q, mode);  // singular poses too
  }
  result.singularity.serial = get.serial();
  result.singularity.parallel = get.parallel();
  if (plan.legs != 3) {
    result.singularity.parallel =
        singularity_measures(
            plan.design, Q,
            std::vector<double>(result.theta.begin(), result.theta.begin() + plan.legs))
            .parallel;
    const double threshold = request.singularity_threshold;
    singular = singular || !(result.singularity.parallel >= threshold) ||
               result.singularity.parallel == 0.0;
  }
  if (singular) {
    result.status = PoseStatus::singular;
    return;
  }
  for (int r = 0; r < 6; ++r) {
    for (int c = r; c < 6; ++c) {
      result.K(r, c) = result.K(c, r) = get.K(upper(r, c));
    }
  }
  // The verdict every solver and every choice of fields share (M27).
  if (engine::is_singular_stiffness(result.K)) {
    result.status = PoseStatus::singular;
    return;
  }
  if (request.indices || request.deflection) {
    fill_indices(request, Q, result);
  }
}

struct ScalarView {
  const KernelOutput<double>& out;
  double sin_theta(int i) const { return out.sin_theta[i]; }
  double cos_theta(int i) const { return out.cos_theta[i]; }
  double serial() const { return out.serial; }
  double parallel() const { return out.parallel; }
  double K(int k) const { return out.K[k]; }
};

struct LaneView {
  const KernelOutput<Lane>& out;
  int lane;
  double sin_theta(int i) const { return out.sin_theta[i](lane); }
  double cos_theta(int i) const { return out.cos_theta[i](lane); }
  double serial() const { return out.serial(lane); }
  double parallel() const { return out.parallel(lane); }
  double K(int k) const { return out.K[k](lane); }
};

// The reference path: IK and the engine's solver per leg (allocates).
void engine_pose(const BatchPlan& plan, const Matrix3d& Q, const WorkingMode& mode,
                 const BatchRequest& request, PoseResult& result) {
  result = PoseResult{};
  if (request.indices && request.conditioning) {
    // Before the checks below, which stop at a singular pose: filled for those too, as on the
    // fast path (an unreachable pose throws Unreachable below).
    const InverseKinematics ik = inverse_kinematics(plan.design, Q, mode);
    if (ik.all_reachable()) {
      result.conditioning = engine_conditioning(plan, Q, ik.theta);
    }
  }
  try {
    const InverseKinematics ik =
        checked_inverse_kinematics(plan.design, Q, mode, request.singularity_threshold, true);
    for (int i = 0; i < plan.legs; ++i) {
      result.theta[i] = ik.theta[i];
      const engine::Model model = leg_model(plan.design, i, Q, ik.theta[i]);
      engine::Data data(model);
      result.K += engine::cartesian_stiffness(model, data, request.solver);
    }
    result.singularity = singularity_measures(plan.design, Q, ik.theta);
    if (engine::is_singular_stiffness(result.K)) {
      result.status = PoseStatus::singular;
      return;
    }
  } catch (const Unreachable&) {
    result.status = PoseStatus::unreachable;
    return;
  } catch (const SingularConfiguration&) {
    result.status = PoseStatus::singular;
    return;
  }
  if (request.indices || request.deflection) {
    fill_indices(request, Q, result);
  }
}

}  // namespace

void evaluate_pose(const BatchPlan& plan, const Matrix3d& Q, const WorkingMode& mode,
                   const BatchRequest& request, PoseResult& result) {
  if (request.solver != engine::Solver::fast) {
    engine_pose(plan, Q, mode, request, result);
    return;
  }
  result = PoseResult{};
  KernelOutput<double> out;
  fast_kernel<double>(plan, row_major(Q), mode, request.singularity_threshold, out);
  finish_pose(plan, Q, mode, request, out.unreachable, out.singular, ScalarView{out}, result);
}

// kLanes consecutive poses through the vectorised kernel (the last block padded by repeating its
// last pose), so that every pose takes the same path whatever the split between threads.
void evaluate_lanes(const BatchPlan& plan, const std::vector<Vector3d>& zyx, std::size_t first,
                    std::size_t count, const WorkingMode& mode, const BatchRequest& request,
                    std::vector<PoseResult>& results) {
  std::array<Lane, 9> Q;
  std::array<Matrix3d, kLanes> orientations;
  for (int l = 0; l < kLanes; ++l) {
    const Vector3d& angles = zyx[first + std::min<std::size_t>(l, count - 1)];
    orientations[l] = orientation_from_zyx(angles(0), angles(1), angles(2));
    const std::array<double, 9> q = row_major(orientations[l]);
    for (int k = 0; k < 9; ++k) {
      Q[k](l) = q[k];
    }
  }
  KernelOutput<Lane> out;
  fast_kernel<Lane>(plan, Q, mode, request.singularity_threshold, out);
  for (std::size_t l = 0; l < count; ++l) {
    PoseResult& result = results[first + l];
    result = PoseResult{};
    finish_pose(plan, orientations[l], mode, request, out.unreachable(static_cast<int>(l)),
                out.singular(static_cast<int>(l)), LaneView{out, static_cast<int>(l)}, result);
  }
}

void evaluate_batch(const BatchPlan& plan, const std::vector<Vector3d>& zyx,
                    const WorkingMode& mode, const BatchRequest& request, int threads,
                    std::vector<PoseResult>& results,
                    const std::function<void(std::size_t)>& progress) {
  if (static_cast<int>(mode.size()) != plan.legs) {
    throw InvalidInput("mode", "one sign per leg (" + std::to_string(plan.legs) + ")",
                       std::to_string(mode.size()) + " signs");
  }
  results.resize(zyx.size());
  const std::size_t count = zyx.size();
  int workers = threads > 0 ? threads : static_cast<int>(std::thread::hardware_concurrency());
  workers = std::max(1, std::min<int>(workers, static_cast<int>(std::max<std::size_t>(count, 1))));
  std::atomic<std::size_t> done{0};
  const bool fast = request.solver == engine::Solver::fast;
  // An exception must never leave a worker thread (std::terminate): the first one is kept and
  // rethrown here, on the caller's thread, after every worker has stopped.
  std::mutex error_mutex;
  std::exception_ptr first_error;
  std::atomic<bool> failed{false};
  const auto evaluate = [&](std::size_t begin, std::size_t end) {
    constexpr std::size_t kReport = 4096;
    std::size_t reported = 0;
    for (std::size_t k = begin; k < end && !failed.load(std::memory_order_relaxed);) {
      if (fast) {
        const std::size_t n = std::min<std::size_t>(kLanes, end - k);
        evaluate_lanes(plan, zyx, k, n, mode, request, results);
        k += n;
      } else {
        evaluate_pose(plan, orientation_from_zyx(zyx[k](0), zyx[k](1), zyx[k](2)), mode, request,
                      results[k]);
        ++k;
      }
      if (k - begin - reported >= kReport) {
        done += k - begin - reported;
        reported = k - begin;
      }
    }
    done += end - begin - reported;
  };
  const auto work = [&](std::size_t begin, std::size_t end) {
    try {
      evaluate(begin, end);
    } catch (...) {
      const std::lock_guard<std::mutex> lock(error_mutex);
      if (!first_error) {
        first_error = std::current_exception();
      }
      failed.store(true);
      done = count;  // lets a progress loop end
    }
  };
  // Contiguous blocks whose starts are multiples of the lane count: each pose is computed by the
  // same code, in the same lane, whatever the split, so the results are identical for any thread
  // count.
  std::vector<std::thread> pool;
  const std::size_t block = (count + workers - 1) / workers / kLanes * kLanes + kLanes;
  std::thread first;
  try {
    for (int t = 1; t < workers; ++t) {
      const std::size_t begin = std::min(count, t * block);
      const std::size_t end = std::min(count, begin + block);
      pool.emplace_back(work, begin, end);
    }
    // The first block runs on a thread of its own only when the caller reports progress;
    // otherwise on the caller's (no thread to start for a small batch: a design study
    // evaluates thousands of 300-pose workspaces).
    if (progress) {
      first = std::thread(work, 0, std::min(count, block));
    }
  } catch (...) {
    // The system refused a thread (a process limit): the started ones are stopped and joined,
    // never left joinable (std::terminate); the caller gets the std::system_error.
    failed.store(true);
    for (std::thread& thread : pool) {
      thread.join();
    }
    throw;
  }
  if (progress) {
    while (done.load() < count) {
      progress(done.load());
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
    first.join();
  } else {
    work(0, std::min(count, block));
  }
  for (std::thread& thread : pool) {
    thread.join();
  }
  if (first_error) {
    std::rethrow_exception(first_error);
  }
  if (progress) {
    progress(count);
  }
}

}  // namespace msa::spm
