// What every robot's evaluation of a pose gives beyond K_C (docs/model.md, M22): the stiffness
// indices and the deflection at the requested point; and the split of many poses over threads.
#include "msa/robot/pose_result.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <atomic>
#include <chrono>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

#include "msa/spatial.hpp"

namespace msa::robot {

std::string to_string(PoseStatus status) {
  switch (status) {
    case PoseStatus::ok:
      return "ok";
    case PoseStatus::unreachable:
      return "unreachable";
    case PoseStatus::singular:
      return "singular";
    case PoseStatus::limit_point:
      return "limit-point";
    case PoseStatus::diverged:
      return "diverged";
  }
  return "unknown";
}

const std::vector<PoseStatus>& pose_statuses() {
  static const std::vector<PoseStatus> statuses{PoseStatus::ok, PoseStatus::unreachable,
                                                PoseStatus::singular, PoseStatus::limit_point,
                                                PoseStatus::diverged};
  return statuses;
}

std::vector<std::string> status_code_names() {
  std::vector<std::string> names;
  const auto name_code = [&](int code, const std::string& name) {
    if (names.size() <= static_cast<std::size_t>(code)) {
      names.resize(static_cast<std::size_t>(code) + 1);
    }
    names[static_cast<std::size_t>(code)] = name;
  };
  for (const PoseStatus status : pose_statuses()) {
    name_code(static_cast<int>(status), to_string(status));
  }
  name_code(kBelowCutCode, "below-cut");
  return names;
}

bool load_not_carried(PoseStatus status) {
  return status == PoseStatus::limit_point || status == PoseStatus::diverged;
}

double load_magnitude(const Vector6d& wrench) {
  const double force = wrench.head<3>().stableNorm();
  return force > 0.0 ? force : wrench.tail<3>().stableNorm();
}

std::string to_string(WrenchFrame frame) {
  return frame == WrenchFrame::platform ? "platform" : "base";
}

std::optional<WrenchFrame> wrench_frame_named(const std::string& name) {
  for (const WrenchFrame frame : {WrenchFrame::base, WrenchFrame::platform}) {
    if (name == to_string(frame)) {
      return frame;
    }
  }
  return std::nullopt;
}

Vector6d wrench_in_base(const Vector6d& wrench, WrenchFrame frame,
                        const Matrix3d& platform_rotation) {
  if (frame == WrenchFrame::base) {
    return wrench;
  }
  Vector6d rotated;
  rotated << platform_rotation * wrench.head<3>(), platform_rotation * wrench.tail<3>();
  return rotated;
}

Vector6d wrench_in_base(const BatchRequest& request, const Matrix3d& platform_rotation) {
  return wrench_in_base(request.wrench, request.wrench_frame, platform_rotation);
}

void fill_pose_indices(const BatchRequest& request, const Matrix3d& platform_rotation,
                       PoseResult& result) {
  // At a point p of the platform, K is transported there (M3): its block eigenvalues and worst
  // deflections are those of the point; K_C is transported congruently, so it is positive
  // definite exactly when K_C is.
  const Matrix6d K = request.point.isZero()
                         ? result.K
                         : transport_stiffness(result.K, platform_rotation * request.point);
  Eigen::LLT<Matrix6d> llt(K);
  if (llt.info() != Eigen::Success) {
    result.status = PoseStatus::singular;
    return;
  }
  if (request.indices) {
    // The iterative 3x3 solver, not computeDirect: the closed form loses up to 1e-8 relative on
    // blocks whose eigenvalues spread over decades.
    Eigen::SelfAdjointEigenSolver<Matrix3d> t(K.topLeftCorner<3, 3>(), Eigen::EigenvaluesOnly);
    Eigen::SelfAdjointEigenSolver<Matrix3d> r(K.bottomRightCorner<3, 3>(), Eigen::EigenvaluesOnly);
    result.translational_eigenvalues = t.eigenvalues();
    result.rotational_eigenvalues = r.eigenvalues();
    const Matrix6d C = llt.solve(Matrix6d::Identity());
    Eigen::SelfAdjointEigenSolver<Matrix3d> cf(C.topLeftCorner<3, 3>(), Eigen::EigenvaluesOnly);
    Eigen::SelfAdjointEigenSolver<Matrix3d> cm(C.bottomRightCorner<3, 3>(), Eigen::EigenvaluesOnly);
    result.worst_force_deflection = cf.eigenvalues()(2);
    result.worst_moment_deflection = cm.eigenvalues()(2);
  }
  if (request.deflection) {
    const Vector6d dt = llt.solve(wrench_in_base(request, platform_rotation));
    result.deflection_magnitude = dt.head<3>().norm();
    result.rotation_magnitude = dt.tail<3>().norm();
  }
}

void evaluate_in_blocks(std::size_t count, int threads, std::size_t step,
                        const std::function<void(std::size_t begin, std::size_t end)>& evaluate,
                        const std::function<void(std::size_t)>& progress) {
  step = std::max<std::size_t>(step, 1);
  int workers = threads > 0 ? threads : static_cast<int>(std::thread::hardware_concurrency());
  workers = std::max(1, std::min<int>(workers, static_cast<int>(std::max<std::size_t>(count, 1))));
  std::atomic<std::size_t> done{0};
  // An exception must never leave a worker thread (std::terminate): the first one is kept and
  // rethrown here, on the caller's thread, after every worker has stopped.
  std::mutex error_mutex;
  std::exception_ptr first_error;
  std::atomic<bool> failed{false};
  const auto run = [&](std::size_t begin, std::size_t end) {
    constexpr std::size_t kReport = 4096;
    std::size_t reported = 0;
    for (std::size_t k = begin; k < end && !failed.load(std::memory_order_relaxed);) {
      const std::size_t n = std::min(step, end - k);
      evaluate(k, k + n);
      k += n;
      if (k - begin - reported >= kReport) {
        done += k - begin - reported;
        reported = k - begin;
      }
    }
    done += end - begin - reported;
  };
  const auto work = [&](std::size_t begin, std::size_t end) {
    try {
      run(begin, end);
    } catch (...) {
      const std::lock_guard<std::mutex> lock(error_mutex);
      if (!first_error) {
        first_error = std::current_exception();
      }
      failed.store(true);
      done = count;  // lets a progress loop end
    }
  };
  // Contiguous blocks whose starts are multiples of the step: each item is computed by the same
  // call, at the same offset within it, whatever the split.
  std::vector<std::thread> pool;
  const std::size_t block = (count + workers - 1) / workers / step * step + step;
  std::thread first;
  try {
    for (int t = 1; t < workers; ++t) {
      const std::size_t begin = std::min(count, t * block);
      const std::size_t end = std::min(count, begin + block);
      pool.emplace_back(work, begin, end);
    }
    // The first block runs on a thread of its own only when the caller reports progress;
    // otherwise on the caller's (no thread to start for a small batch: a design study
    // evaluates thousands of 300-pose workspaces).
    if (progress) {
      first = std::thread(work, 0, std::min(count, block));
    }
  } catch (...) {
    // The system refused a thread (a process limit): the started ones are stopped and joined,
    // never left joinable (std::terminate); the caller gets the std::system_error.
    failed.store(true);
    for (std::thread& thread : pool) {
      thread.join();
    }
    throw;
  }
  if (progress) {
    while (done.load() < count) {
      progress(done.load());
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
    first.join();
  } else {
    work(0, std::min(count, block));
  }
  for (std::thread& thread : pool) {
    thread.join();
  }
  if (first_error) {
    std::rethrow_exception(first_error);
  }
  if (progress) {
    progress(count);
  }
}

}  // namespace msa::robot
