// Writing the planar 3-RRR at one pose as a mechanism file (docs/mechanism-file.md): the chains
// of planar::leg_model as named elements, so that its stiffness is the robot's K_C.
#include <string>
#include <vector>

#include "msa/io/planar_design_yaml.hpp"
#include "msa/planar/stiffness.hpp"
#include "yaml_writer.hpp"

namespace msa::io {

std::string planar_mechanism_to_yaml(const planar::Design& design, const planar::Pose& pose,
                                     const planar::InverseKinematics& ik) {
  using Tree = nlohmann::ordered_json;
  Tree t;
  t["kind"] = "mechanism";
  t["name"] = design.name + " at one pose";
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
