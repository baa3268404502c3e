// What every robot's design keys share (src/study/link_keys.hpp): a section's and a material's
// fields read and rebuilt, and the lookup of a robot's keys.
#include <optional>

#include "link_keys.hpp"
#include "msa/constants.hpp"

namespace msa::study {

namespace detail {

namespace {
std::optional<double> given_shear_factor(const Section& section) {
  return section.shear_factor_given ? std::optional<double>(section.shear_factor) : std::nullopt;
}
}  // namespace

Section rebuilt_section(const Section& s, const std::string& field, double value) {
  const auto pick = [&](const char* name, double current) {
    return field == name ? value : current;
  };
  const std::optional<double> k =
      field == "shear_factor" ? std::optional<double>(value) : given_shear_factor(s);
  switch (s.shape) {
    case SectionShape::rectangle:
      return rectangle_section(pick("radial", s.dimensions[0]), pick("normal", s.dimensions[1]), k);
    case SectionShape::circle:
      return circle_section(pick("diameter", s.dimensions[0]), k);
    case SectionShape::tube:
      return tube_section(pick("outer_diameter", s.dimensions[0]), pick("wall", s.dimensions[1]),
                          k);
    case SectionShape::custom:
      return custom_section(pick("A", s.area), pick("I_radial", s.inertia_radial),
                            pick("I_normal", s.inertia_normal), pick("J", s.torsion_constant), k);
  }
  return s;
}

double section_field(const Section& s, const std::string& field) {
  if (field == "shear_factor") {
    return s.shear_factor;
  }
  switch (s.shape) {
    case SectionShape::rectangle:
      return field == "radial" ? s.dimensions[0] : field == "normal" ? s.dimensions[1] : kNaN;
    case SectionShape::circle:
      return field == "diameter" ? s.dimensions[0] : kNaN;
    case SectionShape::tube:
      return field == "outer_diameter" ? s.dimensions[0] : field == "wall" ? s.dimensions[1] : kNaN;
    case SectionShape::custom:
      return field == "A"          ? s.area
             : field == "I_radial" ? s.inertia_radial
             : field == "I_normal" ? s.inertia_normal
             : field == "J"        ? s.torsion_constant
                                   : kNaN;
  }
  return kNaN;
}

Material rebuilt_material(const Material& m, const std::string& field, double value) {
  return make_material(field == "E" ? value : m.youngs_modulus,
                       field == "nu" ? value : m.poisson_ratio,
                       field == "density" ? value : m.density);
}

double material_field(const Material& m, const std::string& field) {
  return field == "E" ? m.youngs_modulus : field == "nu" ? m.poisson_ratio : m.density;
}

std::vector<std::pair<std::string, std::string>> section_field_names(
    const SectionFieldNames& names) {
  return {{names.radial, "radial"},
          {names.normal, "normal"},
          {"diameter", "diameter"},
          {"outer_diameter", "outer_diameter"},
          {"wall", "wall"},
          {"A", "A"},
          {names.inertia_radial, "I_radial"},
          {names.inertia_normal, "I_normal"},
          {"J", "J"},
          {"shear_factor", "shear_factor"}};
}

}  // namespace detail

const DesignKey* find_design_key(const StudyRobot& robot, const std::string& key,
                                 const RobotDesign* design) {
  const std::vector<DesignKey>& keys =
      design != nullptr && robot.design_keys ? robot.design_keys(*design) : robot.keys;
  for (const DesignKey& candidate : keys) {
    if (candidate.key == key) {
      return &candidate;
    }
  }
  return nullptr;
}

const std::vector<DesignKey>& keys_of(const StudyRobot& robot, const RobotDesign& design) {
  return robot.design_keys ? robot.design_keys(design) : robot.keys;
}

const robot::PoseCoordinates& pose_coordinates(const StudyRobot& robot, const RobotDesign& design) {
  return robot.coordinates != nullptr ? *robot.coordinates : robot.design_coordinates(design);
}

double to_file_units(const DesignKey& key, double si) {
  return key.kind == io::QuantityKind::angle ? si / kDegree : si;
}

double from_file_units(const DesignKey& key, double value) {
  return key.kind == io::QuantityKind::angle ? value * kDegree : value;
}

}  // namespace msa::study
