// libFuzzer harness: the design-file reader, then everything a valid design feeds (warnings, the
// batch plan, one pose through both solvers). Documented outcomes only: a DesignFileError for a
// bad file; for a valid one, a pose that is ok with finite numbers, or unreachable, or singular.
// Anything else (another exception, a crash, a sanitizer report, a non-finite result) is a
// finding. Run by `make fuzz` (docs/reliability.md).
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "msa/io/design_yaml.hpp"
#include "msa/spm/batch.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  msa::spm::Design design;
  std::vector<std::string> warnings;
  try {
    design = msa::io::parse_design(text, "<fuzz>", &warnings);
  } catch (const msa::io::DesignFileError& error) {
    const std::string message = error.what();
    if (message.rfind("<fuzz>", 0) != 0 || message.find('\n') != std::string::npos) {
      std::abort();  // every message is located and one line
    }
    return 0;
  }
  if (design.legs > msa::spm::kMaxBatchLegs) {
    return 0;
  }
  const msa::spm::BatchPlan plan = msa::spm::make_batch_plan(design);
  const msa::Matrix3d Q = msa::spm::orientation_from_zyx(0.1, -0.2, 0.3);
  for (const msa::engine::Solver solver : {msa::engine::Solver::fast, msa::engine::Solver::dense}) {
    msa::spm::BatchRequest request;
    request.solver = solver;
    request.indices = true;
    request.deflection = true;
    request.wrench << 1, 2, 3, 0.1, 0.2, 0.3;
    msa::spm::PoseResult result;
    msa::spm::evaluate_pose(plan, Q, msa::spm::default_mode(design), request, result);
    if (result.status == msa::spm::PoseStatus::ok &&
        (!result.K.allFinite() || !std::isfinite(result.worst_force_deflection) ||
         !std::isfinite(result.deflection_magnitude))) {
      std::abort();  // a non-finite number reported as a result
    }
  }
  return 0;
}
