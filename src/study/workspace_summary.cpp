// A design's summary over a workspace (msa/study/workspace_summary.hpp), compare's reduction.
#include "msa/study/workspace_summary.hpp"

namespace msa::study {

WorkspaceSummary summarize_workspace(const std::vector<robot::Pose>& poses,
                                     const std::vector<const robot::PoseIndex*>& indices,
                                     double quantile, const ChunkEvaluator& evaluate,
                                     WorkspaceBuffers& buffers) {
  std::vector<robot::WorkspaceReduction> reductions;
  for (const robot::PoseIndex* index : indices) {
    reductions.emplace_back(robot::larger_is_better(*index), true);
  }
  std::size_t ok = 0, limit_point = 0, diverged = 0, singular = 0, unreachable = 0;
  robot::evaluate_workspace_in_chunks(
      poses, buffers.chunk, buffers.results, evaluate,
      [&](std::size_t first, const std::vector<robot::Pose>& chunk,
          const std::vector<robot::PoseResult>& results) {
        for (std::size_t k = 0; k < chunk.size(); ++k) {
          const robot::PoseStatus status = results[k].status;
          ok += status == robot::PoseStatus::ok ? 1 : 0;
          limit_point += status == robot::PoseStatus::limit_point ? 1 : 0;
          diverged += status == robot::PoseStatus::diverged ? 1 : 0;
          singular += status == robot::PoseStatus::singular ? 1 : 0;
          unreachable += status == robot::PoseStatus::unreachable ? 1 : 0;
          // Each index over the poses it is given at: every index at the usable poses, the load
          // limits also where the wrench is not carried (M50, M51).
          for (std::size_t i = 0; i < indices.size(); ++i) {
            if (robot::index_defined(*indices[i], status)) {
              reductions[i].add(indices[i]->value(results[k]), first + k);
            }
          }
        }
      });
  WorkspaceSummary summary;
  const auto fraction = [&](std::size_t count) {
    return poses.empty() ? 0.0 : static_cast<double>(count) / static_cast<double>(poses.size());
  };
  summary.usable = fraction(ok);
  summary.limit_point = fraction(limit_point);
  summary.diverged = fraction(diverged);
  summary.singular = fraction(singular);
  summary.unreachable = fraction(unreachable);
  std::size_t given = 0;
  for (const robot::WorkspaceReduction& r : reductions) {
    given += r.count();
  }
  for (std::size_t i = 0; i < indices.size() && given > 0; ++i) {
    robot::WorkspaceReduction& r = reductions[i];
    IndexSummary index;
    index.count = r.count();
    if (index.count > 0) {
      index.min = r.min();
      index.max = r.max();
      index.mean = r.mean();
      index.quantile = r.quantile(quantile);
      index.worst = poses[r.worst_pose()];
    }
    summary.indices.push_back(index);
  }
  return summary;
}

}  // namespace msa::study
