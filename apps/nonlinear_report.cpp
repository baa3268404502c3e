#include "nonlinear_report.hpp"

#include <iomanip>
#include <sstream>

#include "cli_common.hpp"
#include "msa/constants.hpp"
#include "msa/io/quantity.hpp"

namespace msa::cli {

void add_nonlinear_options(CLI::App& command, NonlinearRequest& request, bool segments,
                           const std::string& what) {
  command.add_flag(request.flag, request.enabled, what);
  command
      .add_option("--steps", request.load_steps,
                  "with " + request.flag +
                      ": equal load steps from zero to the wrench (default 10, at most " +
                      std::to_string(engine::kMaxLoadSteps) + ")")
      ->check(CLI::Range(1, engine::kMaxLoadSteps));
  if (segments) {
    command
        .add_option("--link-segments", request.link_segments,
                    "with " + request.flag +
                        ": arcs per curved link, each one co-rotational element (default 4, at "
                        "most " +
                        std::to_string(kMaxLinkSegments) + ")")
        ->check(CLI::Range(1, kMaxLinkSegments));
  }
}

void check_nonlinear_options(const CLI::App& command, const NonlinearRequest& request,
                             bool segments_apply) {
  const auto given = [&](const char* flag) {
    const CLI::Option* option = command.get_option_no_throw(flag);
    return option != nullptr && option->count() > 0;
  };
  for (const char* flag : {"--steps", "--link-segments"}) {
    if (!request.enabled && given(flag)) {
      throw UsageError(std::string(flag) + " applies only with " + request.flag);
    }
  }
  if (!segments_apply && given("--link-segments")) {
    throw UsageError(
        "--link-segments does not apply to a mechanism file: its elements are as the file gives "
        "them");
  }
}

engine::NonlinearSolution solve_or_explain(const engine::Structure& structure,
                                           const Vector6d& wrench,
                                           const NonlinearRequest& request) {
  engine::NonlinearOptions options;
  options.load_steps = request.load_steps;
  engine::NonlinearSolution solution = engine::solve_nonlinear(structure, wrench, options);
  if (solution.status != engine::NonlinearStatus::converged) {
    throw PoseError("the structure does not carry the whole wrench: " + solution.message);
  }
  return solution;
}

namespace {

// |a - b| / |b| for the translation and the rotation, each.
std::string relative_text(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  if (!(b.norm() > 0.0)) {
    return "-";
  }
  std::ostringstream text;
  text << std::fixed << std::setprecision(1) << 100.0 * (a - b).norm() / b.norm() << " %";
  return text.str();
}

}  // namespace

void add_nonlinear_json(nlohmann::json& out, const engine::NonlinearSolution& solution,
                        const Vector6d& linear_deflection, const NonlinearRequest& request,
                        bool with_segments) {
  out["model"] = "nonlinear";
  out["linear_deflection"] = to_json(linear_deflection);
  out["load_steps"] = request.load_steps;
  if (with_segments) {
    out["link_segments"] = request.link_segments;
  }
  nlohmann::json steps = nlohmann::json::array();
  for (const engine::LoadStep& step : solution.steps) {
    steps.push_back({{"load_factor", step.load_factor},
                     {"iterations", step.iterations},
                     {"residual", step.residual}});
  }
  out["steps"] = steps;
  out["newton_iterations"] = solution.newton_iterations;
  if (solution.tangent_stiffness) {
    out["tangent_stiffness"] = to_json(*solution.tangent_stiffness);
  }
  out["tangent_compliance"] = to_json(solution.tangent_compliance);
}

void print_nonlinear_summary(std::ostream& out, const engine::NonlinearSolution& solution,
                             const Vector6d& linear_deflection) {
  const Vector6d& d = solution.output_deflection;
  out << "(large displacements: " << solution.message << "; the rotation is the rotation vector)\n"
      << "linear model: translation " << io::engineering(linear_deflection.head<3>().norm() * 1e3)
      << " mm, rotation " << io::engineering(linear_deflection.tail<3>().norm() / kDegree)
      << " deg; it differs by " << relative_text(linear_deflection.head<3>(), d.head<3>())
      << " in translation, " << relative_text(linear_deflection.tail<3>(), d.tail<3>())
      << " in rotation\n";
}

}  // namespace msa::cli
