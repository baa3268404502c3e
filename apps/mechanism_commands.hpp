#pragma once
// The commands that also accept a mechanism file (kind: mechanism): stiffness, deflection, link.

#include <string>
#include "nonlinear_report.hpp"

#include "cli_common.hpp"

namespace msa::cli {

/// Whether the file at `path` is a mechanism file (it has a top-level `kind:`); false
/// for anything unreadable, which the design reader then reports.
bool is_mechanism_file(const std::string& path);

/// UsageError when --orientation or --mode was given for a mechanism file (they would be
/// silently ignored).
void refuse_pose_flags(const PoseOptions& pose);

/// K at the output node(s); with one output, its indices and rank.
int run_mechanism_stiffness(const std::string& path, bool json);
/// The output's deflection under the wrench (--wrench, else the file's `wrench:`), and every
/// node's deflection and every element's wrench.
int run_mechanism_deflection(const std::string& path, const std::string& wrench, bool json,
                             const NonlinearRequest& nonlinear = {});
/// One flexible element's compliance (in its frame and in global axes); with no name, the list
/// of elements.
int run_mechanism_link(const std::string& path, const std::string& element, bool json);

}  // namespace msa::cli
