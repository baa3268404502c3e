#pragma once
// The example designs of examples/ (the default first), loaded for the tests.

#include <stdexcept>
#include <string>
#include <vector>

#include "msa/spm/design.hpp"

namespace msa::test {

/// The folder of the example files, with its trailing slash.
inline const std::string kExamples = std::string(MSA_SOURCE_DIR) + "/examples/";

/// wrist-rehab, agile-eye, middle-actuated, non-symmetric (R1 != R2, a middle-actuated leg).
std::vector<spm::Design> example_designs();

/// `text` with its first `from` replaced by `to`; throws std::logic_error when `from` is not
/// there (a test's edit that no longer applies must fail, not test the unedited text).
inline std::string with(std::string text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  if (at == std::string::npos) {
    throw std::logic_error("the test's text has no " + from);
  }
  return text.replace(at, from.size(), to);
}

}  // namespace msa::test
