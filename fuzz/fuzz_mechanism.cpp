// libFuzzer harness for mechanism files: any bytes through the reader and, when they read, through
// everything a valid file feeds (fuzz/mechanism_outcome.hpp says what and which outcomes are
// documented). Anything else (an undocumented exception, a non-finite number, a crash, a
// sanitizer report) is a finding (docs/reliability.md; `make fuzz`).
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "mechanism_outcome.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    msa::fuzz::mechanism_outcome(text, "<fuzz>");
  } catch (const msa::fuzz::Undocumented& finding) {
    std::fprintf(stderr, "fuzz_mechanism: %s\n", finding.what.c_str());
    std::abort();
  }
  return 0;
}
