// Many poses over threads (evaluate_batch) by the engine's split (robot::evaluate_in_blocks):
// contiguous blocks aligned to the lane count, so the results do not depend on the thread count.
#include <algorithm>
#include <string>
#include <vector>

#include "batch_kernel.hpp"
#include "msa/errors.hpp"
#include "msa/spatial.hpp"

namespace msa::spm {

using batch_detail::evaluate_lanes;
using batch_detail::kLanes;

void evaluate_batch(const BatchPlan& plan, const std::vector<Vector3d>& zyx,
                    const WorkingMode& mode, const robot::BatchRequest& request, int threads,
                    std::vector<robot::PoseResult>& results,
                    const std::function<void(std::size_t)>& progress) {
  if (static_cast<int>(mode.size()) != plan.legs) {
    throw InvalidInput("mode", "one sign per leg (" + std::to_string(plan.legs) + ")",
                       std::to_string(mode.size()) + " signs");
  }
  results.resize(zyx.size());
  // The vectorised kernel assumes a rigid platform (eq. 10); an elastic one is evaluated pose by
  // pose on the structure model (evaluate_pose), slower but exact. Blocks start at multiples of
  // the lane count, so each pose is computed in the same lane whatever the thread count.
  const bool fast = request.solver == engine::Solver::fast && !has_elastic_platform(plan.design);
  robot::evaluate_in_blocks(
      zyx.size(), threads, kLanes,
      [&](std::size_t begin, std::size_t end) {
        if (fast) {
          evaluate_lanes(plan, zyx, begin, end - begin, mode, request, results);
          return;
        }
        for (std::size_t k = begin; k < end; ++k) {
          evaluate_pose(plan, orientation_from_zyx(zyx[k](0), zyx[k](1), zyx[k](2)), mode, request,
                        results[k]);
        }
      },
      progress);
}

}  // namespace msa::spm
