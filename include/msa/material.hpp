#pragma once
/// @file
/// Isotropic linear-elastic materials (docs/model.md, section 2).

#include <string>
#include <vector>

namespace msa {

/// An isotropic material: Young's modulus E (Pa) and Poisson's ratio nu (-).
/// Build it with make_material() or material_preset(), which validate.
struct Material {
  double youngs_modulus = 0.0;  ///< E, Pa
  double poisson_ratio = 0.0;   ///< nu, dimensionless, in (-1, 0.5)
  double density = 0.0;         ///< kg/m^3; 0 when not given (only masses need it)

  /// Shear modulus G = E / (2 (1 + nu)), Pa (eq. M5).
  double shear_modulus() const { return youngs_modulus / (2.0 * (1.0 + poisson_ratio)); }
};

/// The meaningful range of Young's modulus in a design, Pa: 1 Pa (softer than any gel) to 1e13 Pa
/// (ten times diamond's); spm::validate_design enforces it (make_material accepts any E > 0, for
/// limit studies). Values below 1e5 Pa are accepted but suspicious (GPa typed as Pa).
constexpr double kMinYoungsModulus = 1.0;
constexpr double kMaxYoungsModulus = 1e13;

/// The meaningful range of a density, kg/m^3 (a foam to osmium, with margin).
constexpr double kMinDensity = 1.0;
constexpr double kMaxDensity = 1e5;

/// Validated material. Throws InvalidInput showing the value unless E is finite and > 0, nu is
/// finite and in the open interval (-1, 0.5), and the density is 0 (not given) or positive.
Material make_material(double youngs_modulus, double poisson_ratio, double density = 0.0);

/// Named presets, values and sources in docs/model.md:
///  - "aluminium-6061": E = 68.9 GPa, nu = 0.33, 2700 kg/m^3 (6061-T6, ASM Handbook vol. 2,
///    1990);
///  - "steel": E = 210 GPa, nu = 0.30 (structural steel, EN 1993-1-1:2005, 3.2.6), 7850 kg/m^3
///    (EN 1991-1-1:2002, Table A.4);
///  - "pla": E = 3.5 GPa, nu = 0.36, 1240 kg/m^3 (polylactide, Farah, Anderson and Langer, Adv.
///    Drug Deliv. Rev. 107 (2016) 367-392, Table 3; printed parts are often softer: measure
///    yours).
/// Throws InvalidInput naming the known presets for an unknown name.
Material material_preset(const std::string& name);

/// The names accepted by material_preset().
std::vector<std::string> material_preset_names();

}  // namespace msa
