// The kept-pivot sparse LU (KLU, M45a) against dense LU with partial pivoting (Eigen's
// PartialPivLU, a different algorithm and code): the sign of the determinant, which the
// nonlinear solver's stability test reads, and the solutions, on random matrices of the
// saddle-point shape of a structure with joints, refactorised with kept pivots and with pivots
// that stop fitting.
#include "engine/klu_factorization.hpp"

#include <gtest/gtest.h>

#include <Eigen/LU>
#include <limits>
#include <random>

namespace msa::engine {
namespace {

using SparseMatrix = Eigen::SparseMatrix<double>;

// [K G^T; G 0] with K = M^T M + shift I (indefinite for a negative shift) sparse by bands, G
// sparse random: the pattern of a structure whose joints' multipliers follow its twists.
MatrixXd saddle_point(int twists, int constraints, double shift, std::mt19937& random) {
  std::normal_distribution<double> normal;
  MatrixXd K = MatrixXd::Zero(twists, twists);
  for (int r = 0; r < twists; ++r) {
    for (int c = std::max(0, r - 3); c <= std::min(twists - 1, r + 3); ++c) {
      K(r, c) = normal(random);
    }
  }
  K = K.transpose() * K + shift * MatrixXd::Identity(twists, twists);
  MatrixXd A = MatrixXd::Zero(twists + constraints, twists + constraints);
  A.topLeftCorner(twists, twists) = K;
  for (int k = 0; k < constraints; ++k) {
    for (int c = (5 * k) % twists, n = 0; n < 4; ++n, c = (c + 7) % twists) {
      A(twists + k, c) = A(c, twists + k) = normal(random);
    }
  }
  return A;
}

SparseMatrix sparse(const MatrixXd& A) {
  SparseMatrix S = A.sparseView(0.0, 0.0);
  S.makeCompressed();
  return S;
}

double dense_sign(const MatrixXd& A) {
  const double det = Eigen::PartialPivLU<MatrixXd>(A).determinant();
  return det > 0.0 ? 1.0 : -1.0;
}

TEST(KluFactorization, TheDeterminantsSignAndTheSolutionAreDenseLUs) {
  std::mt19937 random(7);
  int negative = 0;
  for (int trial = 0; trial < 40; ++trial) {
    const int twists = 12 + 6 * (trial % 5);
    const int constraints = trial % 7;
    // Shifts from positive definite K to K with a few negative eigenvalues.
    const double shift = trial % 3 == 0 ? 0.5 : -0.3 * (trial % 4);
    const MatrixXd A = saddle_point(twists, constraints, shift, random);
    const SparseMatrix S = sparse(A);
    KluFactorization lu;
    ASSERT_TRUE(lu.factorize(S, 1, true));
    // Both signs occur among the trials; each must be the dense LU's.
    EXPECT_EQ(lu.sign_of_determinant(), dense_sign(A)) << "trial " << trial;
    negative += lu.sign_of_determinant() < 0.0 ? 1 : 0;
    const VectorXd b = VectorXd::LinSpaced(A.rows(), 1.0, 2.0);
    const VectorXd x = lu.solve(b);
    // Backward stable: the residual is rounding times the condition, far below 1e-8 for these
    // well-scaled matrices of size below 70.
    EXPECT_LT((A * x - b).norm(), 1e-8 * (A.norm() * x.norm() + b.norm())) << "trial " << trial;
  }
  EXPECT_GT(negative, 5);
  EXPECT_LT(negative, 35);
}

TEST(KluFactorization, KeptPivotsFollowAPathAndAreChosenAgainWhenTheyStopFitting) {
  std::mt19937 random(11);
  const MatrixXd A0 = saddle_point(30, 5, 0.2, random);
  KluFactorization lu;
  ASSERT_TRUE(lu.factorize(sparse(A0), 1, true));
  // Along a path: small changes of the values, the pattern fixed. The sign changes where K
  // loses an eigenvalue (the shift crosses its smallest one), and the kept pivots must follow.
  for (int step = 1; step <= 20; ++step) {
    MatrixXd A = A0;
    A.topLeftCorner(30, 30) -= (0.1 * step) * MatrixXd::Identity(30, 30);
    ASSERT_TRUE(lu.factorize(sparse(A), 1, false)) << "step " << step;
    EXPECT_EQ(lu.sign_of_determinant(), dense_sign(A)) << "step " << step;
    const VectorXd b = VectorXd::LinSpaced(A.rows(), -1.0, 3.0);
    const VectorXd x = lu.solve(b);
    EXPECT_LT((A * x - b).norm(), 1e-8 * (A.norm() * x.norm() + b.norm())) << "step " << step;
  }
  // Pivots that stop fitting: a permutation of the rows makes every kept pivot zero or tiny;
  // the factorisation chooses them again and is as exact.
  MatrixXd swapped = A0;
  swapped.row(0).swap(swapped.row(1));
  swapped.row(2).swap(swapped.row(33));
  ASSERT_TRUE(lu.factorize(sparse(swapped), 1, false));
  EXPECT_EQ(lu.sign_of_determinant(), dense_sign(swapped));
  const VectorXd b = VectorXd::Ones(swapped.rows());
  const VectorXd x = lu.solve(b);
  EXPECT_LT((swapped * x - b).norm(), 1e-8 * (swapped.norm() * x.norm() + b.norm()));
  // A multiple right-hand side, column by column the same as single solves.
  const MatrixXd B = MatrixXd::Identity(swapped.rows(), 3);
  const MatrixXd X = lu.solve(B);
  EXPECT_LT((swapped * X - B).norm(), 1e-8 * swapped.norm() * X.norm());
}

TEST(KluFactorization, ASingularMatrixIsRefusedAndANewPatternAnalysedAgain) {
  std::mt19937 random(3);
  // A row of zeros, kept in the pattern as explicit zeros: structurally regular, numerically
  // singular.
  SparseMatrix S = sparse(saddle_point(12, 3, 0.5, random));
  for (int k = 0; k < S.outerSize(); ++k) {
    for (SparseMatrix::InnerIterator it(S, k); it; ++it) {
      if (it.row() == 4) {
        it.valueRef() = 0.0;
      }
    }
  }
  KluFactorization lu;
  EXPECT_FALSE(lu.factorize(S, 1, true));
  EXPECT_FALSE(lu.succeeded());
  EXPECT_EQ(lu.sign_of_determinant(), 0.0);
  // A non-finite entry (an iterate gone astray): a failed factorisation, not a sign.
  SparseMatrix poisoned = sparse(saddle_point(12, 3, 0.5, random));
  poisoned.valuePtr()[5] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(lu.factorize(poisoned, 1, true));
  EXPECT_EQ(lu.sign_of_determinant(), 0.0);
  // Another size and pattern, under a new layout number: analysed again.
  const MatrixXd C = saddle_point(18, 2, 0.5, random);
  ASSERT_TRUE(lu.factorize(sparse(C), 2, false));
  EXPECT_EQ(lu.sign_of_determinant(), dense_sign(C));
}

}  // namespace
}  // namespace msa::engine
