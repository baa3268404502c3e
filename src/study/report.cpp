// The JSON of design studies (docs/design-studies.md): one design's record, the study's
// description. Shared by the command line (report.json, sweep.json, --json) and Python.
#include "msa/study/report.hpp"
#include "msa/constants.hpp"

#include <cmath>

#include "msa/io/quantity.hpp"

namespace msa::study {

nlohmann::json number_or_null(double value) {
  return std::isfinite(value) ? nlohmann::json(value) : nlohmann::json(nullptr);
}

std::string violation_text(const Study& s, const Violation& v) {
  const Measure& m = s.constraints[v.constraint].measure;
  const std::string unit = m.unit() == "-" ? "" : " " + m.unit();
  return "'" + m.name() + "' " +
         (std::isfinite(v.value) ? io::engineering(v.value) + unit : std::string("undefined")) +
         " (" + (v.minimum ? "min " : "max ") + io::engineering(v.limit) + unit + ")";
}

std::string violations_text(const Study& s, const Evaluation& e) {
  std::string text;
  for (const Violation& v : violations(s, e)) {
    text += (text.empty() ? "" : ", ") + violation_text(s, v);
  }
  return text;
}

nlohmann::json violations_json(const Study& s, const Evaluation& e) {
  nlohmann::json list = nlohmann::json::array();
  for (const Violation& v : violations(s, e)) {
    list.push_back({{"constraint", s.constraints[v.constraint].measure.name()},
                    {"value", number_or_null(v.value)},
                    {"limit", v.limit},
                    {"bound", v.minimum ? "min" : "max"},
                    {"unit", s.constraints[v.constraint].measure.unit()}});
  }
  return list;
}

// One design as a JSON object with the columns of designs.csv (numbers as numbers).
nlohmann::json record_json(const Study& s, const DesignRecord& r) {
  nlohmann::json row;
  nlohmann::json variables, choices;
  for (std::size_t i = 0; i < s.variables.size(); ++i) {
    variables[s.variables[i].key->key] = r.x[i];
  }
  for (std::size_t i = 0; i < s.choices.size(); ++i) {
    choices[s.choices[i].key] = s.choices[i].labels[s.combinations[r.combination][i]];
  }
  row["variables"] = variables.is_null() ? nlohmann::json::object() : variables;
  row["choices"] = choices.is_null() ? nlohmann::json::object() : choices;
  const Evaluation& e = r.evaluation;
  row["mode"] = e.valid ? nlohmann::json(to_string(e.mode)) : nlohmann::json(nullptr);
  nlohmann::json objectives = nlohmann::json::array();
  for (std::size_t k = 0; k < s.objectives.size(); ++k) {
    objectives.push_back({{"name", s.objectives[k].measure.name()},
                          {"sense", s.objectives[k].maximize ? "maximize" : "minimize"},
                          {"over", s.objectives[k].measure.over == Aggregate::none
                                       ? nlohmann::json(nullptr)
                                       : nlohmann::json(s.objectives[k].measure.name().substr(
                                             s.objectives[k].measure.index.size() + 1))},
                          {"unit", s.objectives[k].measure.unit()},
                          {"value", e.valid ? number_or_null(e.objectives[k]) : nullptr}});
  }
  row["objectives"] = objectives;
  nlohmann::json constraints = nlohmann::json::array();
  for (std::size_t k = 0; k < s.constraints.size(); ++k) {
    const Constraint& c = s.constraints[k];
    nlohmann::json entry{
        {"index", c.measure.index},
        {"name", c.measure.name()},
        {"over", c.measure.over == Aggregate::none
                     ? nlohmann::json(nullptr)
                     : nlohmann::json(c.measure.name().substr(c.measure.index.size() + 1))},
        {"unit", c.measure.unit()},
        {"value", e.valid ? number_or_null(e.constraints[k]) : nullptr},
        {"margin", e.valid ? number_or_null(e.margins[k]) : nullptr},
        {"ok", e.valid && std::isfinite(e.margins[k]) && e.margins[k] >= 0.0}};
    if (c.min) {
      entry["min"] = *c.min;
    }
    if (c.max) {
      entry["max"] = *c.max;
    }
    constraints.push_back(entry);
  }
  row["constraints"] = constraints;
  row["feasible"] = e.feasible;
  row["violated"] = e.valid && e.violated >= 0
                        ? nlohmann::json(s.constraints[e.violated].measure.name())
                        : nlohmann::json(nullptr);
  row["violations"] = violations_json(s, e);  // every one; `violated` is the first
  row["reachable"] = e.reachable;
  // The worst pose in the robot's coordinates as files write them; the spherical robot's also
  // under its original name, worst_pose_zyx_deg (kept for the JSON's readers, docs/commands.md).
  const robot::PoseCoordinates& coordinates = pose_coordinates(s.robot(), s.bases.front());
  const robot::Pose written = worst_pose_as_written(s, e);
  nlohmann::json worst = nlohmann::json::array();
  for (int k = 0; k < coordinates.count; ++k) {
    worst.push_back(number_or_null(written(k)));
  }
  const bool has_worst = e.valid && e.worst_pose.size() > 0 && std::isfinite(e.worst_pose(0));
  row["worst_pose"] = has_worst ? worst : nullptr;
  if (s.bases.front().index() == 0) {
    row["worst_pose_zyx_deg"] = has_worst ? worst : nullptr;
  }
  if (!e.error.empty()) {
    row["error"] = e.error;
  }
  return row;
}

// What every study output's metadata holds about the study.
nlohmann::json study_json(const Study& s, const std::string& command_line) {
  nlohmann::json j;
  j["study"] = s.name;
  j["study_file"] = s.source;
  const StudyRobot& robot = s.robot();
  j["robot"] = robot.name;
  j["design"] = design_name(s.bases.front());
  j["output_point"] = robot.output_point;
  nlohmann::json coordinates = nlohmann::json::array();
  bool all_degrees = true;
  const robot::PoseCoordinates& pose = pose_coordinates(robot, s.bases.front());
  for (int k = 0; k < pose.count; ++k) {
    const auto c = static_cast<std::size_t>(k);
    coordinates.push_back({{"name", pose.names[c]}, {"unit", pose.units[c]}});
    all_degrees = all_degrees && std::string(pose.units[c]) == "deg";
  }
  const std::vector<double> at(s.workspace.at.data(),
                               s.workspace.at.data() + s.workspace.at.size());
  j["workspace"] = {{"kind", s.workspace.kind},
                    {"spec", s.workspace.spec},
                    {"poses", s.workspace.poses.size()},
                    {"coordinates", coordinates},
                    {"at", at}};
  if (all_degrees) {
    j["workspace"]["at_deg"] = at;  // the spherical robot's original key
  }
  j["mode"] = s.mode ? to_string(*s.mode) : "any";
  nlohmann::json variables = nlohmann::json::array();
  for (const Variable& v : s.variables) {
    variables.push_back(
        {{"key", v.key->key},
         {"unit", v.key->kind == io::QuantityKind::angle ? "deg" : io::bare_unit(v.key->kind)},
         {"lower", v.lower},
         {"upper", v.upper}});
  }
  j["variables"] = variables;
  nlohmann::json choices = nlohmann::json::array();
  for (const Choice& c : s.choices) {
    choices.push_back({{"key", c.key}, {"values", c.labels}});
  }
  j["choices"] = choices;
  nlohmann::json objectives = nlohmann::json::array();
  for (const Objective& o : s.objectives) {
    objectives.push_back({{"name", o.measure.name()},
                          {"sense", o.maximize ? "maximize" : "minimize"},
                          {"unit", o.measure.unit()}});
  }
  j["objectives_spec"] = objectives;
  nlohmann::json constraints = nlohmann::json::array();
  for (const Constraint& c : s.constraints) {
    nlohmann::json entry{{"name", c.measure.name()}, {"unit", c.measure.unit()}};
    if (c.min) {
      entry["min"] = *c.min;
    }
    if (c.max) {
      entry["max"] = *c.max;
    }
    constraints.push_back(entry);
  }
  j["constraints_spec"] = constraints;
  j["point"] = s.at_tool_point ? "tool" : "centre";
  j["wrench_frame"] = robot::to_string(s.wrench_frame);
  j["command_line"] = command_line;
  j["version"] = "msa-stiffness 0.1.0";
  return j;
}

std::string csv_line(const std::vector<std::string>& cells) {
  std::string line;
  for (std::size_t k = 0; k < cells.size(); ++k) {
    const std::string& text = cells[k];
    line += k ? "," : "";
    if (text.find_first_of(",\"\n\r") == std::string::npos) {
      line += text;
      continue;
    }
    line += '"';
    for (const char c : text) {
      line += c == '"' ? std::string("\"\"") : std::string(1, c);
    }
    line += '"';
  }
  return line + "\n";
}

std::string records_csv(const Study& study, const std::vector<DesignRecord>& records, bool header) {
  std::string text = header ? csv_line(record_columns(study)) : std::string();
  for (const DesignRecord& r : records) {
    text += csv_line(record_cells(study, r));
  }
  return text;
}

}  // namespace msa::study
