#pragma once
// The example designs of examples/ (the default first), loaded for the tests.

#include <string>
#include <vector>

#include "msa/spm/design.hpp"

namespace msa::test {

/// The folder of the example files, with its trailing slash.
inline const std::string kExamples = std::string(MSA_SOURCE_DIR) + "/examples/";

/// wrist-rehab, agile-eye, middle-actuated, non-symmetric (R1 != R2, a middle-actuated leg).
std::vector<spm::Design> example_designs();

}  // namespace msa::test
