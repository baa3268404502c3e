#pragma once
// `--nonlinear`: the large-displacement solution (docs/model.md, section 8) of a structure under
// a wrench at its output, as the deflection commands report it (docs/commands.md, deflection).

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>
#include <optional>
#include <ostream>
#include <string>

#include "msa/engine/nonlinear.hpp"

namespace msa::cli {

/// The most arcs per curved link (`--link-segments`): with engine::kMaxLoadSteps and the solver's
/// budget (M45) they bound the command's time (docs/commands.md, deflection).
using engine::kMaxLinkSegments;

struct NonlinearRequest {
  bool enabled = false;              ///< --nonlinear (deflection), --loaded (stiffness)
  std::string flag = "--nonlinear";  ///< which of the two, for messages
  int load_steps = 10;               ///< --steps
  /// --link-segments: arcs per curved link (the spherical robot); 4 keep the loaded deflection
  /// within 2e-3 of its limit (tests/spm/robot_nonlinear_test.cpp).
  int link_segments = 4;
};

/// Adds request.flag (--nonlinear or --loaded, described by `what`), --steps and (when
/// `segments`) --link-segments to a command.
void add_nonlinear_options(CLI::App& command, NonlinearRequest& request, bool segments,
                           const std::string& what);

/// Refuses --steps or --link-segments given without --nonlinear, and --link-segments where
/// `segments_apply` is false (a mechanism file), so that neither is silently ignored
/// (UsageError).
void check_nonlinear_options(const CLI::App& command, const NonlinearRequest& request,
                             bool segments_apply);

/// What a robot's uncarried wrench points to: the path (--curve) and the index over poses.
constexpr const char* kUncarriedHint =
    "deflection --nonlinear --curve FILE.csv (or .png) gives the path up to there, and map "
    "--index critical-load the critical load over the poses";

/// Follows `wrench` from zero with request's steps; the solution as it ends, carried or not.
engine::NonlinearSolution solve_path(const engine::Structure& structure, const Vector6d& wrench,
                                     const NonlinearRequest& request);

/// The PoseError (exit status 3, nothing on stdout) of a solution that does not carry the whole
/// `wrench`: at a limit point the critical load (the load factor and the wrench's size there, N,
/// or N m for a pure moment), else the load factor reached; the last stable equilibrium's
/// displacement (mm) and rotation (deg) of the point; then `hint` (none when empty).
[[noreturn]] void throw_uncarried(const engine::NonlinearSolution& solution, const Vector6d& wrench,
                                  const std::string& hint);

/// solve_path; a limit point or a divergence is throw_uncarried's PoseError.
engine::NonlinearSolution solve_or_explain(const engine::Structure& structure,
                                           const Vector6d& wrench, const NonlinearRequest& request,
                                           const std::string& hint = kUncarriedHint);

/// The two named differences of a model's vector from a reference (msa/engine/nonlinear.hpp).
using engine::relative_difference;
using engine::RelativeDifference;

/// The differences of `model` from `reference` (6-vectors, translation then rotation) as JSON:
/// `translation` and `rotation` (direction and size, the keys fea has always written),
/// `translation_direction_and_size`, `rotation_direction_and_size` (the same values, named),
/// `translation_size` and `rotation_size`; null where the reference's part is zero.
nlohmann::json difference_json(const Vector6d& model, const Vector6d& reference);

/// "12.3 %" with `digits` decimals, "-" when empty.
std::string percent_text(const std::optional<double>& fraction, int digits);

/// JSON keys of the large-displacement part: `model` ("nonlinear"), `linear_deflection`,
/// `linear_difference` (difference_json of the linear deflection from the large-displacement one),
/// `load_steps`, `link_segments` (when given), `steps` (each load step's `load_factor`,
/// `iterations`, `residual`), `newton_iterations` (the solution's total), `tangent_stiffness` (6x6
/// at the point in the loaded state, absent when a joint holds the point rigidly) and
/// `tangent_compliance`.
void add_nonlinear_json(nlohmann::json& out, const engine::NonlinearSolution& solution,
                        const Vector6d& linear_deflection, const NonlinearRequest& request,
                        bool with_segments);

/// `--curve FILE`: the load-deflection path as CSV (FILE.csv) or a picture (FILE.png, .svg, .pdf).
/// UsageError naming --curve for any other name, before anything is solved.
void check_curve_path(const std::string& path);

/// The load steps of a solution drawn as a curve when --steps is not given: the path's converged
/// steps are the curve's points (the path control adds points where it bends, M45).
constexpr int kCurveLoadSteps = 40;

/// The load-deflection path of `solution` (its converged steps, from the unloaded state) under
/// `wrench` (N, N m, the axes the solution was given) with the linear model's deflection under
/// the whole wrench beside it (the linear model scales with the load), written to `path` as
/// check_curve_path says, with sys::OutputFiles' rules (complete or not at all, `design` refused
/// as the output). CSV columns, SI, the unit in each header: load_factor (-), force (N) and
/// moment (N m) (the wrench's sizes at that factor), dp (m) and dp_x..dp_z (m) of the point,
/// dphi (rad) and dphi_x..dphi_z (rad) (the platform's rotation vector), the same eight with
/// linear_ for the linear model, limit_point (-) (1 on the last stable equilibrium before a limit
/// point, else 0). The picture (msa_stiffness.load_curve) is titled `title`.
void write_load_curve(const std::string& path, const engine::NonlinearSolution& solution,
                      const Vector6d& wrench, const Vector6d& linear_deflection,
                      const std::string& design, const std::string& title);

/// The table's lines after the deflection: the linear model's answer and how far it is.
void print_nonlinear_summary(std::ostream& out, const engine::NonlinearSolution& solution,
                             const Vector6d& linear_deflection);

}  // namespace msa::cli
