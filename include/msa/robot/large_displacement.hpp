#pragma once
/// @file
/// The large-displacement indices of a pose (docs/model.md, M49-M51), whatever the robot: the
/// robot at the pose as a general structure whose single output is the request's point, solved
/// along the load path of the request's wrench (engine::solve_nonlinear): loaded-deflection and
/// linear-error at the wrench, and with load_limits the critical load (the first limit point)
/// and the largest load the linear model stays within its tolerance for. Each robot family
/// builds its structure; this is the rest.

#include "msa/engine/nonlinear.hpp"
#include "msa/engine/structure.hpp"
#include "msa/robot/pose_result.hpp"

namespace msa::robot {

/// The load path of the large-displacement indices (M45, M49): steps of at most the wrench over
/// load_steps, 12 halvings, the path control at half the prediction, limit points not located.
engine::NonlinearOptions large_displacement_path(int load_steps);

/// Fills result.loaded_deflection and result.linear_error (and with request.load_limits the
/// critical load, its bound flag and linear_valid_load) for a pose whose result.K (K_C at the
/// robot's output point, base axes) is filled: `structure` is the robot at the pose with its
/// single output at request.point, `platform_rotation` the platform's orientation (the wrench's
/// and the point's frame), `size` the robot's length scale (m, M49's rotations counted as the
/// displacement they make at that radius). A pose whose structure does not carry the whole
/// wrench becomes limit_point or diverged; one whose unloaded structure is a mechanism singular.
/// Throws InvalidInput for a zero wrench or a linear tolerance outside (0, 1].
void fill_large_displacement_indices(const engine::Structure& structure,
                                     const Matrix3d& platform_rotation, double size,
                                     const BatchRequest& request, PoseResult& result);

}  // namespace msa::robot
