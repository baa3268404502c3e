// Writing a Design back as a design file (docs/design-file.md): the inverse of parse_design.
#include <charconv>
#include <nlohmann/json.hpp>
#include <string>

#include "msa/io/design_yaml.hpp"

namespace msa::io {

namespace {

constexpr double kDegree = 3.14159265358979323846 / 180.0;
using Tree = nlohmann::ordered_json;

// An angle (rad) in degrees when the reader's conversion (deg * pi/180) gives it back exactly,
// otherwise as "X rad" (exact: the rad factor is 1).
Tree angle(double radians) {
  const double degrees = radians / kDegree;
  if (degrees * kDegree == radians) {
    return degrees;
  }
  char buffer[64];
  const auto [end, error] = std::to_chars(buffer, buffer + sizeof(buffer), radians);
  return std::string(buffer, error == std::errc() ? end : buffer) + " rad";
}

Tree section_tree(const Section& s) {
  Tree t;
  t["shape"] = to_string(s.shape);
  switch (s.shape) {
    case SectionShape::rectangle:
      t["radial"] = s.dimensions[0];
      t["normal"] = s.dimensions[1];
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
      t["I_radial"] = s.inertia_radial;
      t["I_normal"] = s.inertia_normal;
      t["J"] = s.torsion_constant;
      break;
  }
  if (s.shear_factor_given) {
    t["shear_factor"] = s.shear_factor;
  }
  return t;
}

Tree link_tree(const spm::LinkDesign& link) {
  Tree material;
  material["E"] = link.material.youngs_modulus;
  material["nu"] = link.material.poisson_ratio;
  if (link.material.density != 0.0) {
    material["density"] = link.material.density;
  }
  return Tree{
      {"radius", link.radius}, {"section", section_tree(link.section)}, {"material", material}};
}

Tree design_tree(const spm::Design& d) {
  Tree t;
  t["name"] = d.name;
  t["legs"] = d.legs;
  t["angles"] = Tree{{"alpha1", angle(d.alpha1)},
                     {"alpha2", angle(d.alpha2)},
                     {"beta1", angle(d.beta1)},
                     {"beta2", angle(d.beta2)}};
  t["proximal"] = link_tree(d.proximal);
  t["distal"] = link_tree(d.distal);
  t["actuator"] = Tree{{"stiffness", d.actuator_stiffness}};
  bool uniform = true;
  for (const spm::Actuation a : d.actuation) {
    uniform = uniform && a == d.actuation.front();
  }
  if (uniform && !d.actuation.empty()) {
    t["actuation"] = spm::to_string(d.actuation.front());
  } else {
    Tree list = Tree::array();
    for (const spm::Actuation a : d.actuation) {
      list.push_back(spm::to_string(a));
    }
    t["actuation"] = list;
  }
  t["beam_theory"] = to_string(d.beam_theory);
  if (!d.tool_point.isZero()) {
    t["tool"] = Tree{{"point", {d.tool_point(0), d.tool_point(1), d.tool_point(2)}}};
  }
  return t;
}

// A scalar or a list of scalars as YAML: floating-point numbers as their shortest exact decimal
// ("2e+09", not JSON's "2000000000.0").
std::string scalar(const Tree& value) {
  if (value.is_number_float()) {
    char buffer[64];
    const double x = value.get<double>();
    const auto [end, error] = std::to_chars(buffer, buffer + sizeof(buffer), x);
    return std::string(buffer, error == std::errc() ? end : buffer);
  }
  if (value.is_array()) {
    std::string list = "[";
    for (const Tree& item : value) {
      list += (list.size() > 1 ? ", " : "") + scalar(item);
    }
    return list + "]";
  }
  return value.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

// YAML from the tree: mappings in block style, a mapping of scalars (a section, a material) and
// lists in flow style; numbers as JSON writes them (shortest exact), strings double-quoted
// (JSON's escapes are YAML's).
void emit(const Tree& node, int indent, std::string& out) {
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
      emit(value, indent + 2, out);
      continue;
    }
    if (flat) {
      out += " {";
      bool first = true;
      for (const auto& [k, v] : value.items()) {
        out += (first ? "" : ", ") + k + ": " + scalar(v);
        first = false;
      }
      out += "}\n";
      continue;
    }
    out += " " + scalar(value) + "\n";
  }
}

}  // namespace

std::string design_to_yaml(const spm::Design& design) {
  std::string out = "# written by msa-stiffness (SI units; angles in deg unless marked rad)\n";
  emit(design_tree(design), 0, out);
  return out;
}

std::string design_to_json(const spm::Design& design) {
  return design_tree(design).dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

}  // namespace msa::io
