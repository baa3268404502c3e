#pragma once
/// @file
/// A workspace evaluated as a whole (a design study's, `compare --workspace`): its poses in chunks
/// of kWorkspaceChunk (msa/robot/pose_grid.hpp), so that at most one chunk's results are held,
/// and each index reduced over the usable poses as they arrive: minimum, maximum, mean, a
/// quantile (numpy's linear interpolation between order statistics, so that a user can recompute
/// it) and the worst pose. The one streaming path of both.

#include <cstddef>
#include <functional>
#include <vector>

#include "msa/robot/pose.hpp"
#include "msa/robot/pose_result.hpp"
#include "msa/types.hpp"

namespace msa::robot {

/// One index reduced over usable poses, added in pose order.
class WorkspaceReduction {
 public:
  /// `worst_is_smallest`: where the index is worst (a stiffness: its smallest value);
  /// `keep_values`: whether quantile() will be asked (8 bytes a pose are kept for it).
  WorkspaceReduction(bool worst_is_smallest, bool keep_values)
      : worst_is_smallest_(worst_is_smallest), keep_values_(keep_values) {}

  /// The value of pose `pose` (its index in the workspace).
  void add(double value, std::size_t pose);

  std::size_t count() const { return count_; }
  double min() const { return min_; }
  double max() const { return max_; }
  /// The sum in pose order over the count: the same for any chunk size.
  double mean() const { return sum_ / static_cast<double>(count_); }
  /// q in [0, 1] (keep_values only; sorts the kept values).
  double quantile(double q);
  /// The first pose with the worst value.
  std::size_t worst_pose() const { return worst_pose_; }

 private:
  bool worst_is_smallest_;
  bool keep_values_;
  std::size_t count_ = 0;
  double min_ = 0.0, max_ = 0.0, sum_ = 0.0;
  std::size_t worst_pose_ = 0;
  std::vector<double> values_;
};

/// numpy's linear quantile of `values` (sorted in place), q in [0, 1]; values not empty.
double linear_quantile(std::vector<double>& values, double q);

/// Evaluates `poses` chunk after chunk: `evaluate(chunk, results)` fills one result per pose of
/// the chunk, then `consume(first, chunk, results)` sees them (`first`: the index in `poses` of
/// the chunk's first pose). `chunk` and `results` are the caller's buffers.
void evaluate_workspace_in_chunks(
    const std::vector<Pose>& poses, std::vector<Pose>& chunk, std::vector<PoseResult>& results,
    const std::function<void(const std::vector<Pose>&, std::vector<PoseResult>&)>& evaluate,
    const std::function<void(std::size_t, const std::vector<Pose>&,
                             const std::vector<PoseResult>&)>& consume);

}  // namespace msa::robot
