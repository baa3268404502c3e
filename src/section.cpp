#include "msa/section.hpp"
#include "msa/constants.hpp"

#include <cmath>

#include "msa/errors.hpp"

namespace msa {

namespace {
double validated_shear_factor(std::optional<double> given, double shape_default) {
  if (!given) {
    return shape_default;
  }
  // The energy form factor of any section is >= 1 (equality for a uniform shear stress).
  if (!std::isfinite(*given) || *given < 1.0 || *given > kMaxShearFactor) {
    throw InvalidInput("shear_factor", "a value in [1, " + format_value(kMaxShearFactor) + "]",
                       format_value(*given));
  }
  return *given;
}

}  // namespace

double rectangle_torsion_constant(double side_a, double side_b) {
  require_positive("rectangle side", side_a, "m");
  require_positive("rectangle side", side_b, "m");
  const double a = std::max(side_a, side_b);
  const double b = std::min(side_a, side_b);
  double series = 0.0;
  for (int n = 1; n < 100000; n += 2) {
    const double term = std::tanh(n * kPi * a / (2.0 * b)) / std::pow(n, 5);
    const double previous = series;
    series += term;
    if (series == previous) {
      break;
    }
  }
  return a * b * b * b / 3.0 * (1.0 - 192.0 / std::pow(kPi, 5) * (b / a) * series);
}

Section rectangle_section(double radial, double normal, std::optional<double> shear_factor) {
  require_in_range("radial", radial, kMinSectionLength, kMaxSectionLength, "m");
  require_in_range("normal", normal, kMinSectionLength, kMaxSectionLength, "m");
  Section s;
  s.shape = SectionShape::rectangle;
  s.dimensions[0] = radial;
  s.dimensions[1] = normal;
  s.shear_factor_given = shear_factor.has_value();
  s.area = radial * normal;
  s.inertia_normal = normal * radial * radial * radial / 12.0;
  s.inertia_radial = radial * normal * normal * normal / 12.0;
  s.torsion_constant = rectangle_torsion_constant(radial, normal);
  s.shear_factor = validated_shear_factor(shear_factor, 6.0 / 5.0);
  return s;
}

Section circle_section(double diameter, std::optional<double> shear_factor) {
  require_in_range("diameter", diameter, kMinSectionLength, kMaxSectionLength, "m");
  Section s;
  s.shape = SectionShape::circle;
  s.dimensions[0] = diameter;
  s.shear_factor_given = shear_factor.has_value();
  s.area = kPi * diameter * diameter / 4.0;
  s.inertia_radial = kPi * std::pow(diameter, 4) / 64.0;
  s.inertia_normal = s.inertia_radial;
  s.torsion_constant = 2.0 * s.inertia_radial;
  s.shear_factor = validated_shear_factor(shear_factor, 10.0 / 9.0);
  return s;
}

double tube_shear_form_factor(double m) {
  if (!std::isfinite(m) || m < 0.0 || m >= 1.0) {
    throw InvalidInput("inner/outer radius ratio", "a value in [0, 1)", format_value(m));
  }
  // Cowper, "The shear coefficient in Timoshenko's beam theory", J. Appl. Mech. 33 (1966) 335,
  // Table 1, hollow circle, k = 6 (1 + nu) (1 + m^2)^2 / ((7 + 6 nu)(1 + m^2)^2 + (20 + 12 nu)
  // m^2), form factor 1/k, at nu = 0.3 (eq. M7). It tends to Cowper's thin tube (4 + 3 nu)/(2 + 2
  // nu) and is within 1.6 % of 10/9 for a solid circle.
  const double nu = 0.3;
  const double p = (1.0 + m * m) * (1.0 + m * m);
  return ((7.0 + 6.0 * nu) * p + (20.0 + 12.0 * nu) * m * m) / (6.0 * (1.0 + nu) * p);
}

Section tube_section(double outer_diameter, double wall, std::optional<double> shear_factor) {
  require_in_range("outer_diameter", outer_diameter, kMinSectionLength, kMaxSectionLength, "m");
  require_in_range("wall", wall, kMinSectionLength, kMaxSectionLength, "m");
  if (wall >= outer_diameter / 2.0) {
    throw InvalidInput(
        "wall", "a thickness < outer_diameter / 2 = " + format_value(outer_diameter / 2.0) + " m",
        format_value(wall));
  }
  const double inner_diameter = outer_diameter - 2.0 * wall;
  Section s;
  s.shape = SectionShape::tube;
  s.dimensions[0] = outer_diameter;
  s.dimensions[1] = wall;
  s.shear_factor_given = shear_factor.has_value();
  s.area = kPi * (outer_diameter * outer_diameter - inner_diameter * inner_diameter) / 4.0;
  s.inertia_radial = kPi * (std::pow(outer_diameter, 4) - std::pow(inner_diameter, 4)) / 64.0;
  s.inertia_normal = s.inertia_radial;
  s.torsion_constant = 2.0 * s.inertia_radial;
  s.shear_factor = shear_factor ? validated_shear_factor(shear_factor, 0.0)
                                : tube_shear_form_factor(inner_diameter / outer_diameter);
  return s;
}

Section custom_section(double area, double inertia_radial, double inertia_normal,
                       double torsion_constant, std::optional<double> shear_factor) {
  require_in_range("A", area, kMinSectionLength * kMinSectionLength,
                   kMaxSectionLength * kMaxSectionLength, "m^2");
  require_in_range("I_radial", inertia_radial, kMinSecondMoment, kMaxSecondMoment, "m^4");
  require_in_range("I_normal", inertia_normal, kMinSecondMoment, kMaxSecondMoment, "m^4");
  require_in_range("J", torsion_constant, kMinSecondMoment, kMaxSecondMoment, "m^4");
  Section s;
  s.shape = SectionShape::custom;
  s.shear_factor_given = shear_factor.has_value();
  s.area = area;
  s.inertia_radial = inertia_radial;
  s.inertia_normal = inertia_normal;
  s.torsion_constant = torsion_constant;
  s.shear_factor = shear_factor ? validated_shear_factor(shear_factor, 0.0) : 0.0;
  return s;
}

std::string to_string(SectionShape shape) {
  switch (shape) {
    case SectionShape::rectangle:
      return "rectangle";
    case SectionShape::circle:
      return "circle";
    case SectionShape::tube:
      return "tube";
    case SectionShape::custom:
      return "custom";
  }
  return "unknown";
}

}  // namespace msa
