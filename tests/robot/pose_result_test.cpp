// The robot-independent pose tools (msa/robot/pose_result.hpp, pose_grid.hpp): the indices of a
// K_C against closed forms, the split of many poses over threads, and the grid expansion.
#include "msa/robot/pose_result.hpp"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <random>
#include <stdexcept>
#include <thread>
#include <vector>

#include "msa/errors.hpp"
#include "msa/robot/pose_grid.hpp"
#include "msa/robot/pose_indices.hpp"
#include "msa/spatial.hpp"

namespace msa::robot {
namespace {

// A diagonal K: every index is a closed form of its entries.
TEST(PoseIndices, DiagonalStiffnessGivesItsEntries) {
  PoseResult r;
  const Vector6d k(1e6, 2e6, 4e6, 10.0, 30.0, 20.0);
  r.K = k.asDiagonal();
  BatchRequest request;
  request.indices = true;
  request.deflection = true;
  request.wrench << 3.0, 0.0, 4.0, 0.0, 0.0, 2.0;
  fill_pose_indices(request, Matrix3d::Identity(), r);
  ASSERT_EQ(r.status, PoseStatus::ok);
  // Eigenvalues to the rounding of the 3x3 iterative solver (a few ulps of the largest).
  EXPECT_NEAR(r.translational_eigenvalues(0), 1e6, 1e-9 * 4e6);
  EXPECT_NEAR(r.translational_eigenvalues(2), 4e6, 1e-9 * 4e6);
  EXPECT_NEAR(r.rotational_eigenvalues(0), 10.0, 1e-9 * 30.0);
  EXPECT_NEAR(r.rotational_eigenvalues(2), 30.0, 1e-9 * 30.0);
  EXPECT_NEAR(r.worst_force_deflection, 1.0 / 1e6, 1e-12 / 1e6);
  EXPECT_NEAR(r.worst_moment_deflection, 1.0 / 10.0, 1e-12 / 10.0);
  // dp = (3e-6, 0, 1e-6) m, dphi = (0, 0, 0.1) rad.
  EXPECT_NEAR(r.deflection_magnitude, std::hypot(3.0 / 1e6, 4.0 / 4e6), 1e-12 * 3e-6);
  EXPECT_NEAR(r.rotation_magnitude, 2.0 / 20.0, 1e-12);
  const PoseIndex* effective = find_pose_index("effective-trans-stiffness");
  ASSERT_NE(effective, nullptr);
  EXPECT_NEAR(effective->value(r), 1e6, 1e-6);
}

// At a point p of the platform (rotated by R), the indices are those of K transported there:
// checked against the transport written out, K_p = T^-T K T^-1 with the twist map T of M3
// (independent of transport_stiffness: the compliance at p is T C T^T, dp = dp_O + dphi x r).
TEST(PoseIndices, APointOfThePlatformSeesTheTransportedStiffness) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Matrix6d G;
  for (int i = 0; i < 6; ++i) {
    for (int j = 0; j < 6; ++j) {
      G(i, j) = u(rng);
    }
  }
  Matrix6d K = G * G.transpose() + Matrix6d::Identity();
  K.topLeftCorner<3, 3>() *= 1e6;
  K.topRightCorner<3, 3>() *= 1e3;
  K.bottomLeftCorner<3, 3>() *= 1e3;
  const Matrix3d R = Eigen::AngleAxisd(0.7, Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  BatchRequest request;
  request.indices = true;
  request.deflection = true;
  request.point = Vector3d(0.01, -0.02, 0.12);
  request.wrench << 1.0, -2.0, 3.0, 0.1, 0.2, -0.3;
  PoseResult r;
  r.K = K;
  fill_pose_indices(request, R, r);
  ASSERT_EQ(r.status, PoseStatus::ok);
  // The compliance at p: a twist at O (dp_O; dphi) moves p by dp_O + dphi x r, r = R p.
  const Vector3d arm = R * request.point;
  Matrix6d T = Matrix6d::Identity();
  T.topRightCorner<3, 3>() = -skew(arm);
  const Matrix6d C_O = K.inverse();
  const Matrix6d C_p = T * C_O * T.transpose();
  const Eigen::SelfAdjointEigenSolver<Matrix3d> force(C_p.topLeftCorner<3, 3>());
  const Eigen::SelfAdjointEigenSolver<Matrix3d> moment(C_p.bottomRightCorner<3, 3>());
  EXPECT_NEAR(r.worst_force_deflection, force.eigenvalues()(2), 1e-9 * force.eigenvalues()(2));
  EXPECT_NEAR(r.worst_moment_deflection, moment.eigenvalues()(2), 1e-9 * moment.eigenvalues()(2));
  const Vector6d dt = C_p * request.wrench;
  EXPECT_NEAR(r.deflection_magnitude, dt.head<3>().norm(), 1e-9 * dt.head<3>().norm());
  EXPECT_NEAR(r.rotation_magnitude, dt.tail<3>().norm(), 1e-9 * dt.tail<3>().norm());
  // The rotation's part does not move with the point.
  PoseResult at_o;
  at_o.K = K;
  request.point.setZero();
  fill_pose_indices(request, R, at_o);
  EXPECT_NEAR(at_o.worst_moment_deflection, r.worst_moment_deflection,
              1e-9 * r.worst_moment_deflection);
}

TEST(PoseIndices, ASingularStiffnessMakesThePoseSingular) {
  PoseResult r;
  r.K = Vector6d(1e6, 1e6, 0.0, 1.0, 1.0, 1.0).asDiagonal();
  BatchRequest request;
  request.indices = true;
  fill_pose_indices(request, Matrix3d::Identity(), r);
  EXPECT_EQ(r.status, PoseStatus::singular);
  EXPECT_EQ(to_string(PoseStatus::singular), "singular");
  EXPECT_EQ(to_string(PoseStatus::unreachable), "unreachable");
  EXPECT_EQ(to_string(PoseStatus::ok), "ok");
}

// The status codes of the binary outputs (batch's .npy, map's .npz, Python's STATUS_NAMES) are
// only ever added to: the first three as before, map's below-cut 3, then limit-point and
// diverged; every status has a code and a distinct name.
TEST(PoseResult, StatusCodesAreAppendedNeverRenumbered) {
  EXPECT_EQ(static_cast<int>(PoseStatus::ok), 0);
  EXPECT_EQ(static_cast<int>(PoseStatus::unreachable), 1);
  EXPECT_EQ(static_cast<int>(PoseStatus::singular), 2);
  EXPECT_EQ(kBelowCutCode, 3);
  EXPECT_EQ(static_cast<int>(PoseStatus::limit_point), 4);
  EXPECT_EQ(static_cast<int>(PoseStatus::diverged), 5);
  const std::vector<std::string> names = status_code_names();
  EXPECT_EQ(names, (std::vector<std::string>{"ok", "unreachable", "singular", "below-cut",
                                             "limit-point", "diverged"}));
  for (const PoseStatus status : pose_statuses()) {
    EXPECT_EQ(names.at(static_cast<std::size_t>(status)), to_string(status));
    EXPECT_EQ(load_not_carried(status),
              status == PoseStatus::limit_point || status == PoseStatus::diverged);
  }
}

// Every item is evaluated exactly once, in calls of at most `step` items starting at multiples of
// `step` within each block, whatever the thread count; progress ends at the count.
TEST(EvaluateInBlocks, CoversEveryItemOnceForAnyThreadCountAndStep) {
  for (const std::size_t count : {0u, 1u, 7u, 64u, 1000u}) {
    for (const int threads : {1, 2, 3, 5}) {
      for (const std::size_t step : {1u, 4u, 8u}) {
        std::vector<std::atomic<int>> visits(count);
        std::vector<std::size_t> offsets(count);
        std::atomic<bool> oversized{false};
        evaluate_in_blocks(count, threads, step, [&](std::size_t begin, std::size_t end) {
          if (end - begin > step || end <= begin) {
            oversized = true;
          }
          for (std::size_t k = begin; k < end; ++k) {
            ++visits[k];
            offsets[k] = k - begin;
          }
        });
        EXPECT_FALSE(oversized.load());
        for (std::size_t k = 0; k < count; ++k) {
          ASSERT_EQ(visits[k].load(), 1) << "count " << count << " threads " << threads;
          // The same offset within its call as on one thread: k mod step.
          EXPECT_EQ(offsets[k], k % step) << "count " << count << " threads " << threads;
        }
      }
    }
  }
}

// Work of about 0.3 s per thread (30 us per item, counted every 4096): the progress, reported every
// 100 ms from the calling thread, passes through intermediate counts, never decreases and ends at
// the count.
TEST(EvaluateInBlocks, ReportsProgressUpToTheCount) {
  std::vector<std::size_t> reports;
  constexpr std::size_t kCount = 16000;
  evaluate_in_blocks(
      kCount, 2, 4,
      [](std::size_t begin, std::size_t end) {
        std::this_thread::sleep_for(std::chrono::microseconds(30 * (end - begin)));
      },
      [&](std::size_t done) { reports.push_back(done); });
  ASSERT_GE(reports.size(), 3u);
  EXPECT_EQ(reports.back(), kCount);
  EXPECT_TRUE(std::is_sorted(reports.begin(), reports.end()));
  EXPECT_TRUE(std::any_of(reports.begin(), reports.end(),
                          [](std::size_t done) { return done > 0 && done < kCount; }));
}

TEST(EvaluateInBlocks, RethrowsAWorkersExceptionOnTheCaller) {
  for (const int threads : {1, 2, 4}) {
    EXPECT_THROW(evaluate_in_blocks(1000, threads, 4,
                                    [](std::size_t begin, std::size_t) {
                                      if (begin >= 600) {
                                        throw std::runtime_error("late item");
                                      }
                                    }),
                 std::runtime_error);
  }
}

const PoseCoordinates kPlanar{
    {"x", "y", "phi"}, {"m", "m", "deg"}, "x, y in m, phi in deg", "in m, m, deg", "lengths in m"};

TEST(PoseGrid, ExpandsRowMajorWithTheFirstAxisSlowest) {
  const std::vector<GridAxis> grid = parse_grid("phi:-10:10:3,x:0:0.1:2", kPlanar, {});
  ASSERT_EQ(grid.size(), 2u);
  EXPECT_EQ(grid[0].coordinate, 2);
  EXPECT_EQ(grid[0].name, "phi");
  EXPECT_EQ(grid[1].coordinate, 0);
  EXPECT_EQ(grid_cells(grid), 6u);
  const Vector3d at(0.5, 0.25, 99.0);
  EXPECT_EQ(grid_cell(grid, at, 0), Vector3d(0.0, 0.25, -10.0));
  EXPECT_EQ(grid_cell(grid, at, 1), Vector3d(0.1, 0.25, -10.0));
  EXPECT_EQ(grid_cell(grid, at, 2), Vector3d(0.0, 0.25, 0.0));
  EXPECT_EQ(grid_cell(grid, at, 5), Vector3d(0.1, 0.25, 10.0));
  EXPECT_EQ(grid_values(grid[0]), (std::vector<double>{-10.0, 0.0, 10.0}));
  // Presets by name.
  const std::vector<GridAxis> preset =
      parse_grid("centre-line", kPlanar, {{"centre-line", "y:-1:1:5"}});
  ASSERT_EQ(preset.size(), 1u);
  EXPECT_EQ(preset[0].coordinate, 1);
  EXPECT_EQ(grid_cells(preset), 5u);
}

TEST(PoseGrid, RefusesMalformedSpecsNamingTheFlagAndTheAxes) {
  for (const char* spec :
       {"", "z:0:1:3", "x:0:1", "x:0:1:0", "x:0:1:4001", "x:a:1:3", "x:0:1:3,x:0:1:3",
        "x:0:1:3,y:0:1:3,phi:0:1:3", "x:0:inf:3", "x:0:1e6:3", "x:0:1:3.5"}) {
    try {
      parse_grid(spec, kPlanar, {});
      ADD_FAILURE() << "accepted " << spec;
    } catch (const InvalidInput& error) {
      const std::string message = error.what();
      EXPECT_NE(message.find("--grid: expected AXIS:FROM:TO:COUNT"), std::string::npos) << message;
      EXPECT_NE(message.find("AXIS x, y or phi"), std::string::npos) << message;
    }
  }
}

}  // namespace
}  // namespace msa::robot
