// Many poses over threads (evaluate_batch): contiguous blocks aligned to the lane count, so the
// results do not depend on the thread count; exceptions and refused threads kept off
// std::terminate.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <exception>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "batch_kernel.hpp"
#include "msa/errors.hpp"
#include "msa/spatial.hpp"

namespace msa::spm {

using batch_detail::evaluate_lanes;
using batch_detail::kLanes;

void evaluate_batch(const BatchPlan& plan, const std::vector<Vector3d>& zyx,
                    const WorkingMode& mode, const BatchRequest& request, int threads,
                    std::vector<PoseResult>& results,
                    const std::function<void(std::size_t)>& progress) {
  if (static_cast<int>(mode.size()) != plan.legs) {
    throw InvalidInput("mode", "one sign per leg (" + std::to_string(plan.legs) + ")",
                       std::to_string(mode.size()) + " signs");
  }
  results.resize(zyx.size());
  const std::size_t count = zyx.size();
  int workers = threads > 0 ? threads : static_cast<int>(std::thread::hardware_concurrency());
  workers = std::max(1, std::min<int>(workers, static_cast<int>(std::max<std::size_t>(count, 1))));
  std::atomic<std::size_t> done{0};
  // The vectorised kernel assumes a rigid platform (eq. 10); an elastic one is evaluated pose by
  // pose on the structure model (evaluate_pose), slower but exact.
  const bool fast = request.solver == engine::Solver::fast && !has_elastic_platform(plan.design);
  // An exception must never leave a worker thread (std::terminate): the first one is kept and
  // rethrown here, on the caller's thread, after every worker has stopped.
  std::mutex error_mutex;
  std::exception_ptr first_error;
  std::atomic<bool> failed{false};
  const auto evaluate = [&](std::size_t begin, std::size_t end) {
    constexpr std::size_t kReport = 4096;
    std::size_t reported = 0;
    for (std::size_t k = begin; k < end && !failed.load(std::memory_order_relaxed);) {
      if (fast) {
        const std::size_t n = std::min<std::size_t>(kLanes, end - k);
        evaluate_lanes(plan, zyx, k, n, mode, request, results);
        k += n;
      } else {
        evaluate_pose(plan, orientation_from_zyx(zyx[k](0), zyx[k](1), zyx[k](2)), mode, request,
                      results[k]);
        ++k;
      }
      if (k - begin - reported >= kReport) {
        done += k - begin - reported;
        reported = k - begin;
      }
    }
    done += end - begin - reported;
  };
  const auto work = [&](std::size_t begin, std::size_t end) {
    try {
      evaluate(begin, end);
    } catch (...) {
      const std::lock_guard<std::mutex> lock(error_mutex);
      if (!first_error) {
        first_error = std::current_exception();
      }
      failed.store(true);
      done = count;  // lets a progress loop end
    }
  };
  // Contiguous blocks whose starts are multiples of the lane count: each pose is computed by the
  // same code, in the same lane, whatever the split, so the results are identical for any thread
  // count.
  std::vector<std::thread> pool;
  const std::size_t block = (count + workers - 1) / workers / kLanes * kLanes + kLanes;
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

}  // namespace msa::spm
