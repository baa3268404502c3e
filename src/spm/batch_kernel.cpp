// The fast kernel (docs/model.md, M23): K_C of a pose from the plan's constants, written once
// for a scalar `double` and for Eigen arrays of poses (batch_lanes.hpp), with no heap allocation.
#include <array>

#include "batch_kernel.hpp"

namespace msa::spm::batch_detail {

namespace {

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

}  // namespace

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
    // the serial measure, det[u, w, v] = sin alpha1 (n_proximal . v).
    const V3<T> proximal_e3 = scaled(T(plan.inverse_sin_alpha1), cross(u, w));
    const V3<T> distal_e3 = scaled(T(plan.inverse_sin_alpha2), cross(w, v));
    out.serial = lane_min(out.serial, lane_abs(plan.sin_alpha1 * dot(proximal_e3, v)));
    // m spans the moments the two passive joints let through: their axes' cross product, the
    // unit row n_i of A (M19), which the parallel measure takes for each leg's actuation.
    V3<T> m = plan.base_actuated[i] ? distal_e3 : cross(u, v);
    const T m_norm2 = dot(m, m);
    out.singular = either(out.singular, negate(greater(m_norm2, T(1e-24))));
    m = scaled(T(1.0 / lane_sqrt(m_norm2)), m);
    if (i < 3) {
      normals[i] = plan.base_actuated[i] ? distal_e3 : m;
    }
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

template void fast_kernel<double>(const BatchPlan&, const std::array<double, 9>&,
                                  const WorkingMode&, double, KernelOutput<double>&);
template void fast_kernel<Lane>(const BatchPlan&, const std::array<Lane, 9>&, const WorkingMode&,
                                double, KernelOutput<Lane>&);

}  // namespace msa::spm::batch_detail
