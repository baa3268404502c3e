#pragma once
/// @file
/// The spherical robot as one general structure (engine/structure.hpp; docs/model.md, M33): the
/// legs' chains (leg_model) with their output nodes at O joined into one platform body, the
/// output at O. Its condensed stiffness is K_C of eq. (10) without summing legs: the check of the
/// chain solvers and the base of models the chains cannot hold (an elastic platform, mechanism
/// files).

#include <vector>

#include "msa/engine/structure.hpp"
#include "msa/spm/kinematics.hpp"

namespace msa::spm {

/// The robot at orientation Q with actuated angles theta (rad, from inverse_kinematics), nodes
/// labelled "leg N node K" as in leg_model, the output at O (base axes, SI). With an elastic
/// platform (design key `platform`, M34) each leg ends at its joint 5-6 (leg_model_to_platform)
/// and a spoke (platform_spoke) joins it to the hub, rigidly joined to O (nodes "platform O",
/// "platform hub"; elements "platform spoke N").
engine::Structure robot_structure(const Design& design, const Matrix3d& Q,
                                  const std::vector<double>& theta);

}  // namespace msa::spm
