// The spherical 3-RRR's row of the robot table (apps/robots.cpp).
#include "spherical_commands.hpp"

namespace msa::cli {

RobotCommands spherical_commands() {
  RobotCommands commands;
  commands.stiffness = spherical_stiffness;
  commands.deflection = spherical_deflection;
  commands.ik = spherical_ik;
  commands.fk = spherical_fk;
  commands.mechanism = spherical_mechanism;
  return commands;
}

void refuse_planar_pose(const RobotRequest& request) {
  refuse_flag(request.planar_pose, "--pose", "spherical-3rrr",
              "give the platform orientation with --orientation Z,Y,X (deg)");
}

}  // namespace msa::cli
