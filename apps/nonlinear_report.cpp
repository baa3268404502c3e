#include "nonlinear_report.hpp"

#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <vector>

#include "cli_common.hpp"
#include "msa/constants.hpp"
#include "msa/errors.hpp"
#include "msa/io/quantity.hpp"
#include "msa/sys/output_files.hpp"
#include "msa/sys/text.hpp"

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

engine::NonlinearSolution solve_path(const engine::Structure& structure, const Vector6d& wrench,
                                     const NonlinearRequest& request) {
  engine::NonlinearOptions options;
  options.load_steps = request.load_steps;
  return engine::solve_nonlinear(structure, wrench, options);
}

namespace {

// The wrench's size at `factor` of it: N for the force, N m for the moment (both when both
// act), 4 significant digits.
std::string load_text(double factor, const Vector6d& wrench) {
  const double force = factor * wrench.head<3>().norm();
  const double moment = factor * wrench.tail<3>().norm();
  std::string text;
  if (force > 0.0) {
    text = io::engineering(force, 4) + " N";
  }
  if (moment > 0.0) {
    text += (text.empty() ? "" : " with ") + io::engineering(moment, 4) + " N m";
  }
  return text.empty() ? "0 N" : text;
}

}  // namespace

void throw_uncarried(const engine::NonlinearSolution& solution, const Vector6d& wrench,
                     const std::string& hint) {
  std::ostringstream text;
  text << std::setprecision(6) << "the structure does not carry the whole wrench: ";
  if (solution.status == engine::NonlinearStatus::limit_point && solution.critical_load_factor) {
    // Located by the path's bisection (M46), to critical_tolerance of the load.
    const double critical = *solution.critical_load_factor;
    text << "its tangent stiffness stops being positive definite (buckling or a limit point) at "
            "the load factor "
         << critical << ", a critical load of " << load_text(critical, wrench);
  } else {
    text << solution.message;
  }
  const Vector6d& d = solution.output_deflection;
  text << "; the last stable equilibrium, at the load factor " << solution.load_factor << " ("
       << load_text(solution.load_factor, wrench) << "), moves the point by "
       << io::engineering(d.head<3>().norm() * 1e3, 4) << " mm and turns the platform by "
       << io::engineering(d.tail<3>().norm() / kDegree, 4) << " deg";
  if (!hint.empty()) {
    text << "; " << hint;
  }
  throw PoseError(text.str());
}

engine::NonlinearSolution solve_or_explain(const engine::Structure& structure,
                                           const Vector6d& wrench, const NonlinearRequest& request,
                                           const std::string& hint) {
  engine::NonlinearSolution solution = solve_path(structure, wrench, request);
  if (solution.status != engine::NonlinearStatus::converged) {
    throw_uncarried(solution, wrench, hint);
  }
  return solution;
}

nlohmann::json difference_json(const Vector6d& model, const Vector6d& reference) {
  const auto json_of = [](const std::optional<double>& x) {
    return x ? nlohmann::json(*x) : nlohmann::json();
  };
  const RelativeDifference t = relative_difference(model.head<3>(), reference.head<3>());
  const RelativeDifference r = relative_difference(model.tail<3>(), reference.tail<3>());
  return {{"translation", json_of(t.direction_and_size)},
          {"rotation", json_of(r.direction_and_size)},
          {"translation_direction_and_size", json_of(t.direction_and_size)},
          {"rotation_direction_and_size", json_of(r.direction_and_size)},
          {"translation_size", json_of(t.size)},
          {"rotation_size", json_of(r.size)}};
}

std::string percent_text(const std::optional<double>& fraction, int digits) {
  if (!fraction) {
    return "-";
  }
  std::ostringstream text;
  text << std::fixed << std::setprecision(digits) << 100.0 * *fraction << " %";
  return text.str();
}

void add_nonlinear_json(nlohmann::json& out, const engine::NonlinearSolution& solution,
                        const Vector6d& linear_deflection, const NonlinearRequest& request,
                        bool with_segments) {
  out["model"] = "nonlinear";
  out["linear_deflection"] = to_json(linear_deflection);
  out["linear_difference"] = difference_json(linear_deflection, solution.output_deflection);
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

namespace {

bool ends_with(const std::string& text, const std::string& end) {
  return text.size() > end.size() && text.compare(text.size() - end.size(), end.size(), end) == 0;
}

bool is_picture(const std::string& path) {
  return ends_with(path, ".png") || ends_with(path, ".svg") || ends_with(path, ".pdf");
}

// The curve's rows: the unloaded state, every converged step, and the last stable equilibrium
// when a limit's bisection went past the last step (M46).
std::string curve_csv(const engine::NonlinearSolution& solution, const Vector6d& wrench,
                      const Vector6d& linear_deflection) {
  std::vector<engine::LoadStep> rows{engine::LoadStep{}};
  rows.insert(rows.end(), solution.steps.begin(), solution.steps.end());
  const bool limit = solution.status == engine::NonlinearStatus::limit_point;
  if (solution.status != engine::NonlinearStatus::converged &&
      solution.load_factor > rows.back().load_factor) {
    engine::LoadStep last;
    last.load_factor = solution.load_factor;
    last.output_deflection = solution.output_deflection;
    rows.push_back(last);
  }
  std::string text = "load_factor (-),force (N),moment (N m)";
  for (const char* model : {"", "linear_"}) {
    text += std::string(",") + model + "dp (m)";
    for (const char* axis : {"x", "y", "z"}) {
      text += std::string(",") + model + "dp_" + axis + " (m)";
    }
    text += std::string(",") + model + "dphi (rad)";
    for (const char* axis : {"x", "y", "z"}) {
      text += std::string(",") + model + "dphi_" + axis + " (rad)";
    }
  }
  text += ",limit_point (-)\n";
  for (std::size_t k = 0; k < rows.size(); ++k) {
    const double factor = rows[k].load_factor;
    text += format_value(factor) + "," + format_value(factor * wrench.head<3>().norm()) + "," +
            format_value(factor * wrench.tail<3>().norm());
    for (const Vector6d& d : {rows[k].output_deflection, Vector6d(factor * linear_deflection)}) {
      text += "," + format_value(d.head<3>().norm());
      // + 0.0: no "-0" (a zero of the linear model scaled by a negative component).
      for (int i = 0; i < 3; ++i) {
        text += "," + format_value(d(i) + 0.0);
      }
      text += "," + format_value(d.tail<3>().norm());
      for (int i = 3; i < 6; ++i) {
        text += "," + format_value(d(i) + 0.0);
      }
    }
    text += limit && k + 1 == rows.size() ? ",1\n" : ",0\n";
  }
  return text;
}

}  // namespace

void check_curve_path(const std::string& path) {
  if (!ends_with(path, ".csv") && !is_picture(path)) {
    throw UsageError(
        "--curve: expected FILE.csv (the path's numbers) or FILE.png, .svg, .pdf (its picture), "
        "got " +
        sys::quoted(path));
  }
}

void write_load_curve(const std::string& path, const engine::NonlinearSolution& solution,
                      const Vector6d& wrench, const Vector6d& linear_deflection,
                      const std::string& design, const std::string& title) {
  const std::string csv = curve_csv(solution, wrench, linear_deflection);
  sys::OutputFiles outputs;
  outputs.add_input(design, "DESIGN");
  if (!is_picture(path)) {
    outputs.open(path, "--curve") << csv;
    outputs.commit();
    return;
  }
  // The picture: the Python package reads the numbers from a private scratch file and draws
  // into the reserved temporary picture, renamed onto FILE when complete.
  const ScratchFile numbers("the curve's numbers");
  {
    std::ofstream file(numbers.path(), std::ios::binary);
    file << csv;
    file.close();
    if (!file) {
      throw EnvironmentFailure("cannot write the curve's numbers to " + numbers.path() + " (" +
                               std::strerror(errno) + ")");
    }
  }
  const std::string temporary = outputs.reserve(path, "--curve");
  run_python_module("msa_stiffness.load_curve", {numbers.path(), temporary, title});
  outputs.commit();
}

namespace {

// "direction and size 16.7 %, size 5.7 %" (relative_difference, one decimal).
std::string named_difference(const Vector3d& a, const Vector3d& b) {
  const RelativeDifference d = relative_difference(a, b);
  return "direction and size " + percent_text(d.direction_and_size, 1) + ", size " +
         percent_text(d.size, 1);
}

// Rotations below this (rad) are not resolved by the solution: it converges when no node moves
// by more than 1e-10 of the structure's size (NonlinearOptions::tolerance), so a rotation of
// 1e-9 rad is at its noise. A platform that does not turn (a pure force on a symmetric Delta or
// hexapod) shows rotations of 1e-17 rad, whose relative difference (100 %) means nothing.
constexpr double kUnresolvedRotation = 1e-9;

std::string rotation_difference(const Vector3d& linear, const Vector3d& large) {
  if (linear.norm() < kUnresolvedRotation && large.norm() < kUnresolvedRotation) {
    return "nothing (neither turns by 1e-9 rad)";
  }
  return named_difference(linear, large);
}

}  // namespace

void print_nonlinear_summary(std::ostream& out, const engine::NonlinearSolution& solution,
                             const Vector6d& linear_deflection) {
  const Vector6d& d = solution.output_deflection;
  out << "(large displacements: " << solution.message << "; the rotation is the rotation vector)\n"
      << "linear model: translation " << io::engineering(linear_deflection.head<3>().norm() * 1e3)
      << " mm, rotation " << io::engineering(linear_deflection.tail<3>().norm() / kDegree)
      << " deg; it differs in translation by "
      << named_difference(linear_deflection.head<3>(), d.head<3>()) << ", in rotation by "
      << rotation_difference(linear_deflection.tail<3>(), d.tail<3>()) << "\n";
}

}  // namespace msa::cli
