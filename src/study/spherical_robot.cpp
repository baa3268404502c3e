// The spherical 3-RRR (and N-leg) robot in design studies (docs/design-studies.md): its design
// keys, modes, the batch kernel over the workspace (docs/model.md, M23), the links' clearance
// (M29) and mass.
#include <memory>

#include "design_documents.hpp"  // msa_io's internal headers (src/io)
#include "link_keys.hpp"
#include "msa/errors.hpp"
#include "msa/io/design_yaml.hpp"
#include "msa/io/poses_csv.hpp"
#include "msa/spm/batch.hpp"
#include "msa/spm/clearance.hpp"
#include "msa/spm/kinematics.hpp"
#include "msa/spm/map.hpp"
#include "msa/study/study.hpp"

namespace msa::study {

namespace {

const spm::Design& spherical(const RobotDesign& design) {
  return std::get<spm::Design>(design);
}

std::vector<DesignKey> spherical_keys() {
  using detail::member_key;
  using io::QuantityKind;
  std::vector<DesignKey> keys{
      member_key("angles.alpha1", QuantityKind::angle, &spm::Design::alpha1),
      member_key("angles.alpha2", QuantityKind::angle, &spm::Design::alpha2),
      member_key("angles.beta1", QuantityKind::angle, &spm::Design::beta1),
      member_key("angles.beta2", QuantityKind::angle, &spm::Design::beta2)};
  for (const bool proximal : {true, false}) {
    const std::string link = proximal ? "proximal" : "distal";
    spm::LinkDesign spm::Design::*member = proximal ? &spm::Design::proximal : &spm::Design::distal;
    keys.push_back(
        {link + ".radius", QuantityKind::length,
         [member](const RobotDesign& d) { return (spherical(d).*member).radius; },
         [member](RobotDesign& d, double v) { (std::get<spm::Design>(d).*member).radius = v; }});
    detail::add_link_keys(keys, link, detail::SectionFieldNames{}, member);
  }
  keys.push_back(member_key("actuator.stiffness", QuantityKind::torsional_stiffness,
                            &spm::Design::actuator_stiffness));
  return keys;
}

// The mass of one curved link: density times section area times arc length R alpha (kg).
double arc_mass(const spm::LinkDesign& link, double arc_angle) {
  return link.material.density * link.section.area * link.radius * arc_angle;
}

}  // namespace

std::vector<spm::WorkingMode> all_working_modes(int legs) {
  std::vector<spm::WorkingMode> modes;
  for (unsigned bits = 0; bits < (1u << legs); ++bits) {
    spm::WorkingMode mode(legs);
    for (int leg = 0; leg < legs; ++leg) {
      mode[leg] = (bits >> (legs - 1 - leg)) & 1u ? -1 : +1;
    }
    modes.push_back(mode);
  }
  return modes;
}

StudyRobot spherical_study_robot() {
  StudyRobot robot;
  robot.name = "spherical-3rrr";
  robot.coordinates = &io::euler_pose_columns();
  robot.grid_presets = spm::wrist_presets();
  robot.keys = spherical_keys();
  robot.has_tool_point = true;
  robot.has_clearance = true;
  robot.has_large_displacement = true;
  robot.read = [](const YAML::Node& root, const std::string& source,
                  std::vector<std::string>* warnings) -> RobotDesign {
    return io::detail::read_design_document(io::detail::Reader(source), root, source, warnings);
  };
  robot.to_yaml = [](const RobotDesign& d) { return io::design_to_yaml(spherical(d)); };
  robot.check = [](const RobotDesign& d) {
    spm::check_design_ranges(spherical(d));
    spm::validate_design(spherical(d));
  };
  robot.default_mode = [](const RobotDesign& d) { return spm::default_mode(spherical(d)); };
  robot.set_mode = [](RobotDesign& d, const WorkingMode& mode) {
    std::get<spm::Design>(d).working_mode = mode;
  };
  robot.working_modes = [](const RobotDesign& d) { return all_working_modes(spherical(d).legs); };
  robot.parse_mode = [](const RobotDesign& d,
                        const std::string& text) -> std::optional<WorkingMode> {
    try {
      return text.empty() ? std::nullopt
                          : std::optional<WorkingMode>(spm::working_mode_for(spherical(d), text));
    } catch (const InvalidInput&) {
      return std::nullopt;
    }
  };
  robot.link_mass = [](const RobotDesign& d, bool proximal) {
    const spm::Design& design = spherical(d);
    return design.legs * (proximal ? arc_mass(design.proximal, design.alpha1)
                                   : arc_mass(design.distal, design.alpha2));
  };
  robot.tool_point = [](const RobotDesign& d) { return spherical(d).tool_point; };
  robot.prepare = [](const RobotDesign& d, const robot::BatchRequest& request,
                     int threads) -> PoseEvaluator {
    // The batch plan (the design's pose-independent data) once per design, for every mode.
    auto plan = std::make_shared<const spm::BatchPlan>(spm::make_batch_plan(spherical(d)));
    return [plan, request, threads](const WorkingMode& mode, const std::vector<robot::Pose>& poses,
                                    std::vector<robot::PoseResult>& results) {
      spm::evaluate_batch(*plan, robot::three_coordinates(poses), mode, request, threads, results);
    };
  };
  robot.clearance = [](const RobotDesign& d) -> ClearanceFunction {
    auto plan = std::make_shared<const spm::ClearancePlan>(spm::make_clearance_plan(spherical(d)));
    return [plan](const robot::Pose& zyx, const robot::PoseResult& result) {
      const Matrix3d Q = spm::orientation_from_zyx(zyx(0), zyx(1), zyx(2));
      return spm::link_clearance(*plan, Q, result.theta).distance;
    };
  };
  return robot;
}

}  // namespace msa::study
