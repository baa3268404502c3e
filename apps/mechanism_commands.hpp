#pragma once
// The commands that also accept a mechanism file (kind: mechanism): stiffness, deflection, link.

#include <nlohmann/json.hpp>
#include <string>

#include "cli_common.hpp"
#include "msa/io/mechanism_yaml.hpp"
#include "nonlinear_report.hpp"

namespace msa::cli {

/// Whether the command's design file is a mechanism file (it has a top-level `kind:`); false
/// for anything unreadable, which the design reader then reports.
bool is_mechanism_file(const CommonOptions& common);

/// UsageError when --orientation or --mode was given for a mechanism file (they would be
/// silently ignored).
void refuse_pose_flags(const PoseOptions& pose);

/// K at the output node(s); with one output, its indices and rank.
int run_mechanism_stiffness(const CommonOptions& common);
/// The output's deflection under the wrench (--wrench, else the file's `wrench:`), and every
/// node's deflection and every element's wrench.
int run_mechanism_deflection(const CommonOptions& common, const std::string& wrench,
                             const NonlinearRequest& nonlinear = {});
/// What a robot at a pose adds to the reports of its structure (a robot family without its own
/// reports: the generic parallel robot): the JSON's `kind` and the keys before the structure's,
/// the text's name of the structure and the lines after the title.
struct StructureReport {
  std::string kind = "mechanism";
  std::string what;   ///< "mechanism" when empty; e.g. "robot" gives "robot 'NAME'"
  std::string lines;  ///< after the title line, each ending in "\n"
  nlohmann::json json = nlohmann::json::object();  ///< e.g. robot, pose, theta
  nlohmann::json json_header(const io::Mechanism& mechanism) const;
  std::string title(const io::Mechanism& mechanism) const;
};
int report_structure_stiffness(const io::Mechanism& mechanism, bool json,
                               const StructureReport& report);
int report_structure_deflection(const io::Mechanism& mechanism, const std::string& wrench_text,
                                bool json, const NonlinearRequest& nonlinear,
                                const StructureReport& report);

/// One flexible element's compliance (in its frame and in global axes); with no name, the list
/// of elements.
int run_mechanism_link(const CommonOptions& common, const std::string& element);

}  // namespace msa::cli
