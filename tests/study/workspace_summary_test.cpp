// compare's reduction as library code (msa/study/workspace_summary.hpp): the one quantile against
// numpy's default on hand cases, and a workspace summary against a direct computation.
#include "msa/study/workspace_summary.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <vector>

namespace msa {
namespace {

// numpy.quantile(values, q) (numpy 1.24, default method 'linear'), printed by
// python3 -c "import numpy as np; print(repr(float(np.quantile(v, q))))". The interpolation
// is one subtraction, one product and one sum: within 2 ulp of numpy's (which computes it in
// another order), hence 1e-15 relative.
TEST(WorkspaceSummary, QuantileIsNumpysLinearDefault) {
  struct Case {
    std::vector<double> values;
    double q;
    double numpy;
  };
  const std::vector<Case> cases = {
      {{3.0}, 0.5, 3.0},
      {{1.0, 2.0}, 0.25, 1.25},
      {{4.0, 1.0, 3.0, 2.0}, 0.05, 1.15},
      {{4.0, 1.0, 3.0, 2.0}, 0.5, 2.5},
      {{10.0, -2.0, 7.5, 0.0, 3.0}, 0.9, 9.0},
      {{5.0, 5.0, 1.0}, 1.0, 5.0},
      {{5.0, 5.0, 1.0}, 0.0, 1.0},
      {{1.0, 2.0, 4.0, 8.0, 16.0, 32.0, 64.0}, 0.37, 4.879999999999999},
  };
  for (const Case& c : cases) {
    std::vector<double> values = c.values;
    EXPECT_NEAR(robot::linear_quantile(values, c.q), c.numpy, 1e-15 * std::abs(c.numpy))
        << "q " << c.q;
  }
}

// Ten poses with statuses and a stiffness by hand: the fractions, min / mean / max, the 20 %
// quantile and the worst (smallest) pose, computed here directly from the same numbers; the
// chunked evaluation sees every pose once.
TEST(WorkspaceSummary, FractionsAndIndexSummaryAreTheDirectOnes) {
  const robot::PoseIndex* index = robot::find_pose_index("effective-rot-stiffness");
  ASSERT_NE(index, nullptr);
  std::vector<robot::Pose> poses;
  for (int k = 0; k < 10; ++k) {
    poses.push_back(robot::Pose::Constant(3, static_cast<double>(k)));
  }
  const std::vector<robot::PoseStatus> statuses = {
      robot::PoseStatus::ok,          robot::PoseStatus::unreachable, robot::PoseStatus::ok,
      robot::PoseStatus::singular,    robot::PoseStatus::ok,          robot::PoseStatus::ok,
      robot::PoseStatus::unreachable, robot::PoseStatus::ok,          robot::PoseStatus::ok,
      robot::PoseStatus::ok};
  // worst_moment_deflection (rad/(N m)) gives the effective rotational stiffness 1/that.
  const std::vector<double> deflection = {0.5, 9, 0.25, 9, 0.125, 1.0, 9, 0.2, 0.4, 0.1};
  std::size_t evaluated = 0;
  study::WorkspaceBuffers buffers;
  const study::WorkspaceSummary summary = study::summarize_workspace(
      poses, {index}, 0.2,
      [&](const std::vector<robot::Pose>& chunk, std::vector<robot::PoseResult>& results) {
        results.assign(chunk.size(), robot::PoseResult{});
        for (std::size_t k = 0; k < chunk.size(); ++k) {
          const auto pose = static_cast<std::size_t>(chunk[k](0));
          results[k].status = statuses[pose];
          results[k].worst_moment_deflection = deflection[pose];
          results[k].worst_force_deflection = 1.0;
        }
        evaluated += chunk.size();
      },
      buffers);
  EXPECT_EQ(evaluated, poses.size());
  EXPECT_DOUBLE_EQ(summary.usable, 0.7);
  EXPECT_DOUBLE_EQ(summary.unreachable, 0.2);
  EXPECT_DOUBLE_EQ(summary.singular, 0.1);
  EXPECT_EQ(summary.limit_point + summary.diverged, 0.0);
  ASSERT_EQ(summary.indices.size(), 1u);
  std::vector<double> usable;
  std::vector<std::size_t> at;
  for (std::size_t k = 0; k < poses.size(); ++k) {
    if (statuses[k] == robot::PoseStatus::ok) {
      usable.push_back(1.0 / deflection[k]);
      at.push_back(k);
    }
  }
  const study::IndexSummary& s = summary.indices.front();
  EXPECT_EQ(s.count, usable.size());
  EXPECT_DOUBLE_EQ(s.min, *std::min_element(usable.begin(), usable.end()));
  EXPECT_DOUBLE_EQ(s.max, *std::max_element(usable.begin(), usable.end()));
  EXPECT_DOUBLE_EQ(s.mean, std::accumulate(usable.begin(), usable.end(), 0.0) / 7.0);
  // Sorted: 1, 2, 2.5, 4, 5, 8, 10; position 0.2 * 6 = 1.2: 2 + 0.2 * (2.5 - 2) = 2.1.
  EXPECT_NEAR(s.quantile, 2.1, 1e-15 * 2.1);
  // The smallest stiffness, 1 N m/rad, is pose 5's.
  EXPECT_EQ(s.worst, poses[5]);
}

}  // namespace
}  // namespace msa
