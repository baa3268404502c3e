#pragma once
/// @file
/// What a designer reads from a 6x6 Cartesian stiffness K, whatever the mechanism (docs/model.md,
/// M22): the eigenvalues of its translational and rotational blocks, the worst deflections under
/// a unit force or moment, its numerical rank and null space, the deflection under a wrench, and
/// the one verdict that K is singular. K is translation first: W = K dt, (F; M) = K (dp; dphi).

#include <string>

#include "msa/types.hpp"

namespace msa::engine {

/// Stiffness indices of K (M22).
struct StiffnessIndices {
  Vector3d translational_eigenvalues;  ///< of the 3x3 block K_tt, ascending, N/m
  Matrix3d translational_directions;   ///< matching unit eigenvectors (columns)
  Vector3d rotational_eigenvalues;     ///< of the block K_rr, ascending, N m/rad
  Matrix3d rotational_directions;
  double worst_force_deflection = 0.0;   ///< max |dp| under a unit force (no moment), m/N
  double worst_moment_deflection = 0.0;  ///< max |dphi| under a unit moment (no force), rad/(N m)
};
/// Throws SingularConfiguration unless K is positive definite.
StiffnessIndices stiffness_indices(const Matrix6d& K);

/// Numerical rank of a stiffness matrix, judged on its unit-diagonal scaling
/// K_ij / sqrt(K_ii K_jj) with singular values below 1e-9 of the largest taken as zero (the
/// verdict does not depend on the units).
int stiffness_rank(const Matrix6d& K);

/// Basis of the null space of K (unit columns), from the same scaled SVD mapped back to twists
/// (the null space, unlike eigenvectors, does not depend on the units).
Matrix6Xd stiffness_null_space(const Matrix6d& K);

/// The free motions of a singular K (unit twist columns, translation first): the null space, or,
/// when K is singular by its pivots (is_singular_stiffness, M27) but of full numerical rank, its
/// weakest twist (the smallest singular value's, same scaling). None for a definite K.
Matrix6Xd stiffness_free_motions(const Matrix6d& K);

/// The output's deflection under wrench W (F; M) at the output: dt = K^-1 W (m, rad). Throws
/// SingularConfiguration if K is not positive definite.
Vector6d output_deflection(const Matrix6d& K, const Vector6d& wrench);

/// Throws SingularConfiguration "K_C is singular: the pose has a motion that RESISTED (a pivot of
/// the equilibrated K_C is below kSingularPivot)" when is_singular_stiffness(K) (M27), e.g.
/// RESISTED = "no leg resists": the verdict every robot gives, whichever solver.
void require_nonsingular_stiffness(const Matrix6d& K, const std::string& resisted);

}  // namespace msa::engine
