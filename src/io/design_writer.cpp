// Writing a Design back as a design file (docs/design-file.md): the inverse of parse_design.
#include <charconv>
#include <nlohmann/json.hpp>
#include <string>

#include "msa/constants.hpp"
#include "msa/io/design_yaml.hpp"
#include "msa/io/mechanism_yaml.hpp"
#include "msa/spm/design.hpp"
#include "msa/spm/kinematics.hpp"
#include "yaml_writer.hpp"

namespace msa::io {

namespace {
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

Tree section_tree(const Section& s, const detail::SectionKeys& keys = {}) {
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

Tree material_tree(const Material& m) {
  Tree material;
  material["E"] = m.youngs_modulus;
  material["nu"] = m.poisson_ratio;
  if (m.density != 0.0) {
    material["density"] = m.density;
  }
  return material;
}

Tree link_tree(const spm::LinkDesign& link) {
  return Tree{{"radius", link.radius},
              {"section", section_tree(link.section)},
              {"material", material_tree(link.material)}};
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
  // Written when the design has one (a study's optimum: its mode), as the planar writer does.
  if (!d.working_mode.empty()) {
    t["mode"] = spm::to_string(d.working_mode);
  }
  t["beam_theory"] = to_string(d.beam_theory);
  if (!d.tool_point.isZero()) {
    t["tool"] = Tree{{"point", {d.tool_point(0), d.tool_point(1), d.tool_point(2)}}};
  }
  // A rigid platform is the default and is written as before, without the key.
  if (spm::has_elastic_platform(d)) {
    Tree platform{{"type", "elastic"},
                  {"section", section_tree(d.platform.section)},
                  {"material", material_tree(d.platform.material)}};
    if (d.platform.hub) {
      const Vector3d& hub = *d.platform.hub;
      platform["hub"] = Tree{hub(0), hub(1), hub(2)};
    }
    t["platform"] = platform;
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
    const auto flow_mapping = [](const Tree& mapping) {
      std::string text = "{";
      bool first = true;
      for (const auto& [k, v] : mapping.items()) {
        text += (first ? "" : ", ") + k + ": " + scalar(v);
        first = false;
      }
      return text + "}";
    };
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
    out += " " + scalar(value) + "\n";
  }
}

}  // namespace

namespace detail {

Tree section_yaml_tree(const Section& section, const SectionKeys& keys) {
  return section_tree(section, keys);
}

Tree angle_yaml(double radians) {
  return angle(radians);
}

Tree material_yaml_tree(const Material& material) {
  spm::LinkDesign link;
  link.material = material;
  return link_tree(link)["material"];
}

void emit_yaml(const Tree& tree, std::string& out) {
  emit(tree, 0, out);
}

}  // namespace detail

std::string design_to_yaml(const spm::Design& design) {
  std::string out = "# written by msa-stiffness (SI units; angles in deg unless marked rad)\n";
  emit(design_tree(design), 0, out);
  return out;
}

std::string mechanism_to_yaml(const spm::Design& design, const Matrix3d& Q,
                              const std::vector<double>& theta, bool output_at_tool_point) {
  Tree t;
  t["kind"] = "mechanism";
  t["name"] = mechanism_name_at_pose(design.name);  // within the reader's limit
  t["beam_theory"] = to_string(design.beam_theory);
  Tree materials;
  materials["proximal"] = link_tree(design.proximal)["material"];
  materials["distal"] = link_tree(design.distal)["material"];
  const bool elastic = spm::has_elastic_platform(design);
  if (elastic) {
    materials["platform"] = material_tree(design.platform.material);
  }
  t["materials"] = materials;
  t["sections"] = Tree{{"proximal", section_tree(design.proximal.section)},
                       {"distal", section_tree(design.distal.section)}};
  if (elastic) {
    t["sections"]["platform"] = section_tree(design.platform.section);
  }
  // (+ 0.0 writes a negative zero as 0.)
  const auto point = [](const Vector3d& p) { return Tree{p(0) + 0.0, p(1) + 0.0, p(2) + 0.0}; };
  Tree nodes;
  Tree elements = Tree::array();
  std::vector<std::string> ground;
  const double R1 = design.proximal.radius;
  const double R2 = design.distal.radius;
  nodes["O"] = point(Vector3d::Zero());
  // An elastic platform (M34): spokes from each joint 5-6 to the hub, the hub rigid to O.
  const Vector3d hub = Q * (elastic ? spm::platform_hub(design) : Vector3d::Zero());
  const bool hub_at_centre = hub.isZero(1e-12 * R2);
  const std::string hub_name = hub_at_centre ? "O" : "platform hub";
  if (elastic && !hub_at_centre) {
    nodes[hub_name] = point(hub);
  }
  for (int leg = 0; leg < design.legs; ++leg) {
    // The chain of leg_model (docs/model.md, M21), with the rigid segment R1 w -> R2 w explicit.
    const std::string n = std::to_string(leg + 1);
    const spm::LegGeometry g =
        spm::leg_geometry(design, leg, Q, theta[static_cast<std::size_t>(leg)]);
    const Vector3d& u = g.u;
    const Vector3d& w = g.w;
    const Vector3d& v = g.v;
    const bool base_actuated =
        design.actuation[static_cast<std::size_t>(leg)] == spm::Actuation::base;
    nodes["base " + n] = point(R1 * u);
    nodes["proximal " + n + " start"] = point(R1 * u);
    nodes["proximal " + n + " end"] = point(R1 * w);
    nodes["distal " + n + " start"] = point(R1 * w);
    nodes["distal " + n + " end"] = point(R2 * v);
    nodes["platform " + n] = point(R2 * v);
    ground.push_back("base " + n);
    const auto revolute = [&](const std::string& name, const std::string& from,
                              const std::string& to, const Vector3d& axis, double k) {
      Tree joint{{"type", "joint"}, {"name", name}, {"joint", "revolute"},
                 {"from", from},    {"to", to},     {"axis", point(axis)}};
      if (k > 0.0) {
        joint["stiffness"] = k;
      }
      elements.push_back(joint);
    };
    revolute("joint 1-2 leg " + n, "base " + n, "proximal " + n + " start", u,
             base_actuated ? design.actuator_stiffness : 0.0);
    elements.push_back(Tree{{"type", "arc"},
                            {"name", "proximal link " + n},
                            {"from", "proximal " + n + " start"},
                            {"to", "proximal " + n + " end"},
                            {"centre", point(Vector3d::Zero())},
                            {"section", "proximal"},
                            {"material", "proximal"}});
    revolute("joint 3-4 leg " + n, "proximal " + n + " end", "distal " + n + " start", w,
             base_actuated ? 0.0 : design.actuator_stiffness);
    std::string arc_start = "distal " + n + " start";
    if (R1 != R2) {
      arc_start = "distal " + n + " arc start";
      nodes[arc_start] = point(R2 * w);
      elements.push_back(Tree{{"type", "rigid"},
                              {"name", "segment " + n},
                              {"from", "distal " + n + " start"},
                              {"to", arc_start}});
    }
    elements.push_back(Tree{{"type", "arc"},
                            {"name", "distal link " + n},
                            {"from", arc_start},
                            {"to", "distal " + n + " end"},
                            {"centre", point(Vector3d::Zero())},
                            {"section", "distal"},
                            {"material", "distal"}});
    revolute("joint 5-6 leg " + n, "distal " + n + " end", "platform " + n, v, 0.0);
    if (elastic) {
      // The section's y axis: the platform axis, made normal to the spoke by the reader
      // (straight_beam_frame), as platform_spoke_frame.
      elements.push_back(Tree{{"type", "beam"},
                              {"name", "platform spoke " + n},
                              {"from", "platform " + n},
                              {"to", hub_name},
                              {"section", "platform"},
                              {"material", "platform"},
                              {"y", point(Q.col(2))}});
    } else {
      elements.push_back(Tree{
          {"type", "rigid"}, {"name", "platform " + n}, {"from", "platform " + n}, {"to", "O"}});
    }
  }
  if (elastic && !hub_at_centre) {
    elements.push_back(
        Tree{{"type", "rigid"}, {"name", "platform hub"}, {"from", hub_name}, {"to", "O"}});
  }
  // The tool point: a node rigid to O (one body with the platform), the output instead of O.
  std::string output = "O";
  if (output_at_tool_point && !design.tool_point.isZero()) {
    output = "tool";
    nodes[output] = point(Q * design.tool_point);
    elements.push_back(Tree{{"type", "rigid"}, {"name", "tool"}, {"from", "O"}, {"to", output}});
  }
  t["nodes"] = nodes;
  t["ground"] = ground;
  t["output"] = output;
  t["elements"] = elements;
  std::string out =
      "# written by msa-stiffness: the robot at one pose as a mechanism file (SI units)\n";
  emit(t, 0, out);
  return out;
}

std::string design_to_json(const spm::Design& design) {
  return design_tree(design).dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

}  // namespace msa::io
