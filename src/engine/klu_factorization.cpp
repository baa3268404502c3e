// SuiteSparse's KLU behind a small interface for the nonlinear solver (M45a).
#include "klu_factorization.hpp"

#include <klu.h>

#include <algorithm>
#include <cmath>
#include <new>
#include <stdexcept>
#include <string>
#include <vector>

namespace msa::engine {

namespace {

// The parity of a permutation given as the image of each index: +1 even, -1 odd.
double permutation_parity(const int* image, int size) {
  std::vector<char> seen(static_cast<std::size_t>(size), 0);
  double parity = 1.0;
  for (int start = 0; start < size; ++start) {
    if (seen[start] != 0) {
      continue;
    }
    int length = 0;
    for (int k = start; seen[k] == 0; k = image[k]) {
      seen[k] = 1;
      ++length;
    }
    if (length % 2 == 0) {
      parity = -parity;  // a cycle of even length is an odd number of transpositions
    }
  }
  return parity;
}

// KLU reads the pattern and values through non-const pointers but does not write them.
int* column_starts(const Eigen::SparseMatrix<double>& m) {
  return const_cast<int*>(m.outerIndexPtr());
}
int* row_indices(const Eigen::SparseMatrix<double>& m) {
  return const_cast<int*>(m.innerIndexPtr());
}
double* values(const Eigen::SparseMatrix<double>& m) {
  return const_cast<double*>(m.valuePtr());
}

// Kept pivots degraded: the smallest pivot relative to the largest, or the reciprocal pivot
// growth (KLU's rgrowth: min over columns of max |A| / max |U|, 1 without growth), fell this far
// below its value when the pivots were chosen (partial pivoting keeps both; a pivot sequence
// that no longer fits the matrix loses orders of magnitude in one or the other).
constexpr double kPivotDegradation = 1e-3;

// KLU's errors other than a singular matrix are the environment's (memory) or a misuse.
[[noreturn]] void throw_klu_error(const char* what, int status) {
  if (status == KLU_OUT_OF_MEMORY) {
    throw std::bad_alloc();
  }
  throw std::runtime_error(std::string("KLU could not ") + what + " the matrix (status " +
                           std::to_string(status) + ")");
}

}  // namespace

struct KluFactorization::State {
  klu_common common{};
  klu_symbolic* symbolic = nullptr;
  klu_numeric* numeric = nullptr;
  int layout = 0;
  int size = 0;
  bool succeeded = false;
  double column_sign = 1.0;  // of the column ordering (fixed by the analysis)
  double row_sign = 1.0;     // of the row pivots (fixed when they are chosen)
  double pivot_ratio = 0.0;  // min |U_kk| / max |U_kk| when the pivots were chosen
  double growth = 0.0;       // the reciprocal pivot growth then

  State() { klu_defaults(&common); }
  ~State() { release(); }
  void release_numeric() {
    if (numeric != nullptr) {
      klu_free_numeric(&numeric, &common);
    }
  }
  void release() {
    release_numeric();
    if (symbolic != nullptr) {
      klu_free_symbolic(&symbolic, &common);
    }
  }
  // 0 when a pivot is not finite (a non-finite matrix: KLU reports it factorised).
  double ratio_of_pivots() const {
    const auto* diagonal = static_cast<const double*>(numeric->Udiag);
    double smallest = INFINITY;
    double largest = 0.0;
    for (int k = 0; k < size; ++k) {
      if (!std::isfinite(diagonal[k])) {
        return 0.0;
      }
      smallest = std::min(smallest, std::abs(diagonal[k]));
      largest = std::max(largest, std::abs(diagonal[k]));
    }
    return largest > 0.0 ? smallest / largest : 0.0;
  }
  double pivot_growth(const Eigen::SparseMatrix<double>& m) {
    if (klu_rgrowth(column_starts(m), row_indices(m), values(m), symbolic, numeric, &common) == 0) {
      return 0.0;
    }
    return common.rgrowth;
  }
  bool choose_pivots(const Eigen::SparseMatrix<double>& m) {
    release_numeric();
    numeric = klu_factor(column_starts(m), row_indices(m), values(m), symbolic, &common);
    if (common.status < KLU_OK) {
      release_numeric();
      throw_klu_error("factorise", common.status);
    }
    if (numeric == nullptr || common.status != KLU_OK) {
      release_numeric();
      return false;  // singular
    }
    row_sign = permutation_parity(numeric->Pnum, size);
    pivot_ratio = ratio_of_pivots();
    growth = pivot_growth(m);
    return pivot_ratio > 0.0;
  }
};

KluFactorization::KluFactorization() : state_(std::make_unique<State>()) {}
KluFactorization::~KluFactorization() = default;

bool KluFactorization::factorize(const Eigen::SparseMatrix<double>& matrix, int layout,
                                 bool choose_pivots) {
  State& s = *state_;
  if (!matrix.isCompressed() || matrix.rows() != matrix.cols()) {
    throw std::logic_error("KluFactorization: a square compressed matrix is expected");
  }
  s.succeeded = false;
  if (layout != s.layout || s.symbolic == nullptr) {
    s.release();
    s.size = static_cast<int>(matrix.rows());
    s.symbolic = klu_analyze(s.size, column_starts(matrix), row_indices(matrix), &s.common);
    if (s.symbolic == nullptr) {
      throw_klu_error("analyse", s.common.status);
    }
    s.column_sign = permutation_parity(s.symbolic->Q, s.size);
    s.layout = layout;
  }
  if (!choose_pivots && s.numeric != nullptr) {
    const bool kept = klu_refactor(column_starts(matrix), row_indices(matrix), values(matrix),
                                   s.symbolic, s.numeric, &s.common) != 0 &&
                      s.common.status == KLU_OK;
    if (s.common.status < KLU_OK) {
      throw_klu_error("refactorise", s.common.status);
    }
    if (kept && s.ratio_of_pivots() >= kPivotDegradation * s.pivot_ratio &&
        s.pivot_growth(matrix) >= kPivotDegradation * s.growth) {
      s.succeeded = true;
      return true;
    }
  }
  s.succeeded = s.choose_pivots(matrix);
  return s.succeeded;
}

bool KluFactorization::succeeded() const {
  return state_->succeeded;
}

double KluFactorization::pivot_ratio() const {
  return state_->succeeded ? state_->ratio_of_pivots() : 0.0;
}

double KluFactorization::sign_of_determinant() const {
  const State& s = *state_;
  if (!s.succeeded) {
    return 0.0;
  }
  // P (R \ A) Q = L U with L unit lower triangular and R a positive scaling: the sign of det A
  // is that of the product of U's diagonal times the permutations' parities.
  const auto* diagonal = static_cast<const double*>(s.numeric->Udiag);
  double sign = s.row_sign * s.column_sign;
  for (int k = 0; k < s.size; ++k) {
    if (diagonal[k] < 0.0) {
      sign = -sign;
    } else if (!(diagonal[k] > 0.0)) {
      return 0.0;
    }
  }
  return sign;
}

VectorXd KluFactorization::solve(const VectorXd& rhs) {
  MatrixXd x = rhs;
  return solve(x).col(0);
}

MatrixXd KluFactorization::solve(const MatrixXd& rhs) {
  State& s = *state_;
  if (!s.succeeded || rhs.rows() != s.size) {
    throw std::logic_error("KluFactorization::solve without a matching factorisation");
  }
  MatrixXd x = rhs;
  klu_solve(s.symbolic, s.numeric, s.size, static_cast<int>(x.cols()), x.data(), &s.common);
  return x;
}

}  // namespace msa::engine
