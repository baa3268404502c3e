#pragma once
/// @file
/// Grids of platform orientations for stiffness maps, and named presets for the wrist's range of
/// motion (docs/model.md, M26).

#include <string>
#include <utility>
#include <vector>

#include "msa/robot/pose_grid.hpp"
#include "msa/types.hpp"

namespace msa::spm {

/// Named grids over the platform's Euler angles for the wrist, assuming the forearm along the
/// platform's z axis: pronation/supination about z, flexion/extension about y, radial/ulnar
/// deviation about x. Ranges: normal active ranges of motion, AAOS (Greene and Heckman, The
/// Clinical Measurement of Joint Motion, 1994): flexion 80 / extension 70, radial 20 / ulnar 30,
/// pronation 80 / supination 80 deg.
const std::vector<std::pair<std::string, std::string>>& wrist_presets();

/// robot::parse_grid over the Euler angles z, y, x (deg, io::euler_pose_columns) with the wrist
/// presets: "AXIS:FROM:TO:COUNT[,AXIS:FROM:TO:COUNT]" or a preset name. Throws InvalidInput naming
/// --grid.
std::vector<robot::GridAxis> parse_grid(const std::string& spec);

}  // namespace msa::spm
