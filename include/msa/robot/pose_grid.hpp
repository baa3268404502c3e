#pragma once
/// @file
/// A robot's pose coordinates (1 to 6) as files and flags name them, and grids over one or two of
/// them (docs/model.md, M26): the one grid expansion that `map`, `compare`, the design studies
/// and Python share, whatever the robot (the spherical robot's Z-Y-X Euler angles, the planar
/// robot's x, y, phi, a hexapod's x, y, z, roll, pitch, yaw).

#include <array>
#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include "msa/robot/pose.hpp"
#include "msa/types.hpp"

namespace msa::robot {

/// The coordinates of a robot's pose as written in files and flags (public names): the first
/// `count` (1 to kMaxPoseCoordinates) of names and units.
struct PoseCoordinates {
  std::array<const char*, kMaxPoseCoordinates> names;  ///< lower case, in the pose's order
  std::array<const char*, kMaxPoseCoordinates> units;  ///< of each, as written ("deg", "m")
  const char* meaning;     ///< for messages, e.g. "Euler angles in degrees"
  const char* in_units;    ///< after the names in a row's message: "in degrees" (z,y,x in degrees)
  const char* axis_units;  ///< in a grid's message: "angles in deg"
  int count = 3;           ///< how many coordinates a pose has
  /// The coordinate named `name` (lower case), -1 when none.
  int find(const std::string& name) const;
  /// "z,y,x": the names joined by `separator`.
  std::string joined(const char* separator = ",") const;
};

/// "one" .. "six": a pose's count of numbers in messages ("expected three numbers").
const char* count_word(int count);

/// One axis of a grid: coordinate `coordinate` (0 .. count - 1, named `name`), `count` values from
/// `from` to `to` (the coordinate's unit as written).
struct GridAxis {
  int coordinate = 0;
  std::string name;
  double from = 0.0;
  double to = 0.0;
  int count = 1;
  double value(int k) const { return count == 1 ? from : from + (to - from) * k / (count - 1); }
};

/// The largest count of a grid axis.
constexpr int kMaxGridCount = 4000;

/// The most poses a workspace evaluated as a whole may have (a study's workspace, `compare
/// --workspace`): its per-pose values are kept for the quantiles (8 bytes a pose and measure);
/// the poses themselves are evaluated in chunks of kWorkspaceChunk, so that the results (about
/// 530 bytes a pose) never exceed about 35 MB. `map` and `batch` stream and have no such cap.
constexpr std::size_t kMaxWorkspacePoses = 1000000;
constexpr std::size_t kWorkspaceChunk = 65536;

/// "AXIS:FROM:TO:COUNT[,AXIS:FROM:TO:COUNT]" with AXIS one of the coordinates' names, or the
/// name of one of `presets` (name, spec); one or two different axes, FROM and TO finite within
/// +-1e5, COUNT in [1, kMaxGridCount]. Throws InvalidInput naming `flag`.
std::vector<GridAxis> parse_grid(const std::string& spec, const PoseCoordinates& coordinates,
                                 const std::vector<std::pair<std::string, std::string>>& presets,
                                 const std::string& flag = "--grid");

/// Cell k of a grid in row-major order (the first axis slowest): the pose's coordinates (as many
/// as `at` has), those not on the grid from `at`.
Pose grid_cell(const std::vector<GridAxis>& grid, const Pose& at, std::size_t k);

/// The number of cells of a grid.
std::size_t grid_cells(const std::vector<GridAxis>& grid);

/// The values of one axis, in order (what grid_cell uses).
std::vector<double> grid_values(const GridAxis& axis);

}  // namespace msa::robot
