#include "cli_common.hpp"

#include "python_package.hpp"
#include "robots.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>

#include "msa/constants.hpp"
#include "msa/errors.hpp"
#include "msa/io/design_yaml.hpp"
#include "msa/io/input_file.hpp"
#include "msa/io/poses_csv.hpp"
#include "msa/io/quantity.hpp"
#include "msa/spm/vjm.hpp"
#include "msa/sys/cleanup.hpp"
#include "msa/sys/process.hpp"
#include "msa/sys/text.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <optional>
#include <sstream>
#include <utility>

namespace msa::cli {

void add_common_options(CLI::App& command, CommonOptions& options) {
  command.add_option("DESIGN", options.design_path, "design file (YAML, SI units, angles in deg)")
      ->required();
  command.add_flag("--json", options.json, "machine-readable JSON on stdout instead of a table");
}

std::vector<double> parse_number_list(const std::string& text, std::size_t count,
                                      const std::string& flag, const std::string& what,
                                      double limit) {
  std::vector<double> values;
  std::stringstream stream(text);
  std::string item;
  const auto fail = [&](const std::string& detail) {
    throw UsageError(flag + ": expected " + what + ", got " + sys::quoted(text) + detail);
  };
  while (std::getline(stream, item, ',')) {
    std::size_t used = 0;
    double value = 0.0;
    try {
      value = std::stod(item, &used);
    } catch (const std::exception&) {
      fail(" (" + sys::quoted(item) + " is not a number)");
    }
    while (used < item.size() && std::isspace(static_cast<unsigned char>(item[used]))) {
      ++used;
    }
    if (used != item.size()) {
      fail(" (" + sys::quoted(item) + " is not a number)");
    }
    if (!std::isfinite(value)) {
      fail(" (not finite)");
    }
    if (std::abs(value) > limit) {
      fail(" (" + sys::quoted(item) + " is beyond +-" + format_value(limit) + ")");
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

nlohmann::json to_json(const Vector6d& v) {
  return std::vector<double>(v.data(), v.data() + 6);
}

nlohmann::json to_json(const Vector3d& v) {
  return {v.x(), v.y(), v.z()};
}

nlohmann::json pose_json(const robot::Pose& pose) {
  return std::vector<double>(pose.data(), pose.data() + pose.size());
}

robot::Pose parse_fixed_coordinates(const std::string& text,
                                    const robot::PoseCoordinates& coordinates,
                                    const robot::Pose& defaults, const std::string& what) {
  if (text.empty()) {
    return defaults.size() == coordinates.count ? defaults
                                                : robot::Pose(robot::Pose::Zero(coordinates.count));
  }
  const std::vector<double> values = parse_number_list(
      text, static_cast<std::size_t>(coordinates.count), "--at", what, io::kMaxAngleDegrees);
  return Eigen::Map<const robot::Pose>(values.data(), coordinates.count);
}

void print_matrix(std::ostream& out, const Matrix6d& M, const std::vector<std::string>& row_labels,
                  const std::vector<std::string>& column_labels) {
  if (!M.allFinite()) {
    throw std::logic_error("a result is not finite");  // never printed (docs/reliability.md)
  }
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
  require_finite(document);
  // Numbers keep 17 significant digits, so the JSON round-trips the doubles exactly.
  // Text from input files was validated at the boundary; an invalid byte that slipped through is
  // replaced (U+FFFD), never an exception.
  std::cout << document.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) << '\n';
}

}  // namespace msa::cli

namespace msa::cli {

void add_pose_options(CLI::App& command, PoseOptions& options, bool with_orientation,
                      bool orientation_required) {
  if (with_orientation) {
    CLI::Option* orientation = command.add_option(
        "--orientation", options.orientation,
        "platform orientation Z,Y,X: intrinsic Z-Y-X Euler angles in deg, "
        "Q = Rz(Z) Ry(Y) Rx(X)" +
            std::string(orientation_required ? "" : " (robots; not for a mechanism file)"));
    if (orientation_required) {
      orientation->required();
    }
    add_mode_option(command, options.mode);
  }
  add_singularity_threshold_option(
      command, options.singularity_threshold,
      "refuse poses whose serial or parallel singularity measure (0..1) is below this");
}

void add_robot_pose_options(CLI::App& command, PoseOptions& options, std::string& pose) {
  add_pose_options(command, options, true, false);
  add_planar_pose_option(command, pose);
}

void add_mode_option(CLI::App& command, std::string& mode) {
  command.add_option("--mode", mode,
                     "working mode, one + or - per leg (default the design file's mode, else all "
                     "+; a parallel robot has only its reference assembly's)");
}

void add_load_options(CLI::App& command, std::string& wrench, std::string& frame,
                      const std::string& use, const std::string& note) {
  command.add_option("--wrench", wrench,
                     "Fx,Fy,Fz,Mx,My,Mz (N, N m) " + use + ", in the axes of --wrench-frame" +
                         (note.empty() ? "" : "; " + note));
  add_wrench_frame_option(command, frame);
}

void require_orientation(const PoseOptions& options) {
  if (options.orientation.empty()) {
    throw UsageError("--orientation is required");
  }
}

void add_singularity_threshold_option(CLI::App& command, double& threshold,
                                      const std::string& what) {
  command
      .add_option("--singularity-threshold", threshold,
                  what + " (default " + format_value(threshold) + ")")
      ->check(finite_range(0.0, 1.0));
}

void add_linear_tolerance_option(CLI::App& command, double& tolerance) {
  command
      .add_option("--linear-tolerance", tolerance,
                  "linear-valid-load's limit on linear-error, a fraction (default " +
                      format_value(tolerance) + ": 5 %)")
      ->check(finite_range(1e-6, 1.0));
}

CLI::Validator finite_range(double low, double high) {
  const std::string range = "[" + format_value(low) + ", " + format_value(high) + "]";
  return CLI::Validator(
      [low, high, range](const std::string& text) {
        double value = 0.0;
        std::size_t used = 0;
        try {
          value = std::stod(text, &used);
        } catch (const std::exception&) {
          used = 0;
        }
        // Written so that NaN fails: every comparison with it is false.
        if (used == 0 || used != text.size() || !(value >= low && value <= high)) {
          return "expected a number in " + range + ", got " + sys::quoted(text);
        }
        return std::string();
      },
      "in " + range);
}

void check_output_prefix(const std::string& prefix, const std::string& flag) {
  std::string kind = io::special_file_kind(prefix);
  // /dev/stdout is a regular file when standard output is redirected to one: the files would be
  // /dev/stdout.csv, ... The directory the files go to is what counts: /dev itself and /proc are
  // devices and streams, never a place for new files (a file system mounted below /dev, such as
  // the tmpfs /dev/shm, is one).
  std::error_code ignored;
  const std::filesystem::path written = std::filesystem::path(prefix).parent_path();
  const std::filesystem::path folder =
      std::filesystem::weakly_canonical(written.empty() ? "." : written, ignored);
  for (const std::filesystem::path& candidate : {written, folder}) {
    const std::string text = candidate.lexically_normal().string();
    const bool devices = text == "/dev" || text == "/dev/" || text == "/dev/fd" ||
                         text == "/dev/pts" || text == "/proc" || text.rfind("/proc/", 0) == 0;
    if (kind.empty() && devices) {
      kind = "a name in " + text + " (devices and streams)";
    }
  }
  if (!kind.empty()) {
    throw UsageError(flag +
                     ": expected a prefix of file names (PREFIX.csv, PREFIX.json, ...), "
                     "not " +
                     kind + ", got " + sys::quoted(prefix));
  }
}

Matrix3d parse_orientation(const std::string& text) {
  const std::vector<double> zyx = parse_number_list(
      text, 3, "--orientation", "three angles Z,Y,X in degrees", io::kMaxAngleDegrees);
  return spm::orientation_from_zyx(zyx[0] * kDegree, zyx[1] * kDegree, zyx[2] * kDegree);
}

spm::WorkingMode parse_mode(const std::string& text, const spm::Design& design) {
  try {
    return spm::working_mode_for(design, text);
  } catch (const InvalidInput& error) {
    throw UsageError("--mode: expected " + error.expected() + ", got " + error.got());
  }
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

void add_point_option(CLI::App& command, std::string& point, const std::string& what) {
  command
      .add_option("--point", point,
                  "centre (O, default) or tool (the design's tool.point, platform frame): " + what)
      ->check(CLI::IsMember({"centre", "center", "tool"}));
}

void add_wrench_frame_option(CLI::App& command, std::string& frame) {
  command
      .add_option("--wrench-frame", frame,
                  "the axes of --wrench: base (default, fixed) or platform (they turn with the "
                  "platform: a load in the hand's frame)")
      ->check(CLI::IsMember({"base", "platform"}));
}

robot::WrenchFrame parse_wrench_frame(const std::string& frame) {
  // The option's check admits only the two names.
  return robot::wrench_frame_named(frame).value_or(robot::WrenchFrame::base);
}

Vector3d point_in_platform(const spm::Design& design, const std::string& point) {
  return point == "tool" ? design.tool_point : Vector3d::Zero();
}

namespace {
std::string& invocation_text() {
  static std::string text;
  return text;
}
}  // namespace

const std::string& invocation() {
  return invocation_text();
}

namespace {
std::string& command_name_text() {
  static std::string text;
  return text;
}
}  // namespace

const std::string& command_name() {
  return command_name_text();
}

namespace {
std::string& nested_invocation_text() {
  static std::string text;
  return text;
}
}  // namespace

void set_nested_invocation(const std::string& text) {
  nested_invocation_text() = text;
}

namespace {
std::pair<std::string, std::string>& path_alias() {
  static std::pair<std::string, std::string> alias;
  return alias;
}
}  // namespace

void set_path_alias(const std::string& read, const std::string& shown) {
  path_alias() = {read, shown};
}

const std::string& shown_path(const std::string& path) {
  return !path.empty() && path == path_alias().first ? path_alias().second : path;
}

void set_invocation(int argc, char** argv) {
  command_name_text() = argc > 1 ? sys::escaped(argv[1], 100) : "";
  if (!nested_invocation_text().empty()) {
    invocation_text() = nested_invocation_text();
    nested_invocation_text().clear();
    return;
  }
  invocation_text() = quoted_command_line(argc, argv);
}

std::string quoted_command_line(int argc, char** argv) {
  std::string text = "msa-stiffness";
  for (int k = 1; k < argc; ++k) {
    const std::string argument = argv[k];
    const bool plain =
        !argument.empty() && argument.find_first_not_of(
                                 "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMN"
                                 "OPQRSTUVWXYZ0123456789_-+=.,:/@%") == std::string::npos;
    std::string quoted = "'";
    for (char c : argument) {
      quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
    }
    text += " " + (plain ? argument : quoted + "'");
  }
  return text;
}

void set_invocation_text(const std::string& text) {
  invocation_text() = text;
}

std::string index_help() {
  std::string help;
  for (const robot::PoseIndex& index : robot::pose_indices()) {
    help += (help.empty() ? "" : ", ") + std::string(index.name) + " (" + index.unit + ")";
  }
  return help;
}

nlohmann::json indices_json(const Matrix6d& K) {
  const engine::StiffnessIndices indices = engine::stiffness_indices(K);
  robot::PoseResult pose;
  pose.translational_eigenvalues = indices.translational_eigenvalues;
  pose.rotational_eigenvalues = indices.rotational_eigenvalues;
  pose.worst_force_deflection = indices.worst_force_deflection;
  pose.worst_moment_deflection = indices.worst_moment_deflection;
  nlohmann::json out;
  for (const robot::PoseIndex& index : robot::pose_indices()) {
    // The stiffness indices of K; the conditioning is of the kinematics, not of K.
    if (index.needs_indices && std::string(index.name) != "conditioning") {
      out[index.name] = index.value(pose);
    }
  }
  return out;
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
  // --solver is checked by CLI11 (add_solver_option); vjm is stiffness_by's.
  return spm::parse_solver(text).value_or(engine::Solver::dense);
}

std::vector<const robot::PoseIndex*> parse_index_list(const std::string& text,
                                                      bool echo_when_empty) {
  std::vector<const robot::PoseIndex*> indices;
  std::stringstream stream(text);
  std::string item;
  while (std::getline(stream, item, ',')) {
    const robot::PoseIndex* index = robot::find_pose_index(item);
    if (index == nullptr) {
      throw UsageError("--index: unknown index " + sys::quoted(item) + ", expected some of " +
                       robot::pose_index_names());
    }
    indices.push_back(index);
  }
  if (indices.empty()) {
    throw UsageError("--index: expected at least one index name" +
                     (echo_when_empty ? ", got " + sys::quoted(text) : std::string()));
  }
  return robot::with_companions(indices);
}

void request_indices(robot::BatchRequest& request,
                     const std::vector<const robot::PoseIndex*>& indices, const std::string& wrench,
                     const std::string& wrench_frame) {
  // A given --wrench is always checked, whether or not an index uses it.
  if (!wrench.empty()) {
    request.wrench = parse_wrench(wrench);
  }
  request.wrench_frame = parse_wrench_frame(wrench_frame);
  for (const robot::PoseIndex* index : indices) {
    robot::request_index(request, *index);
    if (request.deflection && wrench.empty()) {
      throw UsageError("--wrench: '" + std::string(index->name) +
                       "' needs --wrench Fx,Fy,Fz,Mx,My,Mz");
    }
    if (request.large_displacement && request.wrench.isZero()) {
      throw UsageError("--wrench: '" + std::string(index->name) +
                       "' needs a nonzero wrench (the load followed from zero)");
    }
  }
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

ScratchFile::ScratchFile(const std::string& what) {
  const char* tmpdir = std::getenv("TMPDIR");
  path_ =
      std::string(tmpdir != nullptr && *tmpdir ? tmpdir : "/tmp") + "/msa-stiffness-python-XXXXXX";
  const int fd = ::mkstemp(path_.data());
  if (fd < 0) {
    throw EnvironmentFailure("cannot create a temporary file for " + what + " (" +
                             std::strerror(errno) + ")");
  }
  ::close(fd);
  slot_ = sys::register_temporary(path_);
}

ScratchFile::~ScratchFile() {
  ::unlink(path_.c_str());
  sys::unregister_temporary(slot_);
}

void run_python_module(const std::string& module, const std::vector<std::string>& arguments) {
  // The log goes to a private temporary file, removed whatever happens: nothing is left behind.
  const ScratchFile log("Python's log");
  const std::string& log_template = log.path();
  sys::ProcessRequest request;
  // Debian's Python by default (the one with python3-matplotlib); MSA_STIFFNESS_PYTHON names
  // another interpreter (a virtual environment's).
  const char* python = std::getenv("MSA_STIFFNESS_PYTHON");
  request.arguments = {python != nullptr && *python ? python : "/usr/bin/python3", "-m", module};
  request.arguments.insert(request.arguments.end(), arguments.begin(), arguments.end());
  request.log_path = log_template;
  request.environment = {{"PYTHONPATH", python_package_dir()}, {"MPLBACKEND", "Agg"}};
  request.timeout_seconds = 600.0;
  const sys::ProcessResult result =
      sys::run_process(request, "install Debian's python3, python3-numpy and python3-matplotlib");
  if (result.succeeded()) {
    return;
  }
  const std::string last = sys::last_line_of(log_template);
  const std::string what =
      module + " failed" +
      (result.signal_number != 0 ? " (signal " + std::to_string(result.signal_number) + ")"
                                 : " (exit " + std::to_string(result.exit_status) + ")") +
      (last.empty() ? "" : ": " + last);
  // A missing module, a full disk, an unwritable file: the environment, not this program.
  if (result.signal_number != 0) {
    throw EnvironmentFailure(what);  // killed (out of memory, a limit): not this program
  }
  for (const char* environmental : {"ModuleNotFoundError", "ImportError", "OSError",
                                    "PermissionError", "No space left", "MemoryError"}) {
    if (last.find(environmental) != std::string::npos) {
      throw EnvironmentFailure(what);
    }
  }
  throw std::runtime_error(what);
}

const DesignFile::Read& DesignFile::read(const std::string& path) const {
  if (read_ && read_->path == path) {
    return *read_;
  }
  auto read = std::make_unique<Read>();
  read->path = path;
  try {
    read->text = io::read_text_file(path, "the design file", io::kMaxTextFileBytes, streams_);
    read->readable = true;
    read->robot = io::document_scalar(read->text, "robot");
    // Any `kind:` (design files have none): the mechanism reader then says what it expects.
    read->mechanism = !io::document_kind(read->text).empty();
  } catch (const io::InputFileError& error) {
    read->error = error.what();  // the reader that needs the text reports it
  }
  read_ = std::move(read);
  return *read_;
}

const std::string& DesignFile::text(const std::string& path) const {
  const Read& file = read(path);
  if (!file.readable) {
    throw io::DesignFileError(file.error);
  }
  return file.text;
}

bool DesignFile::readable(const std::string& path) const {
  return read(path).readable;
}

const io::DocumentScalar& DesignFile::robot(const std::string& path) const {
  return read(path).robot;
}

bool DesignFile::is_mechanism(const std::string& path) const {
  return read(path).mechanism;
}

spm::Design load_design_file(const CommonOptions& common) {
  require_spherical_design(common);
  std::vector<std::string> warnings;
  spm::Design design = io::parse_design(common.design_text(), common.design_path, &warnings);
  for (const std::string& warning : warnings) {
    std::cerr << warning << '\n';
  }
  return design;
}

Vector6d parse_wrench(const std::string& text) {
  const std::vector<double> w =
      parse_number_list(text, 6, "--wrench",
                        "six numbers Fx,Fy,Fz (N),Mx,My,Mz (N m), each within +-1e9", kMaxWrench);
  return Eigen::Map<const Vector6d>(w.data());
}

void require_finite(const nlohmann::json& document) {
  if (document.is_number_float() && !std::isfinite(document.get<double>())) {
    throw std::logic_error("a result is not finite");
  }
  if (document.is_structured()) {
    for (const nlohmann::json& item : document) {
      require_finite(item);
    }
  }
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

namespace {
// "(a, b, c)" in engineering form; entries below 1e-12 of the largest are rounding noise: 0.
std::string engineering_triple(const Vector3d& v) {
  const double scale = v.cwiseAbs().maxCoeff();
  return "(" + io::engineering(v.x(), 6, scale) + ", " + io::engineering(v.y(), 6, scale) + ", " +
         io::engineering(v.z(), 6, scale) + ")";
}
}  // namespace

void print_deflection(std::ostream& out, const Vector6d& deflection) {
  out << "translation (dp_x, dp_y, dp_z) = " << engineering_triple(deflection.head<3>() * 1e3)
      << " mm, |dp| = " << io::engineering(deflection.head<3>().norm() * 1e3) << " mm\n"
      << "rotation (dphi_x, dphi_y, dphi_z) = "
      << engineering_triple(deflection.tail<3>() / kDegree)
      << " deg, |dphi| = " << io::engineering(deflection.tail<3>().norm() / kDegree) << " deg\n";
}

}  // namespace msa::cli
