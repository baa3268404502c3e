// From the kernel's output to PoseResults: one pose (evaluate_pose, the fast kernel or the
// engine's reference path) and blocks of kLanes poses (evaluate_lanes).
#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "batch_kernel.hpp"
#include "msa/constants.hpp"
#include "msa/engine/structure.hpp"
#include "msa/errors.hpp"
#include "msa/spatial.hpp"
#include "msa/spm/robot_structure.hpp"

namespace msa::spm {

namespace batch_detail {
namespace {

// Unpacks one lane (or the scalar) of the kernel's output into a PoseResult.
template <class Get>
void finish_pose(const BatchPlan& plan, const Matrix3d& Q, const WorkingMode& mode,
                 const robot::BatchRequest& request, bool unreachable, bool singular, Get&& get,
                 robot::PoseResult& result) {
  result.status = robot::PoseStatus::ok;
  if (unreachable) {
    result.status = robot::PoseStatus::unreachable;
    return;
  }
  for (int i = 0; i < plan.legs; ++i) {
    if (request.theta || plan.legs != 3) {
      const double theta = std::atan2(get.sin_theta(i), get.cos_theta(i));
      result.theta[i] = theta == -kPi ? -theta : theta;
    }
  }
  if (request.indices && request.conditioning) {
    result.conditioning = fast_conditioning(plan, Q, mode);  // singular poses too
  }
  result.singularity.serial = get.serial();
  result.singularity.parallel = get.parallel();
  if (plan.legs != 3) {
    result.singularity.parallel =
        singularity_measures(
            plan.design, Q,
            std::vector<double>(result.theta.begin(), result.theta.begin() + plan.legs))
            .parallel;
    const double threshold = request.singularity_threshold;
    singular = singular || !(result.singularity.parallel >= threshold) ||
               result.singularity.parallel == 0.0;
  }
  if (singular) {
    result.status = robot::PoseStatus::singular;
    return;
  }
  for (int r = 0; r < 6; ++r) {
    for (int c = r; c < 6; ++c) {
      result.K(r, c) = result.K(c, r) = get.K(upper(r, c));
    }
  }
  // The verdict every solver and every choice of fields share (M27).
  if (engine::is_singular_stiffness(result.K)) {
    result.status = robot::PoseStatus::singular;
    return;
  }
  if (request.indices || request.deflection) {
    robot::fill_pose_indices(request, Q, result);
  }
  if (request.large_displacement && result.status == robot::PoseStatus::ok) {
    fill_large_displacement_indices(plan.design, Q, request, result);
  }
}

struct ScalarView {
  const KernelOutput<double>& out;
  double sin_theta(int i) const { return out.sin_theta[i]; }
  double cos_theta(int i) const { return out.cos_theta[i]; }
  double serial() const { return out.serial; }
  double parallel() const { return out.parallel; }
  double K(int k) const { return out.K[k]; }
};

struct LaneView {
  const KernelOutput<Lane>& out;
  int lane;
  double sin_theta(int i) const { return out.sin_theta[i](lane); }
  double cos_theta(int i) const { return out.cos_theta[i](lane); }
  double serial() const { return out.serial(lane); }
  double parallel() const { return out.parallel(lane); }
  double K(int k) const { return out.K[k](lane); }
};

// The reference path: IK and the engine's solver per leg, or the whole structure for an elastic
// platform (allocates).
void engine_pose(const BatchPlan& plan, const Matrix3d& Q, const WorkingMode& mode,
                 const robot::BatchRequest& request, robot::PoseResult& result) {
  result = robot::PoseResult{};
  if (request.indices && request.conditioning) {
    // Before the checks below, which stop at a singular pose: filled for those too, as on the
    // fast path (an unreachable pose throws Unreachable below).
    const InverseKinematics ik = inverse_kinematics(plan.design, Q, mode);
    if (ik.all_reachable()) {
      result.conditioning = engine_conditioning(plan, Q, ik.theta);
    }
  }
  try {
    const InverseKinematics ik =
        checked_inverse_kinematics(plan.design, Q, mode, request.singularity_threshold, true);
    for (int i = 0; i < plan.legs; ++i) {
      result.theta[i] = ik.theta[i];
      if (!has_elastic_platform(plan.design)) {
        const engine::Model model = leg_model(plan.design, i, Q, ik.theta[i]);
        engine::Data data(model);
        result.K += engine::cartesian_stiffness(model, data, request.solver);
      }
    }
    if (has_elastic_platform(plan.design)) {
      // The legs do not sum on an elastic platform (M34): the whole structure per pose. One
      // factorisation buffer per thread (evaluate_pose has no work argument): the topology is the
      // design's, so each thread analyses the pattern once (for its first pose or a new design)
      // and every later pose only refactorises, with the same result to the last bit.
      thread_local engine::StructureData structure_data;
      result.K = elastic_platform_stiffness(plan.design, Q, ik.theta, structure_data);
    }
    result.singularity = singularity_measures(plan.design, Q, ik.theta);
    if (engine::is_singular_stiffness(result.K)) {
      result.status = robot::PoseStatus::singular;
      return;
    }
  } catch (const Unreachable&) {
    result.status = robot::PoseStatus::unreachable;
    return;
  } catch (const SingularConfiguration&) {
    result.status = robot::PoseStatus::singular;
    return;
  }
  if (request.indices || request.deflection) {
    robot::fill_pose_indices(request, Q, result);
  }
  if (request.large_displacement && result.status == robot::PoseStatus::ok) {
    fill_large_displacement_indices(plan.design, Q, request, result);
  }
}

}  // namespace

// kLanes consecutive poses through the vectorised kernel (the last block padded by repeating its
// last pose), so that every pose takes the same path whatever the split between threads.
void evaluate_lanes(const BatchPlan& plan, const std::vector<Vector3d>& zyx, std::size_t first,
                    std::size_t count, const WorkingMode& mode, const robot::BatchRequest& request,
                    std::vector<robot::PoseResult>& results) {
  std::array<Lane, 9> Q;
  std::array<Matrix3d, kLanes> orientations;
  for (int l = 0; l < kLanes; ++l) {
    const Vector3d& angles = zyx[first + std::min<std::size_t>(l, count - 1)];
    orientations[l] = orientation_from_zyx(angles(0), angles(1), angles(2));
    const std::array<double, 9> q = row_major(orientations[l]);
    for (int k = 0; k < 9; ++k) {
      Q[k](l) = q[k];
    }
  }
  KernelOutput<Lane> out;
  fast_kernel<Lane>(plan, Q, mode, request.singularity_threshold, out);
  for (std::size_t l = 0; l < count; ++l) {
    robot::PoseResult& result = results[first + l];
    result = robot::PoseResult{};
    finish_pose(plan, orientations[l], mode, request, out.unreachable(static_cast<int>(l)),
                out.singular(static_cast<int>(l)), LaneView{out, static_cast<int>(l)}, result);
  }
}

}  // namespace batch_detail

using namespace batch_detail;

void evaluate_pose(const BatchPlan& plan, const Matrix3d& Q, const WorkingMode& mode,
                   const robot::BatchRequest& request, robot::PoseResult& result) {
  // The fast kernel sums rigid-platform legs (eq. 10): an elastic platform takes the engine's.
  if (request.solver != engine::Solver::fast || has_elastic_platform(plan.design)) {
    engine_pose(plan, Q, mode, request, result);
    return;
  }
  result = robot::PoseResult{};
  KernelOutput<double> out;
  fast_kernel<double>(plan, row_major(Q), mode, request.singularity_threshold, out);
  finish_pose(plan, Q, mode, request, out.unreachable, out.singular, ScalarView{out}, result);
}

}  // namespace msa::spm
