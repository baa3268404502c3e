#pragma once
// The design keys of a set of links' section and material, shared by every robot's key table
// (src/study/<robot>_robot.cpp): `PREFIX.section.FIELD` for the fields of the section's shape and
// `PREFIX.material.{E, nu, density}`. Setting a section field rebuilds the section from its
// shape's constructor, so its constants (A, I, J, k) stay consistent (docs/model.md, M6-M7).
// Not installed.

#include <cmath>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "msa/errors.hpp"
#include "msa/study/robot.hpp"

namespace msa::study::detail {

/// A section's fields as a robot's design files name them (the planar robot: width, height,
/// I_out_of_plane, I_in_plane for the spherical robot's radial, normal, I_radial, I_normal).
struct SectionFieldNames {
  const char* radial = "radial";
  const char* normal = "normal";
  const char* inertia_radial = "I_radial";
  const char* inertia_normal = "I_normal";
};

/// The value of a section field by its spherical name (radial, normal, diameter,
/// outer_diameter, wall, A, I_radial, I_normal, J, shear_factor), NaN when the shape has none.
double section_field(const Section& section, const std::string& field);
/// The section rebuilt from its shape's defining values, field `field` (spherical name) replaced.
Section rebuilt_section(const Section& section, const std::string& field, double value);
/// Material with E, nu or density (`field`) replaced, rebuilt by make_material.
Material rebuilt_material(const Material& material, const std::string& field, double value);
double material_field(const Material& material, const std::string& field);

/// The field names of a section (file name, spherical name, kind), in the documented order.
std::vector<std::pair<std::string, std::string>> section_field_names(
    const SectionFieldNames& names);

/// Appends the section and material keys of the links `Design::*link` of a robot whose design is
/// `Design` (an alternative of RobotDesign), named `prefix` ("proximal", "distal").
template <class Design, class Link>
void add_link_keys(std::vector<DesignKey>& keys, const std::string& prefix,
                   const SectionFieldNames& names, Link Design::*link) {
  for (const auto& [file_name, field] : section_field_names(names)) {
    const std::string key = prefix + ".section." + file_name;
    const io::QuantityKind kind = field == "A" ? io::QuantityKind::area
                                  : field.rfind("I_", 0) == 0 || field == "J"
                                      ? io::QuantityKind::second_moment
                                  : field == "shear_factor" ? io::QuantityKind::dimensionless
                                                            : io::QuantityKind::length;
    keys.push_back({key, kind,
                    [link, field = field](const RobotDesign& d) {
                      return section_field((std::get<Design>(d).*link).section, field);
                    },
                    [link, field = field, key](RobotDesign& d, double v) {
                      Section& section = (std::get<Design>(d).*link).section;
                      if (std::isnan(section_field(section, field))) {
                        throw InvalidInput(
                            key, "a field of the section's shape " + to_string(section.shape),
                            key.substr(key.rfind('.') + 1));
                      }
                      try {
                        section = rebuilt_section(section, field, v);
                      } catch (const InvalidInput& error) {
                        throw InvalidInput(key, error.expected(), error.got());
                      }
                    }});
  }
  const std::pair<const char*, io::QuantityKind> material_fields[] = {
      {"E", io::QuantityKind::modulus},
      {"nu", io::QuantityKind::dimensionless},
      {"density", io::QuantityKind::density}};
  for (const auto& [field_name, kind] : material_fields) {
    const std::string field = field_name;
    const std::string key = prefix + ".material." + field;
    keys.push_back({key, kind,
                    [link, field](const RobotDesign& d) {
                      return material_field((std::get<Design>(d).*link).material, field);
                    },
                    [link, field, key](RobotDesign& d, double v) {
                      Material& m = (std::get<Design>(d).*link).material;
                      try {
                        m = rebuilt_material(m, field, v);
                      } catch (const InvalidInput& error) {
                        throw InvalidInput(key, error.expected(), error.got());
                      }
                    }});
  }
}

/// A key of a scalar member of `Design`.
template <class Design>
DesignKey member_key(const std::string& key, io::QuantityKind kind, double Design::*member) {
  return {key, kind, [member](const RobotDesign& d) { return std::get<Design>(d).*member; },
          [member](RobotDesign& d, double v) { std::get<Design>(d).*member = v; }};
}

}  // namespace msa::study::detail
