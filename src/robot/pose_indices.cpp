#include "msa/robot/pose_indices.hpp"

#include <algorithm>
#include <string>
#include <vector>

#include "msa/robot/pose_result.hpp"

namespace msa::robot {

const std::vector<PoseIndex>& pose_indices() {
  using R = PoseResult;
  // The effective stiffnesses come first: they are what a user feels (M22). The block
  // eigenvalues hold the other motions fixed, which nothing in the mechanism does, so they are
  // only upper bounds of the effective ones.
  static const std::vector<PoseIndex> indices{
      {"effective-rot-stiffness", "N m/rad", true,
       [](const R& r) { return 1.0 / r.worst_moment_deflection; },
       "the rotational stiffness felt under a pure moment, weakest direction (1 / "
       "worst-moment-deflection)",
       "effective rotational stiffness (under a pure moment)", "rotational stiffness"},
      {"effective-trans-stiffness", "N/m", true,
       [](const R& r) { return 1.0 / r.worst_force_deflection; },
       "the translational stiffness felt under a pure force at the point, weakest direction (1 / "
       "worst-force-deflection)",
       "effective translational stiffness (under a pure force)", "translational stiffness"},
      {"min-trans-stiffness", "N/m", true,
       [](const R& r) { return r.translational_eigenvalues(0); },
       "smallest eigenvalue of K's translational block: the stiffness with rotations blocked",
       "smallest translational stiffness, rotations blocked", "translational stiffness"},
      {"max-trans-stiffness", "N/m", true,
       [](const R& r) { return r.translational_eigenvalues(2); },
       "largest eigenvalue of K's translational block (rotations blocked)",
       "largest translational stiffness, rotations blocked", "translational stiffness"},
      {"min-rot-stiffness", "N m/rad", true, [](const R& r) { return r.rotational_eigenvalues(0); },
       "smallest eigenvalue of K's rotational block: the stiffness with translations blocked",
       "smallest rotational stiffness, translations blocked", "rotational stiffness"},
      {"max-rot-stiffness", "N m/rad", true, [](const R& r) { return r.rotational_eigenvalues(2); },
       "largest eigenvalue of K's rotational block (translations blocked)",
       "largest rotational stiffness, translations blocked", "rotational stiffness"},
      {"deflection", "m", false, [](const R& r) { return r.deflection_magnitude; },
       "|dp| of the point under --wrench applied there", "displacement under the load",
       "displacement"},
      {"loaded-deflection", "m", false, [](const R& r) { return r.loaded_deflection; },
       "|dp| of the point under --wrench applied there, large displacements (the nonlinear "
       "solution; M49)",
       "displacement under the load, large displacements", "displacement"},
      {"linear-error", "-", false, [](const R& r) { return r.linear_error; },
       "how far the linear deflection under --wrench is from the large-displacement one: "
       "|d_lin - d| / |d|, d = (dp; R dphi), R the distal link radius (M49)",
       "linear model's error under the load", "relative error"},
      // The load path's limits (M50, M51): in N, or N m for a pure moment (index_unit).
      {"critical-load", "N", false, [](const R& r) { return r.critical_load; },
       "the magnitude of --wrench (its force, N; its moment, N m, for a pure moment) at the "
       "first limit point (buckling, snap-through) of the large-displacement path along its "
       "direction, searched up to 100 x the wrench; where none is met below that (or the path "
       "stops), the load reached, flagged by critical-load-bounded (M50)",
       "critical load (first limit point along the load)", "critical load"},
      {"critical-load-bounded", "-", false, [](const R& r) { return r.critical_load_bounded; },
       "1 where critical-load is only a lower bound (no limit point met below 100 x the wrench, "
       "or the path stopped short of one), 0 where it is the located limit point (M50)",
       "critical load only a lower bound (1) or located (0)", "flag"},
      {"linear-valid-load", "N", false, [](const R& r) { return r.linear_valid_load; },
       "the largest multiple of --wrench (its magnitude, N or N m as critical-load) up to which "
       "linear-error stays within --linear-tolerance (default 0.05), never beyond the limit "
       "point nor 100 x the wrench (M51)",
       "largest load the linear model is valid for", "load"},
      {"worst-force-deflection", "m/N", true, [](const R& r) { return r.worst_force_deflection; },
       "largest |dp| of the point per unit force applied there (no moment)",
       "worst displacement per unit force", "displacement per force"},
      {"worst-moment-deflection", "rad/(N m)", true,
       [](const R& r) { return r.worst_moment_deflection; }, "largest |dphi| per unit pure moment",
       "worst rotation per unit moment", "rotation per moment"},
      {"serial-singularity", "-", false, [](const R& r) { return r.singularity.serial; },
       "serial (leg) singularity measure, 0 singular .. 1",
       "serial singularity measure (0: singular)", "measure"},
      {"parallel-singularity", "-", false, [](const R& r) { return r.singularity.parallel; },
       "parallel (platform) singularity measure, 0 singular .. 1",
       "parallel singularity measure (0: singular)", "measure"},
      // The kinematic conditioning (M28): of the actuated joints, unlike the two measures above.
      {"conditioning", "-", true, [](const R& r) { return r.conditioning; },
       "kinematic conditioning sigma_min(J) / sigma_max(J) of the Jacobian J between the "
       "actuated rates and the platform's velocity (each robot's, M28), 0 singular .. 1 "
       "isotropic",
       "kinematic conditioning (0: singular)", "conditioning"},
  };
  return indices;
}

const PoseIndex* find_pose_index(const std::string& name) {
  for (const PoseIndex& index : pose_indices()) {
    if (name == index.name) {
      return &index;
    }
  }
  return nullptr;
}

namespace {

// The indices of the load path's limits (M50, M51): given at limit-point and diverged poses too.
bool is_load_limit_index(const std::string& name) {
  return name == "critical-load" || name == "critical-load-bounded" || name == "linear-valid-load";
}

}  // namespace

const PoseIndex* companion_index(const PoseIndex& index) {
  return std::string(index.name) == "critical-load" ? find_pose_index("critical-load-bounded")
                                                    : nullptr;
}

std::vector<const PoseIndex*> with_companions(const std::vector<const PoseIndex*>& indices) {
  std::vector<const PoseIndex*> out;
  for (const PoseIndex* index : indices) {
    out.push_back(index);
    const PoseIndex* companion = companion_index(*index);
    if (companion != nullptr &&
        std::find(indices.begin(), indices.end(), companion) == indices.end()) {
      out.push_back(companion);
    }
  }
  return out;
}

void request_index(BatchRequest& request, const PoseIndex& index) {
  const std::string name = index.name;
  request.indices = request.indices || index.needs_indices;
  const bool limits = is_load_limit_index(name);
  const bool large = name == "loaded-deflection" || name == "linear-error" || limits;
  request.deflection = request.deflection || name == "deflection" || large;
  request.large_displacement = request.large_displacement || large;
  request.load_limits = request.load_limits || limits;
  request.linear_valid_load = request.linear_valid_load || name == "linear-valid-load";
  request.conditioning = request.conditioning || name == "conditioning";
}

bool needs_large_displacement(const PoseIndex& index) {
  BatchRequest probe;
  request_index(probe, index);
  return probe.large_displacement;
}

bool index_defined(const PoseIndex& index, PoseStatus status) {
  return status == PoseStatus::ok || (load_not_carried(status) && is_load_limit_index(index.name));
}

std::string index_unit(const PoseIndex& index, const BatchRequest& request) {
  const std::string name = index.name;
  if ((name == "critical-load" || name == "linear-valid-load") &&
      !(request.wrench.head<3>().stableNorm() > 0.0) &&
      request.wrench.tail<3>().stableNorm() > 0.0) {
    return "N m";
  }
  return index.unit;
}

bool computes_index(const BatchRequest& request, const PoseIndex& index) {
  const std::string name = index.name;
  if (name == "deflection") {
    return request.deflection;
  }
  if (name == "conditioning") {
    return request.conditioning;
  }
  if (name == "loaded-deflection" || name == "linear-error") {
    return request.large_displacement;
  }
  if (name == "linear-valid-load") {
    return request.large_displacement && request.linear_valid_load;
  }
  if (is_load_limit_index(name)) {
    return request.large_displacement && request.load_limits;
  }
  return !index.needs_indices || request.indices;
}

bool larger_is_better(const PoseIndex& index) {
  const std::string name = index.name;
  return name.find("deflection") == std::string::npos && name != "linear-error";
}

std::string pose_index_names() {
  std::string names;
  for (const PoseIndex& index : pose_indices()) {
    names += (names.empty() ? "" : ", ") + std::string(index.name);
  }
  return names;
}

}  // namespace msa::robot
