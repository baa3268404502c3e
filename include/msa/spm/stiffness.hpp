#pragma once
/// @file
/// The elastostatic model of the spherical manipulator (docs/model.md, M21): one MSA chain
/// per leg on the engine, condensed at the centre O, summed (eq. 10).
///
/// Leg i (spm-convention.md): node 1 = 2 at R1 u_i (base), joint 1-2 about u_i, proximal link 2-3
/// from R1 u_i to R1 w_i, joint 3-4 about w_i at R1 w_i, distal link 4-5 to R2 v_i (the rigid
/// segment R1 w_i -> R2 w_i folded into it, exact since it is rigid), joint 5-6 about v_i, rigid
/// platform 6-e to O. The actuated joint (1-2 for base actuation, 3-4 for middle) is elastic with
/// the actuator stiffness; the others are passive. 7 nodes, 84 unknowns.

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "msa/engine/stiffness.hpp"
#include "msa/spm/kinematics.hpp"

namespace msa::spm {

/// The engine's solver by its name, dense or fast (the converse of engine::to_string(Solver));
/// nullopt for any other text (vjm, the VJM model, is robot_stiffness_vjm, not a solver).
std::optional<engine::Solver> parse_solver(const std::string& name);

/// The engine model of one leg (index from 0) at platform orientation Q with actuated angle theta
/// (rad, from inverse_kinematics).
engine::Model leg_model(const Design& design, int leg, const Matrix3d& Q, double theta);

/// The same leg without its platform link 6-e: its output node is the platform side of joint 5-6
/// at R2 v_i (where an elastic platform's spoke starts; robot_structure).
engine::Model leg_model_to_platform(const Design& design, int leg, const Matrix3d& Q, double theta);

struct LegStiffness {
  Matrix6d K;  ///< at O, base axes, (dp; dphi) x (F; M)
  int rank = 0;
  Matrix6Xd null_space;  ///< unit twists at O (columns) that K maps to zero: 6 - rank of them
};

struct RobotStiffness {
  std::vector<double> theta;  ///< actuated angles, rad
  WorkingMode mode;
  Matrix6d K;  ///< K_C = sum of the legs' K (rigid platform; else M34), at O in B, SI
  std::vector<LegStiffness> legs;
};

/// The pose is out of reach of at least one leg in the working mode (exit status 3 at the CLI).
class Unreachable : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Inverse kinematics that refuses what it cannot evaluate: throws Unreachable naming the legs
/// that cannot reach Q, and SingularConfiguration when a singularity measure
/// (singularity_measures()) is below `singularity_threshold` (serial always; parallel too when
/// `check_parallel`).
InverseKinematics checked_inverse_kinematics(const Design& design, const Matrix3d& Q,
                                             const WorkingMode& mode, double singularity_threshold,
                                             bool check_parallel);

/// K_C at orientation Q in working mode `mode`: checked_inverse_kinematics() (serial and parallel
/// singularities below `singularity_threshold` are refused), one chain per leg, eq. (10). With an
/// elastic platform (M34) K_C is elastic_platform_stiffness() instead (the legs' K, on a rigid
/// platform, are still reported). Throws Unreachable or SingularConfiguration.
RobotStiffness robot_stiffness(const Design& design, const Matrix3d& Q, const WorkingMode& mode,
                               engine::Solver solver, double singularity_threshold = 0.0);

/// K_C of a design with an elastic platform (M34): the whole robot_structure() (legs, spokes,
/// hub) condensed at O by the general structure model (M31), symmetrised. theta from
/// inverse_kinematics. Throws StructureSingular for an internal mobility.
Matrix6d elastic_platform_stiffness(const Design& design, const Matrix3d& Q,
                                    const std::vector<double>& theta);

/// K_C from any per-leg model (a rigid platform): checked_inverse_kinematics(), then
/// `leg_stiffness(leg, theta)` for each leg (6x6 at O, base axes), with ranks and null spaces,
/// summed (eq. 10).
RobotStiffness robot_stiffness_from_legs(
    const Design& design, const Matrix3d& Q, const WorkingMode& mode, double singularity_threshold,
    const std::function<Matrix6d(int leg, double theta)>& leg_stiffness);

/// Stiffness indices of K_C (docs/model.md, M22).
struct StiffnessIndices {
  Vector3d translational_eigenvalues;  ///< of the 3x3 block K_tt, ascending, N/m
  Matrix3d translational_directions;   ///< matching unit eigenvectors (columns), in B
  Vector3d rotational_eigenvalues;     ///< of the block K_rr, ascending, N m/rad
  Matrix3d rotational_directions;
  double worst_force_deflection = 0.0;   ///< max |dp| under a unit force at O (no moment), m/N
  double worst_moment_deflection = 0.0;  ///< max |dphi| under a unit moment (no force), rad/(N m)
};
/// Throws SingularConfiguration unless K is positive definite.
StiffnessIndices stiffness_indices(const Matrix6d& K);

/// Numerical rank of a stiffness matrix, judged on its unit-diagonal scaling
/// K_ij / sqrt(K_ii K_jj) with singular values below 1e-9 of the largest taken as zero.
int stiffness_rank(const Matrix6d& K);

/// Basis of the null space of K (unit columns), from the same scaled SVD mapped back to twists
/// (the null space, unlike eigenvectors, does not depend on the units).
Matrix6Xd stiffness_null_space(const Matrix6d& K);

/// Platform deflection at O under wrench W (F; M) at O: dt = K_C^-1 W (m, rad). Throws
/// SingularConfiguration if K_C is not positive definite.
Vector6d platform_deflection(const Matrix6d& K, const Vector6d& wrench);

/// Velocity Jacobian: theta_dot = J omega, row i = (w_i x v_i)^T / det[u_i, w_i, v_i] (1/1).
/// Throws SingularConfiguration at a serial singularity (|det| < 1e-12).
MatrixXd velocity_jacobian(const Design& design, const Matrix3d& Q,
                           const std::vector<double>& theta);

}  // namespace msa::spm
