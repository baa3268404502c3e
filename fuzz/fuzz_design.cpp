// libFuzzer harness: the readers of every design-file kind on the same bytes (the spherical
// design reader, then everything a valid design feeds: warnings, the batch plan, one pose
// through both solvers; the mechanism reader, then the structure's condensation and deflection;
// the planar robot's reader, then its stiffness at home). Documented outcomes only: a
// DesignFileError for a bad file; for a valid one, a pose that is ok with finite numbers, or
// unreachable, or singular. Anything else (another exception, a crash, a sanitizer report, a
// non-finite result) is a finding. Run by `make fuzz` (docs/reliability.md).
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string>

#include <Eigen/Cholesky>

#include "msa/io/design_yaml.hpp"
#include "msa/io/mechanism_yaml.hpp"
#include "msa/io/planar_design_yaml.hpp"
#include "msa/planar/stiffness.hpp"
#include "msa/spm/batch.hpp"

namespace {

void require_located_line(const msa::io::DesignFileError& error) {
  const std::string message = error.what();
  if (message.rfind("<fuzz>", 0) != 0 || message.find('\n') != std::string::npos) {
    std::abort();  // every message is located and one line
  }
}

void mechanism_file(const std::string& text) {
  msa::io::Mechanism mechanism;
  try {
    mechanism = msa::io::parse_mechanism(text, "<fuzz>");
  } catch (const msa::io::DesignFileError& error) {
    require_located_line(error);
    return;
  }
  // A file that reads condenses (the reader condensed it once already): finite numbers.
  msa::engine::StructureData data;
  const msa::MatrixXd K = msa::engine::condensed_stiffness(mechanism.structure, data);
  if (!K.allFinite()) {
    std::abort();
  }
  if (K.rows() == 6 && !msa::engine::is_singular_stiffness(K)) {
    msa::Vector6d wrench;
    wrench << 1, 2, 3, 0.1, 0.2, 0.3;
    const msa::Vector6d dt = msa::Matrix6d(K).llt().solve(wrench);
    const msa::engine::StructureState state =
        msa::engine::structure_state(mechanism.structure, data, dt);
    for (const msa::Vector6d& node : state.node_deflections) {
      if (!node.allFinite()) {
        std::abort();
      }
    }
  }
}

void planar_design_file(const std::string& text) {
  msa::planar::Design design;
  try {
    design = msa::io::parse_planar_design(text, "<fuzz>");
  } catch (const msa::io::DesignFileError& error) {
    require_located_line(error);
    return;
  }
  try {
    const msa::planar::RobotStiffness result = msa::planar::robot_stiffness(
        design, msa::Vector3d(0.01, -0.02, 0.05), design.working_mode, msa::engine::Solver::fast);
    if (!result.K.allFinite()) {
      std::abort();
    }
  } catch (const msa::robot::Unreachable&) {
  } catch (const msa::SingularConfiguration&) {
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  mechanism_file(text);
  planar_design_file(text);
  msa::spm::Design design;
  std::vector<std::string> warnings;
  try {
    design = msa::io::parse_design(text, "<fuzz>", &warnings);
  } catch (const msa::io::DesignFileError& error) {
    require_located_line(error);
    return 0;
  }
  if (design.legs > msa::spm::kMaxBatchLegs) {
    return 0;
  }
  const msa::spm::BatchPlan plan = msa::spm::make_batch_plan(design);
  const msa::Matrix3d Q = msa::spm::orientation_from_zyx(0.1, -0.2, 0.3);
  for (const msa::engine::Solver solver : {msa::engine::Solver::fast, msa::engine::Solver::dense}) {
    msa::robot::BatchRequest request;
    request.solver = solver;
    request.indices = true;
    request.deflection = true;
    request.wrench << 1, 2, 3, 0.1, 0.2, 0.3;
    msa::robot::PoseResult result;
    msa::spm::evaluate_pose(plan, Q, msa::spm::default_mode(design), request, result);
    if (result.status == msa::robot::PoseStatus::ok &&
        (!result.K.allFinite() || !std::isfinite(result.worst_force_deflection) ||
         !std::isfinite(result.deflection_magnitude))) {
      std::abort();  // a non-finite number reported as a result
    }
  }
  return 0;
}
