#include "msa/robot/workspace_reduction.hpp"

#include <algorithm>
#include <cmath>

#include "msa/robot/pose_grid.hpp"

namespace msa::robot {

void WorkspaceReduction::add(double value, std::size_t pose) {
  if (count_ == 0 || (worst_is_smallest_ ? value < min_ : value > max_)) {
    worst_pose_ = pose;  // strictly worse than every earlier pose: the first worst is kept
  }
  min_ = count_ ? std::min(min_, value) : value;
  max_ = count_ ? std::max(max_, value) : value;
  sum_ += value;
  ++count_;
  if (keep_values_) {
    values_.push_back(value);
  }
}

double WorkspaceReduction::quantile(double q) {
  return linear_quantile(values_, q);
}

double linear_quantile(std::vector<double>& values, double q) {
  std::sort(values.begin(), values.end());
  const double position = q * static_cast<double>(values.size() - 1);
  const std::size_t below = static_cast<std::size_t>(std::floor(position));
  const std::size_t above = std::min(values.size() - 1, below + 1);
  const double fraction = position - static_cast<double>(below);
  return values[below] + fraction * (values[above] - values[below]);
}

void evaluate_workspace_in_chunks(
    const std::vector<Pose>& poses, std::vector<Pose>& chunk, std::vector<PoseResult>& results,
    const std::function<void(const std::vector<Pose>&, std::vector<PoseResult>&)>& evaluate,
    const std::function<void(std::size_t, const std::vector<Pose>&,
                             const std::vector<PoseResult>&)>& consume) {
  for (std::size_t first = 0; first < poses.size(); first += kWorkspaceChunk) {
    const std::size_t count = std::min(kWorkspaceChunk, poses.size() - first);
    chunk.assign(poses.begin() + static_cast<std::ptrdiff_t>(first),
                 poses.begin() + static_cast<std::ptrdiff_t>(first + count));
    evaluate(chunk, results);
    consume(first, chunk, results);
  }
}

}  // namespace msa::robot
