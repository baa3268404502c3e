// The planar 3-RRR in design studies (docs/design-studies.md, "The planar 3-RRR"): its design
// keys (docs/planar-3rrr.md, section 8), its eight working modes, planar::evaluate_batch over the
// workspace (x, y in m, phi), and its links' mass.
#include <memory>

#include "design_documents.hpp"  // msa_io's internal headers (src/io)
#include "link_keys.hpp"
#include "msa/io/planar_design_yaml.hpp"
#include "msa/planar/batch.hpp"
#include "msa/study/study.hpp"

namespace msa::study {

namespace {

const planar::Design& planar_design(const RobotDesign& design) {
  return std::get<planar::Design>(design);
}

std::vector<DesignKey> planar_keys() {
  using detail::member_key;
  using io::QuantityKind;
  std::vector<DesignKey> keys{
      member_key("base_radius", QuantityKind::length, &planar::Design::base_radius),
      member_key("platform_radius", QuantityKind::length, &planar::Design::platform_radius)};
  // A rectangle's sides and a custom section's second moments as the planar files name them.
  const detail::SectionFieldNames names{"width", "height", "I_out_of_plane", "I_in_plane"};
  for (const bool proximal : {true, false}) {
    const std::string link = proximal ? "proximal" : "distal";
    planar::LinkDesign planar::Design::*member =
        proximal ? &planar::Design::proximal : &planar::Design::distal;
    keys.push_back(
        {link + ".length", QuantityKind::length,
         [member](const RobotDesign& d) { return (planar_design(d).*member).length; },
         [member](RobotDesign& d, double v) { (std::get<planar::Design>(d).*member).length = v; }});
    detail::add_link_keys(keys, link, names, member);
  }
  keys.push_back(member_key("actuator_stiffness", QuantityKind::torsional_stiffness,
                            &planar::Design::actuator_stiffness));
  keys.push_back(member_key("passive_stiffness", QuantityKind::torsional_stiffness,
                            &planar::Design::passive_joint_stiffness));
  return keys;
}

planar::WorkingMode planar_mode(const WorkingMode& mode) {
  return {mode.at(0), mode.at(1), mode.at(2)};
}

WorkingMode signs(const planar::WorkingMode& mode) {
  return {mode[0], mode[1], mode[2]};
}

}  // namespace

StudyRobot planar_study_robot() {
  StudyRobot robot;
  robot.name = io::kPlanarRobotName;
  robot.coordinates = &planar::pose_coordinates();
  robot.keys = planar_keys();
  robot.output_point = "the platform centre P";
  robot.no_tool_point = "the planar robot's loads and indices are at the platform centre P";
  robot.no_clearance = "the clearance of links is a measure of the spherical robot only";
  robot.no_large_displacement = "the planar robot has no large-displacement model yet";
  robot.read = [](const YAML::Node& root, const std::string& source,
                  std::vector<std::string>*) -> RobotDesign {
    return io::detail::read_planar_design_document(io::detail::Reader(source), root, source);
  };
  robot.to_yaml = [](const RobotDesign& d) { return io::planar_design_to_yaml(planar_design(d)); };
  robot.check = [](const RobotDesign& d) {
    planar::check_design_ranges(planar_design(d));
    planar::validate_design(planar_design(d));
  };
  robot.default_mode = [](const RobotDesign& d) { return signs(planar_design(d).working_mode); };
  robot.set_mode = [](RobotDesign& d, const WorkingMode& mode) {
    std::get<planar::Design>(d).working_mode = planar_mode(mode);
  };
  robot.working_modes = [](const RobotDesign&) {
    std::vector<WorkingMode> modes;
    for (const planar::WorkingMode& mode : planar::all_working_modes()) {
      modes.push_back(signs(mode));
    }
    return modes;
  };
  robot.parse_mode = [](const RobotDesign&, const std::string& text) -> std::optional<WorkingMode> {
    try {
      return signs(planar::parse_working_mode(text));
    } catch (const InvalidInput&) {
      return std::nullopt;
    }
  };
  robot.link_mass = [](const RobotDesign& d, bool proximal) {
    const planar::LinkDesign& link = proximal ? planar_design(d).proximal : planar_design(d).distal;
    return planar::kLegs * link.material.density * link.section.area * link.length;
  };
  robot.tool_point = [](const RobotDesign&) { return Vector3d::Zero().eval(); };
  robot.prepare = [](const RobotDesign& d, const robot::BatchRequest& request,
                     int threads) -> PoseEvaluator {
    auto design = std::make_shared<const planar::Design>(planar_design(d));
    return
        [design, request, threads](const WorkingMode& mode, const std::vector<robot::Pose>& poses,
                                   std::vector<robot::PoseResult>& results) {
          planar::evaluate_batch(*design, robot::three_coordinates(poses), planar_mode(mode),
                                 request, threads, results);
        };
  };
  return robot;
}

}  // namespace msa::study
