// A structure as a mechanism file (include/msa/io/structure_writer.hpp).
#include "msa/io/structure_writer.hpp"

#include <nlohmann/json.hpp>
#include <stdexcept>
#include <type_traits>
#include <variant>

#include "msa/io/mechanism_yaml.hpp"
#include "yaml_writer.hpp"

namespace msa::io {

namespace {

using Tree = nlohmann::ordered_json;

// (+ 0.0 writes a negative zero as 0.)
Tree vector_tree(const Eigen::Ref<const Eigen::VectorXd>& v) {
  Tree list = Tree::array();
  for (Eigen::Index k = 0; k < v.size(); ++k) {
    list.push_back(v(k) + 0.0);
  }
  return list;
}

Tree matrix_tree(const Eigen::Ref<const MatrixXd>& M) {
  Tree rows = Tree::array();
  for (Eigen::Index r = 0; r < M.rows(); ++r) {
    rows.push_back(vector_tree(M.row(r).transpose()));
  }
  return rows;
}

// A joint's keys: its kind and axes from its free twists S (revolute (0; a), prismatic (a; 0),
// universal (0; a), (0; b); docs/mechanism-file.md) and its spring (K_e = k I for the joints
// that may be elastic).
void add_joint_keys(const Joint& joint, Tree& element) {
  element["joint"] = joint.kind == JointKind::rigid ? "weld" : to_string(joint.kind);
  const Matrix6Xd& S = joint.free_twists;
  switch (joint.kind) {
    case JointKind::revolute:
      element["axis"] = vector_tree(S.col(0).tail<3>());
      break;
    case JointKind::prismatic:
      element["axis"] = vector_tree(S.col(0).head<3>());
      break;
    case JointKind::universal:
      element["axes"] = Tree{vector_tree(S.col(0).tail<3>()), vector_tree(S.col(1).tail<3>())};
      break;
    case JointKind::spherical:
    case JointKind::rigid:
      break;
  }
  if (joint.is_elastic()) {
    element["stiffness"] = joint.stiffness(0, 0);
  }
}

}  // namespace

std::string structure_to_mechanism_yaml(const engine::Structure& structure, const std::string& name,
                                        const std::vector<std::string>& element_names,
                                        const std::optional<Vector6d>& wrench,
                                        const std::string& comment) {
  if (element_names.size() != static_cast<std::size_t>(structure.element_count())) {
    throw std::logic_error("structure_to_mechanism_yaml: one name per element expected");
  }
  Tree t;
  t["kind"] = "mechanism";
  t["name"] = mechanism_name_at_pose(name);
  Tree nodes;
  Tree ground = Tree::array();
  for (int n = 0; n < structure.node_count(); ++n) {
    nodes[structure.node_label(n)] = vector_tree(structure.position(n));
    if (structure.is_grounded(n)) {
      ground.push_back(structure.node_label(n));
    }
  }
  t["nodes"] = nodes;
  t["ground"] = ground;
  const std::vector<int>& outputs = structure.output_nodes();
  if (outputs.size() == 1) {
    t["output"] = structure.node_label(outputs.front());
  } else {
    Tree list = Tree::array();
    for (int n : outputs) {
      list.push_back(structure.node_label(n));
    }
    t["output"] = list;
  }
  if (wrench) {
    t["wrench"] = vector_tree(*wrench);
  }
  Tree elements = Tree::array();
  for (int e = 0; e < structure.element_count(); ++e) {
    const engine::StructureElement& source = structure.element(e);
    Tree element;
    element["type"] = "";  // first in the line, set below
    element["name"] = element_names[static_cast<std::size_t>(e)];
    element["from"] = structure.node_label(source.first_node);
    element["to"] = structure.node_label(source.second_node);
    std::visit(
        [&](const auto& kind) {
          using Kind = std::decay_t<decltype(kind)>;
          if constexpr (std::is_same_v<Kind, engine::RigidLink>) {
            element["type"] = "rigid";
          } else if constexpr (std::is_same_v<Kind, engine::FlexibleLink>) {
            element["type"] = "compliance";
            element["matrix"] = matrix_tree(kind.compliance_at_second_node);
          } else if constexpr (std::is_same_v<Kind, engine::ElementStiffness>) {
            element["type"] = "stiffness";
            element["matrix"] = matrix_tree(kind.stiffness);
          } else {
            element["type"] = "joint";
            add_joint_keys(kind, element);
          }
        },
        source.kind);
    elements.push_back(element);
  }
  t["elements"] = elements;
  std::string out = "# " + comment + "\n";
  detail::emit_yaml(t, out);
  return out;
}

}  // namespace msa::io
