// The study-file schema (docs/design-studies.md, "Study file"), on the validating YAML reader of
// the design files.
#include "msa/study/study_yaml.hpp"
#include "msa/constants.hpp"

#include <yaml-cpp/yaml.h>

#include <cctype>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <variant>

#include "msa/errors.hpp"
#include "msa/io/design_yaml.hpp"
#include "msa/io/input_file.hpp"
#include "msa/io/poses_csv.hpp"
#include "msa/robot/pose_indices.hpp"
#include "msa/robot/pose_result.hpp"
#include "msa/sys/text.hpp"
#include "schema_parts.hpp"  // msa_io's internal headers (src/io)
#include "yaml_reader.hpp"

namespace msa::study {

namespace {

// An index of the large-displacement model (loaded-deflection, linear-error, the load limits).
bool large_displacement_index(const std::string& name) {
  const robot::PoseIndex* index = robot::find_pose_index(name);
  return index != nullptr && robot::needs_large_displacement(*index);
}

using io::DesignFileError;
using io::QuantityKind;
using io::detail::Reader;
using robot::kMaxWorkspacePoses;

// A key of `variables` or `choices` given twice, or inside another one of them (a design key and
// one of its parts): the designs' rows would name values the evaluated design does not have.
void refuse_repeated_key(const Reader& reader, std::vector<std::string>& seen,
                         const YAML::Node& key_node, const std::string& table) {
  const std::string key = key_node.Scalar();
  for (const std::string& other : seen) {
    const bool nested = key.rfind(other + ".", 0) == 0 || other.rfind(key + ".", 0) == 0;
    if (key == other || nested) {
      reader.fail(key_node.Mark(), table + "." + key,
                  key == other
                      ? std::string("duplicated key")
                      : "overlaps the key '" + other + "' (one of them is part of the other)");
    }
  }
  seen.push_back(key);
}

std::string flow_text(const YAML::Node& node) {
  if (node.IsScalar()) {
    return node.Scalar();
  }
  YAML::Emitter out;
  out << YAML::Flow << node;
  return out.c_str();
}

// Sets a dotted key in a YAML tree, creating the mappings on the way.
void set_path(YAML::Node root, const std::string& path, const YAML::Node& value) {
  YAML::Node at = root;
  std::string remaining = path;
  while (true) {
    const std::size_t dot = remaining.find('.');
    const std::string head = remaining.substr(0, dot);
    if (dot == std::string::npos) {
      at[head] = YAML::Clone(value);
      return;
    }
    if (!at[head] || !at[head].IsMap()) {
      at[head] = YAML::Node(YAML::NodeType::Map);
    }
    YAML::Node next = at[head];
    at.reset(next);
    remaining = remaining.substr(dot + 1);
  }
}

struct BaseDocument {
  YAML::Node root;
  std::string source;  // the design file, or the study file for an inline design
};

Measure read_measure(const Reader& reader, const YAML::Node& entry, const std::string& key,
                     const std::string& name_key, const YAML::Node& name_node,
                     const StudyRobot& robot) {
  Measure m;
  m.index = reader.text(name_node, key + "." + name_key, "an index name");
  if (!is_known_measure(m.index)) {
    std::string names;
    for (const std::string& n : measure_names()) {
      names += (names.empty() ? "" : ", ") + n;
    }
    reader.fail(name_node.Mark(), key + "." + name_key,
                "expected one of " + names + ", got " + sys::quoted(m.index));
  }
  if (m.index == "clearance" && !robot.has_clearance) {
    reader.fail(name_node.Mark(), key + "." + name_key,
                "not for a " + robot.name + " design: " + robot.no_clearance);
  }
  if (large_displacement_index(m.index) && !robot.has_large_displacement) {
    reader.fail(name_node.Mark(), key + "." + name_key,
                "not for a " + robot.name + " design: " + robot.no_large_displacement);
  }
  const YAML::Node over = entry["over"];
  if (!is_pose_measure(m.index)) {
    if (over) {
      reader.fail(over.Mark(), key + ".over",
                  "'" + m.index + "' is a property of the design, not of a pose: no 'over'");
    }
    return m;
  }
  if (!over) {
    reader.fail(entry.Mark(), key + ".over",
                "missing required key: how '" + m.index +
                    "' is reduced over the workspace (min, mean, max or qNN)");
  }
  const std::string text = reader.text(over, key + ".over", "min, mean, max or qNN");
  if (text == "min") {
    m.over = Aggregate::min;
  } else if (text == "mean") {
    m.over = Aggregate::mean;
  } else if (text == "max") {
    m.over = Aggregate::max;
  } else {
    double percent = -1.0;
    const char* end = text.data() + text.size();
    const bool parsed = text.size() > 1 && text[0] == 'q' &&
                        std::from_chars(text.data() + 1, end, percent).ptr == end;
    if (!parsed || !(percent >= 0.0 && percent <= 100.0)) {
      reader.fail(
          over.Mark(), key + ".over",
          "expected min, mean, max or qNN (NN a percentile in [0, 100]), got " + sys::quoted(text));
    }
    m.over = Aggregate::quantile;
    m.quantile = percent / 100.0;
  }
  return m;
}

// A limit in the measure's unit; lengths and masses may carry a unit ("5 mm", "0.4 kg").
double read_limit(const Reader& reader, const YAML::Node& node, const std::string& key,
                  const Measure& m) {
  const std::string unit = m.unit();
  if (unit == "m") {
    return reader.quantity(node, key, QuantityKind::length);
  }
  if (unit == "kg") {
    return reader.quantity(node, key, QuantityKind::mass);
  }
  return reader.number(node, key, unit);
}

std::vector<robot::Pose> read_pose_file(const Reader& reader, const YAML::Node& node,
                                        const std::string& path,
                                        const robot::PoseCoordinates& coordinates) {
  // A regular file only: a device or a FIFO could block the reader forever.
  std::error_code status_error;
  if (!std::filesystem::is_regular_file(path, status_error)) {
    reader.fail(node.Mark(), "workspace.poses",
                "expected a regular poses file (CSV), got " + sys::quoted(path));
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    reader.fail(node.Mark(), "workspace.poses",
                "cannot open the poses file " + sys::quoted(path) + ": " + std::strerror(errno));
  }
  std::vector<robot::Pose> written;
  std::vector<std::string> extras;
  try {
    io::PoseCsvReader poses(in, path, coordinates);
    while (poses.read(4096, written, &extras) > 0) {
      if (written.size() > kMaxWorkspacePoses) {
        reader.fail(node.Mark(), "workspace.poses",
                    "expected at most " + std::to_string(kMaxWorkspacePoses) + " poses");
      }
    }
  } catch (const io::InputFileError& error) {
    throw DesignFileError(error.what());
  }
  return written;
}

bool is_angle(const robot::PoseCoordinates& coordinates, int j) {
  return std::string(coordinates.units[static_cast<std::size_t>(j)]) == "deg";
}

// "[Z, Y, X] in degrees", "[X, Y, PHI] (m, m, deg)": a pose as a study file writes it.
std::string pose_form(const robot::PoseCoordinates& coordinates) {
  std::string names, units;
  bool all_angles = true;
  for (int j = 0; j < coordinates.count; ++j) {
    const auto slot = static_cast<std::size_t>(j);
    std::string name = coordinates.names[slot];
    for (char& c : name) {
      c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    }
    names += (j == 0 ? "" : ", ") + name;
    units += (j == 0 ? "" : ", ") + std::string(coordinates.units[slot]);
    all_angles = all_angles && is_angle(coordinates, j);
  }
  return "[" + names + "]" + (all_angles ? std::string(" in degrees") : " (" + units + ")");
}

Workspace read_workspace(const Reader& reader, const YAML::Node& node, const std::string& folder,
                         const StudyRobot& robot, const RobotDesign& base) {
  reader.mapping(node, "workspace", {"preset", "grid", "poses", "at"});
  const robot::PoseCoordinates& coordinates = pose_coordinates(robot, base);
  Workspace w;
  w.at = robot::Pose::Zero(coordinates.count);
  int given = 0;
  for (const char* kind : {"preset", "grid", "poses"}) {
    if (node[kind]) {
      ++given;
      w.kind = kind;
    }
  }
  if (given != 1) {
    reader.fail(node.Mark(), "workspace",
                "expected exactly one of preset, grid, poses, got " + std::to_string(given));
  }
  const YAML::Node value = node[w.kind];
  const std::string key = "workspace." + w.kind;
  if (node["at"] && w.kind == "poses") {
    reader.fail(node["at"].Mark(), "workspace.at",
                "'at' fixes the coordinates off a grid, not of poses");
  }
  if (w.kind == "poses") {
    if (value.IsSequence()) {  // inline rows, as written (what study_to_yaml writes)
      w.spec = "inline";
      for (std::size_t k = 0; k < value.size(); ++k) {
        const YAML::Node row = value[k];
        const std::string row_key = key + "[" + std::to_string(k + 1) + "]";
        if (!row.IsSequence() || row.size() != static_cast<std::size_t>(coordinates.count)) {
          reader.fail(reader.where(row), row_key, "expected " + pose_form(coordinates));
        }
        robot::Pose pose(coordinates.count);
        for (int j = 0; j < coordinates.count; ++j) {
          const char* unit = coordinates.units[static_cast<std::size_t>(j)];
          pose(j) = reader.number(row[j], row_key, unit);
          if (std::abs(pose(j)) > io::kMaxAngleDegrees) {
            reader.fail(row[j].Mark(), row_key,
                        std::string("expected a value within +-1e5 ") + unit);
          }
        }
        w.written.push_back(pose);
      }
      if (w.written.empty() || w.written.size() > kMaxWorkspacePoses) {
        reader.fail(value.Mark(), key,
                    "expected 1 to " + std::to_string(kMaxWorkspacePoses) + " poses");
      }
    } else {
      w.spec = reader.text(value, key, "a poses file (CSV with " + coordinates.joined(",") + ")");
      const std::filesystem::path path = std::filesystem::path(w.spec).is_absolute()
                                             ? std::filesystem::path(w.spec)
                                             : std::filesystem::path(folder) / w.spec;
      w.written = read_pose_file(reader, value, path.string(), coordinates);
    }
    for (const robot::Pose& pose : w.written) {
      w.poses.push_back(pose_in_si(coordinates, pose));
    }
    return w;
  }
  w.spec = reader.text(value, key, w.kind == "preset" ? "a preset name" : "a grid spec");
  if (w.kind == "preset") {
    if (robot.grid_presets.empty()) {
      reader.fail(value.Mark(), key,
                  "a " + robot.name + " design has no workspace presets: give a grid or poses");
    }
    bool known = false;
    std::string names;
    for (const auto& [name, spec] : robot.grid_presets) {
      known = known || name == w.spec;
      names += (names.empty() ? "" : ", ") + name;
    }
    if (!known) {
      reader.fail(value.Mark(), key, "expected one of " + names + ", got " + sys::quoted(w.spec));
    }
  }
  try {
    w.grid = robot::parse_grid(w.spec, coordinates, robot.grid_presets, key);
  } catch (const InvalidInput& error) {
    reader.fail(value.Mark(), key, "expected " + error.expected() + ", got " + error.got());
  }
  if (const YAML::Node at = node["at"]) {
    if (!at.IsSequence() || at.size() != static_cast<std::size_t>(coordinates.count)) {
      reader.fail(reader.where(at), "workspace.at", "expected " + pose_form(coordinates));
    }
    for (int j = 0; j < coordinates.count; ++j) {
      w.at(j) = reader.quantity_as_written(
          at[j], "workspace.at",
          is_angle(coordinates, j) ? QuantityKind::angle : QuantityKind::length);
      // As the grid axes and pose files (io::kMaxAngleDegrees): also refuses what a unit made
      // infinite (1e308 km).
      if (!(std::abs(w.at(j)) <= io::kMaxAngleDegrees)) {
        reader.fail(at[j].Mark(), "workspace.at",
                    std::string("expected a value within +-1e5 ") +
                        coordinates.units[static_cast<std::size_t>(j)] + ", got " +
                        sys::quoted(at[j].Scalar()));
      }
    }
  }
  const std::size_t cells = robot::grid_cells(w.grid);
  if (cells > kMaxWorkspacePoses) {
    reader.fail(value.Mark(), key,
                "expected at most " + std::to_string(kMaxWorkspacePoses) + " poses, got " +
                    std::to_string(cells) + " cells (map streams larger grids)");
  }
  for (std::size_t k = 0; k < cells; ++k) {
    w.poses.push_back(pose_in_si(coordinates, robot::grid_cell(w.grid, w.at, k)));
  }
  return w;
}

BaseDocument read_base(const Reader& reader, const YAML::Node& node, const std::string& source,
                       const std::string& folder) {
  if (node.IsMap()) {
    return {node, source};
  }
  const std::string written = reader.text(node, "design", "a design file or an inline design");
  const std::filesystem::path path = std::filesystem::path(written).is_absolute()
                                         ? std::filesystem::path(written)
                                         : std::filesystem::path(folder) / written;
  std::string text;
  try {
    text = io::read_text_file(path.string(), "the design file");
  } catch (const io::InputFileError& error) {
    reader.fail(node.Mark(), "design", error.what());
  }
  const Reader design_reader(path.string());
  try {
    return {YAML::Load(text), path.string()};
  } catch (const YAML::ParserException& error) {
    design_reader.fail(error.mark, "", "malformed YAML: " + error.msg);
  }
}

// The robot of a base design: its `robot:` (none: the spherical robot, as design files).
const StudyRobot& robot_of(const Reader& base_reader, const YAML::Node& root) {
  const std::vector<StudyRobot>& robots = study_robots();
  if (!root.IsMap() || !root["robot"]) {
    return robots.front();
  }
  const std::string name = base_reader.text(root["robot"], "robot", "a robot's name");
  if (const StudyRobot* robot = find_study_robot(name)) {
    return *robot;
  }
  std::string names;
  for (const StudyRobot& robot : robots) {
    names += (names.empty() ? "" : ", ") + robot.name;
  }
  base_reader.fail(root["robot"].Mark(), "robot",
                   "expected one of " + names + ", got " + sys::quoted(name));
}

// The study's name: `name:`, else the file's stem; printable, on one line.
std::string read_study_name(const Reader& reader, const YAML::Node& root,
                            const std::string& source) {
  const std::string name = root["name"] ? reader.text(root["name"], "name", "a name")
                                        : std::filesystem::path(source).stem().string();
  if (!sys::is_printable_text(name) || name.size() > 200) {
    reader.fail(root["name"] ? root["name"].Mark() : YAML::Mark(), "name",
                "expected printable UTF-8 text of at most 200 bytes on one line");
  }
  return name;
}

// The `choices:` lists, each key's alternatives as written (study.choices gets the keys and the
// alternatives' labels).
struct ChoiceLists {
  std::vector<std::vector<YAML::Node>> alternatives;
  std::vector<YAML::Node> keys;  // the keys' nodes, where an invalid combination is reported
};

ChoiceLists read_choice_lists(const Reader& reader, const YAML::Node& root, Study& study) {
  ChoiceLists lists;
  const YAML::Node choices = root["choices"];
  if (!choices) {
    return lists;
  }
  if (!choices.IsMap()) {
    reader.fail(reader.where(choices), "choices",
                "expected a mapping of design keys to lists of alternatives");
  }
  std::vector<std::string> seen;
  for (const auto& entry : choices) {
    refuse_repeated_key(reader, seen, entry.first, "choices");
    const std::string key = entry.first.Scalar();
    if (key == "robot") {
      reader.fail(entry.first.Mark(), "choices.robot",
                  "the robot is the base design's: a study varies one robot");
    }
    if (key == "mode") {
      // A planar design file names a mode; the study's modes are its own `mode` key, so that
      // every combination is evaluated in the mode its rows say.
      reader.fail(entry.first.Mark(), "choices.mode",
                  "the working mode is the study's key 'mode' (a mode or any), not a choice");
    }
    const YAML::Node list = entry.second;
    if (!list.IsSequence() || list.size() == 0) {
      reader.fail(reader.where(list), "choices." + key,
                  "expected a non-empty list of alternatives");
    }
    Choice choice;
    choice.key = key;
    std::vector<YAML::Node> values;
    for (const auto& value : list) {
      choice.labels.push_back(flow_text(value));
      values.push_back(value);
    }
    study.choices.push_back(choice);
    lists.alternatives.push_back(values);
    lists.keys.push_back(entry.first);
  }
  return lists;
}

// Every combination of the choices' alternatives is a base design, read and validated now.
void read_base_designs(const Reader& reader, const YAML::Node& root, const BaseDocument& base,
                       const StudyRobot& robot, const ChoiceLists& lists, Study& study,
                       std::vector<std::string>* warnings) {
  std::vector<int> odometer(study.choices.size(), 0);
  std::size_t combinations = 1;
  for (const auto& values : lists.alternatives) {
    combinations *= values.size();
    if (combinations > 4096) {
      reader.fail(root["choices"].Mark(), "choices", "expected at most 4096 combinations");
    }
  }
  for (std::size_t c = 0; c < combinations; ++c) {
    YAML::Node document = YAML::Clone(base.root);
    for (std::size_t i = 0; i < study.choices.size(); ++i) {
      set_path(document, study.choices[i].key, lists.alternatives[i][odometer[i]]);
    }
    try {
      study.bases.push_back(robot.read(document, base.source, c == 0 ? warnings : nullptr));
    } catch (const DesignFileError& error) {
      if (study.choices.empty()) {
        throw;
      }
      std::string which;
      for (std::size_t i = 0; i < study.choices.size(); ++i) {
        which += (which.empty() ? "" : ", ") + study.choices[i].key + ": " +
                 study.choices[i].labels[odometer[i]];
      }
      reader.fail(lists.keys.front().Mark(), "choices",
                  "the design with " + which + " is invalid: " + error.what());
    }
    study.combinations.push_back(odometer);
    for (std::size_t i = study.choices.size(); i-- > 0;) {
      if (++odometer[i] < static_cast<int>(lists.alternatives[i].size())) {
        break;
      }
      odometer[i] = 0;
    }
  }
}

// `mode:`: one working mode valid for every base design, or any (every mode); none: the first
// base design's default.
void read_study_mode(const Reader& reader, const YAML::Node& root, const StudyRobot& robot,
                     Study& study) {
  const YAML::Node mode = root["mode"];
  if (!mode) {
    study.mode = robot.default_mode(study.bases.front());
    return;
  }
  const std::string written = reader.text(mode, "mode", "a working mode or any");
  for (const RobotDesign& design : study.bases) {
    if (written == "any") {
      if (robot.default_mode(design).size() > 8) {
        reader.fail(mode.Mark(), "mode", "'any' tries every mode: at most 8 legs");
      }
      continue;
    }
    const std::optional<WorkingMode> parsed = robot.parse_mode(design, written);
    if (!parsed) {
      const std::size_t legs = robot.default_mode(design).size();
      reader.fail(mode.Mark(), "mode",
                  "expected any or one + or - per leg (" + std::to_string(legs) + "), got " +
                      sys::quoted(written));
    }
    study.mode = *parsed;
  }
}

// A variable's bounds hold a value for every base design, and each bound makes a valid design.
void check_variable_bounds(const Reader& reader, const YAML::Node& name_node,
                           const YAML::Node& bounds, const std::string& key,
                           const StudyRobot& robot, const Variable& v, const Study& study) {
  const std::string name = name_node.Scalar();
  for (std::size_t c = 0; c < study.bases.size(); ++c) {
    if (std::isnan(v.key->get(study.bases[c]))) {
      if (std::holds_alternative<ParallelStudyDesign>(study.bases[c])) {
        reader.fail(name_node.Mark(), key, "the design (with its choices) has no such value");
      }
      const bool proximal = name.rfind("proximal", 0) == 0;
      const std::string shape = std::visit(
          [&](const auto& design) -> std::string {
            if constexpr (std::is_same_v<std::decay_t<decltype(design)>, ParallelStudyDesign>) {
              return "";
            } else {
              return to_string(proximal ? design.proximal.section.shape
                                        : design.distal.section.shape);
            }
          },
          study.bases[c]);
      reader.fail(name_node.Mark(), key,
                  "the design's section has no such dimension (its shape is " + shape + ")");
    }
    for (const double bound : {v.lower, v.upper}) {
      RobotDesign design = study.bases[c];
      try {
        v.key->set(design, from_file_units(*v.key, bound));
        robot.check(design);
      } catch (const InvalidInput& error) {
        reader.fail(
            bounds.Mark(), key,
            "the bound " + io::engineering(bound) + " makes an invalid design: " + error.what());
      }
    }
  }
}

// One entry KEY: [lower, upper] of `variables:`.
template <class Entry>
Variable read_variable(const Reader& reader, const Entry& entry, const StudyRobot& robot,
                       const Study& study) {
  const std::string name = entry.first.Scalar();
  const std::string key = "variables." + name;
  Variable v;
  v.key = find_design_key(robot, name, &study.bases.front());
  if (v.key == nullptr) {
    std::string names;
    for (const DesignKey& k : keys_of(robot, study.bases.front())) {
      names += (names.empty() ? "" : ", ") + k.key;
    }
    reader.fail(entry.first.Mark(), key,
                "expected a numeric design key of a " + robot.name + " design (" + names +
                    "), got " + sys::quoted(name));
  }
  for (const Choice& choice : study.choices) {
    if (name == choice.key || name.rfind(choice.key + ".", 0) == 0) {
      reader.fail(entry.first.Mark(), key, "also a choice: a key is a variable or a choice");
    }
  }
  const YAML::Node bounds = entry.second;
  if (!bounds.IsSequence() || bounds.size() != 2) {
    reader.fail(reader.where(bounds), key, "expected [lower, upper]");
  }
  // Bare numbers are kept as written (the file's units); a value with a unit is converted.
  const auto bound_of = [&](const YAML::Node& node, const std::string& bound_key) {
    double bare = 0.0;
    if (node.IsScalar() && node.Tag() != "!" && YAML::convert<double>::decode(node, bare) &&
        std::isfinite(bare)) {
      return bare;
    }
    return to_file_units(*v.key, reader.quantity(node, bound_key, v.key->kind));
  };
  v.lower = bound_of(bounds[0], key + "[1]");
  v.upper = bound_of(bounds[1], key + "[2]");
  if (!(v.lower < v.upper)) {
    reader.fail(bounds.Mark(), key, "expected lower < upper");
  }
  check_variable_bounds(reader, entry.first, bounds, key, robot, v, study);
  return v;
}

void read_variables(const Reader& reader, const YAML::Node& root, const StudyRobot& robot,
                    Study& study) {
  const YAML::Node variables = root["variables"];
  if (!variables) {
    return;
  }
  if (!variables.IsMap()) {
    reader.fail(reader.where(variables), "variables",
                "expected a mapping of design keys to [lower, upper]");
  }
  std::vector<std::string> seen;
  for (const auto& entry : variables) {
    refuse_repeated_key(reader, seen, entry.first, "variables");
    study.variables.push_back(read_variable(reader, entry, robot, study));
  }
}

void read_objectives(const Reader& reader, const YAML::Node& root, const StudyRobot& robot,
                     Study& study) {
  const YAML::Node objectives = root["objectives"];
  if (!objectives) {
    return;
  }
  if (!objectives.IsSequence()) {
    reader.fail(reader.where(objectives), "objectives",
                "expected a list of {maximize: INDEX, over: ...} or {minimize: ...}");
  }
  for (std::size_t k = 0; k < objectives.size(); ++k) {
    const std::string key = "objectives[" + std::to_string(k + 1) + "]";
    const YAML::Node entry = reader.mapping(objectives[k], key, {"maximize", "minimize", "over"});
    if (static_cast<bool>(entry["maximize"]) == static_cast<bool>(entry["minimize"])) {
      reader.fail(entry.Mark(), key, "expected exactly one of maximize, minimize");
    }
    Objective o;
    o.maximize = static_cast<bool>(entry["maximize"]);
    const char* sense = o.maximize ? "maximize" : "minimize";
    o.measure = read_measure(reader, entry, key, sense, entry[sense], robot);
    study.objectives.push_back(o);
  }
}

void read_constraints(const Reader& reader, const YAML::Node& root, const StudyRobot& robot,
                      Study& study) {
  const YAML::Node constraints = root["constraints"];
  if (!constraints) {
    return;
  }
  if (!constraints.IsSequence()) {
    reader.fail(reader.where(constraints), "constraints",
                "expected a list of {index: NAME, over: ..., min: X, max: Y}");
  }
  for (std::size_t k = 0; k < constraints.size(); ++k) {
    const std::string key = "constraints[" + std::to_string(k + 1) + "]";
    const YAML::Node entry = reader.mapping(constraints[k], key, {"index", "over", "min", "max"});
    Constraint c;
    c.measure =
        read_measure(reader, entry, key, "index", reader.required(entry, key, "index"), robot);
    if (!entry["min"] && !entry["max"]) {
      reader.fail(entry.Mark(), key, "expected min, max or both");
    }
    if (entry["min"]) {
      c.min = read_limit(reader, entry["min"], key + ".min", c.measure);
    }
    if (entry["max"]) {
      c.max = read_limit(reader, entry["max"], key + ".max", c.measure);
    }
    if (c.min && c.max && !(*c.min <= *c.max)) {
      reader.fail(entry.Mark(), key, "expected min <= max");
    }
    study.constraints.push_back(c);
  }
}

// Whether an objective or a constraint is on the index `name` (any part of it, for "mass").
bool study_uses_index(const Study& study, const std::string& name, bool part) {
  const auto matches = [&](const Measure& m) {
    return part ? m.index.find(name) != std::string::npos : m.index == name;
  };
  for (const Objective& o : study.objectives) {
    if (matches(o.measure)) {
      return true;
    }
  }
  for (const Constraint& c : study.constraints) {
    if (matches(c.measure)) {
      return true;
    }
  }
  return false;
}

// A mass needs every base design's densities (and a density variable positive bounds).
void check_mass_inputs(const Reader& reader, const YAML::Node& root, const Study& study) {
  if (!study_uses_index(study, "mass", true)) {
    return;
  }
  for (const RobotDesign& each : study.bases) {
    if (const auto* parallel_design = std::get_if<ParallelStudyDesign>(&each)) {
      for (const parallel::ElementInfo& element : parallel_design->design->elements) {
        if ((element.type == "beam" || element.type == "arc") && !(element.mass > 0.0)) {
          reader.fail(root.Mark(), "materials",
                      "a mass needs every beam's and arc's density: give the material of " +
                          sys::quoted(element.name) + " a density (kg/m^3)");
        }
      }
      continue;
    }
    const auto [proximal, distal] = std::visit(
        [](const auto& design) {
          if constexpr (std::is_same_v<std::decay_t<decltype(design)>, ParallelStudyDesign>) {
            return std::pair{0.0, 0.0};
          } else {
            return std::pair{design.proximal.material.density, design.distal.material.density};
          }
        },
        each);
    for (const auto& [link, density] :
         {std::pair{"proximal", proximal}, std::pair{"distal", distal}}) {
      if (!(density > 0.0)) {
        reader.fail(root.Mark(), std::string(link) + ".material.density",
                    "a mass needs the links' density: give material.density (kg/m^3) or "
                    "use a preset");
      }
    }
  }
  for (const Variable& v : study.variables) {
    if (v.key->key.find("density") != std::string::npos && !(v.lower > 0.0)) {
      reader.fail(root["variables"].Mark(), "variables." + v.key->key,
                  "expected a positive density");
    }
  }
}

// `wrench:` and `wrench_frame:`, and the load that the loaded indices need.
void read_study_load(const Reader& reader, const YAML::Node& root, Study& study) {
  if (const YAML::Node wrench = root["wrench"]) {
    if (!wrench.IsSequence() || wrench.size() != 6) {
      reader.fail(reader.where(wrench), "wrench", "expected [Fx, Fy, Fz, Mx, My, Mz] (N, N m)");
    }
    for (int j = 0; j < 6; ++j) {
      const double value = reader.number(wrench[j], "wrench", j < 3 ? "N" : "N m");
      if (std::abs(value) > 1e9) {
        reader.fail(wrench[j].Mark(), "wrench", "expected a value within +-1e9");
      }
      study.wrench(j) = value;
    }
  }
  if (const YAML::Node frame = root["wrench_frame"]) {
    const std::string written = reader.text(frame, "wrench_frame", "base or platform");
    const std::optional<robot::WrenchFrame> named = robot::wrench_frame_named(written);
    if (!named) {
      reader.fail(frame.Mark(), "wrench_frame",
                  "expected base or platform (the axes of wrench), got " + sys::quoted(written));
    }
    study.wrench_frame = *named;
  }
  for (const robot::PoseIndex& index : robot::pose_indices()) {
    const char* loaded = index.name;
    if (loaded != std::string("deflection") && !large_displacement_index(loaded)) {
      continue;  // the indices under the load: deflection and the large-displacement ones
    }
    const bool used = study_uses_index(study, loaded, false);
    if (used && !root["wrench"]) {
      reader.fail(
          root.Mark(), "wrench",
          std::string("the index '") + loaded + "' needs a load: wrench: [Fx, Fy, Fz, Mx, My, Mz]");
    }
    if (used && loaded != std::string("deflection") && study.wrench.isZero()) {
      reader.fail(root["wrench"].Mark(), "wrench",
                  std::string("the index '") + loaded + "' needs a nonzero load");
    }
  }
}

// `point:`, `singularity_threshold:` and `linear_tolerance:`.
void read_study_settings(const Reader& reader, const YAML::Node& root, const StudyRobot& robot,
                         Study& study) {
  if (const YAML::Node point = root["point"]) {
    const std::string written = reader.text(point, "point", "centre or tool");
    if (written != "centre" && written != "tool") {
      reader.fail(point.Mark(), "point", "expected centre or tool, got " + sys::quoted(written));
    }
    study.at_tool_point = written == "tool";
    if (study.at_tool_point && !robot.has_tool_point) {
      reader.fail(point.Mark(), "point",
                  "a " + robot.name + " design has no tool point: " + robot.no_tool_point);
    }
  }
  if (const YAML::Node threshold = root["singularity_threshold"]) {
    study.singularity_threshold = reader.number(threshold, "singularity_threshold", "- in [0, 1]");
    if (!(study.singularity_threshold >= 0.0 && study.singularity_threshold <= 1.0)) {
      reader.fail(threshold.Mark(), "singularity_threshold", "expected a value in [0, 1]");
    }
  }
  // linear-valid-load's limit on linear-error (M51), as map's --linear-tolerance.
  if (const YAML::Node tolerance = root["linear_tolerance"]) {
    study.linear_tolerance = reader.number(tolerance, "linear_tolerance", "- in [1e-6, 1]");
    if (!(study.linear_tolerance >= 1e-6 && study.linear_tolerance <= 1.0)) {
      reader.fail(tolerance.Mark(), "linear_tolerance", "expected a fraction in [1e-6, 1]");
    }
  }
}

// An integer setting SECTION.NAME in [low, high] (sweep's and optimize's counts and seeds).
double read_study_integer(const Reader& reader, const YAML::Node& section,
                          const std::string& section_key, const char* name, double low,
                          double high) {
  const YAML::Node n = section[name];
  const std::string key = section_key + "." + name;
  const double value = reader.number(n, key, "-");
  if (value != std::floor(value) || value < low || value > high) {
    reader.fail(
        n.Mark(), key,
        "expected an integer in [" + io::engineering(low) + ", " + io::engineering(high) + "]");
  }
  return value;
}

// `sweep:` (method grid or lhs and their keys), and the sweep's size within kMaxSweepDesigns.
void read_study_sweep(const Reader& reader, const YAML::Node& root, Study& study) {
  if (const YAML::Node sweep = root["sweep"]) {
    reader.mapping(sweep, "sweep", {"method", "points", "samples", "seed"});
    const std::string method =
        sweep["method"] ? reader.text(sweep["method"], "sweep.method", "grid or lhs") : "grid";
    if (method != "grid" && method != "lhs") {
      reader.fail(sweep["method"].Mark(), "sweep.method",
                  "expected grid or lhs, got " + sys::quoted(method));
    }
    study.sweep.method =
        method == "grid" ? SweepSettings::Method::grid : SweepSettings::Method::lhs;
    if (sweep["points"]) {
      if (method != "grid") {
        reader.fail(sweep["points"].Mark(), "sweep.points", "a grid's key; lhs takes samples");
      }
      study.sweep.points =
          static_cast<int>(read_study_integer(reader, sweep, "sweep", "points", 1, 1000));
    }
    if (sweep["samples"] || sweep["seed"]) {
      if (method != "lhs") {
        reader.fail((sweep["samples"] ? sweep["samples"] : sweep["seed"]).Mark(),
                    sweep["samples"] ? "sweep.samples" : "sweep.seed",
                    "a Latin hypercube's key (method: lhs); a grid takes points");
      }
    }
    if (sweep["samples"]) {
      study.sweep.samples = static_cast<std::size_t>(read_study_integer(
          reader, sweep, "sweep", "samples", 1, static_cast<double>(kMaxSweepDesigns)));
    }
    if (sweep["seed"]) {
      study.sweep.seed = static_cast<std::uint64_t>(
          read_study_integer(reader, sweep, "sweep", "seed", 0, static_cast<double>(kMaxSeed)));
    }
  }
  if (sweep_size(study) > kMaxSweepDesigns ||
      (study.sweep.method == SweepSettings::Method::grid &&
       std::pow(static_cast<double>(study.sweep.points),
                static_cast<double>(study.variables.size())) *
               static_cast<double>(study.bases.size()) >
           static_cast<double>(kMaxSweepDesigns))) {
    reader.fail(root["sweep"] ? root["sweep"].Mark() : root.Mark(), "sweep",
                "expected at most " + std::to_string(kMaxSweepDesigns) + " designs");
  }
}

// `optimize:` (seed, evaluations, NSGA-II's population).
void read_study_optimize(const Reader& reader, const YAML::Node& root, Study& study) {
  const YAML::Node optimize = root["optimize"];
  if (!optimize) {
    return;
  }
  reader.mapping(optimize, "optimize", {"seed", "evaluations", "population"});
  if (optimize["seed"]) {
    study.optimize.seed = static_cast<std::uint64_t>(
        read_study_integer(reader, optimize, "optimize", "seed", 0, static_cast<double>(kMaxSeed)));
  }
  if (optimize["evaluations"]) {
    study.optimize.evaluations = static_cast<std::size_t>(
        read_study_integer(reader, optimize, "optimize", "evaluations", kMinEvaluations,
                           static_cast<double>(kMaxEvaluations)));
  }
  if (optimize["population"]) {
    study.optimize.population =
        static_cast<int>(read_study_integer(reader, optimize, "optimize", "population", 8, 10000));
    if (study.optimize.population % 4 != 0) {
      reader.fail(optimize["population"].Mark(), "optimize.population",
                  "expected a multiple of 4 (NSGA-II)");
    }
  }
}

// The self-contained text: the base design and the poses inline, the rest as written.
std::string self_contained_study(const YAML::Node& root, const BaseDocument& base,
                                 const Study& study) {
  YAML::Node document = YAML::Clone(root);
  document["design"] = YAML::Clone(base.root);
  if (study.workspace.kind == "poses") {
    YAML::Node poses(YAML::NodeType::Sequence);
    for (const robot::Pose& d : study.workspace.written) {
      YAML::Node row(YAML::NodeType::Sequence);
      row.SetStyle(YAML::EmitterStyle::Flow);
      for (int j = 0; j < d.size(); ++j) {
        char buffer[32];
        const auto [end, error] = std::to_chars(buffer, buffer + sizeof(buffer), d(j));
        row.push_back(std::string(buffer, error == std::errc() ? end : buffer));
      }
      poses.push_back(row);
    }
    document["workspace"]["poses"] = poses;
  }
  if (!root["name"]) {
    document["name"] = study.name;
  }
  YAML::Emitter out;
  out << document;
  return std::string(out.c_str()) + "\n";
}

}  // namespace

Study parse_study(const std::string& text, const std::string& source, const std::string& folder,
                  std::vector<std::string>* warnings) {
  return io::detail::read_document<Study>(
      text, source, "study", [&](const Reader& reader, const YAML::Node& root) {
        if (!root || root.IsNull()) {
          reader.fail(YAML::Mark(), "",
                      "the study file is empty; expected a mapping of study keys");
        }
        reader.mapping(root, "",
                       {"name", "design", "workspace", "mode", "variables", "choices", "objectives",
                        "constraints", "wrench", "wrench_frame", "point", "singularity_threshold",
                        "linear_tolerance", "sweep", "optimize"});
        Study study;
        study.source = source;
        study.name = read_study_name(reader, root, source);
        const BaseDocument base =
            read_base(reader, reader.required(root, "", "design"), source, folder);
        const StudyRobot& robot = robot_of(Reader(base.source), base.root);
        const ChoiceLists choices = read_choice_lists(reader, root, study);
        read_base_designs(reader, root, base, robot, choices, study, warnings);
        study.workspace = read_workspace(reader, reader.required(root, "", "workspace"), folder,
                                         robot, study.bases.front());
        read_study_mode(reader, root, robot, study);
        read_variables(reader, root, robot, study);
        read_objectives(reader, root, robot, study);
        read_constraints(reader, root, robot, study);
        check_mass_inputs(reader, root, study);
        read_study_load(reader, root, study);
        read_study_settings(reader, root, robot, study);
        read_study_sweep(reader, root, study);
        read_study_optimize(reader, root, study);
        study.document = self_contained_study(root, base, study);
        return study;
      });
}

Study load_study(const std::string& path, std::vector<std::string>* warnings) {
  std::string text;
  try {
    text = io::read_text_file(path, "the study file");
  } catch (const io::InputFileError& error) {
    throw DesignFileError(error.what());
  }
  const std::filesystem::path folder = std::filesystem::path(path).parent_path();
  return parse_study(text, path, folder.empty() ? "." : folder.string(), warnings);
}

std::string study_to_yaml(const Study& study) {
  return study.document;
}

}  // namespace msa::study
