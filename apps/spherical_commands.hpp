#pragma once
// The spherical 3-RRR's handlers of the pose commands, each in its command's file
// (apps/<command>_command.cpp), gathered by spherical_commands() (apps/spherical_commands.cpp).

#include "msa/spm/design.hpp"
#include "msa/spm/kinematics.hpp"
#include "robots.hpp"

namespace msa::cli {

int spherical_stiffness(const RobotRequest& request);
int spherical_deflection(const RobotRequest& request);
int spherical_ik(const RobotRequest& request);
int spherical_fk(const RobotRequest& request);
int spherical_mechanism(const RobotRequest& request);

/// UsageError for --pose (a planar robot's flag) given for a spherical design.
void refuse_planar_pose(const RobotRequest& request);

/// A spherical pose command's design, orientation, working mode and inverse kinematics.
struct SphericalPose {
  spm::Design design;
  Matrix3d Q = Matrix3d::Identity();
  spm::WorkingMode mode;
  spm::InverseKinematics ik;
};
/// Refuses --pose, requires --orientation, loads the design and solves the IK, refusing an
/// unreachable pose and a serial singularity below --singularity-threshold (IK is defined at a
/// parallel singularity): what ik and mechanism start from.
SphericalPose load_spherical_pose(const RobotRequest& request);

}  // namespace msa::cli
