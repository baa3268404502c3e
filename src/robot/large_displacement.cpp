// The large-displacement indices of a pose, whatever the robot (msa/robot/large_displacement.hpp;
// docs/model.md, M49-M51).
#include "msa/robot/large_displacement.hpp"

#include <algorithm>
#include <string>

#include "msa/engine/stiffness_matrix.hpp"
#include "msa/errors.hpp"
#include "msa/spatial.hpp"

namespace msa::robot {

engine::NonlinearOptions large_displacement_path(int load_steps) {
  engine::NonlinearOptions path;
  path.load_steps = load_steps;
  // A pose past a limit point is limit-point: where the limit lies is not needed, so it is not
  // located (the bisection would solve some twenty more equilibria), unless the load limits are
  // asked (load_path_options: to kLoadLimitTolerance of the wrench).
  path.critical_tolerance = 1.0;
  // The whole load as the largest step: as many halvings as make the smallest step 1/4096 of the
  // load, finer than deflection --nonlinear's default (ten steps over 2^8).
  path.max_halvings = 12;
  // Path control (M45) at half the prediction instead of a quarter: a map's load is the whole
  // load in one step, whose Newton correction is the linear model's error, 4 to 85 % for the
  // default design under 10 to 20 N at a 120 mm handle, so a quarter would split most steps; a
  // jump to another branch is a correction of the order of the prediction itself, still refused,
  // and every iterate keeps the determinant's sign (no single eigenvalue crosses zero; a pair
  // crossing together is only seen at the step's end, by the LDL^T of M46). On 15 x 15
  // grids of +-30 deg under 20 N along the platform axis and 10 N sideways, both reach the same
  // equilibria (1e-14) and the same verdicts (ok or singular), with 1.0 steps a pose instead of
  // 1.8 under the axial load (test:
  // RobotNonlinear.LargeDisplacementIndicesThroughTheBatch against the default path).
  path.largest_correction = 0.5;
  // The pose's linear stiffness is computed before (result.K, found regular): the linear model's
  // mobility test is not run again (M46; a singular unloaded tangent is still refused).
  path.check_mobility = false;
  return path;
}

namespace {

// M49: translations and rotations on one scale, a rotation counted as the displacement it makes
// at the links' radius.
Vector6d on_one_scale(Vector6d d, double size) {
  d.tail<3>() *= size;
  return d;
}

// The linear model's relative error at a load factor s of the wrench along the path (M49, M51):
// |s d_lin - d(s)| / |d(s)|, both on one scale (0 where the path has not moved).
double linear_error_at(double s, const Vector6d& linear, const Vector6d& loaded) {
  const double size = loaded.stableNorm();
  return size > 0.0 ? (s * linear - loaded).stableNorm() / size : 0.0;
}

// The path's options for `request`: the map's path (large_displacement_path), followed on to
// kLoadFactorCap times the wrench with its limit located to kLoadLimitTolerance of the wrench
// for the load limits (M50), and with linear-valid-load the linear error watched (M51).
engine::NonlinearOptions load_path_options(const BatchRequest& request,
                                           const Vector6d& scaled_linear, double size) {
  engine::NonlinearOptions path = large_displacement_path(request.load_steps);
  if (!request.load_limits) {
    return path;
  }
  path.final_load_factor = kLoadFactorCap;
  path.critical_tolerance = kLoadLimitTolerance;
  if (request.linear_valid_load) {
    const double tolerance = request.linear_tolerance;
    path.watch = [scaled_linear, size, tolerance](double s, const Vector6d& d) {
      return linear_error_at(s, scaled_linear, on_one_scale(d, size)) - tolerance;
    };
    path.watch_tolerance = kLoadLimitTolerance;
  }
  return path;
}

// The load limits of a path followed to the cap (M50, M51), in the wrench's magnitude.
void fill_load_limits(const engine::NonlinearSolution& solution, double magnitude,
                      PoseResult& result) {
  const bool limit = solution.status == engine::NonlinearStatus::limit_point &&
                     solution.critical_load_factor.has_value();
  // The limit's bisection midpoint, else where the path stopped: the cap, or a divergence.
  const double critical = limit ? *solution.critical_load_factor : solution.load_factor;
  result.critical_load = critical * magnitude;
  result.critical_load_bounded = limit ? 0.0 : 1.0;
  // Without a crossing the linear error stays within the tolerance as far as the path goes.
  result.linear_valid_load =
      std::min(solution.watch_crossing.value_or(critical), critical) * magnitude;
}

}  // namespace

void fill_large_displacement_indices(const engine::Structure& structure, const Matrix3d& Q,
                                     double size, const BatchRequest& request, PoseResult& result) {
  if (!(request.wrench.stableNorm() > 0.0)) {
    throw InvalidInput("wrench", "a nonzero wrench for the large-displacement indices", "zero");
  }
  if (request.linear_valid_load &&
      !(request.linear_tolerance > 0.0 && request.linear_tolerance <= 1.0)) {
    throw InvalidInput("linear tolerance", "a fraction in (0, 1]",
                       std::to_string(request.linear_tolerance));
  }
  const Vector6d wrench = wrench_in_base(request, Q);
  const Vector6d linear = on_one_scale(
      engine::output_deflection(transport_stiffness(result.K, Q * request.point), wrench), size);
  const engine::NonlinearOptions path = load_path_options(request, linear, size);
  // One work buffer per thread (fill_large_displacement_indices has no work argument): every
  // pose of a design has the same topology, so each thread analyses the pattern once (a new
  // topology is analysed anew) and the results are the same to the last bit.
  thread_local engine::NonlinearData work;
  engine::NonlinearSolution solution;
  try {
    solution = engine::solve_nonlinear(structure, wrench, path, work);
  } catch (const SingularConfiguration&) {
    // The unloaded structure is a mechanism: a singularity the linear K did not show.
    result.status = PoseStatus::singular;
    return;
  }
  if (request.load_limits) {
    fill_load_limits(solution, load_magnitude(request.wrench), result);
  }
  // The wrench itself is always a step's end of the path (NonlinearOptions::final_load_factor).
  const auto at_wrench =
      std::find_if(solution.steps.begin(), solution.steps.end(),
                   [](const engine::LoadStep& step) { return step.load_factor == 1.0; });
  if (at_wrench == solution.steps.end()) {
    // Not carried: a limit point before the whole wrench (M46), or a path Newton could not
    // follow (diverged: no limit seen, so neither a proven limit nor a singularity).
    result.status = solution.status == engine::NonlinearStatus::limit_point
                        ? PoseStatus::limit_point
                        : PoseStatus::diverged;
    return;
  }
  // stableNorm: a tiny wrench's deflection does not underflow to 0 in the squares.
  result.loaded_deflection = at_wrench->output_deflection.head<3>().stableNorm();
  result.linear_error =
      linear_error_at(1.0, linear, on_one_scale(at_wrench->output_deflection, size));
}

}  // namespace msa::robot
