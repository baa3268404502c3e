#include "msa/io/design_yaml.hpp"

#include "design_documents.hpp"
#include "schema_parts.hpp"
#include "yaml_reader.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <fstream>
#include <functional>
#include <map>
#include <set>
#include <sstream>
#include <vector>

#include "msa/errors.hpp"
#include "msa/io/quantity.hpp"
#include "msa/spm/kinematics.hpp"
#include "msa/sys/text.hpp"

namespace msa::io {

namespace {

using detail::locate;
using detail::read_choice;
using detail::read_material;
using detail::read_section;
using detail::Reader;

spm::LinkDesign read_link(const Reader& reader, const YAML::Node& node, const std::string& key) {
  reader.mapping(node, key, {"radius", "section", "material"});
  spm::LinkDesign link;
  link.radius =
      reader.quantity(reader.required(node, key, "radius"), key + ".radius", QuantityKind::length);
  reader.located(node, key, [&] {
    require_in_range("radius", link.radius, spm::kMinLinkRadius, spm::kMaxLinkRadius, "m");
    return 0;
  });
  link.section = read_section(reader, reader.required(node, key, "section"), key + ".section");
  link.material = read_material(reader, reader.required(node, key, "material"), key + ".material");
  return link;
}

spm::Actuation read_actuation(const Reader& reader, const YAML::Node& node,
                              const std::string& key) {
  return read_choice<spm::Actuation>(
      reader, node, key, {{"base", spm::Actuation::base}, {"middle", spm::Actuation::middle}});
}

// A point [x, y, z] of three lengths in the platform frame (tool.point, platform.hub).
Vector3d read_platform_point(const Reader& reader, const YAML::Node& point,
                             const std::string& key) {
  if (!point.IsSequence() || point.size() != 3) {
    reader.fail(reader.where(point), key,
                "expected a list [x, y, z] of three lengths in the platform frame (m, or with a "
                "unit: " +
                    unit_names(QuantityKind::length) + ")");
  }
  Vector3d result;
  for (int k = 0; k < 3; ++k) {
    const std::string element = key + "[" + std::to_string(k + 1) + "]";
    const double value = reader.quantity(point[k], element, QuantityKind::length);
    if (!(std::abs(value) <= spm::kMaxToolDistance)) {
      reader.fail(point[k].Mark(), element,
                  "expected a length within +-" + engineering(spm::kMaxToolDistance) + " m, got " +
                      sys::escaped(point[k].Scalar()));
    }
    result(k) = value;
  }
  return result;
}

// `platform: rigid` or {type: elastic, section, material, hub} (docs/design-file.md).
spm::PlatformDesign read_platform(const Reader& reader, const YAML::Node& node) {
  spm::PlatformDesign platform;
  const char* expected = "expected rigid or a mapping {type: elastic, section, material, hub}";
  if (node.IsScalar()) {
    const std::string value = reader.text(node, "platform", "rigid");
    if (value != "rigid") {
      reader.fail(node.Mark(), "platform", std::string(expected) + ", got " + sys::quoted(value));
    }
    return platform;
  }
  if (!node.IsMap()) {
    reader.fail(reader.where(node), "platform", expected);
  }
  reader.mapping(node, "platform", {"type", "section", "material", "hub"});
  const YAML::Node type = reader.required(node, "platform", "type");
  const std::string value = reader.text(type, "platform.type", "rigid or elastic");
  if (value == "rigid") {
    for (const char* key : {"section", "material", "hub"}) {
      if (node[key]) {
        reader.fail(node[key].Mark(), std::string("platform.") + key,
                    "a rigid platform has no " + std::string(key) + " (set type: elastic)");
      }
    }
    return platform;
  }
  if (value != "elastic") {
    reader.fail(type.Mark(), "platform.type",
                "expected rigid or elastic, got " + sys::quoted(value));
  }
  platform.type = spm::PlatformDesign::Type::elastic;
  platform.section =
      read_section(reader, reader.required(node, "platform", "section"), "platform.section");
  platform.material =
      read_material(reader, reader.required(node, "platform", "material"), "platform.material");
  if (const YAML::Node hub = node["hub"]) {
    platform.hub = read_platform_point(reader, hub, "platform.hub");
  }
  return platform;
}

spm::Design read_design(const Reader& reader, const YAML::Node& root, const std::string& source,
                        std::vector<std::string>* warnings) {
  if (!root || root.IsNull()) {
    reader.fail(YAML::Mark(), "", "the design file is empty; expected a mapping of design keys");
  }
  // `robot:` is optional here (a design file without it is a spherical one); the command line
  // routes other robots to their own readers (apps/robots.cpp). It is checked before the keys,
  // so that another robot's file read here is named as such, not by its first unknown key.
  if (root.IsMap() && root["robot"] &&
      reader.text(root["robot"], "robot", "spherical-3rrr") != "spherical-3rrr") {
    reader.fail(root["robot"].Mark(), "robot",
                "expected spherical-3rrr (a spherical design; another robot's file needs its own "
                "reader), got " +
                    sys::quoted(root["robot"].Scalar()));
  }
  reader.mapping(root, "",
                 {"name", "legs", "angles", "proximal", "distal", "actuator", "actuation",
                  "beam_theory", "tool", "robot", "platform", "mode"});
  spm::Design design;
  // The name reaches JSON, CSV, pictures and terminals: printable UTF-8, one line, bounded.
  if (root["name"]) {
    design.name = reader.text(root["name"], "name", "a name");
    if (!sys::is_printable_text(design.name) || design.name.size() > 200) {
      reader.fail(root["name"].Mark(), "name",
                  "expected printable UTF-8 text of at most 200 bytes on one line, got " +
                      sys::quoted(design.name));
    }
  } else {
    design.name = sys::escaped(source, 200);
  }
  if (root["legs"]) {
    const double legs = reader.number(root["legs"], "legs", "-");
    if (legs != std::floor(legs) || legs < 1 || legs > 64) {
      reader.fail(root["legs"].Mark(), "legs",
                  "expected an integer in [1, 64], got " + sys::quoted(root["legs"].Scalar()));
    }
    design.legs = static_cast<int>(legs);
  }
  const YAML::Node angles = reader.mapping(reader.required(root, "", "angles"), "angles",
                                           {"alpha1", "alpha2", "beta1", "beta2"});
  const auto angle = [&](const char* name) {
    return reader.quantity(reader.required(angles, "angles", name), std::string("angles.") + name,
                           QuantityKind::angle);
  };
  design.alpha1 = angle("alpha1");
  design.alpha2 = angle("alpha2");
  design.beta1 = angle("beta1");
  design.beta2 = angle("beta2");
  design.proximal = read_link(reader, reader.required(root, "", "proximal"), "proximal");
  design.distal = read_link(reader, reader.required(root, "", "distal"), "distal");
  const YAML::Node actuator =
      reader.mapping(reader.required(root, "", "actuator"), "actuator", {"stiffness"});
  design.actuator_stiffness =
      reader.quantity(reader.required(actuator, "actuator", "stiffness"), "actuator.stiffness",
                      QuantityKind::torsional_stiffness);
  if (const YAML::Node tool = root["tool"]) {
    reader.mapping(tool, "tool", {"point"});
    design.tool_point =
        read_platform_point(reader, reader.required(tool, "tool", "point"), "tool.point");
  }
  if (const YAML::Node platform = root["platform"]) {
    design.platform = read_platform(reader, platform);
  }

  design.actuation.assign(design.legs, spm::Actuation::base);
  if (const YAML::Node actuation = root["actuation"]) {
    if (actuation.IsSequence()) {
      if (static_cast<int>(actuation.size()) != design.legs) {
        reader.fail(actuation.Mark(), "actuation",
                    "expected base, middle or a list of " + std::to_string(design.legs) +
                        " of them (one per leg), got a list of " +
                        std::to_string(actuation.size()));
      }
      for (int leg = 0; leg < design.legs; ++leg) {
        design.actuation[leg] =
            read_actuation(reader, actuation[leg], "actuation[" + std::to_string(leg + 1) + "]");
      }
    } else {
      design.actuation.assign(design.legs, read_actuation(reader, actuation, "actuation"));
    }
  }
  if (const YAML::Node mode = root["mode"]) {
    design.working_mode = detail::read_working_mode(
        reader, mode, [&](const std::string& text) { return spm::working_mode_for(design, text); });
  }
  if (const YAML::Node theory = root["beam_theory"]) {
    design.beam_theory = detail::read_beam_theory(reader, theory, "beam_theory");
  }
  // Whole-design checks; the quantity named by the library is a key path ("angles.alpha1",
  // "proximal.shear_factor", ...): report it at that key when the file has it.
  detail::located_document_check(reader, root, [&] {
    spm::check_design_ranges(design);
    spm::validate_design(design);
  });
  if (warnings != nullptr) {
    for (const spm::DesignWarning& warning : spm::design_warnings(design)) {
      const YAML::Node at = locate(root, warning.key).first;
      warnings->push_back(reader.location(reader.where(at)) + ": warning: key '" + warning.key +
                          "': " + warning.message);
    }
  }
  return design;
}

}  // namespace

spm::Design detail::read_design_document(const Reader& reader, const YAML::Node& root,
                                         const std::string& source,
                                         std::vector<std::string>* warnings) {
  return read_design(reader, root, source, warnings);
}

spm::Design parse_design(const std::string& text, const std::string& source,
                         std::vector<std::string>* warnings) {
  return detail::read_document<spm::Design>(text, source, "design",
                                            [&](const Reader& reader, const YAML::Node& root) {
                                              return read_design(reader, root, source, warnings);
                                            });
}

spm::Design load_design(const std::string& path, std::vector<std::string>* warnings) {
  std::string text;
  try {
    text = read_text_file(path, "the design file");
  } catch (const InputFileError& error) {
    throw DesignFileError(error.what());
  }
  return parse_design(text, path, warnings);
}

}  // namespace msa::io
