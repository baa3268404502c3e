#include "msa/io/design_yaml.hpp"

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
#include "msa/sys/text.hpp"

namespace msa::io {

namespace {

using detail::Reader;

std::optional<double> optional_shear_factor(const Reader& reader, const YAML::Node& section,
                                            const std::string& key) {
  if (!section["shear_factor"]) {
    return std::nullopt;
  }
  return reader.quantity(section["shear_factor"], key + ".shear_factor",
                         QuantityKind::dimensionless);
}

Section read_section(const Reader& reader, const YAML::Node& node, const std::string& key) {
  if (!node.IsMap()) {
    reader.mapping(node, key, {"shape"});
  }
  const YAML::Node shape_node = reader.required(node, key, "shape");
  const std::string shape = reader.text(shape_node, key + ".shape", "a section shape");
  const auto field = [&](const char* name, QuantityKind kind) {
    return reader.quantity(reader.required(node, key, name), key + "." + name, kind);
  };
  if (shape == "rectangle") {
    reader.mapping(node, key, {"shape", "radial", "normal", "shear_factor"});
    const double radial = field("radial", QuantityKind::length);
    const double normal = field("normal", QuantityKind::length);
    const auto k = optional_shear_factor(reader, node, key);
    return reader.located(node, key, [&] { return rectangle_section(radial, normal, k); });
  }
  if (shape == "circle") {
    reader.mapping(node, key, {"shape", "diameter", "shear_factor"});
    const double diameter = field("diameter", QuantityKind::length);
    const auto k = optional_shear_factor(reader, node, key);
    return reader.located(node, key, [&] { return circle_section(diameter, k); });
  }
  if (shape == "tube") {
    reader.mapping(node, key, {"shape", "outer_diameter", "wall", "shear_factor"});
    const double outer = field("outer_diameter", QuantityKind::length);
    const double wall = field("wall", QuantityKind::length);
    const auto k = optional_shear_factor(reader, node, key);
    return reader.located(node, key, [&] { return tube_section(outer, wall, k); });
  }
  if (shape == "custom") {
    reader.mapping(node, key, {"shape", "A", "I_radial", "I_normal", "J", "shear_factor"});
    const double area = field("A", QuantityKind::area);
    const double i_radial = field("I_radial", QuantityKind::second_moment);
    const double i_normal = field("I_normal", QuantityKind::second_moment);
    const double torsion = field("J", QuantityKind::second_moment);
    const auto k = optional_shear_factor(reader, node, key);
    return reader.located(node, key,
                          [&] { return custom_section(area, i_radial, i_normal, torsion, k); });
  }
  reader.fail(shape_node.Mark(), key + ".shape",
              "expected one of rectangle, circle, tube, custom, got " + sys::quoted(shape));
}

Material read_material(const Reader& reader, const YAML::Node& node, const std::string& key) {
  if (node.IsScalar()) {
    const std::string name = node.Scalar();
    return reader.located(node, key, [&] { return material_preset(name); });
  }
  reader.mapping(node, key, {"E", "nu", "density"});
  const double E =
      reader.quantity(reader.required(node, key, "E"), key + ".E", QuantityKind::modulus);
  const double nu =
      reader.quantity(reader.required(node, key, "nu"), key + ".nu", QuantityKind::dimensionless);
  const double density =
      node["density"] ? reader.quantity(node["density"], key + ".density", QuantityKind::density)
                      : 0.0;
  return reader.located(node, key, [&] {
    require_in_range("E", E, kMinYoungsModulus, kMaxYoungsModulus, "Pa");
    if (node["density"]) {
      require_in_range("density", density, kMinDensity, kMaxDensity, "kg/m^3");
    }
    return make_material(E, nu, density);
  });
}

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
  const std::string value = reader.text(node, key, "base or middle");
  if (value == "base") {
    return spm::Actuation::base;
  }
  if (value == "middle") {
    return spm::Actuation::middle;
  }
  reader.fail(node.Mark(), key, "expected base or middle, got " + sys::quoted(value));
}

// The node at a dotted key path, as deep as the file has it; whether the whole path was found.
std::pair<YAML::Node, bool> locate(const YAML::Node& root, const std::string& path) {
  YAML::Node at = root;
  std::string remaining = path;
  while (!remaining.empty()) {
    const std::size_t dot = remaining.find('.');
    const std::string head = remaining.substr(0, dot);
    YAML::Node next = at.IsMap() ? at[head] : YAML::Node();
    if (!next) {
      break;
    }
    // reset(), not operator=: assigning a yaml-cpp node writes into the tree it refers to.
    at.reset(next);
    remaining = dot == std::string::npos ? "" : remaining.substr(dot + 1);
  }
  return {at, remaining.empty()};
}

spm::Design read_design(const Reader& reader, const YAML::Node& root, const std::string& source,
                        std::vector<std::string>* warnings) {
  if (!root || root.IsNull()) {
    reader.fail(YAML::Mark(), "", "the design file is empty; expected a mapping of design keys");
  }
  reader.mapping(root, "",
                 {"name", "legs", "angles", "proximal", "distal", "actuator", "actuation",
                  "beam_theory", "tool"});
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
    const YAML::Node point = reader.required(tool, "tool", "point");
    if (!point.IsSequence() || point.size() != 3) {
      reader.fail(reader.where(point), "tool.point",
                  "expected a list [x, y, z] of three lengths in the platform frame (m, or with a "
                  "unit: " +
                      unit_names(QuantityKind::length) + ")");
    }
    for (int k = 0; k < 3; ++k) {
      const std::string key = "tool.point[" + std::to_string(k + 1) + "]";
      const double value = reader.quantity(point[k], key, QuantityKind::length);
      if (!(std::abs(value) <= spm::kMaxToolDistance)) {
        reader.fail(point[k].Mark(), key,
                    "expected a length within +-" + engineering(spm::kMaxToolDistance) +
                        " m, got " + sys::escaped(point[k].Scalar()));
      }
      design.tool_point(k) = value;
    }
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
  if (const YAML::Node theory = root["beam_theory"]) {
    const std::string value = reader.text(theory, "beam_theory", "euler-bernoulli or timoshenko");
    if (value == "timoshenko") {
      design.beam_theory = BeamTheory::timoshenko;
    } else if (value == "euler-bernoulli") {
      design.beam_theory = BeamTheory::euler_bernoulli;
    } else {
      reader.fail(theory.Mark(), "beam_theory",
                  "expected euler-bernoulli or timoshenko, got " + sys::quoted(value));
    }
  }
  // Whole-design checks; the quantity named by the library is a key path ("angles.alpha1",
  // "proximal.shear_factor", ...): report it at that key when the file has it.
  try {
    spm::check_design_ranges(design);
    spm::validate_design(design);
  } catch (const InvalidInput& error) {
    const auto [at, found] = locate(root, error.quantity());
    reader.fail(reader.where(at), error.quantity(),
                "expected " + error.expected() + ", got " +
                    (found ? Reader::as_written(at, error.got()) : error.got()));
  }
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
  const Reader reader(source);
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::ParserException& error) {
    reader.fail(error.mark, "", "malformed YAML: " + error.msg);
  }
  try {
    return read_design(reader, root, source, warnings);
  } catch (const YAML::Exception& error) {
    reader.fail(error.mark, "", "malformed design: " + error.msg);
  }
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
