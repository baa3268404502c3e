#include "msa/engine/stiffness_matrix.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>

#include "msa/engine/stiffness.hpp"
#include "msa/errors.hpp"

namespace msa::engine {
namespace {

// The SVD of K scaled to a unit diagonal (S K S, S = diag(1/sqrt(K_ii))): rank and null space do
// not depend on the units of translations and rotations.
struct ScaledSvd {
  Vector6d scale;
  Eigen::JacobiSVD<Matrix6d> svd;
  int rank = 0;
};

ScaledSvd scaled_svd(const Matrix6d& K) {
  ScaledSvd result;
  for (int i = 0; i < 6; ++i) {
    result.scale(i) = K(i, i) > 0.0 ? 1.0 / std::sqrt(K(i, i)) : 1.0;
  }
  result.svd.compute(result.scale.asDiagonal() * K * result.scale.asDiagonal(),
                     Eigen::ComputeFullV);
  for (int i = 0; i < 6; ++i) {
    result.rank += result.svd.singularValues()(i) > 1e-9 * result.svd.singularValues()(0) ? 1 : 0;
  }
  return result;
}

// The `count` twists of the smallest singular values of S K S, mapped back to twists:
// (S K S) y = 0  <=>  K (S y) = 0.
Matrix6Xd weakest_twists(const ScaledSvd& s, int count) {
  Matrix6Xd basis(6, count);
  for (int k = 0; k < count; ++k) {
    basis.col(k) = (s.scale.asDiagonal() * s.svd.matrixV().col(6 - count + k)).normalized();
  }
  return basis;
}

Eigen::LLT<Matrix6d> positive_definite_factor(const Matrix6d& K) {
  Eigen::LLT<Matrix6d> llt(K);
  if (llt.info() != Eigen::Success) {
    throw SingularConfiguration(
        "the stiffness is not positive definite (a singular pose or structure)");
  }
  return llt;
}

}  // namespace

int stiffness_rank(const Matrix6d& K) {
  return scaled_svd(K).rank;
}

Matrix6Xd stiffness_null_space(const Matrix6d& K) {
  const ScaledSvd s = scaled_svd(K);
  return weakest_twists(s, 6 - s.rank);
}

Matrix6Xd stiffness_free_motions(const Matrix6d& K) {
  const ScaledSvd s = scaled_svd(K);
  return weakest_twists(s, std::max(6 - s.rank, is_singular_stiffness(K) ? 1 : 0));
}

StiffnessIndices stiffness_indices(const Matrix6d& K) {
  const Eigen::LLT<Matrix6d> llt = positive_definite_factor(K);
  StiffnessIndices indices;
  Eigen::SelfAdjointEigenSolver<Matrix3d> translational(K.topLeftCorner<3, 3>());
  Eigen::SelfAdjointEigenSolver<Matrix3d> rotational(K.bottomRightCorner<3, 3>());
  indices.translational_eigenvalues = translational.eigenvalues();
  indices.translational_directions = translational.eigenvectors();
  indices.rotational_eigenvalues = rotational.eigenvalues();
  indices.rotational_directions = rotational.eigenvectors();
  // Under a unit force alone the translation is C_tt F (C = K^-1): its largest norm is the
  // largest singular value of the symmetric C_tt, i.e. its largest eigenvalue (M22).
  const Matrix6d C = llt.solve(Matrix6d::Identity());
  Eigen::SelfAdjointEigenSolver<Matrix3d> force(C.topLeftCorner<3, 3>(), Eigen::EigenvaluesOnly);
  Eigen::SelfAdjointEigenSolver<Matrix3d> moment(C.bottomRightCorner<3, 3>(),
                                                 Eigen::EigenvaluesOnly);
  indices.worst_force_deflection = force.eigenvalues().maxCoeff();
  indices.worst_moment_deflection = moment.eigenvalues().maxCoeff();
  return indices;
}

Vector6d output_deflection(const Matrix6d& K, const Vector6d& wrench) {
  return positive_definite_factor(K).solve(wrench);
}

void require_nonsingular_stiffness(const Matrix6d& K, const std::string& resisted) {
  if (is_singular_stiffness(K)) {
    throw SingularConfiguration("K_C is singular: the pose has a motion that " + resisted +
                                " (a pivot of the equilibrated K_C is below " +
                                format_value(kSingularPivot) + ")");
  }
}

}  // namespace msa::engine
