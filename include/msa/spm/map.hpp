#pragma once
/// @file
/// Grids of platform orientations for stiffness maps, and named presets for the wrist's range of
/// motion (docs/model.md, M26).

#include <string>
#include <utility>
#include <vector>

#include "msa/types.hpp"

namespace msa::spm {

/// One axis of a grid: Euler angle 'z', 'y' or 'x', `count` values from `from` to `to` (deg).
struct GridAxis {
  char axis = 'y';
  double from = 0.0;
  double to = 0.0;
  int count = 1;
  double value(int k) const { return count == 1 ? from : from + (to - from) * k / (count - 1); }
};

/// Named grids over the platform's Euler angles for the wrist, assuming the forearm along the
/// platform's z axis: pronation/supination about z, flexion/extension about y, radial/ulnar
/// deviation about x. Ranges: normal active ranges of motion, AAOS (Greene and Heckman, The
/// Clinical Measurement of Joint Motion, 1994): flexion 80 / extension 70, radial 20 / ulnar 30,
/// pronation 80 / supination 80 deg.
const std::vector<std::pair<std::string, std::string>>& wrist_presets();

/// "AXIS:FROM:TO:COUNT[,AXIS:FROM:TO:COUNT]" (deg) or a preset name; one or two different axes,
/// COUNT in [1, 4000]. Throws InvalidInput naming --grid.
std::vector<GridAxis> parse_grid(const std::string& spec);

/// Cell k of a grid in row-major order (the first axis slowest): Z, Y, X in degrees, the angles
/// not on the grid from `at_deg`. Maps and design studies use this one expansion.
Vector3d grid_cell(const std::vector<GridAxis>& grid, const Vector3d& at_deg, std::size_t k);
/// The number of cells of a grid.
std::size_t grid_cells(const std::vector<GridAxis>& grid);

}  // namespace msa::spm
