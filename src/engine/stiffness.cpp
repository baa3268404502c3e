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
  // L^2 = tr K_rr / tr K_tt (m^2), T = diag(1, 1, 1, 1/L, 1/L, 1/L), A = T K T. A is invariant
  // under a change of length unit or of frame orientation, and unlike an equilibration by the
  // diagonal it keeps a direction whose stiffness is rounding residue (1e-31 beside 1e3) small.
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
  double largest = 0.0;
  for (int i = 0; i < 6; ++i) {
    largest = std::max(largest, K(i, i) * scale[i] * scale[i]);
  }
  // Cholesky of A in place on the lower triangle; the pivots d_j (Schur complements' diagonals)
  // are all >= the smallest eigenvalue of A, and one of them is exactly zero when A is singular
  // (the leading block ending at the last non-zero entry of a null vector is singular).
  double L[6][6];
  for (int j = 0; j < 6; ++j) {
    for (int i = j; i < 6; ++i) {
      double sum = K(i, j) * scale[i] * scale[j];
      for (int k = 0; k < j; ++k) {
        sum -= L[i][k] * L[j][k];
      }
      if (i == j) {
        if (!(sum > kSingularPivot * largest)) {
          return true;
        }
        L[j][j] = std::sqrt(sum);
      } else {
        L[i][j] = sum / L[j][j];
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
