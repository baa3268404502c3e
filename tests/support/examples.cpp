#include "support/examples.hpp"

#include <string>

#include "msa/io/design_yaml.hpp"

namespace msa::test {

std::vector<spm::Design> example_designs() {
  std::vector<spm::Design> designs;
  for (const char* name :
       {"wrist-rehab.yaml", "agile-eye.yaml", "middle-actuated.yaml", "non-symmetric.yaml"}) {
    designs.push_back(io::load_design(std::string(MSA_SOURCE_DIR) + "/examples/" + name));
  }
  return designs;
}

}  // namespace msa::test
