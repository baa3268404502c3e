#pragma once
/// @file
/// Many poses of one planar 3-RRR design (docs/planar-3rrr.md, section 9, "Many poses"): each pose
/// through robot_stiffness (inverse kinematics, singularity measures, one chain per leg), its
/// results in the engine's PoseResult (msa/robot/pose_result.hpp), so that the index table,
/// `batch`, `map` and Python read them as they read the spherical robot's. Poses are split over
/// threads by robot::evaluate_in_blocks: the results do not depend on the thread count (bit for
/// bit).

#include <cstddef>
#include <functional>
#include <vector>

#include "msa/planar/stiffness.hpp"
#include "msa/robot/pose_grid.hpp"
#include "msa/robot/pose_result.hpp"

namespace msa::planar {

/// A pose's coordinates as files and flags write them: x, y (m) and phi (deg), the batch CSV's
/// header and the grid axes of map and compare.
const robot::PoseCoordinates& pose_coordinates();

/// The kinematic conditioning of a reachable pose (docs/planar-3rrr.md, section 9, "Many poses"):
/// sigma_min / sigma_max of J S, J = B^-1 A (velocity_jacobian) and S = diag(1, 1, 1 / r_p): the
/// platform's rotation rate is measured as the speed it gives a point on the platform circle, so
/// that every column of J S is in rad/m and the ratio does not depend on the unit of length. In [0,
/// 1]: 0 at a serial singularity (some B_ii = 0) or a parallel one (A singular), 1 isotropic. J S
/// is decomposed, never inverted.
double conditioning(const Design& design, const Pose& pose, const InverseKinematics& ik);

/// One pose (x m, y m, phi rad) in working mode `mode`: status unreachable when a leg cannot
/// reach it, singular when a singularity measure is below request.singularity_threshold or K_C
/// is singular (engine::is_singular_stiffness), else ok with the actuated angles (theta_i or q_i
/// by the legs' actuation), K_C at P (base axes, SI), the singularity measures and what `request`
/// asks for (robot::fill_pose_indices; request.point must be zero: the loads act at P). The
/// conditioning, when asked for, is filled for every reachable pose, singular ones included.
void evaluate_pose(const Design& design, const Pose& pose, const WorkingMode& mode,
                   const robot::BatchRequest& request, robot::PoseResult& result);

/// evaluate_pose for every pose, on `threads` threads (<= 0: all hardware threads); `progress`,
/// if set, is called from the calling thread with the number of poses done.
void evaluate_batch(const Design& design, const std::vector<Pose>& poses, const WorkingMode& mode,
                    const robot::BatchRequest& request, int threads,
                    std::vector<robot::PoseResult>& results,
                    const std::function<void(std::size_t)>& progress = {});

}  // namespace msa::planar
