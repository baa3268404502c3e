// Stability along the load path (docs/model.md, section 8: M46, M51): whether the tangent stays
// positive definite (the LU determinant's sign, checked by Newton, and the LDL^T's inertia for
// eigenvalues lost in pairs: PatternedLU's comment in nonlinear_internal.hpp), the bisection of a
// limit point's load factor and of a watched quantity's first crossing.
#include <Eigen/SparseCholesky>
#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "nonlinear_internal.hpp"

namespace msa::engine::nonlinear_detail {

bool PairedEigenvalueTest::stays_positive_definite(const SparseMatrix& jacobian, int twists,
                                                   int layout) {
  if (layout != laid_out_for_) {
    lay_out(jacobian, twists);
    laid_out_for_ = layout;
  }
  const double* j = jacobian.valuePtr();
  // Unsymmetric when |J - J^T| > 1e-9 |J| (Frobenius norms; each pair is counted twice in both).
  double difference = 0.0;
  double size = 0.0;
  for (std::size_t p = 0; p < mirror_.size(); ++p) {
    const double d = j[p] - j[mirror_[p]];
    difference += d * d;
    size += j[p] * j[p];
  }
  if (difference > 1e-18 * size) {
    return true;
  }
  double* values = symmetric_.valuePtr();
  double largest_K = 0.0;
  double largest_G = 0.0;
  for (std::size_t q = 0; q < in_jacobian_.size(); ++q) {
    const int p = in_jacobian_[q];
    values[q] = 0.5 * (j[p] + j[mirror_[p]]);
    double gram = 0.0;
    for (int k = gram_begin_[q]; k < gram_begin_[q + 1]; ++k) {
      gram += j[gram_pairs_[k].first] * j[gram_pairs_[k].second];
    }
    gram_[q] = gram;
    if (is_diagonal_[q]) {
      largest_K = std::max(largest_K, std::abs(values[q]));
      largest_G = std::max(largest_G, gram);
    }
  }
  if (largest_G > 0.0) {
    const double rho = 1e4 * largest_K / largest_G;
    for (std::size_t q = 0; q < in_jacobian_.size(); ++q) {
      values[q] += rho * gram_[q];
    }
  }
  ldlt_.factorize(symmetric_);
  return ldlt_.info() == Eigen::Success && (ldlt_.vectorD().array() > 0.0).all();
}

void PairedEigenvalueTest::lay_out(const SparseMatrix& jacobian, int twists) {
  const int* outer = jacobian.outerIndexPtr();
  const int* inner = jacobian.innerIndexPtr();
  const auto position = [&](int row, int col) {
    const int* found = std::lower_bound(inner + outer[col], inner + outer[col + 1], row);
    // The pattern is structurally symmetric (each block is added with its mirror's
    // positions), so the mirror is always there.
    if (found == inner + outer[col + 1] || *found != row) {
      throw std::logic_error("nonlinear: the Jacobian's pattern is not symmetric");
    }
    return static_cast<int>(found - inner);
  };
  mirror_.resize(static_cast<std::size_t>(jacobian.nonZeros()));
  for (int col = 0; col < jacobian.cols(); ++col) {
    for (int p = outer[col]; p < outer[col + 1]; ++p) {
      mirror_[p] = position(col, inner[p]);
    }
  }
  symmetric_ = jacobian.topLeftCorner(twists, twists);
  symmetric_.makeCompressed();
  in_jacobian_.clear();
  is_diagonal_.clear();
  gram_begin_.assign(1, 0);
  gram_pairs_.clear();
  for (int col = 0; col < twists; ++col) {
    for (int p = outer[col]; p < outer[col + 1] && inner[p] < twists; ++p) {
      const int row = inner[p];
      in_jacobian_.push_back(p);
      is_diagonal_.push_back(row == col);
      // (G^T G)(row, col) = sum over constraints k of G(k, row) G(k, col): the multiplier
      // rows present in both columns, merged (each column's rows are sorted).
      auto a = static_cast<int>(
          std::lower_bound(inner + outer[row], inner + outer[row + 1], twists) - inner);
      auto b = static_cast<int>(
          std::lower_bound(inner + outer[col], inner + outer[col + 1], twists) - inner);
      while (a < outer[row + 1] && b < outer[col + 1]) {
        if (inner[a] < inner[b]) {
          ++a;
        } else if (inner[b] < inner[a]) {
          ++b;
        } else {
          gram_pairs_.emplace_back(a++, b++);
        }
      }
      gram_begin_.push_back(static_cast<int>(gram_pairs_.size()));
    }
  }
  gram_.resize(in_jacobian_.size());
  ldlt_.analyzePattern(symmetric_);
}

// Is the equilibrium equilibrate() has just reached stable (M46)? Tested on the tangent of its
// last iterate, assembled and factorised there, whose determinant's sign Newton has already
// checked: the equilibrium is within Newton's tolerance of it, as close as it is to the exact
// one. When stable, the equilibrium's predictor and loaded tangent come from it.
bool NewtonSolver::stable_after_newton() {
  if (!pairs_.stays_positive_definite(storage_.matrix, model_.twists, storage_.layout)) {
    return false;
  }
  record_equilibrium();
  return true;
}

std::string NewtonSolver::limit_message(double critical, double factor, const char* what) {
  std::ostringstream text;
  text << std::setprecision(6)
       << "the tangent stiffness stops being positive definite at the load factor " << critical
       << " (" << what
       << "); the state reported is the last stable equilibrium, at the load factor " << factor;
  return text.str();
}

// The smallest steps fail: a limit point when they met an unstable tangent, a divergence
// otherwise.
void NewtonSolver::give_up(NonlinearSolution& solution, LargeMotionState& state, double& factor,
                           double step_size) {
  if (crossed_) {
    // The smallest steps still meet an unstable tangent: a limit point (a fold, where the
    // load cannot grow) between here and the last step tried. Located by bisection like a
    // limit found after a step (each midpoint whose Newton iterates stay stable and converge
    // raises the lower bound).
    solution.status = NonlinearStatus::limit_point;
    solution.critical_load_factor = locate_limit(state, factor, factor + step_size, solution);
    solution.message = limit_message(*solution.critical_load_factor, factor,
                                     "a limit point: the structure snaps through or buckles");
    return;
  }
  solution.status = NonlinearStatus::diverged;
  std::ostringstream text;
  text << std::setprecision(6) << "Newton's method did not converge beyond the load factor "
       << factor << " even with steps of " << step_size;
  text << (last_failure_.empty()
               ? std::string(" (more load steps may help)")
               : "; last failure: " + last_failure_ + " (more segments per link may help)");
  solution.message = text.str();
}

// NonlinearOptions::watch at a newly accepted equilibrium at `high` whose output moved by
// `deflection`, the previous accepted one being `below` at `low`: the first crossing is
// located between them (M51).
void NewtonSolver::watch_equilibrium(const LargeMotionState& below, double low, double high,
                                     const Vector6d& deflection, NonlinearSolution& solution) {
  if (!options_.watch || solution.watch_crossing || !(options_.watch(high, deflection) > 0.0)) {
    return;
  }
  solution.watch_crossing = locate_crossing(below, low, high);
}

// Bisection of the watched quantity's first crossing between `low` (not positive, the state
// `below`) and `high` (positive), each midpoint solved by Newton from the last one below. The
// path's own state, predictor and loaded tangent are left as they are (record_equilibrium is
// not called). A midpoint Newton cannot solve counts as past the crossing, so the load found
// errs low; when the budget runs out, the bracket reached is kept.
double NewtonSolver::locate_crossing(const LargeMotionState& below, double low, double high) {
  LargeMotionState base = below;
  while (high - low > options_.watch_tolerance * high && !budget_exhausted()) {
    const double middle = 0.5 * (low + high);
    if (!(middle > low && middle < high)) {
      break;
    }
    LargeMotionState trial = base;
    LoadStep step;
    const bool solved = equilibrate(trial, middle, step);
    if (!solved && budget_exhausted()) {
      break;
    }
    if (solved && !(options_.watch(middle, output_deflection_of(trial)) > 0.0)) {
      base = std::move(trial);
      low = middle;
    } else {
      high = middle;
    }
  }
  return low;
}

// Bisection between a stable equilibrium at `low` (in `state` and `factor`, both updated to
// the last stable midpoint) and an unstable one at `high`, each midpoint solved from the last
// stable state.
double NewtonSolver::locate_limit(LargeMotionState& state, double& low, double high,
                                  NonlinearSolution& solution) {
  // Within the solution's budget: when it runs out, the bracket reached is reported.
  while (high - low > options_.critical_tolerance && !budget_exhausted()) {
    const double middle = 0.5 * (low + high);
    if (!(middle > low && middle < high)) {
      break;  // the interval is down to adjacent doubles
    }
    LargeMotionState trial = state;
    LoadStep step;
    if (equilibrate(trial, middle, step) && stable_after_newton()) {
      watch_equilibrium(state, low, middle, output_deflection_of(trial), solution);
      state = std::move(trial);
      low = middle;
    } else if (!budget_exhausted()) {
      high = middle;
    }
  }
  return 0.5 * (low + high);
}

}  // namespace msa::engine::nonlinear_detail
