// The spherical 3-RRR's row of the robot table (apps/robots.cpp).
#include "spherical_commands.hpp"

#include "commands.hpp"
#include "msa/spm/stiffness.hpp"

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

SphericalPose load_spherical_pose(const RobotRequest& request) {
  refuse_planar_pose(request);
  require_orientation(request.pose);
  SphericalPose pose;
  pose.design = load_design_file(request.common.design_path);
  pose.Q = parse_orientation(request.pose.orientation);
  pose.mode = parse_mode(request.pose.mode, pose.design.legs);
  pose.ik = spm::checked_inverse_kinematics(pose.design, pose.Q, pose.mode,
                                            request.pose.singularity_threshold, false);
  return pose;
}

}  // namespace msa::cli
