#include "msa/material.hpp"

#include <cmath>

#include "msa/errors.hpp"
#include "msa/sys/text.hpp"

namespace msa {

Material make_material(double youngs_modulus, double poisson_ratio, double density) {
  require_positive("E", youngs_modulus, "Pa");
  if (!std::isfinite(poisson_ratio) || poisson_ratio <= -1.0 || poisson_ratio >= 0.5) {
    throw InvalidInput("nu", "a finite value in the open interval (-1, 0.5)",
                       format_value(poisson_ratio));
  }
  if (density != 0.0) {
    require_positive("density", density, "kg/m^3");
  }
  return Material{youngs_modulus, poisson_ratio, density};
}

namespace {
struct Preset {
  const char* name;
  double youngs_modulus;
  double poisson_ratio;
  double density;
};
// Values and sources: include/msa/material.hpp and docs/model.md.
constexpr Preset kPresets[] = {
    {"aluminium-6061", 68.9e9, 0.33, 2700.0},
    {"steel", 210.0e9, 0.30, 7850.0},
    {"pla", 3.5e9, 0.36, 1240.0},
};
}  // namespace

Material material_preset(const std::string& name) {
  for (const Preset& preset : kPresets) {
    if (name == preset.name) {
      return make_material(preset.youngs_modulus, preset.poisson_ratio, preset.density);
    }
  }
  std::string known;
  for (const Preset& preset : kPresets) {
    known += (known.empty() ? "" : ", ") + std::string(preset.name);
  }
  throw InvalidInput("material", "one of " + known + " or {E, nu[, density]}", sys::quoted(name));
}

std::vector<std::string> material_preset_names() {
  std::vector<std::string> names;
  for (const Preset& preset : kPresets) {
    names.emplace_back(preset.name);
  }
  return names;
}

}  // namespace msa
