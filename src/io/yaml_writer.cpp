// Writing YAML as every design and mechanism file writer does (src/io/yaml_writer.hpp): shared by
// the robots' writers (design_writer.cpp, planar_design_writer.cpp) and structure_writer.cpp.
#include "yaml_writer.hpp"

#include <charconv>
#include <string>

#include "msa/constants.hpp"

namespace msa::io::detail {

using Tree = nlohmann::ordered_json;

// An angle (rad) in degrees when the reader's conversion (deg * pi/180) gives it back exactly,
// otherwise as "X rad" (exact: the rad factor is 1).
Tree angle_yaml(double radians) {
  const double degrees = radians / kDegree;
  if (degrees * kDegree == radians) {
    return degrees;
  }
  char buffer[64];
  const auto [end, error] = std::to_chars(buffer, buffer + sizeof(buffer), radians);
  return std::string(buffer, error == std::errc() ? end : buffer) + " rad";
}

Tree section_yaml_tree(const Section& s, const SectionKeys& keys) {
  Tree t;
  t["shape"] = to_string(s.shape);
  switch (s.shape) {
    case SectionShape::rectangle:
      t[keys.radial] = s.dimensions[0];
      t[keys.normal] = s.dimensions[1];
      break;
    case SectionShape::circle:
      t["diameter"] = s.dimensions[0];
      break;
    case SectionShape::tube:
      t["outer_diameter"] = s.dimensions[0];
      t["wall"] = s.dimensions[1];
      break;
    case SectionShape::custom:
      t["A"] = s.area;
      t[keys.inertia_radial] = s.inertia_radial;
      t[keys.inertia_normal] = s.inertia_normal;
      t["J"] = s.torsion_constant;
      break;
  }
  if (s.shear_factor_given) {
    t["shear_factor"] = s.shear_factor;
  }
  return t;
}

Tree material_yaml_tree(const Material& m) {
  Tree material;
  material["E"] = m.youngs_modulus;
  material["nu"] = m.poisson_ratio;
  if (m.density != 0.0) {
    material["density"] = m.density;
  }
  return material;
}

namespace {

// A scalar or a list of scalars as YAML: floating-point numbers as their shortest exact decimal
// ("2e+09", not JSON's "2000000000.0").
std::string yaml_scalar(const Tree& value) {
  if (value.is_number_float()) {
    char buffer[64];
    const double x = value.get<double>();
    const auto [end, error] = std::to_chars(buffer, buffer + sizeof(buffer), x);
    return std::string(buffer, error == std::errc() ? end : buffer);
  }
  if (value.is_array()) {
    std::string list = "[";
    for (const Tree& item : value) {
      list += (list.size() > 1 ? ", " : "") + yaml_scalar(item);
    }
    return list + "]";
  }
  return value.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

std::string flow_mapping(const Tree& mapping) {
  std::string text = "{";
  bool first = true;
  for (const auto& [k, v] : mapping.items()) {
    text += (first ? "" : ", ") + k + ": " + yaml_scalar(v);
    first = false;
  }
  return text + "}";
}

// YAML from the tree: mappings in block style, a mapping of scalars (a section, a material) and
// lists in flow style; numbers as JSON writes them (shortest exact), strings double-quoted
// (JSON's escapes are YAML's).
void emit_yaml_at(const Tree& node, int indent, std::string& out) {
  for (const auto& [key, value] : node.items()) {
    out.append(static_cast<std::size_t>(indent), ' ');
    out += key + ":";
    bool flat = value.is_object();
    if (value.is_object()) {
      for (const auto& [k, v] : value.items()) {
        flat = flat && !v.is_structured();
        (void)k;
      }
    }
    if (value.is_object() && !flat) {
      out += "\n";
      emit_yaml_at(value, indent + 2, out);
      continue;
    }
    if (flat) {
      out += " " + flow_mapping(value) + "\n";
      continue;
    }
    if (value.is_array() && !value.empty() && value.front().is_object()) {
      // A list of mappings (a mechanism's elements): one flow mapping per line.
      out += "\n";
      for (const Tree& item : value) {
        out.append(static_cast<std::size_t>(indent) + 2, ' ');
        out += "- " + flow_mapping(item) + "\n";
      }
      continue;
    }
    out += " " + yaml_scalar(value) + "\n";
  }
}

}  // namespace

void emit_yaml(const Tree& tree, std::string& out) {
  emit_yaml_at(tree, 0, out);
}

}  // namespace msa::io::detail
