// The nonlinear static solution's load path (docs/model.md, section 8: M45): Newton-Raphson from
// the Euler prediction at each load step, the path control, halvings and the iteration budget, on
// the large-motion model (nonlinear_model.cpp), its stability tested along the way
// (nonlinear_stability.cpp).
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>
#include <string>
#include <utility>

#include "msa/errors.hpp"
#include "nonlinear_internal.hpp"

namespace msa::engine {

NonlinearData::NonlinearData() : impl_(std::make_unique<Impl>()) {}
NonlinearData::~NonlinearData() = default;
NonlinearData::NonlinearData(NonlinearData&&) noexcept = default;
NonlinearData& NonlinearData::operator=(NonlinearData&&) noexcept = default;

namespace nonlinear_detail {

namespace {

// Forces and moments on one scale: moments divided by the structure's size (M45).
double scaled_norm(const VectorXd& v, double length) {
  double sum = 0.0;
  for (Eigen::Index k = 0; k < v.size(); ++k) {
    const double x = (k % 6) < 3 ? v(k) : v(k) / length;
    sum += x * x;
  }
  return std::sqrt(sum);
}

// An internal mobility is the linear model's to name (M32), with the free motion and the
// elements involved (StructureSingular). An output held rigidly by a joint is not an error here:
// the tangent compliance is reported, and no stiffness.
void name_any_mobility(const Structure& s, StructureData& linear) {
  try {
    condensed_stiffness(s, linear);
  } catch (const StructureSingular& error) {
    if (error.kind() == StructureSingular::Kind::mobility) {
      throw;
    }
  }
}

}  // namespace

NewtonSolver::NewtonSolver(const Structure& s, const Vector6d& wrench,
                           const NonlinearOptions& options, NonlinearData::Impl& work)
    : s_(s),
      options_(options),
      model_(make_large_motion_model(s)),
      length_(nonlinear_structure_size(s)),
      storage_(work.storage),
      lu_(work.lu),
      pairs_(work.pairs),
      linear_(work.linear) {
  lu_.begin_solution();
  budget_ = newton_iteration_budget(options_);
  load_.setZero(model_.size);
  if (model_.first[model_.output_body] < 0) {
    throw InvalidInput("structure output", "a node that can move", "a grounded one");
  }
  load_.segment<6>(model_.first[model_.output_body]) = wrench;
  load_norm_ = scaled_norm(load_.head(model_.twists), length_);
}

// Newton from `state` to equilibrium at `factor` (M45); false if it does not converge.
// `predicted` and `largest_correction`: the path control's reference and limit (M45): Newton
// stops as soon as an iterate has moved further than that from the prediction, with
// path_rejected_ set (no limit: nullptr).
bool NewtonSolver::equilibrate(LargeMotionState& state, double factor, LoadStep& step,
                               const LargeMotionState* predicted, double largest_correction) {
  VectorXd gradient;
  const int twists = model_.twists;
  for (int iteration = 1; iteration <= options_.max_iterations; ++iteration) {
    if (budget_exhausted()) {
      return false;
    }
    ++iterations_;
    try {
      assemble_large_motion(model_, state.bodies, state.multipliers, gradient, storage_);
    } catch (const InvalidInput& error) {
      // An iterate that turned an element too far (M42): a failed step, to be halved.
      last_failure_ = error.what();
      return false;
    }
    const VectorXd residual = gradient - factor * load_;
    lu_.factorize(storage_.matrix, storage_.layout);
    KluFactorization& lu = lu_.lu();
    if (!lu.succeeded()) {
      return false;
    }
    if (lu.sign_of_determinant() != rest_sign_) {
      // An iterate where the tangent has lost an eigenvalue: the step would cross a limit
      // point or jump to another branch (a snap-through), so it fails and is halved.
      crossed_ = true;
      return false;
    }
    const VectorXd increment = -lu.solve(residual);
    if (!increment.allFinite()) {
      return false;
    }
    apply_increment(model_, increment, state.bodies);
    state.multipliers += increment.tail(model_.size - twists);
    if (predicted != nullptr && distance(*predicted, state) > largest_correction) {
      path_rejected_ = true;
      return false;
    }
    // The residual before this correction and the correction itself are both small: Newton's
    // quadratic convergence makes the state after it better still.
    const double relative = scaled_norm(residual.head(twists), length_) / load_norm_;
    const double violation = residual.tail(model_.size - twists).norm();
    const double moved = scaled_norm(increment.head(twists), 1.0 / length_);
    step.iterations = iteration;
    step.residual = relative;
    // Or the correction is down to the rounding of the positions: the out-of-balance force
    // left is the rounding of the internal forces (eps EA, 1e-8 N for a steel bar of 2 cm^2),
    // which a small load's tolerance can be below.
    constexpr double kRoundingOfPositions = 1e-14;
    if ((relative <= options_.tolerance && violation <= options_.tolerance * length_ &&
         moved <= options_.tolerance * length_) ||
        moved <= kRoundingOfPositions * length_) {
      return true;
    }
  }
  return false;
}

// What the next steps need of an accepted equilibrium's tangent, from its factorisation before
// Newton's next iterates refactorise it: its response to the wrench (the Euler predictor's
// direction, M45) and its condensed compliance at the output (M46), in one solve.
void NewtonSolver::record_equilibrium() {
  const int out = model_.first[model_.output_body];
  MatrixXd rhs = MatrixXd::Zero(model_.size, 7);
  rhs.col(0) = load_;
  rhs.block<6, 6>(out, 1).setIdentity();
  const MatrixXd solved = lu_.lu().solve(rhs);
  load_response_ = solved.col(0);
  compliance_ = solved.block<6, 6>(out, 1);
}

// The distance between two states of the structure: positions and rotations (times the
// structure's size) of every body, root sum of squares.
double NewtonSolver::distance(const LargeMotionState& a, const LargeMotionState& b) const {
  double sum = 0.0;
  for (std::size_t k = 0; k < a.bodies.size(); ++k) {
    sum +=
        (a.bodies[k].position - b.bodies[k].position).squaredNorm() +
        length_ * length_ *
            rotation_vector(a.bodies[k].rotation * b.bodies[k].rotation.transpose()).squaredNorm();
  }
  return std::sqrt(sum);
}

// The Euler predictor (M45): from an equilibrium, the tangent's response to the extra load,
// dq = J^-1 (d lambda W) with J factorised at its last Newton iterate: the step's first Newton
// iteration without a new assembly and factorisation, and the reference of the path control.
void NewtonSolver::predict(LargeMotionState& state, double load_increment) {
  const VectorXd increment = load_increment * load_response_;
  if (increment.allFinite()) {
    apply_increment(model_, increment, state.bodies);
    state.multipliers += increment.tail(model_.size - model_.twists);
  }
}

// The condensed tangent compliance at the output, (J^-1)_oo: the inverse of
// K_oo - K_oi K_ii^-1 K_io with the joints' constraints kept (M46), of the last stable
// equilibrium.
Matrix6d NewtonSolver::output_compliance() const {
  if (!compliance_.allFinite()) {
    throw SingularConfiguration("the structure's tangent compliance at the output is not finite");
  }
  return compliance_;
}

// The unloaded structure, checked (a mechanism, an unstable rest) and its tangent recorded.
LargeMotionState NewtonSolver::rest_equilibrium() {
  LargeMotionState state;
  state.multipliers.setZero(model_.size - model_.twists);
  for (const Vector3d& p : model_.rest) {
    state.bodies.push_back({p, Matrix3d::Identity()});
  }
  VectorXd gradient;
  assemble_large_motion(model_, state.bodies, state.multipliers, gradient, storage_);
  lu_.factorize(storage_.matrix, storage_.layout);
  KluFactorization& lu = lu_.lu();
  // Without the linear test first (check_mobility off), a mobility still shows here: it
  // makes the unloaded tangent singular (K is positive semidefinite at rest, so a motion
  // without energy is in its null space), its factorisation fails or its smallest pivot is
  // rounding, and the linear model is asked to name it. The two scales differ (rows only
  // here, Ruiz's rows and columns there), so this is a guard, not the linear test: a sound
  // structure's ratio, of stiffnesses and constraint rows on one row scale, stays orders of
  // magnitude above 1e-12 (the default design's is 6.5e-10 to 2e-8).
  constexpr double kSuspectPivotRatio = 1e-12;
  if (!options_.check_mobility && (!lu.succeeded() || lu.pivot_ratio() < kSuspectPivotRatio)) {
    name_any_mobility(s_, linear_);
  }
  if (!lu.succeeded() || lu.sign_of_determinant() == 0.0) {
    throw SingularConfiguration(
        "the unloaded structure is singular: it is a mechanism, or its constraints are "
        "dependent");
  }
  // At rest K is positive definite on the constraints' null space; the saddle-point matrix
  // then has the sign (-1)^(number of constraints).
  rest_sign_ = (model_.size - model_.twists) % 2 == 0 ? 1.0 : -1.0;
  if (lu.sign_of_determinant() != rest_sign_) {
    throw SingularConfiguration(
        "the unloaded structure is not stable: its stiffness is not positive definite");
  }
  record_equilibrium();
  return state;
}

// One load step from the equilibrium `state` at `factor` to `target` (M45): the Euler
// prediction, then Newton, with the path control when `controlled` and the prediction moves
// the structure. The result is in `trial` (a copy of `state` on entry).
bool NewtonSolver::attempt(const LargeMotionState& state, LargeMotionState& trial, double factor,
                           double target, LoadStep& step, bool controlled) {
  predict(trial, target - factor);
  const LargeMotionState predicted = trial;
  crossed_ = false;
  path_rejected_ = false;
  last_failure_.clear();
  const double predicted_change = distance(state, predicted);
  const bool control = controlled && predicted_change > 0.0;
  return equilibrate(
      trial, target, step, control ? &predicted : nullptr,
      std::max(options_.largest_correction * predicted_change, options_.tolerance * length_));
}

std::string NewtonSolver::budget_message(double factor) const {
  std::ostringstream text;
  text << std::setprecision(6) << "the solution stopped at the load factor " << factor
       << " after its budget of " << budget_ << " Newton iterations, short of the full load";
  return text.str();
}

NonlinearSolution NewtonSolver::run() {
  NonlinearSolution solution;
  LargeMotionState state = rest_equilibrium();
  double factor = 0.0;
  const double full_step = 1.0 / options_.load_steps;
  const double smallest_step = std::ldexp(full_step, -options_.max_halvings);
  const double final_factor = options_.final_load_factor;
  double step_size = full_step;
  int halvings = 0;
  FailedAttempt failed;
  while (load_norm_ > 0.0 && factor < final_factor) {
    // The wrench itself is always a step's end; past it (final_load_factor > 1) the path goes
    // on to the final load with steps up to final_load_factor / load_steps. Snapped to the
    // step's end when within rounding of it (ten steps of 0.1 sum to 0.9999999999999999,
    // which would leave a step of 1e-16).
    const double end = factor < 1.0 ? 1.0 : final_factor;
    double target = std::min(end, factor + step_size);
    if (target > end - 1e-9 * full_step) {
      target = end;
    }
    // Path control (M45): Newton's correction of the Euler prediction is second order in the
    // step; when it grows past a quarter of the prediction, the path bends within the step (or
    // Newton is heading for another branch), so the step is halved, down to the smallest one.
    // Its limit has a floor at Newton's own tolerance on the motion, so that rounding (a
    // prediction that moves nothing) does not reject steps. Off at the smallest step.
    const bool controlled = step_size > smallest_step;
    LargeMotionState trial = state;
    LoadStep step;
    step.load_factor = target;
    // A halved step whose target is still clipped to the full load repeats the attempt that
    // has just failed, from the same state to the same load with the same control: it would
    // fail again in the same way, so its outcome is taken without solving it again (M45).
    const bool repeated =
        failed.valid && failed.target == target && failed.controlled == controlled;
    if (repeated) {
      crossed_ = failed.crossed;
      path_rejected_ = failed.path_rejected;
      last_failure_ = failed.reason;
    } else if (attempt(state, trial, factor, target, step, controlled)) {
      failed.valid = false;
      if (!stable_after_newton()) {
        solution.critical_load_factor = locate_limit(state, factor, target, solution);
        solution.status = NonlinearStatus::limit_point;
        solution.message =
            limit_message(*solution.critical_load_factor, factor, "buckling or a limit point");
        break;
      }
      step.output_deflection = output_deflection_of(trial);
      watch_equilibrium(state, factor, target, step.output_deflection, solution);
      state = std::move(trial);
      factor = target;
      solution.steps.push_back(step);
      halvings = 0;
      step_size = std::min(factor < 1.0 ? full_step : full_step * final_factor, 2.0 * step_size);
      continue;
    } else {
      failed = {true, target, controlled, crossed_, path_rejected_, last_failure_};
    }
    if (budget_exhausted()) {
      solution.status = NonlinearStatus::diverged;
      solution.message = budget_message(factor);
      break;
    }
    if (path_rejected_) {
      step_size *= 0.5;
      continue;
    }
    // Halvings count from the last success, but a step never gets smaller than the full
    // step over 2^max_halvings (successes alone double it back only one step at a time).
    if (++halvings > options_.max_halvings || step_size <= smallest_step) {
      give_up(solution, state, factor, step_size);
      break;
    }
    step_size *= 0.5;
  }
  if (solution.status == NonlinearStatus::converged) {
    solution.message = "converged in " + std::to_string(solution.steps.size()) + " load steps";
  }
  solution.tangent_compliance = output_compliance();
  // Invertible unless a joint holds the output: its pivots then fall to rounding, 1e-16 of the
  // largest. Translations are divided by the structure's size first, so that m/N and
  // 1/(N m) meet on one scale; the threshold 1e-12 leaves 1e4 of margin above rounding and
  // takes a stiffness ratio of 1e12 between two directions to reach.
  Matrix6d scale = Matrix6d::Identity();
  scale.topLeftCorner<3, 3>() /= length_;
  Eigen::FullPivLU<Matrix6d> inverse(scale * solution.tangent_compliance * scale);
  inverse.setThreshold(1e-12);
  if (inverse.isInvertible()) {
    solution.tangent_stiffness = Matrix6d(scale * inverse.inverse() * scale);
  }
  solution.load_factor = factor;
  solution.newton_iterations = iterations_;
  for (int n = 0; n < s_.node_count(); ++n) {
    const int b = s_.body_of(n);
    const NodeState& body = state.bodies[b];
    const Vector3d offset = s_.position(n) - model_.rest[b];
    solution.nodes.push_back({body.position + body.rotation * offset, body.rotation});
  }
  solution.output_deflection = output_deflection_of(state);
  return solution;
}

// The output node's (dp; phi) in `state`.
Vector6d NewtonSolver::output_deflection_of(const LargeMotionState& state) const {
  const int node = s_.output_nodes().front();
  const int b = s_.body_of(node);
  const NodeState& body = state.bodies[b];
  const Vector3d offset = s_.position(node) - model_.rest[b];
  Vector6d d;
  d << body.position + body.rotation * offset - s_.position(node), rotation_vector(body.rotation);
  return d;
}

}  // namespace nonlinear_detail

int newton_iteration_budget(const NonlinearOptions& options) {
  if (options.max_total_iterations > 0) {
    return options.max_total_iterations;
  }
  return 10 * options.load_steps + 400;
}

NonlinearSolution solve_nonlinear(const Structure& structure, const Vector6d& wrench,
                                  const NonlinearOptions& options) {
  NonlinearData work;
  return solve_nonlinear(structure, wrench, options, work);
}

NonlinearSolution solve_nonlinear(const Structure& structure, const Vector6d& wrench,
                                  const NonlinearOptions& options, NonlinearData& work) {
  if (structure.output_nodes().size() != 1) {
    throw InvalidInput("structure outputs", "exactly one output node",
                       std::to_string(structure.output_nodes().size()));
  }
  if (!wrench.allFinite()) {
    throw InvalidInput("wrench", "finite forces (N) and moments (N m)", "non-finite ones");
  }
  if (options.load_steps < 1 || options.load_steps > kMaxLoadSteps || options.max_iterations < 1 ||
      options.max_halvings < 0 || options.max_total_iterations < 0 ||
      !(options.tolerance >= 1e-15) || !(options.critical_tolerance >= 1e-12) ||
      !(options.largest_correction > 0.0) ||
      !(options.final_load_factor >= 1.0 && options.final_load_factor <= 1e6) ||
      !(options.watch_tolerance >= 1e-12 && options.watch_tolerance < 1.0)) {
    throw InvalidInput("nonlinear options",
                       "1 to " + std::to_string(kMaxLoadSteps) +
                           " load steps, at least one iteration, a budget not negative, "
                           "tolerances of at least 1e-15 "
                           "(Newton) and 1e-12 (limit load), a positive largest correction, a "
                           "final load factor in [1, 1e6], a watch tolerance in [1e-12, 1)",
                       "steps " + std::to_string(options.load_steps));
  }
  if (options.check_mobility) {
    nonlinear_detail::name_any_mobility(structure, work.impl().linear);
  }
  return nonlinear_detail::NewtonSolver(structure, wrench, options, work.impl()).run();
}

RelativeDifference relative_difference(const Vector3d& a, const Vector3d& b) {
  const double reference = b.norm();
  if (reference > 0.0) {
    return {(a - b).norm() / reference, std::abs(a.norm() - reference) / reference};
  }
  return a == b ? RelativeDifference{0.0, 0.0} : RelativeDifference{};
}

}  // namespace msa::engine
