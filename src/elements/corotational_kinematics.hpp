#pragma once
// The co-rotational element's deformations and their first derivatives in closed form
// (docs/model.md, M40-M42), generic in the scalar type so that one forward automatic
// differentiation of the internal forces gives the tangent (M43). Private to src/elements and
// to the tests, which differentiate the same deformations twice (nested AutoDiff) as the oracle.

#include <array>

#include "msa/elements/corotational.hpp"
#include "rotations.hpp"

namespace msa::detail {

/// An element's N deformations d and B = dd / d(dx_i, dphi_i, dx_j, dphi_j), the ends' spatial
/// increments (M42): N = 7 for an element with a chord (M41), 6 for one of no length (M41a).
template <class S, int N>
struct ElementKinematics {
  Eigen::Matrix<S, N, 1> d;
  Eigen::Matrix<S, N, 12> B;
};

/// The deformations d = (theta_i; u; theta_j) of M41 and their B.
template <class S>
using CorotationalKinematics = ElementKinematics<S, 7>;

/// The local degrees of freedom of the seven deformations: the first end's rotation, the second
/// end's axial translation and rotation (the first end is the frame's origin, M41).
constexpr std::array<int, 7> kCorotationalLocalDof{3, 4, 5, 6, 9, 10, 11};

inline Eigen::Matrix<double, 7, 7> corotational_stiffness7(const CorotationalElement& e) {
  Eigen::Matrix<double, 7, 7> K7;
  for (int r = 0; r < 7; ++r) {
    for (int c = 0; c < 7; ++c) {
      K7(r, c) = e.local_stiffness(kCorotationalLocalDof[r], kCorotationalLocalDof[c]);
    }
  }
  return K7;
}

/// d and B at the ends' states (x_i, R_i), (x_j, R_j). The element's frame (M40) is the ends'
/// mean rotation M = R_i exp(psi / 2), psi = log(R_i^T R_j), turned by the smallest rotation A
/// that takes the rest chord it carries, a = M r0, onto the current chord e1: F = A M R0. It
/// follows the element whatever local axes were chosen at rest, so the response does not depend
/// on them (the mean of two turned y axes would: by 1e-5 at tens of degrees).
///
/// B in closed form (M42a), every rotation increment spatial (dY = [w_Y]x Y):
/// - w_M = dphi_i + Q (dphi_j - dphi_i), Q = R_i N R_i^T, N = J_l(psi/2) J_l^-1(psi) / 2;
/// - w_A = J_a da + J_b de1 with v = a x e1, s = a.e1 (from A's quaternion (1 + s, v)):
///   J_a = -[e1] - (v e1^T + [v][e1]) / (1 + s), J_b = [a] - (v a^T - [v][a]) / (1 + s);
/// - da = w_M x a, de1 = (I - e1 e1^T) dc / l, so w_F = W w_M + J_b de1 with W = A - J_a [a];
/// - dtheta_k = J_l^-1(theta_k) F^T (dphi_k - w_F), du = e1 . dc.
template <class S>
CorotationalKinematics<S> corotational_kinematics(const CorotationalElement& e, const Vec3<S>& x_i,
                                                  const Mat3<S>& R_i, const Vec3<S>& x_j,
                                                  const Mat3<S>& R_j) {
  using std::sqrt;
  const Mat3<S> I = Mat3<S>::Identity();
  const auto& rest = ConstantIn<S>::of(e.rest_frame);
  const Vec3<S> chord = x_j - x_i;
  const S length = sqrt(chord.squaredNorm());
  const Vec3<S> e1 = chord / length;
  const Vec3<S> psi = log_of(Mat3<S>(R_i.transpose() * R_j));
  const Vec3<S> half = psi * S(0.5);
  const Mat3<S> mean = R_i * exp_of(half);
  const Vec3<S> a = mean * rest.col(0);
  const Vec3<S> v = a.cross(e1);
  const S one_plus_s = 1.0 + a.dot(e1);
  const Mat3<S> V = skew_of(v);
  const Mat3<S> align = I + V + V * V / one_plus_s;
  const Mat3<S> frame = align * mean * rest;
  const Mat3<S> Z_i = frame.transpose() * R_i * rest;
  const Mat3<S> Z_j = frame.transpose() * R_j * rest;
  CorotationalKinematics<S> k;
  const Vec3<S> theta_i = log_of(Z_i);
  const Vec3<S> theta_j = log_of(Z_j);
  k.d.template segment<3>(0) = theta_i;
  k.d(3) = length - e.rest_length;
  k.d.template segment<3>(4) = theta_j;

  const Mat3<S> N = Mat3<S>(left_jacobian(half) * left_jacobian_inverse(psi)) * S(0.5);
  const Mat3<S> Q = R_i * N * R_i.transpose();
  const Mat3<S> skew_e1 = skew_of(e1);
  const Mat3<S> skew_a = skew_of(a);
  const Mat3<S> J_a = -skew_e1 - (v * e1.transpose() + V * skew_e1) / one_plus_s;
  const Mat3<S> J_b = skew_a - (v * a.transpose() - V * skew_a) / one_plus_s;
  const Mat3<S> W = align - J_a * skew_a;
  const Mat3<S> G_x = J_b * Mat3<S>(I - e1 * e1.transpose()) / length;  // w_F per (dx_j - dx_i)
  const Mat3<S> Omega_i = W * (I - Q);                                  // w_F per dphi_i
  const Mat3<S> Omega_j = W * Q;                                        // w_F per dphi_j
  const Mat3<S> L_i = left_jacobian_inverse(theta_i) * frame.transpose();
  const Mat3<S> L_j = left_jacobian_inverse(theta_j) * frame.transpose();
  const Mat3<S> LG_i = L_i * G_x;
  const Mat3<S> LG_j = L_j * G_x;
  k.B.template block<3, 3>(0, 0) = LG_i;
  k.B.template block<3, 3>(0, 3) = L_i - L_i * Omega_i;
  k.B.template block<3, 3>(0, 6) = -LG_i;
  k.B.template block<3, 3>(0, 9) = -L_i * Omega_j;
  k.B.template block<1, 3>(3, 0) = -e1.transpose();
  k.B.template block<1, 3>(3, 3).setZero();
  k.B.template block<1, 3>(3, 6) = e1.transpose();
  k.B.template block<1, 3>(3, 9).setZero();
  k.B.template block<3, 3>(4, 0) = LG_j;
  k.B.template block<3, 3>(4, 3) = -L_j * Omega_i;
  k.B.template block<3, 3>(4, 6) = -LG_j;
  k.B.template block<3, 3>(4, 9) = L_j - L_j * Omega_j;
  return k;
}

/// The mean rotation's spatial increment per end (M42a): w_M = (I - Q) dphi_i + Q dphi_j with
/// Q = R_i N R_i^T, N = J_l(psi/2) J_l^-1(psi) / 2, psi = log(R_i^T R_j).
template <class S>
Mat3<S> mean_rotation_rate(const Mat3<S>& R_i, const Vec3<S>& psi) {
  const Vec3<S> half = psi * S(0.5);
  const Mat3<S> N = Mat3<S>(left_jacobian(half) * left_jacobian_inverse(psi)) * S(0.5);
  return R_i * N * R_i.transpose();
}

/// An element of no length (M41a: a compliant mount, a spring between two coincident points),
/// which has no chord to follow: its frame is the ends' mean rotation M = R_i exp(psi / 2),
/// psi = log(R_i^T R_j), and its six deformations are the relative translation and rotation in
/// that frame, d = (M^T (x_j - x_i) - c0; psi) (psi's components are the same in M's axes as in
/// R_i's, since exp(-psi/2) psi = psi). B in closed form, with w_M of M42a:
/// du = M^T (dc + [c]x w_M), dpsi = J_l^-1(psi) R_i^T (dphi_j - dphi_i).
template <class S>
ElementKinematics<S, 6> point_spring_kinematics(const CorotationalElement& e, const Vec3<S>& x_i,
                                                const Mat3<S>& R_i, const Vec3<S>& x_j,
                                                const Mat3<S>& R_j) {
  const Mat3<S> I = Mat3<S>::Identity();
  const Vec3<S> psi = log_of(Mat3<S>(R_i.transpose() * R_j));
  const Mat3<S> mean_t = Mat3<S>(R_i * exp_of(Vec3<S>(psi * S(0.5)))).transpose();
  const Vec3<S> chord = x_j - x_i;
  ElementKinematics<S, 6> k;
  k.d.template head<3>() = mean_t * chord - e.rest_chord.template cast<S>();
  k.d.template tail<3>() = psi;
  const Mat3<S> Q = mean_rotation_rate(R_i, psi);
  const Mat3<S> turn = mean_t * skew_of(chord);  // du per w_M
  const Mat3<S> L = left_jacobian_inverse(psi) * R_i.transpose();
  k.B.template block<3, 3>(0, 0) = -mean_t;
  k.B.template block<3, 3>(0, 3) = turn * Mat3<S>(I - Q);
  k.B.template block<3, 3>(0, 6) = mean_t;
  k.B.template block<3, 3>(0, 9) = turn * Q;
  k.B.template block<3, 3>(3, 0).setZero();
  k.B.template block<3, 3>(3, 3) = -L;
  k.B.template block<3, 3>(3, 6).setZero();
  k.B.template block<3, 3>(3, 9) = L;
  return k;
}

}  // namespace msa::detail
