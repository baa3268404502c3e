#include "msa/engine/stiffness.hpp"

#include <algorithm>
#include <cmath>

#include "msa/errors.hpp"

namespace msa::engine {

bool is_singular_stiffness(const Matrix6d& K) {
  if (!K.allFinite()) {
    return true;
  }
  // Units: translations and rotations are made comparable by the length L with
  // L^2 = tr K_rr / tr K_tt (m^2), T = diag(1, 1, 1, 1/L, 1/L, 1/L), A = T K T. A does not change
  // with the length unit (L follows it); a rotation of the frame rotates A, keeping its
  // eigenvalues, which the pivoted factorisation below follows. Unlike an equilibration by the
  // diagonal, T keeps a direction whose stiffness is rounding residue (1e-31 beside 1e3) small.
  const double translational = K.topLeftCorner<3, 3>().trace();
  const double rotational = K.bottomRightCorner<3, 3>().trace();
  if (!(translational > 0.0) || !(rotational > 0.0)) {
    return true;
  }
  const double inverse_length = std::sqrt(translational / rotational);
  double scale[6];
  for (int i = 0; i < 6; ++i) {
    scale[i] = i < 3 ? 1.0 : inverse_length;
  }
  // A = T K T; Cholesky with diagonal pivoting (the largest remaining Schur-complement diagonal
  // first), in place. Pivoted, the smallest pivot tracks the smallest eigenvalue of A (without
  // pivoting a null vector whose last entry is small, 1e-4, would inflate the last pivot by
  // 1e8). A pivot below kSingularPivot times the largest diagonal entry: singular.
  double A[6][6];
  double largest = 0.0;
  for (int i = 0; i < 6; ++i) {
    for (int j = 0; j < 6; ++j) {
      A[i][j] = K(i, j) * scale[i] * scale[j];
    }
    largest = std::max(largest, A[i][i]);
  }
  if (!(largest > 0.0)) {
    return true;
  }
  int order[6] = {0, 1, 2, 3, 4, 5};
  for (int k = 0; k < 6; ++k) {
    int best = k;
    for (int i = k + 1; i < 6; ++i) {
      best = A[order[i]][order[i]] > A[order[best]][order[best]] ? i : best;
    }
    std::swap(order[k], order[best]);
    const int p = order[k];
    const double pivot = A[p][p];
    if (!(pivot > kSingularPivot * largest)) {
      return true;
    }
    // Schur complement of the pivot on the remaining rows and columns.
    for (int i = k + 1; i < 6; ++i) {
      const double factor = A[order[i]][p] / pivot;
      for (int j = k + 1; j < 6; ++j) {
        A[order[i]][order[j]] -= factor * A[p][order[j]];
      }
    }
  }
  return false;
}

std::string to_string(Solver solver) {
  return solver == Solver::dense ? "dense" : "fast";
}

Matrix6d cartesian_stiffness(const Model& model, Data& data, Solver solver) {
  return solver == Solver::dense ? cartesian_stiffness_dense(model, data)
                                 : cartesian_stiffness_fast(model);
}

Matrix6d parallel_stiffness(const std::vector<Model>& chains, std::vector<Data>& data,
                            Solver solver) {
  if (chains.empty() || data.size() != chains.size()) {
    throw InvalidInput(
        "parallel chains", "at least one chain and one Data per chain",
        std::to_string(chains.size()) + " chains, " + std::to_string(data.size()) + " Data");
  }
  const Vector3d& platform_point = chains.front().position(chains.front().output_node());
  Matrix6d K = Matrix6d::Zero();
  for (std::size_t i = 0; i < chains.size(); ++i) {
    const Vector3d& p = chains[i].position(chains[i].output_node());
    if ((p - platform_point).norm() > 1e-12) {
      throw InvalidInput("output node of chain " + std::to_string(i + 1),
                         "the common platform point of chain 1", "a different point");
    }
    K += cartesian_stiffness(chains[i], data[i], solver);  // eq. (10)
  }
  return K;
}

}  // namespace msa::engine
