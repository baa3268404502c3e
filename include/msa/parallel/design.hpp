#pragma once
/// @file
/// The generic parallel robot (`robot: parallel`, docs/parallel-robot.md): a robot family defined
/// by its design file. The file describes the robot in one reference assembly: a base (grounded
/// nodes), a rigid platform (the output point P and the legs' attachment points, rigidly joined
/// to P) and N legs, each a serial chain of joints (revolute, prismatic, universal, spherical;
/// some actuated, elastic) and links (straight beams, arcs, rigid links, parallelograms), and
/// which of the platform's six pose coordinates the user gives, which the legs' geometry keeps at
/// their reference values and which the inverse kinematics finds.
///
/// Kinematics treats every flexible element as rigid: the kinematic bodies are the parts of the
/// reference structure joined by anything but a joint; the inverse kinematics (msa/parallel/
/// kinematics.hpp) moves each body rigidly so that every joint's constraints hold and the
/// platform reaches the pose; the robot at that pose is the reference structure with every node
/// and element carried by its body's motion, and its stiffness, deflections and large-
/// displacement solution are the engine's (engine/structure.hpp, engine/nonlinear.hpp).

#include <array>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "msa/engine/structure.hpp"
#include "msa/robot/pose_grid.hpp"
#include "msa/types.hpp"

namespace msa::parallel {

/// The six coordinates of a platform pose: the position of the platform point P (m) and the
/// orientation Q = Rz(yaw) Ry(pitch) Rx(roll) of the platform frame in the base frame (rad
/// inside, deg in files and on the command line); the spherical robot's Z, Y, X are yaw, pitch
/// and roll.
enum class Coordinate { x, y, z, roll, pitch, yaw };
inline constexpr int kCoordinateCount = 6;
/// "x", "y", "z", "roll", "pitch", "yaw".
std::string to_string(Coordinate coordinate);
/// roll, pitch and yaw.
bool is_angle(Coordinate coordinate);

/// What determines each coordinate at a pose.
enum class CoordinateRole {
  chosen,  ///< a pose coordinate: given by the user (--pose, grids, poses files)
  kept,    ///< held at its reference value by the legs' geometry (a Delta's orientation)
  free     ///< found by the inverse kinematics with the legs' joints (a 3-PRS's x, y and yaw)
};

struct PoseSpecification;
/// The chosen coordinates as poses files, grids and tables name them: in the file's order, m and
/// deg (batch, map, compare and the studies).
robot::PoseCoordinates pose_coordinates(const PoseSpecification& specification);

/// All six coordinates of a pose (SI; indexed by Coordinate).
using FullPose = Eigen::Matrix<double, kCoordinateCount, 1>;
/// A pose as the user gives it: the chosen coordinates, in PoseSpecification::chosen's order (SI).
using Pose = Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor, kCoordinateCount, 1>;

struct PoseSpecification {
  /// The pose coordinates in the order the user gives them (one to six, no repeat).
  std::vector<Coordinate> chosen;
  /// Indexed by Coordinate; chosen for those in `chosen`.
  std::array<CoordinateRole, kCoordinateCount> role{};
  /// The platform's pose in the reference assembly: P's position and the platform frame's
  /// orientation (SI).
  FullPose reference = FullPose::Zero();
};

/// An actuated joint: a revolute or prismatic joint of a leg whose value the inverse kinematics
/// reports (theta1..thetaN, in legs' order) and whose stiffness is the actuator's.
struct Actuator {
  std::string name;        ///< the joint's name
  int element = -1;        ///< its index among Design::reference's elements
  int leg = -1;            ///< its index in Design::legs
  bool prismatic = false;  ///< its value is a length (m), else an angle (rad)
  /// Its value in the reference assembly (SI): the reported value is this plus the joint's
  /// motion from the reference assembly.
  double reference_value = 0.0;
  /// Its range (SI; the file's `range: [min, max]`, a stroke or an angle range): a pose that
  /// needs a value outside it is unreachable. Unbounded by default.
  double lower = -std::numeric_limits<double>::infinity();
  double upper = std::numeric_limits<double>::infinity();
};

struct Leg {
  std::string name;
  /// Its elements among Design::reference's, from the base to the platform.
  std::vector<int> elements;
};

/// What the file said of an element, for messages and for writing the robot at a pose as a
/// mechanism file.
struct ElementInfo {
  std::string name;         ///< unique in the design
  std::string type;         ///< beam, arc, rigid, joint or parallelogram's parts as those
  std::string description;  ///< e.g. "revolute joint, elastic 2e4 N m/rad", "beam 0.5 m"
  /// A beam's or arc's (a parallelogram's rods too) density x area x length, kg; 0 for joints,
  /// rigid links and elements of a material without a density.
  double mass = 0.0;
};

struct Design {
  std::string name;
  std::string source;  ///< the file it was read from
  /// The whole robot in the reference assembly: the base nodes grounded, P the only output; node
  /// and element labels are the file's names (element labels "element 'NAME'"). A universal
  /// joint's first free twist turns with its first node's body, the second with its second's.
  engine::Structure reference;
  std::vector<ElementInfo> elements;  ///< one per element of `reference`, in its order
  std::vector<Leg> legs;
  std::vector<Actuator> actuators;  ///< in legs' order, then the chain's
  PoseSpecification pose;
  /// The wrench at P of deflection's default load (F; M), if the file gives one.
  std::optional<Vector6d> wrench;
};

}  // namespace msa::parallel
