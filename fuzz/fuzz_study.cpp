// libFuzzer harness: the study-file reader, then the first designs of a valid study through the
// evaluation and the designs.csv row. Documented outcomes only: a DesignFileError (located, one
// line) for a bad file; for a valid study, rows whose numbers are finite (an undefined value is
// an empty field, never "nan" or "inf"). Anything else is a finding (docs/reliability.md).
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "msa/io/design_yaml.hpp"
#include "msa/study/report.hpp"
#include "msa/study/study.hpp"
#include "msa/study/study_yaml.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  msa::study::Study study;
  try {
    study = msa::study::parse_study(text, "<fuzz>", MSA_EXAMPLES_DIR);
  } catch (const msa::io::DesignFileError& error) {
    const std::string message = error.what();
    if (message.find('\n') != std::string::npos || message.empty()) {
      std::abort();  // every message is one line
    }
    return 0;
  }
  // Bounded work per input: a few designs over at most a few hundred poses.
  if (study.workspace.poses.size() > 400) {
    return 0;
  }
  const std::size_t designs = std::min<std::size_t>(3, msa::study::sweep_size(study));
  for (const msa::study::DesignRecord& record : msa::study::sweep(study, 0, designs, 1)) {
    const std::string row = msa::study::csv_line(msa::study::record_cells(study, record));
    if (row.find("nan") != std::string::npos || row.find("inf") != std::string::npos) {
      if (record.evaluation.error.find("nan") == std::string::npos &&
          record.evaluation.error.find("inf") == std::string::npos) {
        std::abort();  // a non-finite number reported as a result
      }
    }
  }
  return 0;
}
