#pragma once
/// @file
/// Spatial algebra for 6-dof deflections and wrenches (docs/model.md, section 1).
///
/// Every 6-vector is translation first: twist t = (dp; dphi), wrench W = (F; M). Matrices are
/// expressed in the global frame unless the name says otherwise.

#include "msa/types.hpp"

namespace msa {

/// Wraps an angle to (-pi, pi] (rad).
double wrap_angle(double angle);

/// Skew-symmetric matrix [v]x such that [v]x a = v x a (eq. M1).
Matrix3d skew(const Vector3d& v);

/// Rigid transfer of eq. (4), D(d) = [I, [d]x^T; 0, I] (eq. M2).
/// For a rigid body, the deflection of point B from that of point A with d = p_B - p_A (m):
/// t_B = D(d) t_A. Its transpose carries wrenches the other way: the wrench at A equivalent to a
/// wrench W_B applied at B is D(d)^T W_B.
Matrix6d rigid_transfer(const Vector3d& d);

/// Block rotation diag(R, R): re-expresses a 6-vector given in frame F in frame G when R = R_GF.
Matrix6d block_rotation(const Matrix3d& R_GF);

/// Moves a 6x6 compliance C_A (deflection at A per wrench at A) rigidly to point B, d = p_B - p_A:
/// C_B = D(d) C_A D(d)^T (eq. M3). Valid for the compliance of whatever is attached behind A.
Matrix6d transport_compliance(const Matrix6d& C_A, const Vector3d& d);

/// Moves a 6x6 stiffness K_A (wrench at A per deflection at A) rigidly to point B, d = p_B - p_A:
/// K_B = D(d)^-T K_A D(d)^-1 = D(-d)^T K_A D(-d) (eq. M3).
Matrix6d transport_stiffness(const Matrix6d& K_A, const Vector3d& d);

/// Re-expresses a 6x6 stiffness or compliance given in frame F in frame G (R = R_GF):
/// M_G = diag(R, R) M_F diag(R, R)^T.
Matrix6d rotate_6x6(const Matrix6d& M_F, const Matrix3d& R_GF);

/// The one conversion from the paper's rotation-first ordering (theta; u) of eq. (1) to ours,
/// translation first (u; theta): swaps the 3x3 blocks, M_ours = P M_paper P^T with
/// P = [0 I; I 0]. The permutation is its own inverse, so this also converts back.
Matrix6d rotation_first_to_translation_first(const Matrix6d& M_rotation_first);

/// Elementary right-handed rotations about the base axes (angles in rad).
Matrix3d rotation_x(double angle);
Matrix3d rotation_y(double angle);
Matrix3d rotation_z(double angle);
/// Rotation by `angle` (rad) about the unit vector `axis`.
Matrix3d rotation_about(const Vector3d& axis, double angle);

}  // namespace msa
