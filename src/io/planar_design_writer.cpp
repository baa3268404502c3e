// Writing planar 3-RRR designs: as a design file (docs/planar-3rrr.md, section 8; the inverse of
// parse_planar_design), and at one pose as a mechanism file (docs/mechanism-file.md): the chains
// of planar::leg_model as named elements, so that its stiffness is the robot's K_C.
#include <string>
#include <vector>

#include "msa/io/mechanism_yaml.hpp"
#include "msa/io/planar_design_yaml.hpp"
#include "msa/planar/stiffness.hpp"
#include "yaml_writer.hpp"

namespace msa::io {

namespace {

// The design's keys as the planar design file names them (docs/planar-3rrr.md, section 8).
nlohmann::ordered_json planar_design_tree(const planar::Design& d) {
  using Tree = nlohmann::ordered_json;
  const auto angles = [](const std::array<double, planar::kLegs>& values) {
    Tree list = Tree::array();
    for (const double a : values) {
      list.push_back(detail::angle_yaml(a));
    }
    return list;
  };
  const auto link = [](const planar::LinkDesign& l) {
    return Tree{{"length", l.length},
                {"section", detail::section_yaml_tree(l.section, detail::kPlanarSectionKeys)},
                {"material", detail::material_yaml_tree(l.material)}};
  };
  Tree t;
  t["robot"] = kPlanarRobotName;
  t["name"] = d.name;
  t["base_radius"] = d.base_radius;
  t["platform_radius"] = d.platform_radius;
  t["base_angles"] = angles(d.base_angles);
  t["platform_angles"] = angles(d.platform_angles);
  t["proximal"] = link(d.proximal);
  t["distal"] = link(d.distal);
  t["actuator_stiffness"] = d.actuator_stiffness;
  t["passive_stiffness"] = d.passive_joint_stiffness;
  const bool uniform = d.actuation[1] == d.actuation[0] && d.actuation[2] == d.actuation[0];
  if (uniform) {
    t["actuation"] = planar::to_string(d.actuation[0]);
  } else {
    Tree list = Tree::array();
    for (const planar::Actuation a : d.actuation) {
      list.push_back(planar::to_string(a));
    }
    t["actuation"] = list;
  }
  t["mode"] = planar::to_string(d.working_mode);
  t["beam_theory"] = to_string(d.beam_theory);
  return t;
}

}  // namespace

std::string planar_design_to_yaml(const planar::Design& d) {
  std::string out = "# written by msa-stiffness (SI units; angles in deg unless marked rad)\n";
  detail::emit_yaml(planar_design_tree(d), out);
  return out;
}

std::string planar_design_to_json(const planar::Design& d) {
  return planar_design_tree(d).dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

std::string planar_mechanism_to_yaml(const planar::Design& design, const planar::Pose& pose,
                                     const planar::InverseKinematics& ik) {
  using Tree = nlohmann::ordered_json;
  Tree t;
  t["kind"] = "mechanism";
  t["name"] = mechanism_name_at_pose(design.name);  // within the reader's limit
  t["beam_theory"] = to_string(design.beam_theory);
  t["materials"] = Tree{{"proximal", detail::material_yaml_tree(design.proximal.material)},
                        {"distal", detail::material_yaml_tree(design.distal.material)}};
  t["sections"] = Tree{{"proximal", detail::section_yaml_tree(design.proximal.section)},
                       {"distal", detail::section_yaml_tree(design.distal.section)}};
  // (+ 0.0 writes a negative zero as 0.)
  const auto point = [](const Vector3d& p) { return Tree{p(0) + 0.0, p(1) + 0.0, p(2) + 0.0}; };
  // A link's section: its radial axis (local y) in the plane, normal to the link; normal along z.
  const auto in_plane_normal = [&](const Vector3d& from, const Vector3d& to) {
    const Vector3d d = (to - from).normalized();
    return point(Vector3d(-d.y(), d.x(), 0.0));
  };
  const Vector3d z = Vector3d::UnitZ();
  Tree nodes;
  Tree elements = Tree::array();
  std::vector<std::string> ground;
  nodes["P"] = point(Vector3d(pose.x(), pose.y(), 0.0));
  for (int leg = 0; leg < planar::kLegs; ++leg) {
    const planar::LegConfiguration& c = ik.legs[static_cast<std::size_t>(leg)];
    if (!c.reachable) {
      throw planar::Unreachable("leg " + std::to_string(leg + 1) + " cannot reach the pose");
    }
    const std::string n = std::to_string(leg + 1);
    const bool base = design.actuation[static_cast<std::size_t>(leg)] == planar::Actuation::base;
    const double k = design.actuator_stiffness;
    const double k_passive = design.passive_joint_stiffness;
    nodes["base " + n] = point(c.A);
    nodes["proximal " + n + " start"] = point(c.A);
    nodes["proximal " + n + " end"] = point(c.B);
    nodes["distal " + n + " start"] = point(c.B);
    nodes["distal " + n + " end"] = point(c.C);
    nodes["platform " + n] = point(c.C);
    ground.push_back("base " + n);
    const auto revolute = [&](const std::string& name, const std::string& from,
                              const std::string& to, double stiffness) {
      Tree joint{{"type", "joint"}, {"name", name}, {"joint", "revolute"},
                 {"from", from},    {"to", to},     {"axis", point(z)}};
      if (stiffness > 0.0) {
        joint["stiffness"] = stiffness;
      }
      elements.push_back(joint);
    };
    const auto beam = [&](const std::string& name, const std::string& link, const Vector3d& from,
                          const Vector3d& to) {
      elements.push_back(Tree{{"type", "beam"},
                              {"name", name},
                              {"from", link + " " + n + " start"},
                              {"to", link + " " + n + " end"},
                              {"section", link},
                              {"material", link},
                              {"y", in_plane_normal(from, to)}});
    };
    revolute("joint A leg " + n, "base " + n, "proximal " + n + " start", base ? k : k_passive);
    beam("proximal link " + n, "proximal", c.A, c.B);
    revolute("joint B leg " + n, "proximal " + n + " end", "distal " + n + " start",
             base ? k_passive : k);
    beam("distal link " + n, "distal", c.B, c.C);
    revolute("joint C leg " + n, "distal " + n + " end", "platform " + n, k_passive);
    elements.push_back(
        Tree{{"type", "rigid"}, {"name", "platform " + n}, {"from", "platform " + n}, {"to", "P"}});
  }
  t["nodes"] = nodes;
  t["ground"] = ground;
  t["output"] = "P";
  t["elements"] = elements;
  std::string out =
      "# written by msa-stiffness: the planar 3-RRR at one pose as a mechanism file (SI units)\n";
  detail::emit_yaml(t, out);
  return out;
}

}  // namespace msa::io
