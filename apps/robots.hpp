#pragma once
// The robot families of the command line: which robot a design file describes (its top-level
// `robot:`), and the table of each family's command handlers. The pose commands (stiffness,
// deflection, ik, fk, mechanism) parse their flags into one RobotRequest and hand it to
// run_robot_command, which picks the handler of the file's robot; a robot is one file of handlers
// (apps/<robot>_commands.cpp, a `<robot>_commands()` function) and one line in robot_families()
// (apps/robots.cpp).

#include <algorithm>
#include <array>
#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "cli_common.hpp"
#include "mechanism_commands.hpp"
#include "msa/robot/pose_grid.hpp"
#include "msa/robot/pose_result.hpp"
#include "nonlinear_report.hpp"

namespace msa::cli {

/// The robot of a design file without `robot:`.
constexpr const char* kDefaultRobot = "spherical-3rrr";

/// Every flag of the pose commands, as given (a command fills what it has; a handler refuses a
/// flag that does not apply to its robot, naming the one that does).
struct RobotRequest {
  CommonOptions common;     ///< DESIGN and --json
  PoseOptions pose;         ///< --orientation, --mode, --singularity-threshold
  std::string planar_pose;  ///< --pose X,Y,PHI (m, m, deg)
  std::string solver = "fast";
  std::string wrench;
  std::string wrench_frame = "base";  ///< --wrench-frame: the axes of --wrench
  std::string curve;                  ///< deflection --curve FILE (with --nonlinear)
  std::string point = "centre";
  std::string theta;      ///< fk's --theta
  std::string out = "-";  ///< mechanism's --out
  /// "base" or "middle" actuates that joint of every leg; empty: the design's.
  std::string actuation;
  NonlinearRequest nonlinear;  ///< deflection's --nonlinear, --steps, --link-segments
};

/// A command's handler for one robot; returns the exit status.
using CommandHandler = int (*)(const RobotRequest&);

/// A design's poses as the batch and map commands see them, whatever the robot: the coordinates
/// of a pose (1 to 6, columns.count) as a CSV names them (with their units) and the evaluation of
/// many poses given in those units into PoseResults (msa/robot/pose_result.hpp).
struct PoseSpace {
  std::string robot;                 ///< the design file's `robot:`
  std::string design_name;           ///< the design's `name:`
  int legs = 3;                      ///< actuated joints (theta1..thetaN)
  robot::PoseCoordinates columns{};  ///< the coordinates' names and units (CSV, --grid)
  const char* at_description = "";   ///< map's --at: "three angles Z,Y,X in degrees"
  /// The coordinates off a grid without --at, as written (columns.count of them; empty: zeros).
  robot::Pose at_default;
  /// Named grids for --grid (name, spec): the spherical robot's wrist presets.
  std::vector<std::pair<std::string, std::string>> grid_presets;
  std::string mode;                        ///< the working mode, as written (+++)
  std::vector<std::string> working_modes;  ///< every working mode of the design, as written
  std::string actuation;  ///< "base", "middle", or one per leg ("base,middle,base")
  /// Each actuated joint's unit as written (theta1..thetaN): "deg" (an angle) or "m" (a
  /// prismatic actuator's length); empty: every one "deg".
  std::vector<std::string> actuator_units;
  Vector3d tool_point = Vector3d::Zero();     ///< in the platform frame (m), zero when none
  const char* output_point = "the centre O";  ///< where K_C is given, for titles
  /// Evaluates `poses` (coordinates as in `columns`, in `units`) with `request` on `threads`
  /// threads (<= 0: all); `progress` as robot::evaluate_in_blocks.
  std::function<void(const std::vector<robot::Pose>& poses, const robot::BatchRequest& request,
                     int threads, std::vector<robot::PoseResult>& results,
                     const std::function<void(std::size_t)>& progress)>
      evaluate;
  /// The same design in working mode `mode` ("": the design's) with every leg actuated at
  /// `actuation` ("base", "middle"; "": the design's own), without reading the file again
  /// (compare --modes --actuations).
  std::function<PoseSpace(const std::string& mode, const std::string& actuation)> variant;
};

/// The unit of actuated joint `joint` (0-based) as PoseSpace::actuator_units gives it ("deg" when
/// empty), and its value `si` (rad or m) as written: deg wrapped to (-180, 180], or m.
const char* actuator_unit(const std::vector<std::string>& units, int joint);
double actuator_as_written(const std::vector<std::string>& units, int joint, double si);

/// A design's actuation as PoseSpace::actuation writes it: "base" or "middle" when every leg has
/// it, else one per leg ("base,middle,base"); to_string of the robot's Actuation, found by ADL.
template <class Actuations>
std::string actuation_text(const Actuations& actuation) {
  const bool uniform = std::all_of(actuation.begin(), actuation.end(),
                                   [&](auto a) { return a == actuation.front(); });
  std::string text;
  for (std::size_t leg = 0; leg < (uniform ? 1 : actuation.size()); ++leg) {
    text += (leg ? "," : "") + to_string(actuation[leg]);
  }
  return text;
}

/// A robot's PoseSpace for request.common.design_path, request.pose.mode and request.point
/// (centre or tool: sets request_point, in the platform frame, for the BatchRequest).
using PoseSpaceLoader = PoseSpace (*)(const RobotRequest& request, Vector3d& request_point);

/// A robot family's handlers; nullptr: "COMMAND: not available for robot NAME yet" (exit 2).
struct RobotCommands {
  CommandHandler stiffness = nullptr;
  CommandHandler deflection = nullptr;
  CommandHandler ik = nullptr;
  CommandHandler fk = nullptr;
  CommandHandler mechanism = nullptr;
  PoseSpaceLoader poses = nullptr;  ///< batch, map
};

struct RobotFamily {
  std::string name;  ///< the design file's `robot:` value
  RobotCommands commands;
};

/// The handlers of each family, in apps/<robot>_commands.cpp.
RobotCommands spherical_commands();
RobotCommands planar_commands();
RobotCommands parallel_commands();

/// Every robot the command line knows, the default (spherical-3rrr) first.
const std::vector<RobotFamily>& robot_families();

/// The robot of the command's design file (read once, CommonOptions::file): its top-level
/// `robot:` (kDefaultRobot when absent, or when the file is unreadable or not YAML: the design
/// reader then says what is wrong). Throws io::DesignFileError "FILE:LINE:COLUMN: key 'robot':
/// expected one of ..., got ..." (exit 2) for a value no family has.
const RobotFamily& robot_family(const CommonOptions& common);

/// The pose commands of the table.
enum class RobotCommand { stiffness, deflection, ik, fk, mechanism };
std::string to_string(RobotCommand command);

/// Runs `command` for the robot of request.common.design_path (UsageError naming the command
/// and the robot when the family has no handler for it).
int run_robot_command(RobotCommand command, const RobotRequest& request);

/// The PoseSpace of the robot of request.common.design_path (UsageError "COMMAND: not available
/// for robot NAME yet" when the family has none); `request_point` as PoseSpaceLoader.
PoseSpace load_pose_space(const RobotRequest& request, Vector3d& request_point);
/// load_pose_space of the design, --mode and --point of a command over many poses.
PoseSpace load_pose_space(const CommonOptions& common, const std::string& mode,
                          const std::string& point, Vector3d& request_point);

/// UsageError "COMMAND: not available for robot NAME yet" unless the command's design file is a
/// spherical-3rrr one: what the commands without a table entry (fea, draw, link) call through
/// load_design_file.
void require_spherical_design(const CommonOptions& common);

/// --pose X,Y,PHI (m, m, deg), the planar robots' pose.
void add_planar_pose_option(CLI::App& command, std::string& pose);

/// UsageError when `value` is not empty: "FLAG does not apply to a ROBOT design; REASON".
void refuse_flag(const std::string& value, const std::string& flag, const std::string& robot,
                 const std::string& reason);

}  // namespace msa::cli
