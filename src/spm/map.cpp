#include "msa/spm/map.hpp"

#include "msa/io/poses_csv.hpp"

namespace msa::spm {

const std::vector<std::pair<std::string, std::string>>& wrist_presets() {
  static const std::vector<std::pair<std::string, std::string>> presets{
      {"flexion-extension", "y:-70:80:151"},
      {"radial-ulnar", "x:-20:30:51"},
      {"pronation-supination", "z:-80:80:161"},
      {"wrist", "y:-70:80:151,x:-20:30:51"},
  };
  return presets;
}

std::vector<robot::GridAxis> parse_grid(const std::string& spec) {
  return robot::parse_grid(spec, io::euler_pose_columns(), wrist_presets());
}

}  // namespace msa::spm
