#include "cli_common.hpp"

#include "msa/spm/vjm.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <sstream>

namespace msa::cli {

void add_common_options(CLI::App& command, CommonOptions& options) {
  command.add_option("DESIGN", options.design_path, "design file (YAML, SI units, angles in deg)")
      ->required();
  command.add_flag("--json", options.json, "machine-readable JSON on stdout instead of a table");
}

std::vector<double> parse_number_list(const std::string& text, std::size_t count,
                                      const std::string& flag, const std::string& what) {
  std::vector<double> values;
  std::stringstream stream(text);
  std::string item;
  const auto fail = [&](const std::string& detail) {
    throw UsageError(flag + ": expected " + what + ", got '" + text + "'" + detail);
  };
  while (std::getline(stream, item, ',')) {
    std::size_t used = 0;
    double value = 0.0;
    try {
      value = std::stod(item, &used);
    } catch (const std::exception&) {
      fail(" ('" + item + "' is not a number)");
    }
    while (used < item.size() && std::isspace(static_cast<unsigned char>(item[used]))) {
      ++used;
    }
    if (used != item.size()) {
      fail(" ('" + item + "' is not a number)");
    }
    if (!std::isfinite(value)) {
      fail(" (not finite)");
    }
    values.push_back(value);
  }
  if (!text.empty() && text.back() == ',') {
    fail(" (trailing comma)");
  }
  if (values.size() != count) {
    fail(" (" + std::to_string(values.size()) + " values)");
  }
  return values;
}

nlohmann::json to_json(const Matrix6d& M) {
  nlohmann::json rows = nlohmann::json::array();
  for (int r = 0; r < 6; ++r) {
    nlohmann::json row = nlohmann::json::array();
    for (int c = 0; c < 6; ++c) {
      row.push_back(M(r, c));
    }
    rows.push_back(row);
  }
  return rows;
}

nlohmann::json to_json(const Vector3d& v) {
  return {v.x(), v.y(), v.z()};
}

void print_matrix(std::ostream& out, const Matrix6d& M, const std::vector<std::string>& row_labels,
                  const std::vector<std::string>& column_labels) {
  out << std::setw(10) << "";
  for (const std::string& label : column_labels) {
    out << std::setw(13) << label;
  }
  out << '\n';
  // Entries below 1e-12 of the largest are rounding residue of exact zeros: shown as 0 (the JSON
  // output keeps every digit).
  const double negligible = 1e-12 * M.cwiseAbs().maxCoeff();
  for (int r = 0; r < 6; ++r) {
    out << std::setw(10) << row_labels[r];
    for (int c = 0; c < 6; ++c) {
      std::ostringstream cell;
      cell << std::setprecision(5) << std::scientific << M(r, c);
      out << std::setw(13) << (std::abs(M(r, c)) <= negligible ? std::string("0") : cell.str());
    }
    out << '\n';
  }
}

void print_json(const nlohmann::json& document) {
  // Numbers keep 17 significant digits, so the JSON round-trips the doubles exactly.
  std::cout << document.dump(2) << '\n';
}

}  // namespace msa::cli

namespace msa::cli {

namespace {
constexpr double kDegree = 3.14159265358979323846 / 180.0;
}

void add_pose_options(CLI::App& command, PoseOptions& options, bool with_orientation) {
  if (with_orientation) {
    command
        .add_option("--orientation", options.orientation,
                    "platform orientation Z,Y,X: intrinsic Z-Y-X Euler angles in deg, "
                    "Q = Rz(Z) Ry(Y) Rx(X)")
        ->required();
    command.add_option("--mode", options.mode, "working mode, one + or - per leg (default all +)");
  }
  command
      .add_option("--singularity-threshold", options.singularity_threshold,
                  "refuse poses whose serial or parallel singularity measure (0..1) is below "
                  "this (default 1e-6)")
      ->check(CLI::Range(0.0, 1.0));
}

Matrix3d parse_orientation(const std::string& text) {
  const std::vector<double> zyx =
      parse_number_list(text, 3, "--orientation", "three angles Z,Y,X in degrees");
  return spm::orientation_from_zyx(zyx[0] * kDegree, zyx[1] * kDegree, zyx[2] * kDegree);
}

spm::WorkingMode parse_mode(const std::string& text, int legs) {
  if (text.empty()) {
    return spm::WorkingMode(legs, +1);
  }
  spm::WorkingMode mode;
  for (char c : text) {
    if (c != '+' && c != '-') {
      mode.clear();
      break;
    }
    mode.push_back(c == '+' ? +1 : -1);
  }
  if (static_cast<int>(mode.size()) != legs) {
    throw UsageError("--mode: expected one + or - per leg (" + std::to_string(legs) +
                     " characters, e.g. " + std::string(legs, '+') + "), got '" + text + "'");
  }
  return mode;
}

void add_solver_option(CLI::App& command, std::string& solver, bool with_vjm) {
  command
      .add_option("--solver", solver,
                  std::string("dense: the paper's full 84-unknown system per leg; fast: the "
                              "structured solver (agrees to 1e-10)") +
                      (with_vjm ? "; vjm: the independent virtual joint method model" : "") +
                      "; default " + solver)
      ->check(with_vjm ? CLI::IsMember({"dense", "fast", "vjm"})
                       : CLI::IsMember({"dense", "fast"}));
}

spm::RobotStiffness stiffness_by(const std::string& solver, const spm::Design& design,
                                 const Matrix3d& Q, const spm::WorkingMode& mode,
                                 double singularity_threshold) {
  if (solver == "vjm") {
    return spm::robot_stiffness_vjm(design, Q, mode, singularity_threshold);
  }
  return spm::robot_stiffness(design, Q, mode, parse_solver(solver), singularity_threshold);
}

engine::Solver parse_solver(const std::string& text) {
  return text == "fast" ? engine::Solver::fast : engine::Solver::dense;
}

nlohmann::json degrees_json(const std::vector<double>& radians) {
  nlohmann::json out = nlohmann::json::array();
  for (double angle : radians) {
    out.push_back(spm::wrap_angle(angle) / kDegree + 0.0);  // + 0.0: no "-0"
  }
  return out;
}

nlohmann::json orientation_json(const Matrix3d& Q) {
  const Vector3d zyx = spm::zyx_from_orientation(Q);
  return degrees_json({zyx(0), zyx(1), zyx(2)});
}

const std::vector<IndexField>& index_fields() {
  using R = spm::PoseResult;
  static const std::vector<IndexField> fields{
      {"min-trans-stiffness", "N/m", true,
       [](const R& r) { return r.translational_eigenvalues(0); }},
      {"max-trans-stiffness", "N/m", true,
       [](const R& r) { return r.translational_eigenvalues(2); }},
      {"min-rot-stiffness", "N m/rad", true,
       [](const R& r) { return r.rotational_eigenvalues(0); }},
      {"max-rot-stiffness", "N m/rad", true,
       [](const R& r) { return r.rotational_eigenvalues(2); }},
      {"deflection", "m", false, [](const R& r) { return r.deflection_magnitude; }},
      {"worst-force-deflection", "m/N", true, [](const R& r) { return r.worst_force_deflection; }},
      {"worst-moment-deflection", "rad/(N m)", true,
       [](const R& r) { return r.worst_moment_deflection; }},
      {"serial-singularity", "-", false, [](const R& r) { return r.singularity.serial; }},
      {"parallel-singularity", "-", false, [](const R& r) { return r.singularity.parallel; }},
  };
  return fields;
}

const IndexField* find_index_field(const std::string& name) {
  for (const IndexField& field : index_fields()) {
    if (name == field.name) {
      return &field;
    }
  }
  return nullptr;
}

std::string index_field_names() {
  std::string names;
  for (const IndexField& field : index_fields()) {
    names += (names.empty() ? "" : ", ") + std::string(field.name);
  }
  return names;
}

std::string shell_quoted(const std::string& text) {
  std::string result = "'";
  for (char c : text) {
    result += c == '\'' ? std::string("'\\''") : std::string(1, c);
  }
  return result + "'";
}

bool run_python_module(const std::string& module, const std::string& arguments,
                       const std::string& log) {
  const std::string command = "PYTHONPATH=" + shell_quoted(MSA_PYTHON_DIR) +
                              " /usr/bin/python3 -m " + module + " " + arguments + " > " +
                              shell_quoted(log) + " 2>&1";
  if (std::system(command.c_str()) != 0) {
    return false;
  }
  std::error_code ignored;
  std::filesystem::remove(log, ignored);
  return true;
}

nlohmann::json pose_json(const spm::Design& design, const Matrix3d& Q,
                         const std::vector<double>& theta, const spm::WorkingMode& mode) {
  nlohmann::json out;
  out["design"] = design.name;
  out["orientation_zyx_deg"] = orientation_json(Q);
  out["theta_deg"] = degrees_json(theta);
  out["mode"] = spm::to_string(mode);
  return out;
}

}  // namespace msa::cli
