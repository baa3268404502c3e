#include "msa/robot/pose_grid.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "msa/errors.hpp"
#include "msa/sys/text.hpp"

namespace msa::robot {

int PoseCoordinates::find(const std::string& name) const {
  for (int k = 0; k < count; ++k) {
    if (name == names[static_cast<std::size_t>(k)]) {
      return k;
    }
  }
  return -1;
}

std::string PoseCoordinates::joined(const char* separator) const {
  std::string text;
  for (int k = 0; k < count; ++k) {
    text += (k ? separator : "") + std::string(names[static_cast<std::size_t>(k)]);
  }
  return text;
}

const char* count_word(int count) {
  static const char* const words[] = {"no", "one", "two", "three", "four", "five", "six"};
  return count >= 0 && count <= kMaxPoseCoordinates ? words[count] : "too many";
}

std::vector<GridAxis> parse_grid(const std::string& spec, const PoseCoordinates& coordinates,
                                 const std::vector<std::pair<std::string, std::string>>& presets,
                                 const std::string& flag) {
  std::string text = spec;
  std::string names;
  for (const auto& [name, grid] : presets) {
    names += (names.empty() ? "" : ", ") + name;
    if (spec == name) {
      text = grid;
    }
  }
  // "z, y or x": the names, the last after "or".
  std::string axes_text = coordinates.names[0];
  for (int k = 1; k < coordinates.count; ++k) {
    axes_text += (k + 1 < coordinates.count ? ", " : " or ") +
                 std::string(coordinates.names[static_cast<std::size_t>(k)]);
  }
  const std::string expected = "AXIS:FROM:TO:COUNT[,AXIS:FROM:TO:COUNT] with AXIS " + axes_text +
                               ", " + coordinates.axis_units + " and COUNT in [1, " +
                               std::to_string(kMaxGridCount) + "]" +
                               (names.empty() ? "" : ", or a preset (" + names + ")");
  std::vector<GridAxis> axes;
  std::stringstream parts(text);
  std::string part;
  while (std::getline(parts, part, ',')) {
    std::stringstream fields(part);
    std::string axis, from, to, count;
    if (!std::getline(fields, axis, ':') || !std::getline(fields, from, ':') ||
        !std::getline(fields, to, ':') || !std::getline(fields, count)) {
      throw InvalidInput(flag, expected, sys::quoted(spec));
    }
    GridAxis g;
    g.coordinate = coordinates.find(axis);
    if (g.coordinate < 0) {
      throw InvalidInput(flag, expected, sys::quoted(spec));
    }
    g.name = axis;
    try {
      std::size_t used = 0;
      g.from = std::stod(from, &used);
      if (used != from.size()) {
        throw std::invalid_argument(from);
      }
      g.to = std::stod(to, &used);
      if (used != to.size()) {
        throw std::invalid_argument(to);
      }
      g.count = std::stoi(count, &used);
      if (used != count.size()) {
        throw std::invalid_argument(count);
      }
    } catch (const std::exception&) {
      throw InvalidInput(flag, expected, sys::quoted(spec));
    }
    // Values within +-1e5 (deg or m), as in pose files (io::kMaxAngleDegrees).
    if (!std::isfinite(g.from) || !std::isfinite(g.to) || std::abs(g.from) > 1e5 ||
        std::abs(g.to) > 1e5 || g.count < 1 || g.count > kMaxGridCount) {
      throw InvalidInput(flag, expected, sys::quoted(spec));
    }
    axes.push_back(g);
  }
  if (axes.empty() || axes.size() > 2 ||
      (axes.size() == 2 && axes[0].coordinate == axes[1].coordinate)) {
    throw InvalidInput(flag, expected + " (one or two different axes)", sys::quoted(spec));
  }
  return axes;
}

Pose grid_cell(const std::vector<GridAxis>& grid, const Pose& at, std::size_t k) {
  const std::size_t n1 = grid.size() > 1 ? static_cast<std::size_t>(grid[1].count) : 1;
  Pose cell = at;
  cell(grid[0].coordinate) = grid[0].value(static_cast<int>(k / n1));
  if (grid.size() > 1) {
    cell(grid[1].coordinate) = grid[1].value(static_cast<int>(k % n1));
  }
  return cell;
}

std::size_t grid_cells(const std::vector<GridAxis>& grid) {
  std::size_t cells = 1;
  for (const GridAxis& g : grid) {
    cells *= static_cast<std::size_t>(g.count);
  }
  return cells;
}

std::vector<double> grid_values(const GridAxis& axis) {
  std::vector<double> values;
  values.reserve(static_cast<std::size_t>(axis.count));
  for (int k = 0; k < axis.count; ++k) {
    values.push_back(axis.value(k));
  }
  return values;
}

}  // namespace msa::robot
