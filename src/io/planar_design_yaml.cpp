// The planar 3-RRR design-file reader (docs/planar-3rrr.md, section 8), on the validating YAML
// reader shared with the spherical design files (yaml_reader.hpp). The section and material
// readers follow design_yaml.cpp's, with the planar names of a rectangle's sides (width in the
// plane, height out of it).
#include "msa/io/planar_design_yaml.hpp"

#include "design_documents.hpp"
#include "schema_parts.hpp"
#include "yaml_reader.hpp"

#include <yaml-cpp/yaml.h>

#include <array>
#include <optional>
#include <string>
#include <utility>

#include "msa/errors.hpp"
#include "msa/io/input_file.hpp"
#include "msa/io/quantity.hpp"
#include "msa/sys/text.hpp"

namespace msa::io {

namespace {

using detail::locate;
using detail::read_choice;
using detail::read_material;
using detail::read_section;
using detail::Reader;

double read_length(const Reader& reader, const YAML::Node& map, const std::string& parent,
                   const std::string& name) {
  const std::string key = Reader::join_key(parent, name);
  const YAML::Node node = reader.required(map, parent, name);
  const double value = reader.quantity(node, key, QuantityKind::length);
  reader.located(node, key, [&] {
    require_in_range(key, value, planar::kMinLength, planar::kMaxLength, "m");
    return 0;
  });
  return value;
}

// A link: its length, section and material (the design's top-level material when absent).
planar::LinkDesign read_link(const Reader& reader, const YAML::Node& node, const std::string& key,
                             const std::optional<Material>& default_material) {
  reader.mapping(node, key, {"length", "section", "material"});
  planar::LinkDesign link;
  link.length = read_length(reader, node, key, "length");
  link.section = read_section(reader, reader.required(node, key, "section"), key + ".section",
                              detail::kPlanarSectionKeys);
  if (node["material"] || !default_material) {
    link.material =
        read_material(reader, reader.required(node, key, "material"), key + ".material");
  } else {
    link.material = *default_material;
  }
  return link;
}

planar::Actuation read_actuation(const Reader& reader, const YAML::Node& node,
                                 const std::string& key) {
  return read_choice<planar::Actuation>(
      reader, node, key,
      {{"base", planar::Actuation::base}, {"middle", planar::Actuation::middle}});
}

std::array<double, planar::kLegs> read_angles(const Reader& reader, const YAML::Node& node,
                                              const std::string& key) {
  if (!node.IsSequence() || node.size() != planar::kLegs) {
    reader.fail(reader.where(node), key,
                "expected a list of three angles, one per leg (deg, or with a unit: " +
                    unit_names(QuantityKind::angle) + ")");
  }
  std::array<double, planar::kLegs> angles{};
  for (int i = 0; i < planar::kLegs; ++i) {
    angles[i] =
        reader.quantity(node[i], key + "[" + std::to_string(i + 1) + "]", QuantityKind::angle);
  }
  return angles;
}

}  // namespace

planar::Design detail::read_planar_design_document(const Reader& reader, const YAML::Node& root,
                                                   const std::string& source) {
  if (!root || root.IsNull()) {
    reader.fail(YAML::Mark(), "", "the design file is empty; expected a mapping of design keys");
  }
  // `robot:` first, so that another robot's file read here is named as such, not by its first
  // unknown key.
  if (root.IsMap()) {
    const YAML::Node robot = reader.required(root, "", "robot");
    const std::string robot_name = reader.text(robot, "robot", kPlanarRobotName);
    if (robot_name != kPlanarRobotName) {
      reader.fail(robot.Mark(), "robot",
                  std::string("expected ") + kPlanarRobotName + ", got " + sys::quoted(robot_name));
    }
  }
  reader.mapping(root, "",
                 {"robot", "name", "base_radius", "platform_radius", "base_angles",
                  "platform_angles", "proximal", "distal", "material", "actuator_stiffness",
                  "passive_stiffness", "actuation", "mode", "beam_theory"});
  planar::Design design = planar::default_design();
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
  design.base_radius = read_length(reader, root, "", "base_radius");
  design.platform_radius = read_length(reader, root, "", "platform_radius");
  if (root["base_angles"]) {
    design.base_angles = read_angles(reader, root["base_angles"], "base_angles");
  }
  if (root["platform_angles"]) {
    design.platform_angles = read_angles(reader, root["platform_angles"], "platform_angles");
  }
  std::optional<Material> material;
  if (root["material"]) {
    material = read_material(reader, root["material"], "material");
  }
  design.proximal = read_link(reader, reader.required(root, "", "proximal"), "proximal", material);
  design.distal = read_link(reader, reader.required(root, "", "distal"), "distal", material);
  const YAML::Node k = reader.required(root, "", "actuator_stiffness");
  design.actuator_stiffness =
      reader.quantity(k, "actuator_stiffness", QuantityKind::torsional_stiffness);
  reader.located(k, "actuator_stiffness", [&] {
    require_in_range("actuator_stiffness", design.actuator_stiffness, planar::kMinActuatorStiffness,
                     planar::kMaxActuatorStiffness, "N m/rad");
    return 0;
  });
  if (const YAML::Node passive = root["passive_stiffness"]) {
    design.passive_joint_stiffness =
        reader.quantity(passive, "passive_stiffness", QuantityKind::torsional_stiffness);
    reader.located(passive, "passive_stiffness", [&] {
      require_in_range("passive_stiffness", design.passive_joint_stiffness, 0.0,
                       planar::kMaxActuatorStiffness, "N m/rad");
      return 0;
    });
  }
  design.actuation.fill(planar::Actuation::base);
  if (const YAML::Node actuation = root["actuation"]) {
    if (actuation.IsSequence()) {
      if (actuation.size() != planar::kLegs) {
        reader.fail(actuation.Mark(), "actuation",
                    "expected base, middle or a list of 3 of them (one per leg), got a list of " +
                        std::to_string(actuation.size()));
      }
      for (int leg = 0; leg < planar::kLegs; ++leg) {
        design.actuation[leg] =
            read_actuation(reader, actuation[leg], "actuation[" + std::to_string(leg + 1) + "]");
      }
    } else {
      design.actuation.fill(read_actuation(reader, actuation, "actuation"));
    }
  }
  if (const YAML::Node mode = root["mode"]) {
    design.working_mode = detail::read_working_mode(
        reader, mode, [](const std::string& text) { return planar::parse_working_mode(text); });
  }
  if (const YAML::Node theory = root["beam_theory"]) {
    design.beam_theory = detail::read_beam_theory(reader, theory, "beam_theory");
  }
  // Whole-design checks (e.g. a timoshenko beam on a custom section without a shear factor):
  // the library names the key path, reported at that key, or as deep as the file has it.
  detail::located_document_check(reader, root, [&] {
    planar::check_design_ranges(design);
    planar::validate_design(design);
  });
  return design;
}

planar::Design parse_planar_design(const std::string& text, const std::string& source) {
  return detail::read_document<planar::Design>(
      text, source, "design", [&](const Reader& reader, const YAML::Node& root) {
        return detail::read_planar_design_document(reader, root, source);
      });
}

planar::Design load_planar_design(const std::string& path) {
  std::string text;
  try {
    text = read_text_file(path, "the design file");
  } catch (const InputFileError& error) {
    throw DesignFileError(error.what());
  }
  return parse_planar_design(text, path);
}

}  // namespace msa::io
