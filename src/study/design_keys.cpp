// The numeric keys of a design file that a study may vary (docs/design-studies.md), with how each
// is read from and written into a Design. Setting a section dimension rebuilds the section from
// its shape's constructor, so its constants (A, I, J, k) stay consistent (docs/model.md, M6-M7).
#include <cmath>
#include <limits>
#include <optional>

#include "msa/constants.hpp"
#include "msa/errors.hpp"
#include "msa/study/study.hpp"

namespace msa::study {

namespace {
spm::LinkDesign& link_of(spm::Design& design, bool proximal) {
  return proximal ? design.proximal : design.distal;
}
const spm::LinkDesign& link_of(const spm::Design& design, bool proximal) {
  return proximal ? design.proximal : design.distal;
}

std::optional<double> given_shear_factor(const Section& section) {
  return section.shear_factor_given ? std::optional<double>(section.shear_factor) : std::nullopt;
}

// The section rebuilt from its shape's defining values, one of them replaced.
Section rebuilt(const Section& s, const std::string& field, double value) {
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

// The value of a section field, NaN when the shape has no such field.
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

std::vector<DesignKey> make_keys() {
  using io::QuantityKind;
  std::vector<DesignKey> keys;
  const auto angle = [&](const char* name, double spm::Design::*member) {
    keys.push_back({std::string("angles.") + name, QuantityKind::angle,
                    [member](const spm::Design& d) { return d.*member; },
                    [member](spm::Design& d, double v) { d.*member = v; }});
  };
  angle("alpha1", &spm::Design::alpha1);
  angle("alpha2", &spm::Design::alpha2);
  angle("beta1", &spm::Design::beta1);
  angle("beta2", &spm::Design::beta2);
  for (const bool proximal : {true, false}) {
    const std::string link = proximal ? "proximal" : "distal";
    keys.push_back({link + ".radius", QuantityKind::length,
                    [proximal](const spm::Design& d) { return link_of(d, proximal).radius; },
                    [proximal](spm::Design& d, double v) { link_of(d, proximal).radius = v; }});
    const std::pair<const char*, QuantityKind> fields[] = {
        {"radial", QuantityKind::length},
        {"normal", QuantityKind::length},
        {"diameter", QuantityKind::length},
        {"outer_diameter", QuantityKind::length},
        {"wall", QuantityKind::length},
        {"A", QuantityKind::area},
        {"I_radial", QuantityKind::second_moment},
        {"I_normal", QuantityKind::second_moment},
        {"J", QuantityKind::second_moment},
        {"shear_factor", QuantityKind::dimensionless}};
    for (const auto& [field_name, kind] : fields) {
      const std::string field = field_name;
      const std::string key = link + ".section." + field;
      keys.push_back({key, kind,
                      [proximal, field](const spm::Design& d) {
                        return section_field(link_of(d, proximal).section, field);
                      },
                      [proximal, field, key](spm::Design& d, double v) {
                        Section& section = link_of(d, proximal).section;
                        if (std::isnan(section_field(section, field))) {
                          throw InvalidInput(
                              key, "a field of the section's shape " + to_string(section.shape),
                              field);
                        }
                        try {
                          section = rebuilt(section, field, v);
                        } catch (const InvalidInput& error) {
                          throw InvalidInput(key, error.expected(), error.got());
                        }
                      }});
    }
    const std::pair<const char*, QuantityKind> material_fields[] = {
        {"E", QuantityKind::modulus},
        {"nu", QuantityKind::dimensionless},
        {"density", QuantityKind::density}};
    for (const auto& [field_name, kind] : material_fields) {
      const std::string field = field_name;
      const std::string key = link + ".material." + field;
      keys.push_back(
          {key, kind,
           [proximal, field](const spm::Design& d) {
             const Material& m = link_of(d, proximal).material;
             return field == "E" ? m.youngs_modulus : field == "nu" ? m.poisson_ratio : m.density;
           },
           [proximal, field, key](spm::Design& d, double v) {
             Material& m = link_of(d, proximal).material;
             try {
               m = make_material(field == "E" ? v : m.youngs_modulus,
                                 field == "nu" ? v : m.poisson_ratio,
                                 field == "density" ? v : m.density);
             } catch (const InvalidInput& error) {
               throw InvalidInput(key, error.expected(), error.got());
             }
           }});
    }
  }
  keys.push_back({"actuator.stiffness", QuantityKind::torsional_stiffness,
                  [](const spm::Design& d) { return d.actuator_stiffness; },
                  [](spm::Design& d, double v) { d.actuator_stiffness = v; }});
  return keys;
}

}  // namespace

const std::vector<DesignKey>& design_keys() {
  static const std::vector<DesignKey> keys = make_keys();
  return keys;
}

const DesignKey* find_design_key(const std::string& key) {
  for (const DesignKey& candidate : design_keys()) {
    if (candidate.key == key) {
      return &candidate;
    }
  }
  return nullptr;
}

double to_file_units(const DesignKey& key, double si) {
  return key.kind == io::QuantityKind::angle ? si / kDegree : si;
}

double from_file_units(const DesignKey& key, double value) {
  return key.kind == io::QuantityKind::angle ? value * kDegree : value;
}

}  // namespace msa::study
