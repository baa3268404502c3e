#pragma once
// A sparse LU that keeps its pivots (SuiteSparse's KLU): for a sequence of matrices with one
// pattern whose values change a little from one to the next (Newton's iterates along a load
// path), the ordering is analysed once, the row pivots chosen by partial pivoting on the first
// matrix, and the later ones refactorised with those pivots, a few times cheaper than choosing
// them again. The pivots are chosen again whenever the kept ones degrade (docs/model.md, M45a).
#include <Eigen/SparseCore>
#include <memory>

#include "msa/types.hpp"

namespace msa::engine {

class KluFactorization {
 public:
  KluFactorization();
  ~KluFactorization();
  KluFactorization(const KluFactorization&) = delete;
  KluFactorization& operator=(const KluFactorization&) = delete;

  // Factorises `matrix` (square, compressed): the ordering is analysed again when `layout`
  // differs from the last call's (a new pattern), the pivots chosen again when `choose_pivots`
  // or when keeping them fails or degrades the pivots. False when the matrix is singular.
  bool factorize(const Eigen::SparseMatrix<double>& matrix, int layout, bool choose_pivots);

  bool succeeded() const;
  // +1 or -1: the sign of the determinant of the last matrix factorised (0 if it failed).
  double sign_of_determinant() const;
  // The smallest |U_kk| over the largest in the last factorisation, KLU's rows scaled to a
  // largest entry of 1: rounding (1e-16 and below) for a singular matrix, 0 if it failed.
  double pivot_ratio() const;
  // Solves with the last matrix factorised (requires succeeded()).
  VectorXd solve(const VectorXd& rhs);
  MatrixXd solve(const MatrixXd& rhs);

 private:
  struct State;  // KLU's objects (klu.h stays out of the engine's headers)
  std::unique_ptr<State> state_;
};

}  // namespace msa::engine
