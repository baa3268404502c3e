#pragma once
/// @file
/// A design's summary over a workspace, as `compare` reports it (docs/commands.md, compare): the
/// fractions of poses by status and, for each index, its minimum, mean, quantile, maximum and
/// worst pose over the poses it is given at (robot::index_defined). The reduction is the
/// studies' own (robot::WorkspaceReduction, whose quantile is the one definition,
/// robot::linear_quantile: numpy's default); the poses are evaluated
/// in chunks (robot::evaluate_workspace_in_chunks), so at most one chunk's results are held.

#include <cstddef>
#include <functional>
#include <vector>

#include "msa/robot/pose.hpp"
#include "msa/robot/pose_indices.hpp"
#include "msa/robot/pose_result.hpp"
#include "msa/robot/workspace_reduction.hpp"

namespace msa::study {

/// One index over the workspace.
struct IndexSummary {
  std::size_t count = 0;  ///< the poses it is given at (robot::index_defined); 0: none
  double min = 0, mean = 0, quantile = 0, max = 0;
  robot::Pose worst;  ///< the first worst pose (the smallest value where larger is better)
};

/// The fractions of the workspace's poses by status and each index's summary.
struct WorkspaceSummary {
  double usable = 0;  ///< ok
  /// Reachable, regular poses whose structure does not carry the wrench (M50, M51).
  double limit_point = 0, diverged = 0;
  double singular = 0, unreachable = 0;
  /// In the order of the indices; empty when no index is given at any pose.
  std::vector<IndexSummary> indices;
};

/// Evaluates the poses of a chunk, one result per pose.
using ChunkEvaluator =
    std::function<void(const std::vector<robot::Pose>& chunk, std::vector<robot::PoseResult>&)>;

/// The buffers of summarize_workspace, reused from one design to the next.
struct WorkspaceBuffers {
  std::vector<robot::Pose> chunk;
  std::vector<robot::PoseResult> results;
};

/// `poses` evaluated by `evaluate` and summarised: `quantile` in [0, 1] (0.05: the 5 % quantile).
WorkspaceSummary summarize_workspace(const std::vector<robot::Pose>& poses,
                                     const std::vector<const robot::PoseIndex*>& indices,
                                     double quantile, const ChunkEvaluator& evaluate,
                                     WorkspaceBuffers& buffers);

}  // namespace msa::study
