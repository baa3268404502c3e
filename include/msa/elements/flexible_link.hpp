#pragma once
/// @file
/// A flexible link between two nodes, from its end compliance (docs/model.md, eq. M10).

#include "msa/types.hpp"

namespace msa {

/// The 12x12 stiffness of eq. (3), [W_i; W_j] = [K11 K12; K21 K22] [dt_i; dt_j], in global axes,
/// of an element whose compliance when clamped at node i, measured at node j, is C_j (global
/// axes, translation first), with d_ij = p_j - p_i (m):
///   K22 = C_j^-1, K21 = -K22 D, K12 = K21^T, K11 = D^T K22 D, D = D(d_ij) (eq. M10).
/// Symmetric positive semi-definite of rank 6; its null space is the rigid motions
/// dt_j = D dt_i. Throws InvalidInput if C_j is not symmetric positive definite.
Matrix12d flexible_link_stiffness(const Matrix6d& compliance_at_j, const Vector3d& d_ij);

/// The end compliance of a free-free 12x12 element stiffness, clamped at i and loaded at j:
/// C_j = (K22)^-1 (eq. M10 read backwards).
Matrix6d end_compliance_from_stiffness(const Matrix12d& stiffness);

/// Throws InvalidInput unless M is symmetric (relative 1e-12) and positive definite.
void require_symmetric_positive_definite(const std::string& quantity, const Matrix6d& M);

}  // namespace msa
