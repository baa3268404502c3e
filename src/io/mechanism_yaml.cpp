// Mechanism files (docs/mechanism-file.md): named nodes, elements, ground and outputs, read into
// the general structure model (engine/structure.hpp).
#include "msa/io/mechanism_yaml.hpp"
#include "msa/constants.hpp"

#include <yaml-cpp/yaml.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <map>
#include <set>
#include <sstream>

#include "msa/elements/curved_beam.hpp"
#include "msa/elements/straight_beam.hpp"
#include "msa/errors.hpp"
#include "msa/io/input_file.hpp"
#include "msa/spatial.hpp"
#include "msa/sys/text.hpp"
#include "schema_parts.hpp"
#include "structure_parts.hpp"
#include "yaml_reader.hpp"

namespace msa::io {

namespace {

using detail::Reader;

const std::vector<std::string> kTopKeys = {"kind",     "name",  "beam_theory", "materials",
                                           "sections", "nodes", "ground",      "output",
                                           "elements", "wrench"};

// Lists in keys count from 1, as in design and study files (the default names too: "beam 1").
std::string element_key(std::size_t index) {
  return "elements[" + std::to_string(index + 1) + "]";
}

class MechanismReader {
 public:
  MechanismReader(const Reader& reader, const YAML::Node& root) : reader_(reader), root_(root) {}

  Mechanism read(const std::string& source) {
    if (!root_ || root_.IsNull()) {
      reader_.fail(YAML::Mark(), "", "the mechanism file is empty; expected a mapping of keys");
    }
    reader_.mapping(root_, "", kTopKeys);
    Mechanism mechanism;
    mechanism.source = source;
    const std::string kind = reader_.text(reader_.required(root_, "", "kind"), "kind", "mechanism");
    if (kind != "mechanism") {
      reader_.fail(root_["kind"].Mark(), "kind", "expected mechanism, got " + sys::quoted(kind));
    }
    // Without a name, the path, escaped and bounded as design files do (a long path is no error).
    mechanism.name = sys::escaped(source, kMaxMechanismNameBytes);
    if (const YAML::Node name = root_["name"]) {
      mechanism.name = reader_.text(name, "name", "a name");
      if (!sys::is_printable_text(mechanism.name) ||
          mechanism.name.size() > kMaxMechanismNameBytes) {
        reader_.fail(name.Mark(), "name",
                     "expected printable UTF-8 text of at most " +
                         std::to_string(kMaxMechanismNameBytes) + " bytes on one line, got " +
                         (sys::is_printable_text(mechanism.name)
                              ? std::to_string(mechanism.name.size()) + " bytes"
                              : sys::quoted(mechanism.name)));
      }
    }
    tables_.read(reader_, root_);
    read_nodes();
    read_elements(mechanism);
    for (const auto& [name, node] : sequence_or_one("ground")) {
      builder_.ground(node_index(name, node, "ground"));
    }
    for (const auto& [name, node] : sequence_or_one("output")) {
      const int index = node_index(name, node, "output");
      reader_.located(node, "output", [&] {
        builder_.add_output(index);
        return 0;
      });
    }
    if (const YAML::Node wrench = root_["wrench"]) {
      mechanism.wrench = detail::read_wrench(reader_, wrench, "wrench");
    }
    try {
      mechanism.structure = builder_.build();
    } catch (const InvalidInput& error) {
      // Whole-structure checks name a node (its key under `nodes`) or the structure.
      if (nodes_.count(error.quantity()) > 0) {
        reader_.fail(root_["nodes"][error.quantity()].Mark(), "nodes." + error.quantity(),
                     "expected " + error.expected() + ", got " + error.got());
      }
      reader_.fail(YAML::Mark(), "", error.what());
    }
    if (mechanism.wrench && mechanism.structure.output_nodes().size() != 1) {
      reader_.fail(root_["wrench"].Mark(), "wrench",
                   "expected a single output node to apply it to");
    }
    // A structure that cannot be condensed is a bad file: say where.
    try {
      engine::StructureData data;
      engine::condensed_stiffness(mechanism.structure, data);
    } catch (const engine::StructureSingular& error) {
      const YAML::Node at =
          error.elements().empty()
              ? root_["elements"]
              : element_nodes_[static_cast<std::size_t>(error.elements().front())];
      const std::string key = error.elements().empty()
                                  ? std::string("elements")
                                  : element_key(static_cast<std::size_t>(error.elements().front()));
      reader_.fail(at.Mark(), key, error.what());
    }
    return mechanism;
  }

 private:
  void read_nodes() {
    const YAML::Node nodes = reader_.required(root_, "", "nodes");
    if (!nodes.IsMap() || nodes.size() == 0) {
      reader_.fail(reader_.where(nodes), "nodes",
                   "expected a mapping of node names to points [x, y, z]");
    }
    detail::require_unique_names(reader_, nodes, "nodes");
    for (const auto& entry : nodes) {
      const std::string name = entry.first.Scalar();
      if (!sys::is_printable_text(name) || name.empty() || name.size() > 100) {
        reader_.fail(entry.first.Mark(), "nodes", "expected a printable node name of 1..100 bytes");
      }
      const Vector3d point = detail::read_point(reader_, entry.second, "nodes." + name);
      nodes_.emplace(name, builder_.add_node(point, name));
      points_.push_back(point);
    }
  }

  // Entries within +-max_entry, each at its place; a compliance's diagonal entries (its
  // compliances along the axes) at least `min_diagonal`.
  template <int Size>
  Eigen::Matrix<double, Size, Size> read_matrix(const YAML::Node& node, const std::string& key,
                                                double max_entry, double min_diagonal) const {
    const std::string shape = std::to_string(Size) + " rows of " + std::to_string(Size) +
                              " numbers (SI, translation first)";
    if (!node.IsSequence() || node.size() != Size) {
      reader_.fail(reader_.where(node), key, "expected " + shape);
    }
    Eigen::Matrix<double, Size, Size> M;
    for (std::size_t r = 0; r < Size; ++r) {
      if (!node[r].IsSequence() || node[r].size() != Size) {
        reader_.fail(reader_.where(node[r]), key, "expected " + shape);
      }
      for (std::size_t c = 0; c < Size; ++c) {
        const std::string entry =
            key + "[" + std::to_string(r + 1) + "][" + std::to_string(c + 1) + "]";
        const double value = reader_.number(node[r][c], entry, "SI");
        if (std::abs(value) > max_entry || (r == c && value < min_diagonal)) {
          const std::string low = r == c && min_diagonal > 0.0
                                      ? detail::bound_text(min_diagonal)
                                      : "-" + detail::bound_text(max_entry);
          reader_.fail(node[r][c].Mark(), entry,
                       "expected a number within [" + low + ", " + detail::bound_text(max_entry) +
                           "] (SI), got " + Reader::as_written(node[r][c], ""));
        }
        M(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(c)) = value;
      }
    }
    return M;
  }

  std::vector<std::pair<std::string, YAML::Node>> sequence_or_one(const char* key) const {
    const YAML::Node node = reader_.required(root_, "", key);
    std::vector<std::pair<std::string, YAML::Node>> names;
    if (node.IsScalar()) {
      names.emplace_back(node.Scalar(), node);
    } else if (node.IsSequence() && node.size() > 0) {
      for (const auto& item : node) {
        names.emplace_back(reader_.text(item, key, "a node name"), item);
      }
    } else {
      reader_.fail(reader_.where(node), key, "expected a node name or a list of node names");
    }
    return names;
  }

  int node_index(const std::string& name, const YAML::Node& at, const std::string& key) const {
    const auto found = nodes_.find(name);
    if (found == nodes_.end()) {
      std::string hint;
      std::size_t closest = 3;  // suggest only within an edit distance of 2
      for (const auto& [candidate, index] : nodes_) {
        const std::size_t distance = detail::edit_distance(name, candidate);
        if (distance < closest) {
          closest = distance;
          hint = " (did you mean '" + candidate + "'?)";
        }
      }
      reader_.fail(at.Mark(), key, "no node named " + sys::quoted(name) + hint + " in 'nodes'");
    }
    return found->second;
  }

  void read_elements(Mechanism& mechanism) {
    const YAML::Node elements = reader_.required(root_, "", "elements");
    if (!elements.IsSequence() || elements.size() == 0) {
      reader_.fail(reader_.where(elements), "elements", "expected a list of elements");
    }
    for (std::size_t index = 0; index < elements.size(); ++index) {
      const YAML::Node element = elements[index];
      element_nodes_.push_back(element);
      mechanism.elements.push_back(read_element(element, element_key(index), index));
    }
  }

  MechanismElement read_element(const YAML::Node& element, const std::string& key,
                                std::size_t index) {
    if (!element.IsMap()) {
      reader_.fail(reader_.where(element), key, "expected a mapping with type, from and to");
    }
    const std::string type = reader_.text(reader_.required(element, key, "type"), key + ".type",
                                          "beam, arc, rigid, joint, compliance or stiffness");
    MechanismElement result;
    result.type = type;
    result.name = element["name"] ? reader_.text(element["name"], key + ".name", "a name")
                                  : type + " " + std::to_string(index + 1);
    if (!sys::is_printable_text(result.name) || result.name.empty() || result.name.size() > 100) {
      reader_.fail(element["name"].Mark(), key + ".name",
                   "expected a printable element name of 1..100 bytes");
    }
    if (!element_names_.insert(result.name).second) {
      reader_.fail(
          element["name"] ? element["name"].Mark() : element.Mark(), key + ".name",
          "expected a name no other element has, got " + sys::quoted(result.name) + " again");
    }
    if (type == "beam") {
      read_curve(element, key, result,
                 {"type", "name", "from", "to", "section", "material", "y", "beam_theory"},
                 detail::add_beam);
    } else if (type == "arc") {
      read_curve(
          element, key, result,
          {"type", "name", "from", "to", "centre", "normal", "section", "material", "beam_theory"},
          detail::add_arc);
    } else if (type == "rigid") {
      reader_.mapping(element, key, {"type", "name", "from", "to"});
      const std::pair<int, int> nodes = ends(element, key);
      const int i = nodes.first;
      const int j = nodes.second;
      result.description = "rigid link";
      builder_.add_rigid_link(i, j, result.name);
    } else if (type == "joint") {
      read_joint(element, key, result);
    } else if (type == "compliance") {
      read_compliance(element, key, result);
    } else if (type == "stiffness") {
      read_stiffness(element, key, result);
    } else {
      reader_.fail(
          element["type"].Mark(), key + ".type",
          "expected beam, arc, rigid, joint, compliance or stiffness, got " + sys::quoted(type));
    }
    return result;
  }

  // The element's two nodes, checked different.
  std::pair<int, int> ends(const YAML::Node& element, const std::string& key) const {
    const YAML::Node from = reader_.required(element, key, "from");
    const YAML::Node to = reader_.required(element, key, "to");
    const int i = node_index(reader_.text(from, key + ".from", "a node name"), from, key + ".from");
    const int j = node_index(reader_.text(to, key + ".to", "a node name"), to, key + ".to");
    if (i == j) {
      reader_.fail(to.Mark(), key + ".to",
                   "expected a node other than 'from' (an element joins two nodes), got " +
                       sys::quoted(to.Scalar()) + " again");
    }
    return {i, j};
  }

  // A straight beam or an arc (structure_parts.hpp), between the element's two nodes.
  template <class Add>
  void read_curve(const YAML::Node& element, const std::string& key, MechanismElement& result,
                  const std::vector<std::string>& keys, Add&& add) {
    reader_.mapping(element, key, keys);
    const std::pair<int, int> nodes = ends(element, key);
    detail::ElementPlacement placement;
    placement.i = nodes.first;
    placement.j = nodes.second;
    placement.from = points_[static_cast<std::size_t>(nodes.first)];
    placement.to = points_[static_cast<std::size_t>(nodes.second)];
    const detail::BuiltElement built =
        add(reader_, tables_, element, key, placement, result.name, builder_);
    result.description = built.description;
    result.compliance = built.compliance;
    result.frame = built.frame;
  }

  void read_joint(const YAML::Node& element, const std::string& key, MechanismElement& result) {
    reader_.mapping(element, key,
                    {"type", "name", "from", "to", "joint", "axis", "axes", "stiffness"});
    const std::pair<int, int> nodes = ends(element, key);
    const detail::JointSpec spec = detail::read_joint_spec(reader_, element, key);
    result.description = spec.description;
    reader_.located(element, key, [&] {
      builder_.add_joint(nodes.first, nodes.second, spec.joint, result.name);
      return 0;
    });
  }

  void read_compliance(const YAML::Node& element, const std::string& key,
                       MechanismElement& result) {
    reader_.mapping(element, key, {"type", "name", "from", "to", "matrix"});
    const std::pair<int, int> nodes = ends(element, key);
    const int i = nodes.first;
    const int j = nodes.second;
    const YAML::Node matrix = reader_.required(element, key, "matrix");
    const Matrix6d C =
        read_matrix<6>(matrix, key + ".matrix", kMaxComplianceEntry, 1.0 / kMaxSpringStiffness);
    result.compliance = C;
    result.description = "flexible element given by its compliance";
    reader_.located(element, key, [&] {
      builder_.add_flexible_link(i, j, C, result.name);
      return 0;
    });
    // Positive definite (checked above) is not enough: a nearly singular C would give a
    // stiffness C^-1 past any bound.
    const double smallest =
        Eigen::SelfAdjointEigenSolver<Matrix6d>(C, Eigen::EigenvaluesOnly).eigenvalues()(0);
    if (!(smallest * kMaxSpringStiffness >= 1.0)) {
      reader_.fail(matrix.Mark(), key + ".matrix",
                   "expected a compliance whose stiffness C^-1 is at most " +
                       detail::bound_text(kMaxSpringStiffness) +
                       " (SI; its smallest eigenvalue at least " +
                       detail::bound_text(1.0 / kMaxSpringStiffness) +
                       "), got a smallest eigenvalue of " + format_value(smallest));
    }
  }

  void read_stiffness(const YAML::Node& element, const std::string& key, MechanismElement& result) {
    reader_.mapping(element, key, {"type", "name", "from", "to", "matrix"});
    const std::pair<int, int> nodes = ends(element, key);
    const int i = nodes.first;
    const int j = nodes.second;
    const YAML::Node matrix = reader_.required(element, key, "matrix");
    const Matrix12d K = read_matrix<12>(matrix, key + ".matrix", kMaxStiffnessEntry, 0.0);
    // A stiffness of 1e-300 everywhere would pass the checks below (they are relative) and make
    // the deflection overflow.
    if (!(K.cwiseAbs().maxCoeff() >= kMinSpringStiffness)) {
      reader_.fail(matrix.Mark(), key + ".matrix",
                   "expected a stiffness whose largest entry is at least " +
                       detail::bound_text(kMinSpringStiffness) + " (SI), got " +
                       format_value(K.cwiseAbs().maxCoeff()));
    }
    result.description = "flexible element given by its 12x12 stiffness";
    reader_.located(element, key, [&] {
      builder_.add_element_stiffness(i, j, K, result.name);
      return 0;
    });
  }

  const Reader& reader_;
  YAML::Node root_;
  detail::ElementTables tables_;
  std::map<std::string, int> nodes_;
  std::vector<Vector3d> points_;
  std::vector<YAML::Node> element_nodes_;
  std::set<std::string> element_names_;
  engine::StructureBuilder builder_;
};

}  // namespace

std::string mechanism_name_at_pose(std::string_view design_name) {
  constexpr std::string_view kSuffix = " at one pose";
  constexpr std::string_view kCut = "...";
  if (design_name.size() + kSuffix.size() <= kMaxMechanismNameBytes) {
    return std::string(design_name) + std::string(kSuffix);
  }
  std::size_t keep = kMaxMechanismNameBytes - kSuffix.size() - kCut.size();
  // Back to the first byte of a character (UTF-8 continuation bytes are 10xxxxxx), so that the
  // name stays valid UTF-8.
  while (keep > 0 && (static_cast<unsigned char>(design_name[keep]) & 0xC0u) == 0x80u) {
    --keep;
  }
  return std::string(design_name.substr(0, keep)) + std::string(kCut) + std::string(kSuffix);
}

Mechanism parse_mechanism(const std::string& text, const std::string& source) {
  return detail::read_document<Mechanism>(text, source, "mechanism",
                                          [&](const Reader& reader, const YAML::Node& root) {
                                            return MechanismReader(reader, root).read(source);
                                          });
}

Mechanism load_mechanism(const std::string& path) {
  std::string text;
  try {
    text = read_text_file(path, "the mechanism file");
  } catch (const InputFileError& error) {
    throw DesignFileError(error.what());
  }
  return parse_mechanism(text, path);
}

std::string document_kind(const std::string& text) {
  try {
    const YAML::Node root = YAML::Load(text);
    if (root.IsMap() && root["kind"] && root["kind"].IsScalar()) {
      return root["kind"].Scalar();
    }
  } catch (const YAML::Exception&) {
    // Not YAML: the caller's reader says where.
  }
  return "";
}

DocumentScalar document_scalar(const std::string& text, const std::string& key) {
  DocumentScalar scalar;
  try {
    const YAML::Node root = YAML::Load(text);
    if (root.IsMap() && root[key] && root[key].IsScalar()) {
      scalar.present = true;
      scalar.value = root[key].Scalar();
      scalar.line = root[key].Mark().line + 1;
      scalar.column = root[key].Mark().column + 1;
    }
  } catch (const YAML::Exception&) {
    // Not YAML: the caller's reader says where.
  }
  return scalar;
}

}  // namespace msa::io
