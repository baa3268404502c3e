// Writing a Design back as a design file (docs/design-file.md): the inverse of parse_design.
#include <nlohmann/json.hpp>
#include <string>

#include "msa/io/design_yaml.hpp"
#include "msa/io/mechanism_yaml.hpp"
#include "msa/spm/design.hpp"
#include "msa/spm/kinematics.hpp"
#include "yaml_writer.hpp"

namespace msa::io {

namespace {
using Tree = nlohmann::ordered_json;

// The writers' shared pieces (yaml_writer.hpp), under the names this file has always used.
Tree angle(double radians) {
  return detail::angle_yaml(radians);
}
Tree section_tree(const Section& s) {
  return detail::section_yaml_tree(s);
}
Tree material_tree(const Material& m) {
  return detail::material_yaml_tree(m);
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

}  // namespace

std::string design_to_yaml(const spm::Design& design) {
  std::string out = "# written by msa-stiffness (SI units; angles in deg unless marked rad)\n";
  detail::emit_yaml(design_tree(design), out);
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
  detail::emit_yaml(t, out);
  return out;
}

std::string design_to_json(const spm::Design& design) {
  return design_tree(design).dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

}  // namespace msa::io
