#pragma once
/// @file
/// Kinematics of the generic parallel robot (docs/parallel-robot.md, "How the kinematics
/// works"): every flexible element is treated as rigid. The kinematic bodies are the parts of the
/// reference structure joined by anything but a joint; the ground body holds every grounded node
/// and the platform body the output point P. Each body b moves rigidly from the reference assembly
/// by g_b = (R_b, t_b): a reference point x goes to R_b x + t_b.
///
/// Inverse kinematics in maximal coordinates: the unknowns are the motions of the non-ground
/// bodies; each joint between its first node's body a and its second node's body b, at its
/// reference point c with its reference axes, gives the equations
///   weld        R_a = R_b (3), g_a c = g_b c (3)
///   revolute u  g_a c = g_b c (3), R_b u perpendicular to R_a n1 and R_a n2 (2; n1, n2 _|_ u)
///   prismatic u R_a = R_b (3), (g_b c - g_a c) perpendicular to R_a n1 and R_a n2 (2)
///   universal   g_a c = g_b c (3), (R_a u1).(R_b u2) = u1.u2 (1)
///   spherical   g_a c = g_b c (3)
/// with R_a = R_b written 1/2 sum_i (R_a e_i) x (R_b e_i) = 0 (its derivative is w_b - w_a
/// there), and the platform gives one equation per chosen or kept coordinate (P's position, the
/// ZYX Euler angles of Q = R_platform Q_ref). Gauss-Newton with the analytic Jacobian (left
/// perturbation: a body twist (v, w) at the origin moves a current point y by v + w x y) and
/// minimum-norm least-squares steps (idle motions such as an SPS leg's spin stay still,
/// consistent redundant loops such as a parallelogram converge), from the reference assembly
/// along the straight path in the pose coordinates (branch continuation, deterministic: never
/// from another pose's solution).

#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Cholesky>

#include "msa/elements/joint.hpp"
#include "msa/engine/structure.hpp"
#include "msa/parallel/design.hpp"
#include "msa/robot/pose.hpp"

namespace msa::parallel {

namespace detail {
/// Rows of the kinematic Jacobian that touch at most two bodies (a joint's, the platform's, an
/// actuator's): the block sparsity of the normal equations (src/parallel).
struct RowBlock {
  int row = 0;
  int rows = 0;
  int body_a = -1;
  int body_b = -1;
};
}  // namespace detail

/// The pose is out of reach of the robot in its working mode (the legs cannot be assembled
/// there, or reaching it from the reference assembly crosses a leg's serial singularity): the
/// robot layer's one Unreachable (exit status 3 at the command line), as every family's.
using Unreachable = robot::Unreachable;

/// A body's rigid motion from the reference assembly: x -> R x + t.
struct BodyMotion {
  Matrix3d rotation = Matrix3d::Identity();
  Vector3d translation = Vector3d::Zero();
  Vector3d apply(const Vector3d& x) const { return rotation * x + translation; }
};

/// A joint of the kinematic model (reference geometry).
struct KinematicJoint {
  int element = -1;  ///< its index among Design::reference's elements
  int body_a = -1;   ///< the body of its first node
  int body_b = -1;   ///< the body of its second node
  JointKind kind = JointKind::rigid;
  Vector3d point = Vector3d::Zero();  ///< c, m
  /// revolute/prismatic: the axis u; universal: u1 (turns with a), u2 (turns with b).
  Vector3d axis = Vector3d::Zero();
  Vector3d axis_2 = Vector3d::Zero();
  /// Two unit vectors perpendicular to `axis` (revolute, prismatic), n2 = u x n1.
  Vector3d normal_1 = Vector3d::Zero();
  Vector3d normal_2 = Vector3d::Zero();
  int rows = 0;  ///< its number of equations
};

/// The unknowns of one solve: the bodies moved, and per body of the model its first column
/// (6 per body: v / size, w), -1 for a body held.
struct KinematicUnknowns {
  std::vector<int> bodies;
  std::vector<int> column;
  int columns = 0;
};

/// The kinematic model of a design: built once (immutable), shared by threads.
struct KinematicModel {
  int body_count = 0;
  std::vector<int> body_of_node;  ///< per node of Design::reference
  int ground = -1;
  int platform = -1;
  int output_node = -1;
  Vector3d point = Vector3d::Zero();                      ///< P in the reference assembly
  Matrix3d reference_orientation = Matrix3d::Identity();  ///< Q_ref
  double size = 1.0;  ///< engine::structure_length(reference), m: the scale of lengths
  std::vector<KinematicJoint> joints;
  /// Per joint element of the reference, its index in `joints` (-1 for other elements).
  std::vector<int> joint_of_element;
  /// The connected groups of non-ground, non-platform bodies (joined by joints), each with the
  /// joints touching it and the design's leg it belongs to (for messages).
  struct Group {
    std::vector<int> bodies;
    std::vector<int> joints;
    int rows = 0;
    int leg = -1;
    KinematicUnknowns unknowns;  ///< its bodies, the base and the platform held
    /// The leg's sign reference (working mode): the rank and the leading left and right
    /// singular vectors U, V of its Jacobian J (platform held) at the reference assembly, where
    /// det(U^T J V) > 0. U (V) is left empty when it is square (rank = rows, columns): then
    /// det(U^T J V) = det U det(J V) and `reference_sign` holds the sign of det U (det V).
    int rank = 0;
    MatrixXd left;
    MatrixXd right;
    int reference_sign = 1;
  };
  std::vector<Group> groups;
  /// Per actuator (Design::actuators), its joint's index in `joints`.
  std::vector<int> actuator_joint;
  /// Every joint with equations and their rows; every body but the ground as unknowns.
  std::vector<int> all_joints;
  int all_rows = 0;
  KinematicUnknowns moving;
};

/// Builds the kinematic model; throws InvalidInput for a design it cannot handle (naming the
/// element).
KinematicModel kinematic_model(const Design& design);

/// The robot assembled at a pose.
struct Assembly {
  std::vector<BodyMotion> bodies;    ///< per kinematic body
  FullPose pose = FullPose::Zero();  ///< all six coordinates, free ones included (SI)
  VectorXd actuators;                ///< per Design::actuators: its value (m or rad)
  std::vector<int> leg_signs;        ///< per KinematicModel::groups: +1 (the reference branch)
};

/// A thread's work buffers for the kinematics (one per thread; not shared).
struct KinematicsWork {
  MatrixXd jacobian;
  VectorXd residual;
  VectorXd step;
  MatrixXd normal;
  Eigen::LLT<MatrixXd> solver;
  std::vector<detail::RowBlock> blocks;
  MatrixXd reduced;
  std::vector<BodyMotion> trial;
};

/// The full pose from the chosen coordinates (PoseSpecification::chosen's order): kept and free
/// coordinates at their reference values. InvalidInput unless `chosen` has one value per chosen
/// coordinate.
FullPose full_pose(const PoseSpecification& specification, const Pose& chosen);

/// Q = Rz(yaw) Ry(pitch) Rx(roll) and back (roll, pitch, yaw).
Matrix3d orientation(double roll, double pitch, double yaw);
Vector3d euler_angles(const Matrix3d& Q);

/// "(x, y, z) = (.. mm, .. mm, .. mm)": the chosen coordinates, mm and deg, for messages.
std::string describe_pose(const PoseSpecification& specification, const Pose& chosen);

/// Throws InvalidInput naming the key (e.g. "pose.coordinates") unless the design is coherent.
void validate(const Design& design);

/// The residuals of every equation with all non-ground bodies unknown (the platform's equations
/// for the coordinates chosen or kept, at `target`; then, when `actuators` is given, one per
/// actuator: its joint's motion from the reference minus the value), scaled: lengths by 1/size,
/// and their Jacobian with respect to the bodies' twists in KinematicModel body order without
/// the ground, (v/size, w) per body (for tests; the solvers assemble the same rows).
void loop_equations(const Design& design, const KinematicModel& model,
                    const std::vector<BodyMotion>& bodies, const FullPose& target,
                    VectorXd& residual, MatrixXd& jacobian, const VectorXd* actuators = nullptr);

/// The inverse kinematics (file comment); throws Unreachable naming the pose and why.
Assembly inverse_kinematics(const Design& design, const KinematicModel& model, const Pose& pose,
                            KinematicsWork& work);

/// The forward kinematics: the assembly whose actuators have the given values (per
/// Design::actuators, SI), by the same continuation from the reference assembly with the
/// actuators' equations in place of the platform's. Throws Unreachable.
Assembly forward_kinematics(const Design& design, const KinematicModel& model,
                            const VectorXd& actuators, KinematicsWork& work);

/// The robot at an assembly: the reference structure with every node carried by its body
/// (a prismatic joint's second node placed at its first node's point, rigidly offset), every
/// flexible element's compliance or stiffness rotated with its body, and every joint's free
/// twists turned with its bodies (spring unchanged).
engine::Structure structure_at(const Design& design, const KinematicModel& model,
                               const Assembly& assembly);

/// The 6x6 stiffness at P of structure_at (engine::output_stiffness; `data` reused per thread).
Matrix6d stiffness_at(const Design& design, const KinematicModel& model, const Assembly& assembly,
                      engine::StructureData& data);

}  // namespace msa::parallel
