#pragma once
/// @file
/// The spherical robot as one general structure (engine/structure.hpp; docs/model.md, M33): the
/// legs' chains (leg_model) with their output nodes at O joined into one platform body, the
/// output at O. Its condensed stiffness is K_C of eq. (10) without summing legs: the check of the
/// chain solvers and the base of models the chains cannot hold (an elastic platform, mechanism
/// files).

#include <vector>

#include "msa/engine/nonlinear.hpp"
#include "msa/engine/structure.hpp"
#include "msa/robot/pose_result.hpp"
#include "msa/spm/kinematics.hpp"

namespace msa::spm {

/// The robot at orientation Q with actuated angles theta (rad, from inverse_kinematics), nodes
/// labelled "leg N node K" as in leg_model, the output at O (base axes, SI). With an elastic
/// platform (design key `platform`, M34) each leg ends at its joint 5-6 (leg_model_to_platform)
/// and a spoke (platform_spoke) joins it to the hub, rigidly joined to O (nodes "platform O",
/// "platform hub"; elements "platform spoke N").
struct RobotStructureOptions {
  /// As in leg_model: the same stiffness, each curved link in that many arcs (for the
  /// large-displacement model, M44).
  int link_segments = 1;
  /// The output: O (the default) or a point fixed to the platform (platform frame, m, e.g. the
  /// tool point), node "output point", joined rigidly to the platform. A wrench there then moves
  /// with that point under large displacements.
  Vector3d output_point = Vector3d::Zero();
};
engine::Structure robot_structure(const Design& design, const Matrix3d& Q,
                                  const std::vector<double>& theta,
                                  const RobotStructureOptions& options = {});

/// The load path of the large-displacement indices (M45, M49): steps of at most the wrench over
/// load_steps, 12 halvings, the path control at half the prediction, limit points not located.
engine::NonlinearOptions large_displacement_path(int load_steps);

/// The indices of large displacements (M49) for a pose whose result.K (K_C at O) and
/// result.theta are filled: the robot's structure with its output at request.point
/// (link_segments arcs per link) follows request.wrench from zero (steps of at most the wrench
/// over load_steps, M45). Fills
/// loaded_deflection and linear_error; a pose whose structure does not carry the whole wrench
/// (a limit point, a divergence) becomes singular.
void fill_large_displacement_indices(const Design& design, const Matrix3d& Q,
                                     const robot::BatchRequest& request, robot::PoseResult& result);

}  // namespace msa::spm
