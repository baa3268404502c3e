#pragma once
// `--nonlinear`: the large-displacement solution (docs/model.md, section 8) of a structure under
// a wrench at its output, as the deflection commands report it (docs/commands.md, deflection).

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>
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

/// Solves; a limit point or a divergence is a PoseError (exit status 3) naming the load factor.
engine::NonlinearSolution solve_or_explain(const engine::Structure& structure,
                                           const Vector6d& wrench, const NonlinearRequest& request);

/// JSON keys of the large-displacement part: `model` ("nonlinear"), `linear_deflection`,
/// `load_steps`, `link_segments` (when given), `steps` (each load step's `load_factor`,
/// `iterations`, `residual`), `newton_iterations` (the solution's total), `tangent_stiffness` (6x6
/// at the point in the loaded state, absent when a joint holds the point rigidly) and
/// `tangent_compliance`.
void add_nonlinear_json(nlohmann::json& out, const engine::NonlinearSolution& solution,
                        const Vector6d& linear_deflection, const NonlinearRequest& request,
                        bool with_segments);

/// The table's lines after the deflection: the linear model's answer and how far it is.
void print_nonlinear_summary(std::ostream& out, const engine::NonlinearSolution& solution,
                             const Vector6d& linear_deflection);

}  // namespace msa::cli
