// Many poses of the planar 3-RRR into the engine's PoseResults (docs/planar-3rrr.md, section 9,
// "Many poses").
#include "msa/planar/batch.hpp"

#include <Eigen/SVD>
#include <cmath>

#include "msa/errors.hpp"

namespace msa::planar {

const robot::PoseCoordinates& pose_coordinates() {
  static const robot::PoseCoordinates coordinates{
      {"x", "y", "phi"},
      {"m", "m", "deg"},
      "the platform centre in m and its rotation in degrees",
      "in m, m and degrees",
      "x and y in m, phi in deg",
      3};
  return coordinates;
}

double conditioning(const Design& design, const Pose& pose, const InverseKinematics& ik) {
  const JacobianMatrices m = jacobian_matrices(design, pose, ik);
  Matrix3d scaled = m.A;
  scaled.col(2) /= design.platform_radius;  // S: rad/s -> the speed of the platform circle
  for (int i = 0; i < kLegs; ++i) {
    if (!(m.B(i, i) != 0.0)) {
      return 0.0;  // a serial singularity: J unbounded
    }
    scaled.row(i) /= m.B(i, i);
  }
  if (!scaled.allFinite()) {
    return 0.0;
  }
  const Eigen::JacobiSVD<Matrix3d> svd(scaled);
  const Vector3d sigma = svd.singularValues();
  return sigma(0) > 0.0 ? sigma(2) / sigma(0) : 0.0;
}

void evaluate_pose(const Design& design, const Pose& pose, const WorkingMode& mode,
                   const robot::BatchRequest& request, robot::PoseResult& result) {
  if (!request.point.isZero()) {
    throw InvalidInput("point", "the platform centre P (a planar-3rrr design has no tool point)",
                       "a point off P");
  }
  if (request.large_displacement) {
    throw InvalidInput("index",
                       "an index of the linear model (planar-3rrr has no large-"
                       "displacement model yet)",
                       "an index of the large-displacement model (loaded-deflection, "
                       "linear-error, critical-load, critical-load-bounded, linear-valid-load)");
  }
  result = robot::PoseResult{};
  const InverseKinematics ik = inverse_kinematics(design, pose, mode);
  if (!ik.all_reachable()) {
    result.status = robot::PoseStatus::unreachable;
    return;
  }
  if (request.indices && request.conditioning) {
    result.conditioning = conditioning(design, pose, ik);  // singular poses too
  }
  const Vector3d actuated = actuated_angles(design, ik);
  for (int i = 0; i < kLegs; ++i) {
    result.theta[i] = actuated(i);
  }
  result.singularity = singularity_measures(design, pose, ik);
  try {
    result.K = robot_stiffness(design, pose, mode, request.solver, request.singularity_threshold,
                               LegDetail::none)
                   .K;
  } catch (const SingularConfiguration&) {
    result.status = robot::PoseStatus::singular;
    return;
  }
  if (request.indices || request.deflection) {
    robot::fill_pose_indices(request, platform_rotation(pose), result);
  }
}

void evaluate_batch(const Design& design, const std::vector<Pose>& poses, const WorkingMode& mode,
                    const robot::BatchRequest& request, int threads,
                    std::vector<robot::PoseResult>& results,
                    const std::function<void(std::size_t)>& progress) {
  results.resize(poses.size());
  robot::evaluate_in_blocks(
      poses.size(), threads, 1,
      [&](std::size_t begin, std::size_t end) {
        for (std::size_t k = begin; k < end; ++k) {
          evaluate_pose(design, poses[k], mode, request, results[k]);
        }
      },
      progress);
}

}  // namespace msa::planar
