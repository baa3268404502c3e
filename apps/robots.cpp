// The robot families and the dispatch of the pose commands (apps/robots.hpp).
#include "robots.hpp"

#include "msa/constants.hpp"
#include "msa/io/design_yaml.hpp"
#include "msa/io/input_file.hpp"
#include "msa/io/mechanism_yaml.hpp"
#include "msa/spm/kinematics.hpp"
#include "msa/sys/text.hpp"

namespace msa::cli {

const std::vector<RobotFamily>& robot_families() {
  // A new robot: its handlers in apps/<robot>_commands.cpp and one line here.
  static const std::vector<RobotFamily> families = {
      {kDefaultRobot, spherical_commands()},
      {"planar-3rrr", planar_commands()},
      {"parallel", parallel_commands()},
  };
  return families;
}

const RobotFamily& robot_family(const CommonOptions& common) {
  const std::vector<RobotFamily>& families = robot_families();
  // An unreadable file: the default's reader reports it.
  const io::DocumentScalar& robot = common.file->robot(common.design_path);
  if (!robot.present) {
    return families.front();
  }
  std::string names;
  for (const RobotFamily& family : families) {
    if (family.name == robot.value) {
      return family;
    }
    names += (names.empty() ? "" : ", ") + family.name;
  }
  throw io::DesignFileError(sys::escaped(common.design_path, 200) + ":" +
                            std::to_string(robot.line) + ":" + std::to_string(robot.column) +
                            ": key 'robot': expected one of " + names + ", got " +
                            sys::quoted(robot.value));
}

std::string to_string(RobotCommand command) {
  switch (command) {
    case RobotCommand::stiffness:
      return "stiffness";
    case RobotCommand::deflection:
      return "deflection";
    case RobotCommand::ik:
      return "ik";
    case RobotCommand::fk:
      return "fk";
    case RobotCommand::mechanism:
      return "mechanism";
  }
  return "?";
}

int run_robot_command(RobotCommand command, const RobotRequest& request) {
  const RobotFamily& family = robot_family(request.common);
  const RobotCommands& c = family.commands;
  CommandHandler handler = nullptr;
  switch (command) {
    case RobotCommand::stiffness:
      handler = c.stiffness;
      break;
    case RobotCommand::deflection:
      handler = c.deflection;
      break;
    case RobotCommand::ik:
      handler = c.ik;
      break;
    case RobotCommand::fk:
      handler = c.fk;
      break;
    case RobotCommand::mechanism:
      handler = c.mechanism;
      break;
  }
  if (handler == nullptr) {
    throw UsageError(to_string(command) + ": not available for robot " + family.name + " yet");
  }
  return handler(request);
}

PoseSpace load_pose_space(const RobotRequest& request, Vector3d& request_point) {
  const RobotFamily& family = robot_family(request.common);
  if (family.commands.poses == nullptr) {
    throw UsageError(command_name() + ": not available for robot " + family.name + " yet");
  }
  return family.commands.poses(request, request_point);
}

PoseSpace load_pose_space(const CommonOptions& common, const std::string& mode,
                          const std::string& point, Vector3d& request_point) {
  RobotRequest request;
  request.common = common;
  request.pose.mode = mode;
  request.point = point;
  return load_pose_space(request, request_point);
}

void require_spherical_design(const CommonOptions& common) {
  const RobotFamily& family = robot_family(common);
  if (family.name != kDefaultRobot) {
    throw UsageError(command_name() + ": not available for robot " + family.name + " yet");
  }
}

const char* actuator_unit(const std::vector<std::string>& units, int joint) {
  const auto k = static_cast<std::size_t>(joint);
  return k < units.size() && units[k] == "m" ? "m" : "deg";
}

double actuator_as_written(const std::vector<std::string>& units, int joint, double si) {
  // + 0.0: no "-0".
  return std::string(actuator_unit(units, joint)) == "m" ? si + 0.0
                                                         : spm::wrap_angle(si) / kDegree + 0.0;
}

void add_planar_pose_option(CLI::App& command, std::string& pose) {
  command.add_option("--pose", pose,
                     "platform pose: X,Y,PHI of a planar robot (the centre P in m, the rotation "
                     "about z in deg); a parallel robot's coordinates as its file lists them (m, "
                     "deg; default its reference assembly); not for a spherical design, which "
                     "takes --orientation");
}

void refuse_flag(const std::string& value, const std::string& flag, const std::string& robot,
                 const std::string& reason) {
  if (!value.empty()) {
    throw UsageError(flag + " does not apply to a " + robot + " design; " + reason);
  }
}

}  // namespace msa::cli
