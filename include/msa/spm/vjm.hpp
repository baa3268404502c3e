#pragma once
/// @file
/// An independent virtual joint method (VJM) model of the manipulator (docs/model.md, M24), for
/// cross-checking the MSA model: per leg, each flexible link is a 6-dof virtual spring at its
/// tip with the link's compliance, the actuator a 1-dof spring; the passive joints enter through
/// the standard bordered system (Pashkevich, Chablat, Wenger, Mech. Mach. Theory 44 (2009) 966):
///   S0 = J_theta K_theta^-1 J_theta^T,   [S0 J_q; J_q^T 0]^-1 = [K_i *; * *].

#include "msa/spm/stiffness.hpp"

namespace msa::spm {

/// The stiffness of one leg at O (base axes, SI) by the VJM, at orientation Q with actuated
/// angle theta (rad).
Matrix6d vjm_leg_stiffness(const Design& design, int leg, const Matrix3d& Q, double theta);

/// K_C by the VJM: the same checks and result layout as robot_stiffness() (solver name aside).
RobotStiffness robot_stiffness_vjm(const Design& design, const Matrix3d& Q, const WorkingMode& mode,
                                   double singularity_threshold = 0.0);

}  // namespace msa::spm
