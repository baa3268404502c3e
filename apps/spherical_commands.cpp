// The spherical 3-RRR's row of the robot table (apps/robots.cpp).
#include "spherical_commands.hpp"

#include <memory>

#include "commands.hpp"
#include "msa/constants.hpp"
#include "msa/io/poses_csv.hpp"
#include "msa/spm/batch.hpp"
#include "msa/spm/map.hpp"
#include "msa/spm/stiffness.hpp"
#include "msa/study/study.hpp"

namespace msa::cli {

namespace {

// The PoseSpace of a loaded design in working mode `mode_text`, with every leg actuated at
// `actuation` ("base", "middle"; empty: the design's own). Variants reuse the loaded design.
PoseSpace spherical_space(spm::Design design, const std::string& mode_text,
                          const std::string& actuation) {
  if (!actuation.empty()) {
    design.actuation.assign(static_cast<std::size_t>(design.legs),
                            actuation == "middle" ? spm::Actuation::middle : spm::Actuation::base);
  }
  const spm::WorkingMode mode = parse_mode(mode_text, design);
  PoseSpace space;
  space.robot = kDefaultRobot;
  space.design_name = design.name;
  space.legs = design.legs;
  space.columns = io::euler_pose_columns();
  space.at_description = "three angles Z,Y,X in degrees";
  space.grid_presets = spm::wrist_presets();
  space.mode = spm::to_string(mode);
  if (design.legs <= 8) {  // 2^legs modes: compare --modes refuses more
    for (const spm::WorkingMode& m : study::all_working_modes(design.legs)) {
      space.working_modes.push_back(spm::to_string(m));
    }
  }
  space.actuation = actuation_text(design.actuation);
  space.tool_point = design.tool_point;
  // The plan is made once and shared by every call (a copy of the PoseSpace shares it too).
  const auto plan = std::make_shared<const spm::BatchPlan>(spm::make_batch_plan(design));
  space.evaluate = [plan, mode](const std::vector<robot::Pose>& zyx_degrees,
                                const robot::BatchRequest& batch, int threads,
                                std::vector<robot::PoseResult>& results,
                                const std::function<void(std::size_t)>& progress) {
    std::vector<Vector3d> radians(zyx_degrees.size());
    for (std::size_t k = 0; k < radians.size(); ++k) {
      radians[k] = zyx_degrees[k] * kDegree;
    }
    spm::evaluate_batch(*plan, radians, mode, batch, threads, results, progress);
  };
  space.variant = [design](const std::string& variant_mode, const std::string& variant_actuation) {
    return spherical_space(design, variant_mode, variant_actuation);
  };
  return space;
}

// Poses as Z-Y-X Euler angles in degrees, evaluated by the batch kernel (msa/spm/batch.hpp).
PoseSpace spherical_poses(const RobotRequest& request, Vector3d& request_point) {
  refuse_planar_pose(request);
  const spm::Design design = load_design_file(request.common);
  request_point = point_in_platform(design, request.point);
  return spherical_space(design, request.pose.mode, request.actuation);
}

}  // namespace

RobotCommands spherical_commands() {
  RobotCommands commands;
  commands.stiffness = spherical_stiffness;
  commands.deflection = spherical_deflection;
  commands.ik = spherical_ik;
  commands.fk = spherical_fk;
  commands.mechanism = spherical_mechanism;
  commands.poses = spherical_poses;
  return commands;
}

void refuse_planar_pose(const RobotRequest& request) {
  refuse_flag(request.planar_pose, "--pose", "spherical-3rrr",
              "give the platform orientation with --orientation Z,Y,X (deg)");
}

SphericalPose load_spherical_pose(const RobotRequest& request) {
  refuse_planar_pose(request);
  require_orientation(request.pose);
  SphericalPose pose;
  pose.design = load_design_file(request.common);
  pose.Q = parse_orientation(request.pose.orientation);
  pose.mode = parse_mode(request.pose.mode, pose.design);
  pose.ik = spm::checked_inverse_kinematics(pose.design, pose.Q, pose.mode,
                                            request.pose.singularity_threshold, false);
  return pose;
}

}  // namespace msa::cli
