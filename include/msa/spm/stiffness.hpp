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
#include "msa/engine/stiffness_matrix.hpp"
#include "msa/robot/pose.hpp"
#include "msa/spm/kinematics.hpp"

namespace msa::engine {
class StructureData;  // msa/engine/structure.hpp
}  // namespace msa::engine

namespace msa::spm {

/// The engine's solver by its name, dense or fast (the converse of engine::to_string(Solver));
/// nullopt for any other text (vjm, the VJM model, is robot_stiffness_vjm, not a solver).
std::optional<engine::Solver> parse_solver(const std::string& name);

/// The engine model of one leg (index from 0) at platform orientation Q with actuated angle theta
/// (rad, from inverse_kinematics). `link_segments` splits each curved link into that many equal
/// arcs, each with its exact compliance (eq. 1): the same leg stiffness (a series of exact arcs
/// is the exact arc), more nodes for the large-displacement model (M44), where each arc turns as
/// one co-rotational element. Throws InvalidInput unless 1 <= link_segments <= 1000.
engine::Model leg_model(const Design& design, int leg, const Matrix3d& Q, double theta,
                        int link_segments = 1);

/// The same leg without its platform link 6-e: its output node is the platform side of joint 5-6
/// at R2 v_i (where an elastic platform's spoke starts; robot_structure).
engine::Model leg_model_to_platform(const Design& design, int leg, const Matrix3d& Q, double theta,
                                    int link_segments = 1);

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

/// The pose is out of reach of at least one leg in the working mode (exit status 3 at the CLI):
/// the robot layer's one exception for it.
using Unreachable = robot::Unreachable;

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

/// The same with the caller's factorisation buffers: a design's structure has one topology at
/// every pose, so reusing `data` over a workspace analyses the sparse pattern once and then only
/// refactorises (M32); the result is the same to the last bit.
Matrix6d elastic_platform_stiffness(const Design& design, const Matrix3d& Q,
                                    const std::vector<double>& theta, engine::StructureData& data);

/// K_C from any per-leg model (a rigid platform): checked_inverse_kinematics(), then
/// `leg_stiffness(leg, theta)` for each leg (6x6 at O, base axes), with ranks and null spaces,
/// summed (eq. 10).
RobotStiffness robot_stiffness_from_legs(
    const Design& design, const Matrix3d& Q, const WorkingMode& mode, double singularity_threshold,
    const std::function<Matrix6d(int leg, double theta)>& leg_stiffness);

/// Platform deflection at O under wrench W (F; M) at O: dt = K_C^-1 W (m, rad) (the engine's
/// output_deflection). Throws SingularConfiguration if K_C is not positive definite.
inline Vector6d platform_deflection(const Matrix6d& K, const Vector6d& wrench) {
  return engine::output_deflection(K, wrench);
}

/// Velocity Jacobian of the actuated joints: theta_dot = J omega (1/1; docs/model.md, M19), row i
/// = n_i^T / (a_i . n_i) for leg i's actuation (actuation_normal): (w_i x v_i)^T / det[u_i, w_i,
/// v_i] for base actuation, (u_i x v_i)^T / (w_i . (u_i x v_i)) for middle actuation, whose rate
/// is the distal link's relative to the proximal one about w_i. `theta` are the base joints'
/// angles of inverse_kinematics() (they place w_i). Throws SingularConfiguration at a serial
/// singularity (|det| < 1e-12).
MatrixXd velocity_jacobian(const Design& design, const Matrix3d& Q,
                           const std::vector<double>& theta);

}  // namespace msa::spm
