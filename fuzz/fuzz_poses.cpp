// libFuzzer harness: the streaming pose-file reader, with each robot's pose coordinates (the
// spherical robot's z,y,x and the planar robot's x,y,phi), extra columns passed through.
// Documented outcomes only: poses within the bound, one passed-through field list per pose when
// the header has other columns, or one InputFileError whose message is located and one line.
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

#include "msa/io/poses_csv.hpp"
#include "msa/planar/batch.hpp"

namespace {

void read_all(const std::string& text, const msa::robot::PoseCoordinates& coordinates) {
  std::istringstream in(text);
  try {
    msa::io::PoseCsvReader reader(in, "<fuzz>", coordinates);
    std::vector<msa::robot::Pose> poses;
    std::vector<std::string> extras;
    const bool pass_through = !reader.extra_columns().empty();
    while (reader.read(7, poses, pass_through ? &extras : nullptr) > 0) {
    }
    for (const msa::robot::Pose& pose : poses) {
      if (!pose.allFinite() || pose.cwiseAbs().maxCoeff() > msa::io::kMaxAngleDegrees) {
        std::abort();
      }
    }
    if (poses.size() != reader.rows() || (pass_through && extras.size() != poses.size())) {
      std::abort();
    }
  } catch (const msa::io::InputFileError& error) {
    const std::string message = error.what();
    if (message.rfind("<fuzz>:", 0) != 0 || message.find('\n') != std::string::npos ||
        message.size() > 1000) {
      std::abort();
    }
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  read_all(text, msa::io::euler_pose_columns());
  read_all(text, msa::planar::pose_coordinates());
  return 0;
}
