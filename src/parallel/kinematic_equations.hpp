#pragma once
// The generic parallel robot's kinematic equations and their Jacobian (private to
// src/parallel; the equations are listed in msa/parallel/kinematics.hpp).

#include <vector>

#include "msa/parallel/kinematics.hpp"

namespace msa::parallel::detail {

/// Singular values below this fraction of the largest are zero (rank of a leg's Jacobian, the
/// least-squares steps): the equations are scaled to O(1), so 1e-10 sits far above rounding
/// (1e-16) and far below any genuine stiffness of the equations near a reachable pose.
inline constexpr double kRankTolerance = 1e-10;

/// A set of equations: the joints' rows (in `joints` order), then one row per platform
/// coordinate chosen or kept (when `platform_goal` is set), then one per actuator (when
/// `actuator_goal` is set: the joints' motions from the reference, not the reported values).
struct EquationSet {
  const std::vector<int>* joints = nullptr;  ///< indices into KinematicModel::joints
  int joint_rows = 0;
  int columns = 0;  ///< 6 per unknown body
  const FullPose* platform_goal = nullptr;
  const VectorXd* actuator_goal = nullptr;
};

/// The rows of the platform's equations for a specification: the chosen and kept coordinates.
int platform_rows(const PoseSpecification& pose);

/// Residuals (lengths / size, angles in rad) and Jacobian (columns (v / size, w) per unknown body
/// at column[body], -1 for a body held fixed). Sizes `residual` and `jacobian` itself; lists the
/// row blocks in `blocks` when given.
void evaluate(const Design& design, const KinematicModel& model,
              const std::vector<BodyMotion>& bodies, const std::vector<int>& column,
              const EquationSet& set, VectorXd& residual, MatrixXd& jacobian,
              std::vector<RowBlock>* blocks = nullptr);

/// J^T J from the row blocks (6x6 products of the two bodies each block touches).
void normal_matrix(const MatrixXd& jacobian, const std::vector<RowBlock>& blocks,
                   const std::vector<int>& column, MatrixXd& normal);

/// The joint's motion from the reference (revolute: the angle of b relative to a about the axis,
/// rad in (-pi, pi]; prismatic: b's slide along the axis relative to a, m).
double joint_motion(const KinematicJoint& joint, const std::vector<BodyMotion>& bodies);

/// The platform's six coordinates at an assembly (position as Design's pose coordinates:
/// reference value + P's displacement).
FullPose platform_pose(const Design& design, const KinematicModel& model,
                       const std::vector<BodyMotion>& bodies);

/// The platform's motion that puts it at a full pose.
BodyMotion platform_motion(const Design& design, const KinematicModel& model, const FullPose& pose);

}  // namespace msa::parallel::detail
