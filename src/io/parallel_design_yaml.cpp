// `robot: parallel` design files (docs/parallel-robot.md): legs of joints and links in one
// reference assembly, expanded into the reference structure (engine/structure.hpp) with the
// element builders mechanism files use (structure_parts.hpp).
#include "msa/io/parallel_design_yaml.hpp"

#include <yaml-cpp/yaml.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <map>
#include <set>

#include "expression.hpp"
#include "msa/constants.hpp"
#include "msa/errors.hpp"
#include "msa/io/input_file.hpp"
#include "msa/io/mechanism_yaml.hpp"
#include "msa/parallel/kinematics.hpp"
#include "msa/sys/text.hpp"
#include "schema_parts.hpp"
#include "structure_parts.hpp"
#include "yaml_reader.hpp"

namespace msa::io {

namespace {

using detail::Reader;

const std::vector<std::string> kParallelTopKeys = {
    "robot",    "name", "parameters", "beam_theory", "materials",
    "sections", "pose", "platform",   "legs",        "wrench"};
// Keys whose values are text, never expressions (names, kinds, coordinate lists, flags); a
// material's or section's name too, when `material:` or `section:` is a name.
const std::vector<std::string> kParallelTextKeys = {
    "robot", "name", "beam_theory", "shape", "joint", "link", "coordinates", "kept", "actuated"};
const std::vector<std::string> kParallelPoseKeys = {"coordinates", "kept", "reference"};
const std::vector<std::string> kParallelCoordinateNames = {"x", "y", "z", "roll", "pitch", "yaw"};
const std::vector<std::string> kParallelPlatformKeys = {"point"};
const std::vector<std::string> kParallelLegKeys = {"name", "from", "copies", "chain"};
const std::vector<std::string> kParallelCopiesKeys = {"count", "axis"};
const std::vector<std::string> kParallelJointKeys = {"joint",     "name",     "axis",      "axes",
                                                     "stiffness", "actuated", "reference", "range"};
// A chain's link items, by kind.
const std::vector<std::pair<std::string, std::vector<std::string>>> kParallelLinkKeys = {
    {"rigid", {"link", "name", "to"}},
    {"beam", {"link", "name", "to", "section", "material", "y", "beam_theory"}},
    {"arc", {"link", "name", "to", "centre", "normal", "section", "material", "beam_theory"}},
    {"parallelogram",
     {"link", "name", "to", "width", "axis", "section", "material", "beam_theory"}}};

// Names the file gives (legs, elements): printable, bounded so that the names made from them
// ("<leg> platform", "<parallelogram> rod a") stay short.
constexpr std::size_t kMaxParallelNameBytes = 80;

std::string item_key(const std::string& list, std::size_t index) {
  return list + "[" + std::to_string(index + 1) + "]";
}

// One leg of the file as built: its name, the turn of its copy and the suffix its copy's given
// names get (" 2" for the second copy; "" without copies).
struct LegCopy {
  std::string name;
  Matrix3d turn = Matrix3d::Identity();
  std::string suffix;
};

// The running state of one leg's chain: the node the next item starts from and its point.
struct ChainState {
  int leg = -1;
  const LegCopy* copy = nullptr;
  int node = -1;
  Vector3d point = Vector3d::Zero();
  std::map<std::string, int> counts;  // items of each kind so far (default names)
  int moving_joints = 0;
};

// A value as a file writes it: SI with its kind's unit ("0.31 m", "0.52 rad"), bare when
// dimensionless; 17 digits, so that it reads back to the same double.
std::string written_value(double value, QuantityKind kind) {
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), "%.17g", value);
  std::string text = buffer;
  if (kind == QuantityKind::angle) {
    text += " rad";
  } else if (kind != QuantityKind::dimensionless) {
    text += std::string(" ") + bare_unit(kind);
  }
  return text;
}

// The node at a study key ("parameters.arm", "legs[1].chain[2].stiffness"), null when the
// document has none.
YAML::Node node_at(const YAML::Node& root, const std::string& key) {
  YAML::Node node;
  node.reset(root);
  std::size_t at = 0;
  while (at <= key.size() && node) {
    const std::size_t dot = key.find('.', at);
    std::string segment = key.substr(at, dot == std::string::npos ? std::string::npos : dot - at);
    const std::size_t bracket = segment.find('[');
    const std::string name = segment.substr(0, bracket);
    if (!node.IsMap() || !node[name]) {
      return YAML::Node(YAML::NodeType::Undefined);
    }
    node.reset(
        node[name]);  // (assignment would change the node itself: yaml-cpp's reference semantics)
    if (bracket != std::string::npos) {
      const std::size_t index = std::strtoul(segment.c_str() + bracket + 1, nullptr, 10);
      if (!node.IsSequence() || index < 1 || index > node.size()) {
        return YAML::Node(YAML::NodeType::Undefined);
      }
      node.reset(node[index - 1]);
    }
    if (dot == std::string::npos) {
      break;
    }
    at = dot + 1;
  }
  return node;
}

// The kinds of the sections' and materials' numeric fields (design-file.md's tables).
QuantityKind field_kind(const std::string& field) {
  static const std::map<std::string, QuantityKind> kinds = {
      {"diameter", QuantityKind::length},
      {"outer_diameter", QuantityKind::length},
      {"wall", QuantityKind::length},
      {"radial", QuantityKind::length},
      {"normal", QuantityKind::length},
      {"A", QuantityKind::area},
      {"I_radial", QuantityKind::second_moment},
      {"I_normal", QuantityKind::second_moment},
      {"J", QuantityKind::second_moment},
      {"E", QuantityKind::modulus},
      {"density", QuantityKind::density}};
  const auto found = kinds.find(field);
  return found == kinds.end() ? QuantityKind::dimensionless : found->second;
}

class ParallelReader {
 public:
  ParallelReader(const Reader& reader, const YAML::Node& root,
                 const ParallelDesignValues* values = nullptr,
                 std::vector<ParallelDesignValue>* keys = nullptr)
      : reader_(reader), root_(root), values_(values), keys_(keys) {}

  parallel::Design read(const std::string& source) {
    if (!root_ || root_.IsNull()) {
      reader_.fail(YAML::Mark(), "", "the design file is empty; expected a mapping of design keys");
    }
    // `robot:` first, so that another robot's file read here is named as such.
    if (root_.IsMap()) {
      const YAML::Node robot = reader_.required(root_, "", "robot");
      const std::string robot_name = reader_.text(robot, "robot", kParallelRobotName);
      if (robot_name != kParallelRobotName) {
        reader_.fail(
            robot.Mark(), "robot",
            std::string("expected ") + kParallelRobotName + ", got " + sys::quoted(robot_name));
      }
    }
    reader_.mapping(root_, "", kParallelTopKeys);
    design_.source = source;
    design_.name = sys::escaped(source, kMaxMechanismNameBytes);
    if (const YAML::Node name = root_["name"]) {
      design_.name = reader_.text(name, "name", "a name");
      if (!sys::is_printable_text(design_.name) || design_.name.size() > kMaxMechanismNameBytes) {
        reader_.fail(name.Mark(), "name",
                     "expected printable UTF-8 text of at most " +
                         std::to_string(kMaxMechanismNameBytes) + " bytes on one line, got " +
                         sys::quoted(design_.name));
      }
    }
    apply_values();
    read_parameters();
    substitute_expressions(root_, "");
    tables_.read(reader_, root_);
    read_platform();
    read_pose();
    read_legs();
    if (const YAML::Node wrench = root_["wrench"]) {
      design_.wrench = detail::read_wrench(reader_, wrench, "wrench");
    }
    build();
    if (keys_ != nullptr) {
      collect_keys();
    }
    return std::move(design_);
  }

 private:
  // A study's values, written into the document (a copy) in place of the file's.
  void apply_values() {
    if (values_ == nullptr) {
      return;
    }
    for (const ParallelDesignValue& value : *values_) {
      YAML::Node node = node_at(root_, value.key);
      if (!node || !node.IsScalar()) {
        reader_.fail(YAML::Mark(), value.key, "no such value in the design to vary");
      }
      node = written_value(value.value, value.kind);
      node.SetTag("?");
    }
  }

  // Every value a study may vary, with its value in this design (SI).
  void collect_keys() {
    for (const auto& entry : root_["parameters"] ? root_["parameters"] : YAML::Node()) {
      const std::string name = entry.first.Scalar();
      const detail::ExpressionValue& value = parameters_.at(name);
      // A parameter of no kind a file writes (N/m) is not a study key: its value could not be
      // written back with its unit.
      if (const std::optional<QuantityKind> kind = detail::kind_of(value.dimension)) {
        keys_->push_back({"parameters." + name, *kind, value.value});
      }
    }
    for (const char* table : {"sections", "materials"}) {
      const YAML::Node node = root_[table];
      if (!node || !node.IsMap()) {
        continue;
      }
      for (const auto& entry : node) {
        if (!entry.second.IsMap()) {
          continue;
        }
        for (const auto& field : entry.second) {
          const std::string name = field.first.Scalar();
          if (name == "shape") {
            continue;
          }
          const std::string key = std::string(table) + "." + entry.first.Scalar() + "." + name;
          const QuantityKind kind = field_kind(name);
          keys_->push_back({key, kind, reader_.quantity(field.second, key, kind)});
        }
      }
    }
    const YAML::Node legs = root_["legs"];
    for (std::size_t n = 0; n < legs.size(); ++n) {
      const YAML::Node chain = legs[n]["chain"];
      for (std::size_t m = 0; m < chain.size(); ++m) {
        const YAML::Node item = chain[m];
        if (!item["joint"] || !item["stiffness"] || !item["actuated"] ||
            !item["actuated"].as<bool>(false)) {
          continue;
        }
        const std::string key = item_key(item_key("legs", n) + ".chain", m) + ".stiffness";
        const bool revolute = item["joint"].Scalar() == "revolute";
        const QuantityKind kind =
            revolute ? QuantityKind::torsional_stiffness : QuantityKind::dimensionless;
        keys_->push_back({key, kind,
                          revolute ? reader_.quantity(item["stiffness"], key, kind)
                                   : reader_.number(item["stiffness"], key, "N/m")});
      }
    }
  }

  // `parameters:` in the file's order, each an expression of the earlier ones (SI values).
  void read_parameters() {
    const YAML::Node table = root_["parameters"];
    if (!table) {
      return;
    }
    if (!table.IsMap()) {
      reader_.fail(reader_.where(table), "parameters",
                   "expected a mapping of names to values (0.25 m, 30 deg, 2 * arm)");
    }
    detail::require_unique_names(reader_, table, "parameters");
    for (const auto& entry : table) {
      const std::string name = entry.first.Scalar();
      const std::string key = "parameters." + name;
      if (!detail::is_parameter_name(name)) {
        reader_.fail(entry.first.Mark(), key,
                     "expected a name of letters, digits and '_' starting with a letter (not "
                     "a function's: sin, cos, tan, asin, acos, atan, atan2, sqrt), got " +
                         sys::quoted(name));
      }
      parameters_[name] = evaluate(entry.second, key);
    }
  }

  // A value's number: a plain YAML number, or an expression (a quantity "0.25 m" is one).
  detail::ExpressionValue evaluate(const YAML::Node& node, const std::string& key) const {
    if (!node.IsScalar()) {
      reader_.fail(reader_.where(node), key,
                   "expected a number, a quantity (0.25 m) or an expression (2 * arm)");
    }
    if (plain_number(node)) {
      return {node.as<double>(), {}};
    }
    try {
      return detail::evaluate_expression(node.Scalar(), parameters_);
    } catch (const detail::ExpressionError& error) {
      reader_.fail(node.Mark(), key, error.what());
    }
  }

  static bool plain_number(const YAML::Node& node) {
    double value = 0.0;
    const std::string& text = node.Scalar();
    return text != "true" && text != "false" && YAML::convert<double>::decode(node, value);
  }

  // Replaces every numeric value given as an expression (2 * arm, cos(tilt)) by its value, so
  // that the readers below see numbers: SI with the kind's SI unit ("0.5 m", "0.52 rad"), or a bare
  // number when dimensionless or of no kind a file writes with a unit (a force, N/m). Numbers and
  // quantities ("250 mm") are left as written, for the readers' own messages.
  void substitute_expressions(YAML::Node node, const std::string& key) {
    if (node.IsMap()) {
      for (auto entry : node) {
        const std::string name = entry.first.Scalar();
        const bool text = std::find(kParallelTextKeys.begin(), kParallelTextKeys.end(), name) !=
                          kParallelTextKeys.end();
        const bool named = entry.second.IsScalar() &&
                           (name == "material" || name == "section" || key == "materials");
        if ((key.empty() && name == "parameters") || text || named) {
          continue;
        }
        substitute_expressions(entry.second, key.empty() ? name : key + "." + name);
      }
    } else if (node.IsSequence()) {
      for (std::size_t k = 0; k < node.size(); ++k) {
        substitute_expressions(node[k], key + "[" + std::to_string(k + 1) + "]");
      }
    } else if (node.IsScalar() && !as_written(node)) {
      const detail::ExpressionValue value = evaluate(node, key);
      const std::optional<QuantityKind> kind = detail::kind_of(value.dimension);
      const bool unit =
          kind && *kind != QuantityKind::dimensionless && *kind != QuantityKind::force;
      char buffer[64];
      std::snprintf(buffer, sizeof(buffer), "%.17g", value.value);
      std::string written = buffer;
      if (unit) {
        written += std::string(" ") + (*kind == QuantityKind::angle ? "rad" : bare_unit(*kind));
      }
      node = written;
      node.SetTag("?");
    }
  }

  // Whether the readers take a scalar as written: a number (quoted numbers are refused there, as
  // before), or "NUMBER UNIT" with a known unit or an unknown one-word unit that names no
  // parameter ("3 furlongs": the readers' message lists the key's units).
  bool as_written(const YAML::Node& node) const {
    if (plain_number(node)) {
      return true;
    }
    double number = 0.0;
    std::string unit;
    if (!split_quantity(node.Scalar(), number, unit) || unit.empty()) {
      return false;
    }
    const bool word = std::all_of(unit.begin(), unit.end(),
                                  [](unsigned char c) { return std::isalpha(c) || c >= 0x80; });
    return (word && parameters_.count(unit) == 0) || detail::is_known_unit(unit);
  }

  void read_platform() {
    const YAML::Node platform =
        reader_.mapping(reader_.required(root_, "", "platform"), "platform", kParallelPlatformKeys);
    point_ = detail::read_point(reader_, reader_.required(platform, "platform", "point"),
                                "platform.point");
    platform_node_ = add_node(point_, "P", platform["point"], "platform.point");
    builder_.add_output(platform_node_);
  }

  // A coordinate's name; a located error with a suggestion otherwise.
  parallel::Coordinate coordinate(const YAML::Node& node, const std::string& key) const {
    const std::string name = reader_.text(node, key, "a coordinate (x, y, z, roll, pitch or yaw)");
    std::string hint;
    for (std::size_t k = 0; k < kParallelCoordinateNames.size(); ++k) {
      const std::string& candidate = kParallelCoordinateNames[k];
      if (name == candidate) {
        return static_cast<parallel::Coordinate>(k);
      }
      std::string lower = name;
      std::transform(lower.begin(), lower.end(), lower.begin(),
                     [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
      const std::size_t distance = detail::edit_distance(name, candidate);
      if (hint.empty() && (lower == candidate || (distance <= 2 && distance < candidate.size()))) {
        hint = " (did you mean '" + candidate + "'?)";
      }
    }
    reader_.fail(node.Mark(), key,
                 "expected one of x, y, z, roll, pitch, yaw" + hint + ", got " + sys::quoted(name));
  }

  // `pose.coordinates` or `pose.kept`: coordinates each given once and in no other list.
  void read_coordinate_list(const YAML::Node& list, const std::string& key,
                            parallel::CoordinateRole role, bool may_be_empty) {
    if (!list.IsSequence() || (!may_be_empty && list.size() == 0)) {
      reader_.fail(reader_.where(list), key,
                   std::string("expected a list of ") + (may_be_empty ? "" : "one to six ") +
                       "coordinates among x, y, z, roll, pitch, yaw");
    }
    for (std::size_t k = 0; k < list.size(); ++k) {
      const std::string entry = key + "[" + std::to_string(k + 1) + "]";
      const parallel::Coordinate c = coordinate(list[k], entry);
      const auto index = static_cast<std::size_t>(c);
      if (given_[index]) {
        reader_.fail(list[k].Mark(), entry,
                     "expected each coordinate once in pose.coordinates and pose.kept, got " +
                         sys::quoted(list[k].Scalar()) + " again");
      }
      given_[index] = true;
      design_.pose.role[index] = role;
      if (role == parallel::CoordinateRole::chosen) {
        design_.pose.chosen.push_back(c);
      }
    }
  }

  void read_pose() {
    const YAML::Node pose =
        reader_.mapping(reader_.required(root_, "", "pose"), "pose", kParallelPoseKeys);
    design_.pose.role.fill(parallel::CoordinateRole::free);
    read_coordinate_list(reader_.required(pose, "pose", "coordinates"), "pose.coordinates",
                         parallel::CoordinateRole::chosen, false);
    if (const YAML::Node kept = pose["kept"]) {
      read_coordinate_list(kept, "pose.kept", parallel::CoordinateRole::kept, true);
    }
    design_.pose.reference.head<3>() = point_;
    const YAML::Node reference = pose["reference"];
    if (!reference) {
      return;
    }
    reader_.mapping(reference, "pose.reference", kParallelCoordinateNames);
    for (std::size_t k = 0; k < kParallelCoordinateNames.size(); ++k) {
      const YAML::Node value = reference[kParallelCoordinateNames[k]];
      if (!value) {
        continue;
      }
      const std::string key = "pose.reference." + kParallelCoordinateNames[k];
      const bool angle = k >= 3;
      const double v =
          reader_.quantity(value, key, angle ? QuantityKind::angle : QuantityKind::length);
      const auto index = static_cast<Eigen::Index>(k);
      // Euler angles (ZYX) are defined away from pitch = +-90 deg (gimbal lock).
      const bool pitch = kParallelCoordinateNames[k] == "pitch";
      if (angle && !(pitch ? std::abs(v) < 0.5 * kPi : std::abs(v) <= kPi)) {
        reader_.fail(value.Mark(), key,
                     std::string("expected an angle in ") + (pitch ? "(-90, 90)" : "[-180, 180]") +
                         " deg, got " + Reader::as_written(value, ""));
      }
      // P's position is platform.point: a reference position elsewhere is a contradiction.
      if (!angle && std::abs(v - point_(index)) > 1e-9 * (1.0 + point_.norm())) {
        reader_.fail(value.Mark(), key,
                     "expected P's position in the reference assembly (platform.point's " +
                         format_value(point_(index)) + " m), got " + Reader::as_written(value, ""));
      }
      design_.pose.reference(index) = angle ? v : point_(index);
    }
  }

  std::string given_name(const YAML::Node& node, const std::string& key) const {
    const std::string name = reader_.text(node, key, "a name");
    if (!sys::is_printable_text(name) || name.empty() || name.size() > kMaxParallelNameBytes) {
      reader_.fail(node.Mark(), key,
                   "expected a printable name of 1.." + std::to_string(kMaxParallelNameBytes) +
                       " bytes, got " + sys::quoted(name));
    }
    return name;
  }

  // The leg's copies: one without `copies`, else `count` turned by 360/count deg about `axis`.
  std::vector<LegCopy> leg_copies(const YAML::Node& leg, const std::string& key) {
    const YAML::Node name_node = leg["name"];
    const std::string given = name_node ? given_name(name_node, key + ".name") : "";
    int count = 1;
    Vector3d axis = Vector3d::UnitZ();
    const YAML::Node copies = leg["copies"];
    if (copies) {
      reader_.mapping(copies, key + ".copies", kParallelCopiesKeys);
      const YAML::Node count_node = reader_.required(copies, key + ".copies", "count");
      const double value = reader_.number(count_node, key + ".copies.count", "-");
      if (value != std::floor(value) || value < 1 || value > kMaxParallelLegs) {
        reader_.fail(count_node.Mark(), key + ".copies.count",
                     "expected an integer in [1, " + std::to_string(kMaxParallelLegs) + "], got " +
                         Reader::as_written(count_node, ""));
      }
      count = static_cast<int>(value);
      if (copies["axis"]) {
        axis = detail::read_direction(reader_, copies["axis"], key + ".copies.axis");
      }
    }
    std::vector<LegCopy> result;
    for (int k = 0; k < count; ++k) {
      if (design_.legs.size() + result.size() >= static_cast<std::size_t>(kMaxParallelLegs)) {
        reader_.fail(
            leg.Mark(), key,
            "expected at most " + std::to_string(kMaxParallelLegs) + " legs (copies included)");
      }
      LegCopy copy;
      copy.suffix = copies ? " " + std::to_string(k + 1) : "";
      copy.name = given.empty() ? "leg " + std::to_string(design_.legs.size() + result.size() + 1)
                                : given + copy.suffix;
      copy.turn = Eigen::AngleAxisd(2.0 * kPi * k / count, axis).toRotationMatrix();
      if (!leg_names_.insert(copy.name).second) {
        reader_.fail(
            name_node ? name_node.Mark() : leg.Mark(), key + ".name",
            "expected a leg name no other leg has, got " + sys::quoted(copy.name) + " again");
      }
      result.push_back(copy);
    }
    return result;
  }

  void read_legs() {
    const YAML::Node legs = reader_.required(root_, "", "legs");
    if (!legs.IsSequence() || legs.size() == 0) {
      reader_.fail(reader_.where(legs), "legs", "expected a list of at least one leg");
    }
    for (std::size_t n = 0; n < legs.size(); ++n) {
      const YAML::Node leg = legs[n];
      const std::string key = item_key("legs", n);
      reader_.mapping(leg, key, kParallelLegKeys);
      const Vector3d from =
          detail::read_point(reader_, reader_.required(leg, key, "from"), key + ".from");
      const YAML::Node chain = reader_.required(leg, key, "chain");
      if (!chain.IsSequence() || chain.size() == 0) {
        reader_.fail(reader_.where(chain), key + ".chain",
                     "expected a list of joints and links from the base to the platform");
      }
      for (const LegCopy& copy : leg_copies(leg, key)) {
        read_leg(leg, key, from, copy);
      }
    }
  }

  void read_leg(const YAML::Node& leg, const std::string& key, const Vector3d& from,
                const LegCopy& copy) {
    ChainState state;
    state.leg = static_cast<int>(design_.legs.size());
    state.copy = &copy;
    design_.legs.push_back(parallel::Leg{copy.name, {}});
    state.point = copy.turn * from;
    state.node = add_node(state.point, copy.name + " base", leg["from"], key + ".from");
    builder_.ground(state.node);
    const YAML::Node chain = leg["chain"];
    for (std::size_t m = 0; m < chain.size(); ++m) {
      read_item(chain[m], item_key(key + ".chain", m), state);
    }
    if (state.moving_joints == 0) {
      reader_.fail(chain.Mark(), key + ".chain",
                   "expected a joint that moves (revolute, prismatic, universal or spherical): "
                   "links and welds alone hold the platform rigidly to the base");
    }
    const std::string name = copy.name + " platform";
    check_unique(name, leg, key);
    add_element(leg, key, {name, "rigid", "rigid link to P"}, state.leg,
                [&] { builder_.add_rigid_link(state.node, platform_node_, name); });
  }

  void read_item(const YAML::Node& item, const std::string& key, ChainState& state) {
    const bool joint = item.IsMap() && item["joint"];
    const bool link = item.IsMap() && item["link"];
    if (joint == link) {
      reader_.fail(reader_.where(item), key,
                   std::string(joint ? "expected either 'joint' or 'link', got both"
                                     : "expected a joint {joint: KIND, ...} or a link {link: "
                                       "KIND, to: [x, y, z], ...}"));
    }
    if (joint) {
      read_joint(item, key, state);
    } else {
      read_link(item, key, state);
    }
  }

  // The item's name: given (with its copy's suffix) or "<leg> <kind> <k>"; unique.
  std::string name_of(const YAML::Node& item, const std::string& key, const std::string& kind,
                      ChainState& state) {
    const int k = ++state.counts[kind];
    const std::string name = item["name"]
                                 ? given_name(item["name"], key + ".name") + state.copy->suffix
                                 : state.copy->name + " " + kind + " " + std::to_string(k);
    check_unique(name, item, key);
    return name;
  }

  void check_unique(const std::string& name, const YAML::Node& item, const std::string& key) {
    if (!element_names_.insert(name).second) {
      reader_.fail(item["name"] ? item["name"].Mark() : item.Mark(), key + ".name",
                   "expected a name no other element has, got " + sys::quoted(name) + " again");
    }
  }

  int add_node(const Vector3d& point, const std::string& label, const YAML::Node& item,
               const std::string& key) {
    node_items_.emplace_back(item, key);
    node_labels_.push_back(label);
    return builder_.add_node(point, label);
  }

  // Adds one element through `add` (a builder call), recording where the file gives it.
  template <class Add>
  void add_element(const YAML::Node& item, const std::string& key, parallel::ElementInfo info,
                   int leg, Add&& add) {
    reader_.located(item, key, [&] {
      add();
      return 0;
    });
    const int index = static_cast<int>(design_.elements.size());
    design_.elements.push_back(std::move(info));
    design_.legs[static_cast<std::size_t>(leg)].elements.push_back(index);
    element_items_.emplace_back(item, key);
  }

  // `range: [min, max]`: the actuator's stroke (lengths) or angle range, containing its value in
  // the reference assembly.
  void read_range(const YAML::Node& item, const std::string& key,
                  parallel::Actuator& actuator) const {
    const YAML::Node range = item["range"];
    if (!range) {
      return;
    }
    const std::string where = key + ".range";
    const QuantityKind kind = actuator.prismatic ? QuantityKind::length : QuantityKind::angle;
    if (!range.IsSequence() || range.size() != 2) {
      reader_.fail(range.Mark(), where, "expected [min, max]");
    }
    // List elements are counted from 1 in keys, as every list of the file.
    actuator.lower = reader_.quantity(range[0], where + "[1]", kind);
    actuator.upper = reader_.quantity(range[1], where + "[2]", kind);
    if (!(actuator.lower < actuator.upper)) {
      reader_.fail(range.Mark(), where, "expected min < max");
    }
    if (!(actuator.reference_value >= actuator.lower &&
          actuator.reference_value <= actuator.upper)) {
      reader_.fail(range.Mark(), where,
                   "expected a range containing the actuator's value in the reference assembly "
                   "(its 'reference', default 0)");
    }
  }

  void read_joint(const YAML::Node& item, const std::string& key, ChainState& state) {
    reader_.mapping(item, key, kParallelJointKeys);
    const detail::JointSpec spec = detail::read_joint_spec(reader_, item, key, state.copy->turn);
    const std::string name = name_of(item, key, spec.kind, state);
    bool actuated = false;
    if (const YAML::Node flag = item["actuated"]) {
      if (!flag.IsScalar() || !YAML::convert<bool>::decode(flag, actuated)) {
        reader_.fail(reader_.where(flag), key + ".actuated", "expected true or false");
      }
    }
    const bool lengthwise = spec.kind == "prismatic";
    if (actuated && spec.kind != "revolute" && !lengthwise) {
      reader_.fail(
          item["actuated"].Mark(), key + ".actuated",
          "expected a revolute or prismatic joint to actuate, got a " + spec.kind + " joint");
    }
    if (actuated && spec.stiffness == 0.0) {
      reader_.fail(item["stiffness"] ? item["stiffness"].Mark() : item.Mark(), key + ".stiffness",
                   "expected the actuator's stiffness (an actuated joint is elastic), got " +
                       std::string(item["stiffness"] ? "0" : "none"));
    }
    double reference = 0.0;
    if (const YAML::Node value = item["reference"]) {
      if (!actuated) {
        reader_.fail(value.Mark(), key + ".reference",
                     "only an actuated joint has a 'reference' (its value in the reference "
                     "assembly)");
      }
      reference = reader_.quantity(value, key + ".reference",
                                   lengthwise ? QuantityKind::length : QuantityKind::angle);
      if (!(std::abs(reference) <= (lengthwise ? 1e3 : kPi))) {
        reader_.fail(value.Mark(), key + ".reference",
                     std::string("expected ") +
                         (lengthwise ? "a length within +-1000 m" : "an angle in [-180, 180] deg") +
                         ", got " + Reader::as_written(value, ""));
      }
    }
    const int next = add_node(state.point, name + " end", item, key);
    if (actuated) {
      parallel::Actuator actuator{name, static_cast<int>(design_.elements.size()), state.leg,
                                  lengthwise, reference};
      read_range(item, key, actuator);
      design_.actuators.push_back(actuator);
    } else if (const YAML::Node range = item["range"]) {
      reader_.fail(range.Mark(), key + ".range",
                   "only an actuated joint has a 'range' (its stroke or angle range)");
    }
    state.moving_joints += spec.kind == "weld" ? 0 : 1;
    add_element(item, key, {name, "joint", spec.description}, state.leg,
                [&] { builder_.add_joint(state.node, next, spec.joint, name); });
    state.node = next;
  }

  void read_link(const YAML::Node& item, const std::string& key, ChainState& state) {
    const YAML::Node kind_node = item["link"];
    const std::string kind =
        reader_.text(kind_node, key + ".link", "rigid, beam, arc or parallelogram");
    const auto keys = std::find_if(kParallelLinkKeys.begin(), kParallelLinkKeys.end(),
                                   [&](const auto& entry) { return entry.first == kind; });
    if (keys == kParallelLinkKeys.end()) {
      reader_.fail(kind_node.Mark(), key + ".link",
                   "expected rigid, beam, arc or parallelogram, got " + sys::quoted(kind));
    }
    reader_.mapping(item, key, keys->second);
    const Vector3d to = state.copy->turn *
                        detail::read_point(reader_, reader_.required(item, key, "to"), key + ".to");
    const std::string name = name_of(item, key, kind, state);
    if (kind == "parallelogram") {
      add_parallelogram(item, key, name, to, state);
      return;
    }
    const int next = add_node(to, name + " end", item, key);
    detail::ElementPlacement placement{state.node, next, state.point, to, state.copy->turn};
    if (kind == "rigid") {
      add_element(item, key, {name, "rigid", "rigid link"}, state.leg,
                  [&] { builder_.add_rigid_link(state.node, next, name); });
    } else {
      const auto builder = kind == "beam" ? detail::add_beam : detail::add_arc;
      detail::BuiltElement built;
      add_element(item, key, {name, kind, ""}, state.leg,
                  [&] { built = builder(reader_, tables_, item, key, placement, name, builder_); });
      design_.elements.back().description = built.description;
      design_.elements.back().mass = built.mass;
    }
    state.node = next;
    state.point = to;
  }

  // Two rods of the same length, +-width/2 along `axis` from the current point and from `to`,
  // each with a universal joint at the top (axes: `axis`, and the normal of the rods' plane)
  // and a ball at the bottom, rigid bars to the current point and to a node at `to`.
  void add_parallelogram(const YAML::Node& item, const std::string& key, const std::string& name,
                         const Vector3d& to, ChainState& state) {
    const YAML::Node width_node = reader_.required(item, key, "width");
    const double width = reader_.quantity(width_node, key + ".width", QuantityKind::length);
    if (!(width >= kMinElementLength && width <= 1e3)) {
      reader_.fail(width_node.Mark(), key + ".width",
                   "expected a length in [" + detail::bound_text(kMinElementLength) +
                       ", 1000] m, got " + Reader::as_written(width_node, ""));
    }
    const Vector3d axis =
        state.copy->turn *
        detail::read_direction(reader_, reader_.required(item, key, "axis"), key + ".axis");
    const Vector3d rod = to - state.point;
    if (!(rod.norm() >= kMinElementLength) || axis.cross(rod.normalized()).norm() < 1e-6) {
      reader_.fail(item["axis"].Mark(), key + ".axis",
                   "expected an axis across the rods (not along the current point -> 'to')");
    }
    const Vector3d normal = rod.normalized().cross(axis).normalized();
    const int end = add_node(to, name + " end", item, key);
    for (const char* side : {"a", "b"}) {
      const double sign = side[0] == 'a' ? 0.5 : -0.5;
      const Vector3d top = state.point + sign * width * axis;
      const Vector3d bottom = to + sign * width * axis;
      const std::string part = name + " " + side;
      const int hand = add_node(top, part + " hand", item, key);
      const int rod_top = add_node(top, part + " rod top", item, key);
      const int rod_bottom = add_node(bottom, part + " rod bottom", item, key);
      const int foot = add_node(bottom, part + " foot", item, key);
      const auto add = [&](const std::string& element, const std::string& type,
                           const std::string& description, auto&& build) {
        check_unique(element, item, key);
        add_element(item, key, {element, type, description}, state.leg, build);
      };
      add(name + " bar " + side, "rigid", "rigid link",
          [&] { builder_.add_rigid_link(state.node, hand, name + " bar " + side); });
      add(name + " upper joint " + side, "joint", "universal joint, passive", [&] {
        builder_.add_joint(hand, rod_top, universal_joint(axis, normal),
                           name + " upper joint " + side);
      });
      detail::BuiltElement built;
      add(name + " rod " + side, "beam", "", [&] {
        built = detail::add_beam(reader_, tables_, item, key,
                                 {rod_top, rod_bottom, top, bottom, state.copy->turn},
                                 name + " rod " + side, builder_);
      });
      design_.elements.back().description = built.description;
      design_.elements.back().mass = built.mass;
      add(name + " ball " + side, "joint", "spherical joint, passive",
          [&] { builder_.add_joint(rod_bottom, foot, spherical_joint(), name + " ball " + side); });
      add(name + " end bar " + side, "rigid", "rigid link",
          [&] { builder_.add_rigid_link(foot, end, name + " end bar " + side); });
    }
    state.moving_joints += 4;
    state.node = end;
    state.point = to;
  }

  void build() {
    try {
      design_.reference = builder_.build();
    } catch (const InvalidInput& error) {
      // Whole-structure checks name a node: say where the file made it.
      for (int node = 0; node < builder_.node_count(); ++node) {
        if (node_labels_[static_cast<std::size_t>(node)] == error.quantity()) {
          const auto& [item, key] = node_items_[static_cast<std::size_t>(node)];
          reader_.fail(reader_.where(item), key,
                       "node " + sys::quoted(error.quantity()) + ": expected " + error.expected() +
                           ", got " + error.got());
        }
      }
      reader_.fail(YAML::Mark(), "", error.what());
    }
    // A reference structure that cannot be condensed is a bad file: say where.
    try {
      engine::StructureData data;
      engine::condensed_stiffness(design_.reference, data);
    } catch (const engine::StructureSingular& error) {
      if (error.elements().empty()) {
        reader_.fail(root_["legs"].Mark(), "legs", error.what());
      }
      const auto& [item, key] = element_items_[static_cast<std::size_t>(error.elements().front())];
      reader_.fail(item.Mark(), key, error.what());
    }
    // The kinematics' own checks (parallel::validate, the kinematic model's: e.g. a prismatic
    // joint followed directly by another joint), at the key or the element they name.
    detail::located_document_check(reader_, root_, [&] {
      parallel::validate(design_);
      try {
        parallel::kinematic_model(design_);
      } catch (const InvalidInput& error) {
        for (std::size_t k = 0; k < design_.elements.size(); ++k) {
          const std::string& name = design_.elements[k].name;
          if (error.quantity() == name || error.quantity() == name + " axis") {
            const auto& [item, key] = element_items_[k];
            reader_.fail(
                item.Mark(), key,
                sys::quoted(name) + ": expected " + error.expected() + ", got " + error.got());
          }
        }
        throw;
      }
    });
  }

  const Reader& reader_;
  YAML::Node root_;
  const ParallelDesignValues* values_ = nullptr;
  std::vector<ParallelDesignValue>* keys_ = nullptr;
  std::map<std::string, detail::ExpressionValue> parameters_;
  detail::ElementTables tables_;
  engine::StructureBuilder builder_;
  parallel::Design design_;
  Vector3d point_ = Vector3d::Zero();
  int platform_node_ = -1;
  std::array<bool, parallel::kCoordinateCount> given_{};
  std::set<std::string> leg_names_;
  std::set<std::string> element_names_;
  std::vector<std::string> node_labels_;
  std::vector<std::pair<YAML::Node, std::string>> node_items_;
  std::vector<std::pair<YAML::Node, std::string>> element_items_;
};

}  // namespace

std::vector<std::pair<std::string, std::vector<std::string>>> parallel_design_keys() {
  std::vector<std::pair<std::string, std::vector<std::string>>> keys = {
      {"", kParallelTopKeys},
      {"pose", kParallelPoseKeys},
      {"pose.reference", kParallelCoordinateNames},
      {"platform", kParallelPlatformKeys},
      {"legs[]", kParallelLegKeys},
      {"copies", kParallelCopiesKeys},
      {"joint", kParallelJointKeys}};
  keys.insert(keys.end(), kParallelLinkKeys.begin(), kParallelLinkKeys.end());
  return keys;
}

parallel::Design parse_parallel_design(const std::string& text, const std::string& source) {
  return detail::read_document<parallel::Design>(text, source, "design",
                                                 [&](const Reader& reader, const YAML::Node& root) {
                                                   return ParallelReader(reader, root).read(source);
                                                 });
}

parallel::Design read_parallel_design_document(const YAML::Node& root, const std::string& source,
                                               const ParallelDesignValues& values,
                                               std::vector<ParallelDesignValue>* keys) {
  const Reader reader(source);
  try {
    return ParallelReader(reader, YAML::Clone(root), &values, keys).read(source);
  } catch (const YAML::Exception& error) {
    reader.fail(error.mark, "", "malformed design: " + error.msg);
  }
}

std::string parallel_design_to_yaml(const YAML::Node& root, const ParallelDesignValues& values) {
  YAML::Node copy = YAML::Clone(root);
  for (const ParallelDesignValue& value : values) {
    YAML::Node node = node_at(copy, value.key);
    if (!node || !node.IsScalar()) {
      throw InvalidInput(value.key, "a value of the design", "none");
    }
    node = written_value(value.value, value.kind);
    node.SetTag("?");
  }
  YAML::Emitter out;
  out << copy;
  return std::string(out.c_str()) + "\n";
}

parallel::Design load_parallel_design(const std::string& path) {
  std::string text;
  try {
    text = read_text_file(path, "the design file");
  } catch (const InputFileError& error) {
    throw DesignFileError(error.what());
  }
  return parse_parallel_design(text, path);
}

}  // namespace msa::io
