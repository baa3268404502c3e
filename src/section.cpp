#include "msa/section.hpp"

#include <array>
#include <cmath>

#include "msa/errors.hpp"

namespace msa {

namespace {

constexpr double kPi = 3.14159265358979323846;

double validated_shear_factor(std::optional<double> given, double shape_default) {
  if (!given) {
    return shape_default;
  }
  // The energy form factor of any section is >= 1 (equality for a uniform shear stress).
  if (!std::isfinite(*given) || *given < 1.0) {
    throw InvalidInput("shear_factor", "a finite value >= 1", format_value(*given));
  }
  return *given;
}

// 32-point Gauss-Legendre rule on [-1, 1] (nodes for positive half; symmetric).
// Generated once by Newton iteration on the Legendre polynomial below.
struct GaussLegendre {
  static constexpr int kPoints = 32;
  std::array<double, kPoints> nodes{};
  std::array<double, kPoints> weights{};
  GaussLegendre() {
    for (int i = 0; i < kPoints; ++i) {
      double x = std::cos(kPi * (i + 0.75) / (kPoints + 0.5));
      double derivative = 0.0;
      for (int iteration = 0; iteration < 100; ++iteration) {
        double p0 = 1.0;
        double p1 = x;
        for (int k = 2; k <= kPoints; ++k) {
          const double p2 = ((2.0 * k - 1.0) * x * p1 - (k - 1.0) * p0) / k;
          p0 = p1;
          p1 = p2;
        }
        derivative = kPoints * (x * p1 - p0) / (x * x - 1.0);
        const double step = p1 / derivative;
        x -= step;
        if (std::abs(step) < 1e-16) {
          break;
        }
      }
      nodes[i] = x;
      weights[i] = 2.0 / ((1.0 - x * x) * derivative * derivative);
    }
  }
};

template <class Function>
double integrate(const Function& f, double from, double to) {
  static const GaussLegendre rule;
  const double half = 0.5 * (to - from);
  const double middle = 0.5 * (to + from);
  double sum = 0.0;
  for (int i = 0; i < GaussLegendre::kPoints; ++i) {
    sum += rule.weights[i] * f(middle + half * rule.nodes[i]);
  }
  return sum * half;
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
  require_positive("radial", radial, "m");
  require_positive("normal", normal, "m");
  Section s;
  s.shape = SectionShape::rectangle;
  s.area = radial * normal;
  s.inertia_normal = normal * radial * radial * radial / 12.0;
  s.inertia_radial = radial * normal * normal * normal / 12.0;
  s.torsion_constant = rectangle_torsion_constant(radial, normal);
  s.shear_factor = validated_shear_factor(shear_factor, 6.0 / 5.0);
  return s;
}

Section circle_section(double diameter, std::optional<double> shear_factor) {
  require_positive("diameter", diameter, "m");
  Section s;
  s.shape = SectionShape::circle;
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
  // Unit outer radius; the factor is dimensionless. Cut at height y: width b(y), first moment Q(y).
  const double ri = m;
  const double area = kPi * (1.0 - ri * ri);
  const double inertia = kPi * (1.0 - std::pow(ri, 4)) / 4.0;
  const auto chord = [](double r, double y) { return y < r ? std::sqrt(r * r - y * y) : 0.0; };
  const auto q_squared_over_b = [&](double y) {
    const double b = 2.0 * (chord(1.0, y) - chord(ri, y));
    const double q = 2.0 / 3.0 * (std::pow(chord(1.0, y), 3) - std::pow(chord(ri, y), 3));
    return b > 0.0 ? q * q / b : 0.0;
  };
  // int over the section of (Q/b)^2 dA = int (Q^2 / b) dy over y in (-1, 1), even in y.
  // y = ri sin(t) on [0, ri] and y = sin(t) on [ri, 1] remove the square-root kinks.
  double integral = 0.0;
  if (ri > 0.0) {
    integral += integrate(
        [&](double t) { return q_squared_over_b(ri * std::sin(t)) * ri * std::cos(t); }, 0.0,
        kPi / 2.0);
  }
  integral += integrate([&](double t) { return q_squared_over_b(std::sin(t)) * std::cos(t); },
                        std::asin(ri), kPi / 2.0);
  return area / (inertia * inertia) * 2.0 * integral;
}

Section tube_section(double outer_diameter, double wall, std::optional<double> shear_factor) {
  require_positive("outer_diameter", outer_diameter, "m");
  require_positive("wall", wall, "m");
  if (wall >= outer_diameter / 2.0) {
    throw InvalidInput("wall", "a thickness < outer_diameter / 2 = " +
                                   format_value(outer_diameter / 2.0) + " m",
                       format_value(wall));
  }
  const double inner_diameter = outer_diameter - 2.0 * wall;
  Section s;
  s.shape = SectionShape::tube;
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
  require_positive("A", area, "m^2");
  require_positive("I_radial", inertia_radial, "m^4");
  require_positive("I_normal", inertia_normal, "m^4");
  require_positive("J", torsion_constant, "m^4");
  Section s;
  s.shape = SectionShape::custom;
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
