#pragma once
// Shared pieces of the subcommands: errors with exit statuses, parsing of flag values, and
// printing of tables and JSON. No mechanics here: the subcommands call the library.

#include <CLI/CLI.hpp>
#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>

#include "msa/io/mechanism_yaml.hpp"
#include "msa/robot/pose.hpp"
#include "msa/robot/pose_grid.hpp"
#include "msa/spm/design.hpp"
#include "msa/types.hpp"

namespace msa::cli {

/// What a subcommand runs once the command line is parsed; returns the exit status.
using Runner = std::function<int()>;

/// Bad command-line value (exit status 2); the message names the flag.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The pose is out of reach or singular (exit status 3).
class PoseError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A command's design file, read once (io::read_text_file, its size limit) at the first use:
/// the dispatch on its `kind:` (a mechanism file) and `robot:` (the family) and the family's
/// reader (io::parse_design, parse_planar_design, parse_parallel_design, parse_mechanism) all
/// take this text, so a FIFO (`<(...)`) works as a design file. An unreadable file is reported
/// by the reader that needs its text (the error as io::load_design gives it), so the flags are
/// checked first as before.
class DesignFile {
 public:
  /// The text of the file at `path`; io::DesignFileError when it could not be read.
  const std::string& text(const std::string& path) const;
  /// Whether the file at `path` could be read (false: text() throws).
  bool readable(const std::string& path) const;
  /// Its top-level `robot:` (absent when unreadable or not YAML) and whether it has a `kind:`.
  const io::DocumentScalar& robot(const std::string& path) const;
  bool is_mechanism(const std::string& path) const;
  /// Refuses a FIFO, for a command that hands the path to another reader (draw's Python).
  void refuse_streams() { streams_ = io::Streams::refused; }

 private:
  struct Read {
    std::string path, text, error;
    bool readable = false;
    io::DocumentScalar robot;
    bool mechanism = false;
  };
  const Read& read(const std::string& path) const;
  mutable std::unique_ptr<Read> read_;
  io::Streams streams_ = io::Streams::allowed;
};

/// Options every subcommand shares.
struct CommonOptions {
  std::string design_path;
  bool json = false;
  /// design_path's text, read once; copies of the options share it.
  std::shared_ptr<DesignFile> file = std::make_shared<DesignFile>();
  /// The text of design_path (io::DesignFileError when unreadable).
  const std::string& design_text() const { return file->text(design_path); }
};
/// Adds the positional DESIGN and --json to a subcommand.
void add_common_options(CLI::App& command, CommonOptions& options);

/// Parses "a,b,c" into exactly `count` finite numbers, each within +-`limit`; UsageError naming
/// `flag` otherwise.
std::vector<double> parse_number_list(const std::string& text, std::size_t count,
                                      const std::string& flag, const std::string& what,
                                      double limit = 1e300);

/// --at: the pose coordinates off a grid, as written: `text`'s coordinates.count numbers (each
/// within io::kMaxAngleDegrees; UsageError naming --at and `what` otherwise), or `defaults`
/// (zeros when it has no coordinates) when `text` is empty.
robot::Pose parse_fixed_coordinates(const std::string& text,
                                    const robot::PoseCoordinates& coordinates,
                                    const robot::Pose& defaults, const std::string& what);

/// The design file (a spherical-3rrr one: require_spherical_design), its warnings (suspicious
/// values) printed on stderr, one line each.
spm::Design load_design_file(const CommonOptions& common);

/// --wrench Fx,Fy,Fz,Mx,My,Mz (N, N m), each within +-kMaxWrench.
Vector6d parse_wrench(const std::string& text);
/// Wrench components beyond 1e9 N (N m) are refused: a hundred thousand tonnes-force, far past
/// any load a manipulator model is asked about, and small enough that no deflection overflows.
constexpr double kMaxWrench = 1e9;

/// A result that is about to be reported: throws std::logic_error (a defect, exit 70) if any
/// number in it is not finite, so that no non-finite number is ever printed as a result.
void require_finite(const nlohmann::json& document);

nlohmann::json to_json(const Matrix6d& M);
nlohmann::json to_json(const Vector3d& v);
nlohmann::json to_json(const Vector6d& v);
/// A pose's coordinates as an array (a named function: an Eigen expression converts to a Pose as
/// well as to a Vector3d).
nlohmann::json pose_json(const robot::Pose& pose);

/// Prints a 6x6 matrix with row and column labels, `unit_note` underneath.
void print_matrix(std::ostream& out, const Matrix6d& M, const std::vector<std::string>& row_labels,
                  const std::vector<std::string>& column_labels);

/// Writes JSON to stdout (indented, with a final newline).
void print_json(const nlohmann::json& document);
/// The deflection table's two lines: "translation (dp_x, dp_y, dp_z) = (...) mm, |dp| = ... mm"
/// and "rotation (dphi_x, dphi_y, dphi_z) = (...) deg, |dphi| = ... deg" (entries below 1e-12 of
/// the largest are rounding noise, printed 0).
void print_deflection(std::ostream& out, const Vector6d& deflection);

}  // namespace msa::cli

#include "msa/engine/stiffness.hpp"
#include "msa/spm/batch.hpp"
#include "msa/spm/kinematics.hpp"
#include "msa/spm/stiffness.hpp"

namespace msa::cli {

/// --orientation Z,Y,X (deg), --mode (+/- per leg), --singularity-threshold.
struct PoseOptions {
  std::string orientation;
  std::string mode;
  double singularity_threshold = 1e-6;
};
/// Adds the pose flags to a subcommand; `orientation_required` for all but fk.
/// `orientation_required` false: the command also takes mechanism files, which have no
/// orientation, and checks it itself (require_orientation).
void add_pose_options(CLI::App& command, PoseOptions& options, bool with_orientation,
                      bool orientation_required = true);
/// UsageError "--orientation is required" (CLI11's wording) when it was not given.
void require_orientation(const PoseOptions& options);
/// The pose flags of the commands at one pose of any robot: add_pose_options (orientation not
/// required) and --pose (add_planar_pose_option, apps/robots.hpp).
void add_robot_pose_options(CLI::App& command, PoseOptions& options, std::string& pose);
/// --mode: one + or - per leg; the one declaration of every command that takes it.
void add_mode_option(CLI::App& command, std::string& mode);
/// The load flags: --wrench Fx,Fy,Fz,Mx,My,Mz (N, N m) and --wrench-frame, one declaration for
/// every command that takes a load. `use` says what the wrench is and where it acts ("at the
/// point, for deflection"), `note` (optional) what else applies.
void add_load_options(CLI::App& command, std::string& wrench, std::string& frame,
                      const std::string& use, const std::string& note = "");
/// --singularity-threshold: a finite number in [0, 1] (NaN refused), `what` for --help.
void add_singularity_threshold_option(CLI::App& command, double& threshold,
                                      const std::string& what);
/// The check of every floating-point flag: a number in [low, high], NaN and the infinities
/// refused (CLI::Range lets NaN through, every comparison with it being false), so a bad value
/// is exit 2 naming the flag: "--quantile: expected a number in [0, 100], got 'nan'".
CLI::Validator finite_range(double low, double high);
/// --linear-tolerance: linear-valid-load's limit on linear-error (docs/model.md, M51), a fraction
/// in [1e-6, 1].
void add_linear_tolerance_option(CLI::App& command, double& tolerance);
/// --out PREFIX (PREFIX.csv, PREFIX.json, ...): UsageError naming `flag` when PREFIX itself is an
/// existing directory, FIFO, device or socket, or a name under /dev or /proc (/dev/stdout would
/// give /dev/stdout.csv, also when standard output is a regular file).
void check_output_prefix(const std::string& prefix, const std::string& flag);
/// Q from "Z,Y,X" in degrees (UsageError naming --orientation otherwise).
Matrix3d parse_orientation(const std::string& text);
/// The working mode from --mode "+-+" (one sign per leg; empty text gives the design's own,
/// its file's `mode`, else all '+').
spm::WorkingMode parse_mode(const std::string& text, const spm::Design& design);
/// --solver fast|dense (and vjm where `with_vjm`).
void add_solver_option(CLI::App& command, std::string& solver, bool with_vjm = false);

/// --point centre|tool (default centre): where loads act and deflections and indices refer to.
void add_point_option(CLI::App& command, std::string& point, const std::string& what);
/// --wrench-frame base|platform (default base): the axes --wrench is given in.
void add_wrench_frame_option(CLI::App& command, std::string& frame);
/// robot::WrenchFrame of --wrench-frame's text (checked by the option).
robot::WrenchFrame parse_wrench_frame(const std::string& frame);
/// The chosen point in the platform frame (m): O for centre, the design's tool.point for tool.
Vector3d point_in_platform(const spm::Design& design, const std::string& point);
/// The command line of this run, as typed (arguments shell-quoted where needed), for reports
/// (map's JSON `command_line`); set by run_command_line.
const std::string& invocation();
void set_invocation(int argc, char** argv);
/// "msa-stiffness ARG..." with each argument after argv[0] shell-quoted where needed.
std::string quoted_command_line(int argc, char** argv);
/// The invocation() the next set_invocation() records instead of its arguments: a command run by
/// another one on temporary files (optimize's map) records the command line it stands for.
void set_nested_invocation(const std::string& text);
/// While a command runs another one on a temporary file (optimize's map on best.yaml), the file
/// the reports name instead (`shown` for `read`; an empty `read` ends it).
void set_path_alias(const std::string& read, const std::string& shown);
/// `path`, or the name it stands for (set_path_alias).
const std::string& shown_path(const std::string& path);
/// The subcommand of this run (argv[1], "" when none), for messages; set by set_invocation.
const std::string& command_name();
/// Restores a saved invocation() (after a command ran another one, e.g. optimize's map).
void set_invocation_text(const std::string& text);

/// "name (unit), ..." of every index, for --help.
std::string index_help();
/// The stiffness indices of `K` (at whatever point it is), by their public index names.
nlohmann::json indices_json(const Matrix6d& K);
engine::Solver parse_solver(const std::string& text);
/// --index NAME[,NAME...]: the indices of robot::pose_indices() by name, in the order given;
/// UsageError naming --index for an unknown name or none (`echo_when_empty`: the message quotes
/// the empty text, as map's does).
std::vector<const robot::PoseIndex*> parse_index_list(const std::string& text,
                                                      bool echo_when_empty);
/// Asks `request` for what `indices` need, with the wrench of --wrench (`wrench` parsed whenever
/// given; UsageError when the index deflection has none) in the axes of --wrench-frame.
void request_indices(robot::BatchRequest& request,
                     const std::vector<const robot::PoseIndex*>& indices, const std::string& wrench,
                     const std::string& wrench_frame = "base");

/// K_C by the chosen solver: the MSA engine's dense or fast solver, or the VJM model.
spm::RobotStiffness stiffness_by(const std::string& solver, const spm::Design& design,
                                 const Matrix3d& Q, const spm::WorkingMode& mode,
                                 double singularity_threshold);

/// Angles in degrees wrapped to (-180, 180], as JSON.
nlohmann::json degrees_json(const std::vector<double>& radians);
/// Z, Y, X Euler angles of Q in degrees.
nlohmann::json orientation_json(const Matrix3d& Q);

/// A private temporary file (mkstemp in $TMPDIR or /tmp), removed when it goes out of scope or
/// on a signal (sys::register_temporary): a scratch file another program reads or writes.
/// EnvironmentFailure naming `what` when it cannot be created.
class ScratchFile {
 public:
  explicit ScratchFile(const std::string& what);
  ~ScratchFile();
  ScratchFile(const ScratchFile&) = delete;
  ScratchFile& operator=(const ScratchFile&) = delete;
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  int slot_ = -1;
};

/// Runs Debian's `/usr/bin/python3 -m module arguments...` (no shell) with this build's Python
/// package on PYTHONPATH. Throws EnvironmentFailure when Python or a module it imports (numpy,
/// matplotlib) is missing or an output cannot be written, std::runtime_error for any other
/// failure of the script, with the last line it printed.
void run_python_module(const std::string& module, const std::vector<std::string>& arguments);

/// The JSON keys every pose command shares: design, orientation_zyx_deg, theta_deg, mode.
nlohmann::json pose_json(const spm::Design& design, const Matrix3d& Q,
                         const std::vector<double>& theta, const spm::WorkingMode& mode);

}  // namespace msa::cli
