#pragma once
/// @file
/// The JSON form of studies and their designs (docs/design-studies.md, "Outputs").

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "msa/study/study.hpp"

namespace msa::study {

/// A finite number, or null.
nlohmann::json number_or_null(double value);

/// One design: variables (key -> value in file units), choices, mode, objectives and
/// constraints (name, value, limits, margin, ok), feasible, violated (the first constraint not
/// met), violations (violations_json), reachable, worst_pose_zyx_deg, error.
nlohmann::json record_json(const Study& study, const DesignRecord& record);

/// Every constraint `e` does not meet, as [{constraint, value, limit, bound: min|max, unit}]
/// (value null when undefined); empty when it meets them all.
nlohmann::json violations_json(const Study& study, const Evaluation& e);
/// One unmet constraint for messages: "'reachable' 0.65595 (min 0.7)", "'mass' 0.111 kg (max
/// 0.01 kg)", "'clearance:min' undefined (min 0 m)".
std::string violation_text(const Study& study, const Violation& violation);
/// Every one of them, separated by ", " (empty when none).
std::string violations_text(const Study& study, const Evaluation& e);

/// What a study asks: its file, design, workspace, mode, variables, choices, objectives_spec,
/// constraints_spec, point, command_line, version.
nlohmann::json study_json(const Study& study, const std::string& command_line);

/// The optimizer's history as report.json keys (docs/design-studies.md, "Outputs"): `history`
/// ([evaluations, best] per point; with several objectives [evaluations, designs on the front,
/// hypervolume, best of each objective]), `history_meaning` and, with several objectives,
/// `hypervolume_reference` (how the hypervolume is normalised).
nlohmann::json history_json(const Study& study, const OptimizeResult& result);

/// One CSV line (with its newline): fields quoted when they hold a comma, a quote or a line
/// break (RFC 4180).
std::string csv_line(const std::vector<std::string>& cells);

/// The rows of designs.csv for `records`, with the header line when `header`.
std::string records_csv(const Study& study, const std::vector<DesignRecord>& records, bool header);

}  // namespace msa::study
