#pragma once
// The spherical 3-RRR's handlers of the pose commands, each in its command's file
// (apps/<command>_command.cpp), gathered by spherical_commands() (apps/spherical_commands.cpp).

#include "robots.hpp"

namespace msa::cli {

int spherical_stiffness(const RobotRequest& request);
int spherical_deflection(const RobotRequest& request);
int spherical_ik(const RobotRequest& request);
int spherical_fk(const RobotRequest& request);
int spherical_mechanism(const RobotRequest& request);

/// UsageError for --pose (a planar robot's flag) given for a spherical design.
void refuse_planar_pose(const RobotRequest& request);

}  // namespace msa::cli
