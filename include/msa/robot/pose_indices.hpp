#pragma once
/// @file
/// The stiffness indices of a pose (docs/model.md, M22 and M28): the one table of their public
/// names, units, meanings and plot labels, and of how each is read from a PoseResult, whichever
/// robot filled it. `map --index`, `batch --fields`, `compare`, the design studies, the Python
/// package (`pose_indices`, `batch`, `map`) and its pictures (msa_stiffness.plot) all take them
/// from here.

#include <string>
#include <vector>

namespace msa::robot {

struct PoseResult;      // msa/robot/pose_result.hpp
struct BatchRequest;    // msa/robot/pose_result.hpp
enum class PoseStatus;  // msa/robot/pose_result.hpp

/// A stiffness index of a pose, as `map --index`, `batch --fields` and Python name it (public
/// names), with its unit and how to read it from a PoseResult (docs/model.md, M22).
struct PoseIndex {
  const char* name;
  const char* unit;
  bool needs_indices;  ///< computed only with BatchRequest::indices
  double (*value)(const PoseResult&);
  const char* meaning;   ///< one line for --help and the docs
  const char* title;     ///< a picture's panel title (msa_stiffness.plot)
  const char* quantity;  ///< a picture's colour bar or y axis, without the unit
};
/// Every index, in the documented order.
const std::vector<PoseIndex>& pose_indices();
/// nullptr when unknown.
const PoseIndex* find_pose_index(const std::string& name);
/// "a, b, c" for messages.
std::string pose_index_names();
/// Asks `request` for what `index` needs (indices, deflection, conditioning).
void request_index(BatchRequest& request, const PoseIndex& index);
/// Whether `request` computes `index` (the converse of request_index).
bool computes_index(const BatchRequest& request, const PoseIndex& index);
/// Whether `index` needs the large-displacement model (request_index sets large_displacement):
/// loaded-deflection, linear-error, critical-load, critical-load-bounded, linear-valid-load.
bool needs_large_displacement(const PoseIndex& index);
/// Whether `index` is given at a pose of `status`: every index at an ok pose; at a limit-point
/// or diverged one (the wrench not carried) only the load path's limits, critical-load,
/// critical-load-bounded and linear-valid-load (M50, M51); none elsewhere.
bool index_defined(const PoseIndex& index, PoseStatus status);
/// The index's unit for `request`: the table's, except critical-load and linear-valid-load,
/// "N m" under a pure moment (they are the wrench's magnitude).
std::string index_unit(const PoseIndex& index, const BatchRequest& request);
/// The index always written beside `index`, or nullptr: critical-load-bounded beside
/// critical-load, since a critical load at the search's cap (or where the path stopped) is only a
/// lower bound and must not be read as the structure's strength without its flag (M50).
const PoseIndex* companion_index(const PoseIndex& index);
/// `indices` with each one's companion (companion_index) after it where the list lacks it.
std::vector<const PoseIndex*> with_companions(const std::vector<const PoseIndex*>& indices);
/// Whether a larger value of the index is better (a stiffness, a distance to a singularity) or
/// worse (a deflection).
bool larger_is_better(const PoseIndex& index);

}  // namespace msa::robot
