#pragma once
// What a mechanism file may lead to (docs/mechanism-file.md, docs/reliability.md), checked on any
// bytes: by the libFuzzer harness (fuzz/fuzz_mechanism.cpp) and, on its seed corpus, by the test
// suite (tests/io/fuzz_corpus_test.cpp). The reader, then everything a valid file feeds through
// the library as stiffness, deflection and link use it: the condensed stiffness, its rank and
// indices (the headline's effective stiffnesses), the deflection under the file's wrench, a fixed
// one and the largest one accepted (every component 1e9), every node's deflection and element's
// wrench, and every element's compliance in its frame. Documented outcomes: a DesignFileError
// located at the source on one line; for a valid file, finite numbers, or an output whose K is
// singular (deflection's exit status 3). Bounded work: one condensation and a few
// back-substitutions; no large-displacement solve (its load steps and Newton iterations are the
// nonlinear tests').
#include <cmath>
#include <exception>
#include <string>

#include <Eigen/Cholesky>

#include "msa/engine/stiffness.hpp"
#include "msa/engine/stiffness_matrix.hpp"
#include "msa/engine/structure.hpp"
#include "msa/io/mechanism_yaml.hpp"
#include "msa/spatial.hpp"

namespace msa::fuzz {

enum class MechanismOutcome { refused, read };

/// A violation of the documented outcomes: what went wrong.
struct Undocumented {
  std::string what;
};

inline void require(bool documented, const char* what) {
  if (!documented) {
    throw Undocumented{what};
  }
}

inline bool finite_indices(const Matrix6d& K) {
  const engine::StiffnessIndices indices = engine::stiffness_indices(K);
  return indices.translational_eigenvalues.allFinite() &&
         indices.rotational_eigenvalues.allFinite() &&
         std::isfinite(indices.worst_force_deflection) &&
         std::isfinite(indices.worst_moment_deflection) &&
         std::isfinite(1.0 / indices.worst_force_deflection) &&
         std::isfinite(1.0 / indices.worst_moment_deflection);
}

// deflection: the output's deflection (Cholesky, as the command solves it), then the
// back-substitution to every node and element.
inline void check_deflection(const io::Mechanism& mechanism, engine::StructureData& data,
                             const Matrix6d& K, const Vector6d& wrench) {
  const Vector6d dt = K.llt().solve(wrench);
  require(dt.allFinite(), "a deflection is not finite");
  const engine::StructureState state = engine::structure_state(mechanism.structure, data, dt);
  for (const Vector6d& node : state.node_deflections) {
    require(node.allFinite(), "a node's deflection is not finite");
  }
  for (const Vector6d& element : state.element_wrenches) {
    require(element.allFinite(), "an element's wrench is not finite");
  }
}

inline void check_valid(const io::Mechanism& mechanism) {
  require(mechanism.name.size() <= io::kMaxMechanismNameBytes, "the name is too long");
  // The reader condensed the structure once already: it condenses, to finite numbers.
  engine::StructureData data;
  const MatrixXd K = engine::condensed_stiffness(mechanism.structure, data);
  require(K.allFinite(), "K is not finite");
  // link: every flexible element's compliance, in global axes and in its frame.
  for (const io::MechanismElement& element : mechanism.elements) {
    if (element.compliance) {
      require(element.compliance->allFinite(), "a compliance is not finite");
      require(
          !element.frame || rotate_6x6(*element.compliance, element.frame->transpose()).allFinite(),
          "a compliance in its frame is not finite");
    }
  }
  if (K.rows() != 6) {
    require(!mechanism.wrench, "a wrench with several outputs");
    return;
  }
  const Matrix6d K_out = K;
  require(engine::stiffness_rank(K_out) <= 6, "a rank above 6");
  if (engine::is_singular_stiffness(K_out)) {
    return;  // a free motion of the output: stiffness prints the rank, deflection exit 3
  }
  require(finite_indices(K_out), "an index is not finite");
  if (mechanism.wrench) {
    require(mechanism.wrench->cwiseAbs().maxCoeff() <= io::kMaxMechanismWrench,
            "a wrench beyond the range");
    check_deflection(mechanism, data, K_out, *mechanism.wrench);
  }
  Vector6d fixed;
  fixed << 1, 2, 3, 0.1, 0.2, 0.3;
  check_deflection(mechanism, data, K_out, fixed);
  check_deflection(mechanism, data, K_out, Vector6d::Constant(io::kMaxMechanismWrench));
}

/// Reads `text` as a mechanism file from `source` and checks the outcome; throws Undocumented
/// for anything else (another exception included).
inline MechanismOutcome mechanism_outcome(const std::string& text, const std::string& source) {
  io::Mechanism mechanism;
  try {
    mechanism = io::parse_mechanism(text, source);
  } catch (const io::DesignFileError& error) {
    const std::string message = error.what();
    require(message.rfind(source + ":", 0) == 0, "an error not located at the file");
    require(message.find('\n') == std::string::npos, "an error of several lines");
    return MechanismOutcome::refused;
  } catch (const std::exception& error) {
    throw Undocumented{std::string("the reader threw: ") + error.what()};
  }
  try {
    check_valid(mechanism);
  } catch (const std::exception& error) {
    throw Undocumented{std::string("a valid file threw: ") + error.what()};
  }
  return MechanismOutcome::read;
}

}  // namespace msa::fuzz
