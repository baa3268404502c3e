// libFuzzer harness: the generic parallel robot's design-file reader (robot: parallel,
// docs/parallel-robot.md) on any bytes, then everything a valid design feeds: the kinematic model
// and batch plan, the reference pose and a pose off it through the inverse kinematics, the
// structure at the pose and its indices, and the robot at the pose written as a mechanism file
// and read back. Documented outcomes only: a DesignFileError (located, one line) for a bad file;
// for a valid one, a pose that is ok with finite numbers, or unreachable, or singular. Anything
// else (another exception, a crash, a sanitizer report, a non-finite result, a written file the
// mechanism reader refuses) is a finding. Run by `make fuzz` (docs/reliability.md).
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "msa/io/mechanism_yaml.hpp"
#include "msa/io/parallel_design_yaml.hpp"
#include "msa/io/structure_writer.hpp"
#include "msa/parallel/batch.hpp"

namespace {

void require_located_line(const msa::io::DesignFileError& error) {
  const std::string message = error.what();
  if (message.rfind("<fuzz>", 0) != 0 || message.find('\n') != std::string::npos) {
    std::abort();  // every message is located and one line
  }
}

// The pose `offset` (m, rad) away from the reference in every chosen coordinate.
msa::robot::Pose pose_off_reference(const msa::parallel::PoseSpecification& spec, double offset) {
  msa::robot::Pose pose(static_cast<Eigen::Index>(spec.chosen.size()));
  for (std::size_t k = 0; k < spec.chosen.size(); ++k) {
    pose(static_cast<Eigen::Index>(k)) = spec.reference(static_cast<int>(spec.chosen[k])) + offset;
  }
  return pose;
}

void check_pose(const msa::parallel::BatchPlan& plan, const msa::robot::Pose& pose) {
  msa::robot::BatchRequest request;
  request.indices = true;
  request.deflection = true;
  request.wrench << 1, 2, 3, 0.1, 0.2, 0.3;
  msa::parallel::PoseWork work;
  msa::robot::PoseResult result;
  msa::parallel::evaluate_pose(plan, pose, request, work, result);
  if (result.status == msa::robot::PoseStatus::ok &&
      (!result.K.allFinite() || !std::isfinite(result.worst_force_deflection) ||
       !std::isfinite(result.deflection_magnitude) ||
       !(result.singularity.serial >= 0.0 && result.singularity.serial <= 1.0) ||
       !(result.singularity.parallel >= 0.0 && result.singularity.parallel <= 1.0))) {
    std::abort();  // a non-finite number (or a measure out of [0, 1]) reported as a result
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  msa::parallel::Design design;
  try {
    design = msa::io::parse_parallel_design(text, "<fuzz>");
  } catch (const msa::io::DesignFileError& error) {
    require_located_line(error);
    return 0;
  }
  const msa::parallel::BatchPlan plan = msa::parallel::make_batch_plan(design);
  // Over many poses a result holds at most kMaxActuatedJoints actuators (a documented limit,
  // refused with InvalidInput), as fuzz_design skips designs of more legs than the batch takes.
  if (design.actuators.size() <= static_cast<std::size_t>(msa::robot::kMaxActuatedJoints)) {
    check_pose(plan, pose_off_reference(design.pose, 0.0));
    check_pose(plan, pose_off_reference(design.pose, 0.01));
  }
  // The reference assembly as a mechanism file reads back (mechanism's output at a pose).
  std::vector<std::string> names;
  for (const msa::parallel::ElementInfo& element : design.elements) {
    names.push_back(element.name);
  }
  const std::string written = msa::io::structure_to_mechanism_yaml(design.reference, design.name,
                                                                   names, design.wrench, "fuzz");
  try {
    (void)msa::io::parse_mechanism(written, "<written>");
  } catch (const std::exception&) {
    std::abort();
  }
  return 0;
}
