#include "msa/spm/map.hpp"

#include <cmath>
#include <sstream>

#include "msa/errors.hpp"
#include "msa/sys/text.hpp"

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

std::vector<GridAxis> parse_grid(const std::string& spec) {
  std::string text = spec;
  std::string names;
  for (const auto& [name, grid] : wrist_presets()) {
    names += (names.empty() ? "" : ", ") + name;
    if (spec == name) {
      text = grid;
    }
  }
  const std::string expected =
      "AXIS:FROM:TO:COUNT[,AXIS:FROM:TO:COUNT] with AXIS z, y or x, angles in deg and COUNT in "
      "[1, 4000], or a preset (" +
      names + ")";
  std::vector<GridAxis> axes;
  std::stringstream parts(text);
  std::string part;
  while (std::getline(parts, part, ',')) {
    std::stringstream fields(part);
    std::string axis, from, to, count;
    if (!std::getline(fields, axis, ':') || !std::getline(fields, from, ':') ||
        !std::getline(fields, to, ':') || !std::getline(fields, count) || axis.size() != 1 ||
        (axis[0] != 'z' && axis[0] != 'y' && axis[0] != 'x')) {
      throw InvalidInput("--grid", expected, sys::quoted(spec));
    }
    GridAxis g;
    g.axis = axis[0];
    try {
      std::size_t used = 0;
      g.from = std::stod(from, &used);
      if (used != from.size())
        throw std::invalid_argument(from);
      g.to = std::stod(to, &used);
      if (used != to.size())
        throw std::invalid_argument(to);
      g.count = std::stoi(count, &used);
      if (used != count.size())
        throw std::invalid_argument(count);
    } catch (const std::exception&) {
      throw InvalidInput("--grid", expected, sys::quoted(spec));
    }
    // Angles within +-1e5 deg, as everywhere (io::kMaxAngleDegrees).
    if (!std::isfinite(g.from) || !std::isfinite(g.to) || std::abs(g.from) > 1e5 ||
        std::abs(g.to) > 1e5 || g.count < 1 || g.count > 4000) {
      throw InvalidInput("--grid", expected, sys::quoted(spec));
    }
    axes.push_back(g);
  }
  if (axes.empty() || axes.size() > 2 || (axes.size() == 2 && axes[0].axis == axes[1].axis)) {
    throw InvalidInput("--grid", expected + " (one or two different axes)", sys::quoted(spec));
  }
  return axes;
}

Vector3d grid_cell(const std::vector<GridAxis>& grid, const Vector3d& at_deg, std::size_t k) {
  const auto slot = [](char axis) { return axis == 'z' ? 0 : (axis == 'y' ? 1 : 2); };
  const std::size_t n1 = grid.size() > 1 ? static_cast<std::size_t>(grid[1].count) : 1;
  Vector3d zyx = at_deg;
  zyx(slot(grid[0].axis)) = grid[0].value(static_cast<int>(k / n1));
  if (grid.size() > 1) {
    zyx(slot(grid[1].axis)) = grid[1].value(static_cast<int>(k % n1));
  }
  return zyx;
}

std::size_t grid_cells(const std::vector<GridAxis>& grid) {
  std::size_t cells = 1;
  for (const GridAxis& g : grid) {
    cells *= static_cast<std::size_t>(g.count);
  }
  return cells;
}

}  // namespace msa::spm
