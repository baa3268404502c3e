#pragma once
/// @file
/// Cross-sections of beams and curved links (docs/model.md, section 2).
///
/// A section is described in its principal axes. For a curved link (spm-convention.md) these are
/// the radial direction and the normal of the arc's plane; for a straight beam, its local y
/// ("radial") and z ("normal") axes. All lengths in m.

#include <optional>
#include <string>

namespace msa {

/// The meaningful range of section dimensions, m: 1 um (below, no beam model applies) to 10 m
/// (beyond any link); areas and second moments between the corresponding powers. Values outside
/// are refused: they can only be typing errors, and they would overflow the compliances later.
constexpr double kMinSectionLength = 1e-6;
constexpr double kMaxSectionLength = 10.0;
constexpr double kMinSecondMoment = 1e-24;  ///< (1 um)^4, m^4
constexpr double kMaxSecondMoment = 1e4;    ///< (10 m)^4, m^4
constexpr double kMaxShearFactor = 100.0;

enum class SectionShape { rectangle, circle, tube, custom };

/// Section constants. Build with the *_section() functions, which validate and fill all fields.
struct Section {
  SectionShape shape = SectionShape::custom;
  double area = 0.0;              ///< A, m^2
  double inertia_radial = 0.0;    ///< I_radial, second moment about the radial axis, m^4
                                  ///< (resists out-of-plane bending of a curved link)
  double inertia_normal = 0.0;    ///< I_normal, second moment about the arc-plane normal, m^4
                                  ///< (resists in-plane bending)
  double torsion_constant = 0.0;  ///< J, Saint-Venant torsion constant, m^4 (not the polar moment)
  double shear_factor = 0.0;      ///< form factor k >= 1: shear flexibility is k / (G A)
  /// The shape's defining dimensions as given, m (rectangle: radial, normal; circle: diameter;
  /// tube: outer diameter, wall; custom: unused), so that a design can be written back.
  double dimensions[2] = {0.0, 0.0};
  bool shear_factor_given = false;  ///< k was given, not the shape's default
};

/// Saint-Venant torsion constant of a solid a x b rectangle (any order of the sides), m^4 (eq. M6):
/// J = (a b^3 / 3) [1 - (192 / pi^5) (b / a) sum_{n odd} tanh(n pi a / (2 b)) / n^5], a >= b,
/// the series summed until its terms no longer change the sum in double precision.
double rectangle_torsion_constant(double side_a, double side_b);

/// Solid rectangle, `radial` along the radial axis and `normal` along the arc-plane normal (m).
/// I_normal = normal radial^3 / 12, I_radial = radial normal^3 / 12. Form factor 6/5 by default.
Section rectangle_section(double radial, double normal, std::optional<double> shear_factor = {});

/// Solid circle of diameter d (m). J = pi d^4 / 32. Form factor 10/9 by default.
Section circle_section(double diameter, std::optional<double> shear_factor = {});

/// Circular tube (m); wall < outer_diameter / 2. J = pi (D^4 - d^4) / 32. Default form factor:
/// tube_shear_form_factor() (Cowper's hollow circle at nu = 0.3).
Section tube_section(double outer_diameter, double wall, std::optional<double> shear_factor = {});

/// Shear form factor of a circular tube with inner to outer radius ratio m in [0, 1) (eq. M7):
/// Cowper's (1966) hollow-circle coefficient at nu = 0.3, f = 1/k, from 1.128 (solid) to 1.885
/// (thin wall). The elementary horizontal-cut formula (which gives 10/9 for the solid circle) is
/// not used for tubes: it tends to 1.5 for a thin wall instead of the shear-flow value near 2.
double tube_shear_form_factor(double inner_to_outer_ratio);

/// Any section given by its constants (m^2, m^4). shear_factor is needed for Timoshenko beams;
/// when absent it is left 0 and timoshenko models reject the section.
Section custom_section(double area, double inertia_radial, double inertia_normal,
                       double torsion_constant, std::optional<double> shear_factor = {});

std::string to_string(SectionShape shape);

}  // namespace msa
