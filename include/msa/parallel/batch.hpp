#pragma once
/// @file
/// The generic parallel robot over many poses (docs/parallel-robot.md, "Many poses"): what batch,
/// map, compare and the studies call. A pose's evaluation is the inverse kinematics from the
/// reference assembly (msa/parallel/kinematics.hpp), the robot's structure at the assembly and
/// its condensation at P (the general structure model), then the robot layer's indices
/// (robot::fill_pose_indices); per thread one KinematicsWork and one engine::StructureData (the
/// sparsity pattern analysed once: every pose has the reference structure's topology).

#include <cstddef>
#include <functional>
#include <vector>

#include "msa/parallel/kinematics.hpp"
#include "msa/robot/pose.hpp"
#include "msa/robot/pose_result.hpp"

namespace msa::parallel {

/// What is computed once per design: the design, its kinematic model and the ranks of the
/// singularity measures' Jacobians at the reference assembly.
struct BatchPlan {
  Design design;
  KinematicModel model;
  /// Per KinematicModel::groups: the ranks of its equations with the platform held, and of its
  /// bodies' columns with its actuators locked too; the rank of the platform's stacked
  /// constraints (6 for a robot the actuators hold).
  std::vector<int> leg_ranks;
  std::vector<int> locked_ranks;
  std::vector<int> constraint_ranks;  ///< per leg: how many platform directions it constrains
  int platform_rank = 0;
};

/// Builds the plan (validates the design: InvalidInput naming the key).
BatchPlan make_batch_plan(Design design);

/// The distances to singularity of an assembly, each in [0, 1] and 0 at a singularity (M53):
/// serial, the smallest over the legs of sigma_r / sigma_1 of a leg's equations with the
/// platform held (r its rank at the reference assembly: a leg that gains a motion of its own);
/// parallel, sigma_r / sigma_1 of the directions every leg constrains the platform's twist in
/// with the actuators locked (each leg's equations projected on the left null space of its own
/// bodies' columns, an orthonormal basis of their row space per leg, stacked: 6 columns; 0 when
/// the platform gains a motion). The equations are those of the inverse
/// kinematics, lengths scaled by the robot's size.
robot::SingularityMeasures singularity_measures(const BatchPlan& plan, const Assembly& assembly);

/// The rows W of the parallel measure: per leg, the platform twists (v / size, w; v the velocity
/// of the base origin carried by the platform) its equations allow with its actuators locked are
/// those with W_leg t = 0, W_leg's rows orthonormal (a UPS leg: one unit row along
/// (size u, A x u), u its direction, A its platform joint).
MatrixXd locked_platform_constraints(const BatchPlan& plan, const Assembly& assembly);

/// A thread's buffers.
struct PoseWork {
  KinematicsWork kinematics;
  engine::StructureData structure;
};

/// One pose (the chosen coordinates, SI): status unreachable when the inverse kinematics finds
/// no assembly, singular when the structure has a free motion at P or K_C is not positive
/// definite, else K_C at P (base axes), the actuators' values (theta, SI), the measures and what
/// `request` asks (indices, deflection; the large-displacement indices from the structure at the
/// pose, robot::fill_large_displacement_indices, at P only; conditioning is not computed for this
/// robot: InvalidInput).
void evaluate_pose(const BatchPlan& plan, const robot::Pose& pose,
                   const robot::BatchRequest& request, PoseWork& work, robot::PoseResult& result);

/// Every pose on `threads` threads (robot::evaluate_in_blocks: the results do not depend on the
/// thread count); `progress` as there.
void evaluate_batch(const BatchPlan& plan, const std::vector<robot::Pose>& poses,
                    const robot::BatchRequest& request, int threads,
                    std::vector<robot::PoseResult>& results,
                    const std::function<void(std::size_t)>& progress = {});

}  // namespace msa::parallel
