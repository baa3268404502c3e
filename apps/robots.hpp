#pragma once
// The robot families of the command line: which robot a design file describes (its top-level
// `robot:`), and the table of each family's command handlers. The pose commands (stiffness,
// deflection, ik, fk, mechanism) parse their flags into one RobotRequest and hand it to
// run_robot_command, which picks the handler of the file's robot; a robot is one file of handlers
// (apps/<robot>_commands.cpp, a `<robot>_commands()` function) and one line in robot_families()
// (apps/robots.cpp).

#include <string>
#include <vector>

#include "cli_common.hpp"
#include "mechanism_commands.hpp"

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
  std::string point = "centre";
  std::string theta;      ///< fk's --theta
  std::string out = "-";  ///< mechanism's --out
};

/// A command's handler for one robot; returns the exit status.
using CommandHandler = int (*)(const RobotRequest&);

/// A robot family's handlers; nullptr: "COMMAND: not available for robot NAME yet" (exit 2).
struct RobotCommands {
  CommandHandler stiffness = nullptr;
  CommandHandler deflection = nullptr;
  CommandHandler ik = nullptr;
  CommandHandler fk = nullptr;
  CommandHandler mechanism = nullptr;
};

struct RobotFamily {
  std::string name;  ///< the design file's `robot:` value
  RobotCommands commands;
};

/// The handlers of each family, in apps/<robot>_commands.cpp.
RobotCommands spherical_commands();
RobotCommands planar_commands();

/// Every robot the command line knows, the default (spherical-3rrr) first.
const std::vector<RobotFamily>& robot_families();

/// The robot of the design file at `path`: its top-level `robot:` (kDefaultRobot when absent, or
/// when the file is unreadable or not YAML: the design reader then says what is wrong). Throws
/// io::DesignFileError "FILE:LINE:COLUMN: key 'robot': expected one of ..., got ..." (exit 2)
/// for a value no family has.
const RobotFamily& robot_family(const std::string& path);

/// The pose commands of the table.
enum class RobotCommand { stiffness, deflection, ik, fk, mechanism };
std::string to_string(RobotCommand command);

/// Runs `command` for the robot of request.common.design_path (UsageError naming the command
/// and the robot when the family has no handler for it).
int run_robot_command(RobotCommand command, const RobotRequest& request);

/// UsageError "COMMAND: not available for robot NAME yet" unless the design file at `path` is a
/// spherical-3rrr one: what the commands without a table entry (batch, compare, fea, draw, link,
/// map, the studies) call through load_design_file.
void require_spherical_design(const std::string& path);

/// --pose X,Y,PHI (m, m, deg), the planar robots' pose.
void add_planar_pose_option(CLI::App& command, std::string& pose);

/// UsageError when `value` is not empty: "FLAG does not apply to a ROBOT design; REASON".
void refuse_flag(const std::string& value, const std::string& flag, const std::string& robot,
                 const std::string& reason);

}  // namespace msa::cli
