// libFuzzer harness: the streaming pose-file reader. Documented outcomes only: poses within the
// angle bound, or one InputFileError whose message is located and one line.
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <sstream>
#include <string>

#include "msa/io/poses_csv.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  try {
    msa::io::PoseCsvReader reader(in, "<fuzz>");
    std::vector<msa::Vector3d> poses;
    while (reader.read(7, poses) > 0) {
    }
    for (const msa::Vector3d& pose : poses) {
      if (!pose.allFinite() || pose.cwiseAbs().maxCoeff() > msa::io::kMaxAngleDegrees) {
        std::abort();
      }
    }
    if (poses.size() != reader.rows()) {
      std::abort();
    }
  } catch (const msa::io::InputFileError& error) {
    const std::string message = error.what();
    if (message.rfind("<fuzz>:", 0) != 0 || message.find('\n') != std::string::npos ||
        message.size() > 1000) {
      std::abort();
    }
  }
  return 0;
}
