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
#include "yaml_reader.hpp"

namespace msa::io {

namespace {

using detail::Reader;

const std::vector<std::string> kTopKeys = {"kind",     "name",  "beam_theory", "materials",
                                           "sections", "nodes", "ground",      "output",
                                           "elements", "wrench"};

// A range's bound as the documentation writes it: "1e9", "1e-6" (format_value gives "1e+09").
std::string bound_text(double bound) {
  std::string text = format_value(bound);
  for (const auto& [from, to] :
       {std::pair<const char*, const char*>{"e+0", "e"}, {"e+", "e"}, {"e-0", "e-"}}) {
    const std::size_t at = text.find(from);
    if (at != std::string::npos) {
      text.replace(at, std::string(from).size(), to);
    }
  }
  return text;
}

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
    read_theory();
    read_tables();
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
      mechanism.wrench = read_six(wrench, "wrench");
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
  void read_theory() {
    if (const YAML::Node theory = root_["beam_theory"]) {
      theory_ = detail::read_beam_theory(reader_, theory, "beam_theory");
    }
  }

  // A mapping of names (nodes, materials, sections): the reader's check of its keys, with every
  // name allowed, refuses a name given twice (YAML itself would keep one silently).
  void require_unique_names(const YAML::Node& table, const std::string& key) const {
    std::vector<std::string> names;
    for (const auto& entry : table) {
      names.push_back(entry.first.Scalar());
    }
    reader_.mapping(table, key, names);
  }

  void read_tables() {
    if (const YAML::Node materials = root_["materials"]) {
      if (!materials.IsMap()) {
        reader_.fail(materials.Mark(), "materials", "expected a mapping of names to materials");
      }
      require_unique_names(materials, "materials");
      for (const auto& entry : materials) {
        const std::string name = entry.first.Scalar();
        materials_.emplace(name, detail::read_material(reader_, entry.second, "materials." + name));
      }
    }
    if (const YAML::Node sections = root_["sections"]) {
      if (!sections.IsMap()) {
        reader_.fail(sections.Mark(), "sections", "expected a mapping of names to sections");
      }
      require_unique_names(sections, "sections");
      for (const auto& entry : sections) {
        const std::string name = entry.first.Scalar();
        sections_.emplace(name, detail::read_section(reader_, entry.second, "sections." + name));
      }
    }
  }

  void read_nodes() {
    const YAML::Node nodes = reader_.required(root_, "", "nodes");
    if (!nodes.IsMap() || nodes.size() == 0) {
      reader_.fail(reader_.where(nodes), "nodes",
                   "expected a mapping of node names to points [x, y, z]");
    }
    require_unique_names(nodes, "nodes");
    for (const auto& entry : nodes) {
      const std::string name = entry.first.Scalar();
      if (!sys::is_printable_text(name) || name.empty() || name.size() > 100) {
        reader_.fail(entry.first.Mark(), "nodes", "expected a printable node name of 1..100 bytes");
      }
      const Vector3d point = read_point(entry.second, "nodes." + name);
      nodes_.emplace(name, builder_.add_node(point, name));
      points_.push_back(point);
    }
  }

  Vector3d read_point(const YAML::Node& node, const std::string& key) const {
    if (!node.IsSequence() || node.size() != 3) {
      reader_.fail(reader_.where(node), key, "expected a point [x, y, z] (m, or with units)");
    }
    Vector3d point;
    for (std::size_t k = 0; k < 3; ++k) {
      point(static_cast<Eigen::Index>(k)) =
          reader_.quantity(node[k], key + "[" + std::to_string(k + 1) + "]", QuantityKind::length);
      if (std::abs(point(static_cast<Eigen::Index>(k))) > 1e3) {
        reader_.fail(node[k].Mark(), key, "expected coordinates within 1000 m of the origin");
      }
    }
    return point;
  }

  Vector3d read_direction(const YAML::Node& node, const std::string& key) const {
    if (!node.IsSequence() || node.size() != 3) {
      reader_.fail(reader_.where(node), key, "expected a direction [x, y, z]");
    }
    Vector3d direction;
    for (std::size_t k = 0; k < 3; ++k) {
      direction(static_cast<Eigen::Index>(k)) =
          reader_.number(node[k], key + "[" + std::to_string(k + 1) + "]", "-");
    }
    if (!(direction.norm() > 1e-12) || !(direction.norm() < 1e12)) {
      reader_.fail(node.Mark(), key, "expected a non-zero direction");
    }
    return direction.normalized();
  }

  Vector6d read_six(const YAML::Node& node, const std::string& key) const {
    if (!node.IsSequence() || node.size() != 6) {
      reader_.fail(reader_.where(node), key,
                   "expected six numbers [F_x, F_y, F_z, M_x, M_y, M_z] (N, N m)");
    }
    Vector6d six;
    for (std::size_t k = 0; k < 6; ++k) {
      const std::string entry = key + "[" + std::to_string(k + 1) + "]";
      const char* unit = k < 3 ? "N" : "N m";
      six(static_cast<Eigen::Index>(k)) = reader_.number(node[k], entry, unit);
      if (std::abs(six(static_cast<Eigen::Index>(k))) > kMaxMechanismWrench) {
        reader_.fail(node[k].Mark(), entry,
                     "expected a number within +-" + bound_text(kMaxMechanismWrench) + " (" + unit +
                         "), got " + Reader::as_written(node[k], ""));
      }
    }
    return six;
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
          const std::string low =
              r == c && min_diagonal > 0.0 ? bound_text(min_diagonal) : "-" + bound_text(max_entry);
          reader_.fail(node[r][c].Mark(), entry,
                       "expected a number within [" + low + ", " + bound_text(max_entry) +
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

  Section section_of(const YAML::Node& element, const std::string& key) const {
    const YAML::Node node = reader_.required(element, key, "section");
    if (node.IsScalar()) {
      const auto found = sections_.find(node.Scalar());
      if (found == sections_.end()) {
        reader_.fail(node.Mark(), key + ".section",
                     "no section named " + sys::quoted(node.Scalar()) + " in 'sections'");
      }
      return found->second;
    }
    return detail::read_section(reader_, node, key + ".section");
  }

  Material material_of(const YAML::Node& element, const std::string& key) const {
    const YAML::Node node = reader_.required(element, key, "material");
    if (node.IsScalar()) {
      const auto found = materials_.find(node.Scalar());
      if (found != materials_.end()) {
        return found->second;
      }
    }
    return detail::read_material(reader_, node, key + ".material");  // a preset or a mapping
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
      read_beam(element, key, result);
    } else if (type == "arc") {
      read_arc(element, key, result);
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

  void read_beam(const YAML::Node& element, const std::string& key, MechanismElement& result) {
    reader_.mapping(element, key,
                    {"type", "name", "from", "to", "section", "material", "y", "beam_theory"});
    const std::pair<int, int> nodes = ends(element, key);
    const int i = nodes.first;
    const int j = nodes.second;
    const Section section = section_of(element, key);
    const Material material = material_of(element, key);
    const Vector3d p = points_[static_cast<std::size_t>(i)];
    const Vector3d q = points_[static_cast<std::size_t>(j)];
    const Vector3d axis = q - p;
    if (!(axis.norm() >= kMinElementLength)) {
      reader_.fail(element.Mark(), key,
                   "expected a beam of at least " + bound_text(kMinElementLength) +
                       " m from 'from' to 'to', got " + format_value(axis.norm()) + " m");
    }
    // The section's radial axis: `y` when given, else the global axis least aligned with the
    // beam (any is right for a symmetric section).
    Vector3d y_hint;
    if (element["y"]) {
      y_hint = read_direction(element["y"], key + ".y");
    } else {
      Eigen::Index least = 0;
      axis.cwiseAbs().minCoeff(&least);
      y_hint = Vector3d::Unit(least);
    }
    const BeamTheory theory = element_theory(element, key);
    const Matrix3d frame =
        reader_.located(element, key, [&] { return straight_beam_frame(p, q, y_hint); });
    const StraightBeam beam = reader_.located(
        element, key, [&] { return make_straight_beam(axis.norm(), section, material, theory); });
    result.compliance = rotate_6x6(straight_beam_tip_compliance(beam), frame);
    result.frame = frame;
    std::ostringstream description;
    description.precision(6);
    description << "straight beam, " << axis.norm() << " m";
    result.description = description.str();
    reader_.located(element, key, [&] {
      builder_.add_element_stiffness(i, j, straight_beam_global_stiffness(beam, frame),
                                     result.name);
      return 0;
    });
  }

  void read_arc(const YAML::Node& element, const std::string& key, MechanismElement& result) {
    reader_.mapping(
        element, key,
        {"type", "name", "from", "to", "centre", "normal", "section", "material", "beam_theory"});
    const std::pair<int, int> nodes = ends(element, key);
    const int i = nodes.first;
    const int j = nodes.second;
    const Vector3d centre = read_point(reader_.required(element, key, "centre"), key + ".centre");
    const Vector3d start = points_[static_cast<std::size_t>(i)] - centre;
    const Vector3d tip = points_[static_cast<std::size_t>(j)] - centre;
    const double radius = start.norm();
    if (!(radius >= kMinElementLength)) {
      reader_.fail(element["centre"].Mark(), key + ".centre",
                   "expected an arc of radius at least " + bound_text(kMinElementLength) +
                       " m (the distance from 'centre' to 'from'), got " + format_value(radius) +
                       " m");
    }
    if (std::abs(tip.norm() - radius) > 1e-9 * radius) {
      reader_.fail(element["centre"].Mark(), key + ".centre",
                   "expected a point equidistant from 'from' and 'to' (the arc's centre), got "
                   "distances " +
                       format_value(radius) + " m and " + format_value(tip.norm()) + " m");
    }
    // The arc runs from `from` to `to` by a right-handed turn about its normal: `normal` when
    // given (arcs beyond 180 deg), else the shorter arc.
    Vector3d normal = start.cross(tip);
    if (element["normal"]) {
      const Vector3d given = read_direction(element["normal"], key + ".normal");
      if (std::abs(given.dot(start)) > 1e-9 * radius || std::abs(given.dot(tip)) > 1e-9 * radius) {
        reader_.fail(element["normal"].Mark(), key + ".normal",
                     "expected the normal of the arc's plane (perpendicular to centre->from and "
                     "centre->to)");
      }
      normal = given;
    } else if (!(normal.norm() > 1e-9 * radius * radius)) {
      reader_.fail(element["centre"].Mark(), key,
                   "'from', 'to' and 'centre' are aligned: give the arc plane's 'normal'");
    }
    normal.normalize();
    double angle = std::atan2(start.cross(tip).dot(normal), start.dot(tip));
    if (angle <= 0.0) {
      angle += 2.0 * kPi;
    }
    const Section section = section_of(element, key);
    const Material material = material_of(element, key);
    const BeamTheory theory = element_theory(element, key);
    const CurvedBeam beam = reader_.located(
        element, key, [&] { return make_curved_beam(radius, angle, section, material, theory); });
    const ArcPlacement placement{centre, start / radius, normal};
    result.compliance = curved_beam_global_tip_compliance(beam, placement);
    result.frame = arc_tip_frame(beam, placement);
    std::ostringstream description;
    description.precision(6);
    description << "circular arc, radius " << radius << " m, " << angle / kDegree << " deg";
    result.description = description.str();
    reader_.located(element, key, [&] {
      builder_.add_flexible_link(i, j, *result.compliance, result.name);
      return 0;
    });
  }

  void read_joint(const YAML::Node& element, const std::string& key, MechanismElement& result) {
    reader_.mapping(element, key,
                    {"type", "name", "from", "to", "joint", "axis", "axes", "stiffness"});
    const std::pair<int, int> nodes = ends(element, key);
    const int i = nodes.first;
    const int j = nodes.second;
    const YAML::Node kind_node = reader_.required(element, key, "joint");
    const std::string kind = reader_.text(kind_node, key + ".joint",
                                          "revolute, prismatic, universal, spherical or weld");
    Joint joint;
    const auto no_key = [&](const char* name) {
      if (element[name]) {
        reader_.fail(element[name].Mark(), key + "." + name,
                     "a " + kind + " joint has no '" + name + "'");
      }
    };
    if (kind == "revolute" || kind == "prismatic") {
      no_key("axes");
      const Vector3d axis = read_direction(reader_.required(element, key, "axis"), key + ".axis");
      double stiffness = 0.0;
      if (const YAML::Node k = element["stiffness"]) {
        stiffness = kind == "revolute"
                        ? reader_.quantity(k, key + ".stiffness", QuantityKind::torsional_stiffness)
                        : reader_.number(k, key + ".stiffness", "N/m");
        if (stiffness != 0.0 &&
            !(stiffness >= kMinSpringStiffness && stiffness <= kMaxSpringStiffness)) {
          reader_.fail(k.Mark(), key + ".stiffness",
                       "expected 0 (passive) or a stiffness in [" +
                           bound_text(kMinSpringStiffness) + ", " +
                           bound_text(kMaxSpringStiffness) + "], got " +
                           Reader::as_written(k, format_value(stiffness)));
        }
      }
      joint =
          kind == "revolute" ? revolute_joint(axis, stiffness) : prismatic_joint(axis, stiffness);
      result.description = kind + " joint, " +
                           (stiffness > 0.0 ? "elastic " + format_value(stiffness) +
                                                  (kind == "revolute" ? " N m/rad" : " N/m")
                                            : std::string("passive"));
    } else if (kind == "universal") {
      no_key("axis");
      no_key("stiffness");
      const YAML::Node axes = reader_.required(element, key, "axes");
      if (!axes.IsSequence() || axes.size() != 2) {
        reader_.fail(reader_.where(axes), key + ".axes",
                     "expected two directions [[x, y, z], [x, y, z]]");
      }
      const Vector3d a = read_direction(axes[0], key + ".axes[0]");
      const Vector3d b = read_direction(axes[1], key + ".axes[1]");
      if (a.cross(b).norm() < 1e-6) {
        reader_.fail(axes.Mark(), key + ".axes", "expected two axes that are not parallel");
      }
      joint = universal_joint(a, b);
      result.description = "universal joint, passive";
    } else if (kind == "spherical" || kind == "weld") {
      no_key("axis");
      no_key("axes");
      no_key("stiffness");
      joint = kind == "spherical" ? spherical_joint() : rigid_joint();
      result.description = kind + " joint" + (kind == "spherical" ? ", passive" : "");
    } else {
      reader_.fail(
          kind_node.Mark(), key + ".joint",
          "expected revolute, prismatic, universal, spherical or weld, got " + sys::quoted(kind));
    }
    reader_.located(element, key, [&] {
      builder_.add_joint(i, j, joint, result.name);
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
                       bound_text(kMaxSpringStiffness) + " (SI; its smallest eigenvalue at least " +
                       bound_text(1.0 / kMaxSpringStiffness) + "), got a smallest eigenvalue of " +
                       format_value(smallest));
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
                       bound_text(kMinSpringStiffness) + " (SI), got " +
                       format_value(K.cwiseAbs().maxCoeff()));
    }
    result.description = "flexible element given by its 12x12 stiffness";
    reader_.located(element, key, [&] {
      builder_.add_element_stiffness(i, j, K, result.name);
      return 0;
    });
  }

  BeamTheory element_theory(const YAML::Node& element, const std::string& key) const {
    const YAML::Node theory = element["beam_theory"];
    return theory ? detail::read_beam_theory(reader_, theory, key + ".beam_theory") : theory_;
  }

  const Reader& reader_;
  YAML::Node root_;
  BeamTheory theory_ = BeamTheory::timoshenko;
  std::map<std::string, Material> materials_;
  std::map<std::string, Section> sections_;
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
