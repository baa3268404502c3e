#pragma once
/// @file
/// The elastostatic model of the planar 3-RRR on the engine (docs/planar-3rrr.md, section 6): one
/// MSA chain per leg in 3-D (the robot's plane is z = 0, every joint axis along z), condensed at
/// the platform centre P, summed (eq. 10).
///
/// Leg i: node 0 at A_i fixed to the base; revolute about z at A_i (elastic with the actuator
/// stiffness if base-actuated, else passive); the flexible proximal link A_i -> B_i; revolute about
/// z at B_i (elastic if middle-actuated); the flexible distal link B_i -> C_i; passive revolute
/// about z at C_i; the rigid platform C_i -> P, the output node. 7 nodes.

#include <array>
#include <stdexcept>

#include "msa/engine/stiffness.hpp"
#include "msa/engine/stiffness_matrix.hpp"
#include "msa/planar/kinematics.hpp"

namespace msa::planar {

/// The 6x6 compliance of a straight link from `from` to `to` (base plane), clamped at `from`,
/// at `to`, global axes, translation first: straight_beam_tip_compliance in the beam's local axes
/// (x along the link, y in the plane, z out of it) rotated to global axes.
Matrix6d link_compliance(const StraightBeam& beam, const Vector3d& from, const Vector3d& to);

/// The engine model of one leg (index from 0) in configuration `leg_configuration` (from
/// inverse_kinematics) with the platform centre at `pose`.
engine::Model leg_model(const Design& design, int leg, const Pose& pose,
                        const LegConfiguration& leg_configuration);

struct LegStiffness {
  Matrix6d K = Matrix6d::Zero();  ///< at P, base axes, (dp; dphi) x (F; M), SI
  /// 6 - the number of passive joints (4 with zero passive stiffness); -1 when not computed
  /// (LegDetail::none).
  int rank = 0;
};

/// Whether robot_stiffness computes each leg's rank (a 6x6 SVD per leg): the stiffness command
/// reports them; a batch of poses needs only K_C.
enum class LegDetail { ranks, none };

struct RobotStiffness {
  InverseKinematics ik;
  Vector3d actuated = Vector3d::Zero();  ///< actuated angles, rad
  robot::SingularityMeasures measures;
  Matrix6d K = Matrix6d::Zero();  ///< K_C = sum of the legs' K at P, base axes, SI
  std::array<LegStiffness, kLegs> legs;
};

/// K_C at `pose` in working mode `mode`: inverse kinematics (Unreachable naming the legs that
/// cannot reach), the singularity measures (SingularConfiguration when either is below
/// `singularity_threshold`, or is 0), one chain per leg, their stiffnesses at P summed (eq. 10);
/// throws SingularConfiguration when K_C fails engine::is_singular_stiffness.
RobotStiffness robot_stiffness(const Design& design, const Pose& pose, const WorkingMode& mode,
                               engine::Solver solver, double singularity_threshold = 0.0,
                               LegDetail detail = LegDetail::ranks);

/// The in-plane block of a 6x6 stiffness: rows and columns (x, y, phi_z) = indices (0, 1, 5),
/// i.e. (dp_x, dp_y, dphi_z) x (F_x, F_y, M_z).
Matrix3d in_plane_block(const Matrix6d& K);
/// The out-of-plane (transverse) block: indices (2, 3, 4), (dp_z, dphi_x, dphi_y) x (F_z, M_x,
/// M_y).
Matrix3d out_of_plane_block(const Matrix6d& K);

/// The stiffness of the actuators alone, links and passive joints rigid: J^T diag(k) J with
/// J = velocity_jacobian (N/m, N/rad, N m/rad over (x, y, phi)): the limit of in_plane_block(K_C)
/// as E -> infinity (docs/planar-3rrr.md, section 6).
Matrix3d actuator_only_stiffness(const Design& design, const Pose& pose,
                                 const InverseKinematics& ik);

}  // namespace msa::planar
