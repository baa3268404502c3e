#pragma once
/// @file
/// A robot's pose, whatever the robot: 1 to 6 coordinates (a 1-DOF robot's one; the spherical
/// robot's Z, Y, X Euler angles and the planar robot's x, y, phi; a Delta's x, y, z; a hexapod's
/// x, y, z, roll, pitch, yaw), and the one exception of a pose out of a robot's reach.

#include <stdexcept>
#include <vector>

#include "msa/types.hpp"

namespace msa::robot {

/// The most coordinates a pose has (a rigid body's six).
constexpr int kMaxPoseCoordinates = 6;

/// A pose's coordinates, in the order of its robot's PoseCoordinates (msa/robot/pose_grid.hpp):
/// as written (deg, m) or in SI, as each use says. At most six, stored inline (no heap
/// allocation: a pose is made per cell of a map, per row of a poses file).
using Pose = Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor, kMaxPoseCoordinates, 1>;

/// Poses of three coordinates (the spherical and the planar robots) as the 3-vectors their
/// libraries take.
inline std::vector<Vector3d> three_coordinates(const std::vector<Pose>& poses) {
  std::vector<Vector3d> out;
  out.reserve(poses.size());
  for (const Pose& pose : poses) {
    out.emplace_back(pose(0), pose(1), pose(2));
  }
  return out;
}

/// The pose is out of reach of at least one leg in the working mode (exit status 3 at the CLI,
/// Python's UnreachableError): every robot family throws this one type, with its own message.
class Unreachable : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace msa::robot
