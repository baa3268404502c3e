#include "msa/elements/curved_beam.hpp"
#include "msa/constants.hpp"

#include <cmath>

#include "msa/errors.hpp"
#include "msa/spatial.hpp"

namespace msa {

namespace {
// c_alpha alpha + c_sin sin(alpha) + c_sin2 sin(2 alpha) / 2 without cancellation for small
// alpha (eq. M9a): below 1 rad by its Taylor series, whose alpha^(2k+1) coefficient is
// c_alpha + c_sin + c_sin2 for k = 0 and (-1)^k (c_sin + 4^k c_sin2) / (2k+1)! after; 30 terms
// reach rounding level at alpha = 1. Several of the s_k vanish like alpha^3 or alpha^5, and the
// direct formula would lose all their digits on a short arc of large radius.
double sine_combination(double alpha, double c_alpha, double c_sin, double c_sin2) {
  if (alpha >= 1.0) {
    return c_alpha * alpha + c_sin * std::sin(alpha) + c_sin2 * std::sin(2.0 * alpha) / 2.0;
  }
  double sum = (c_alpha + c_sin + c_sin2) * alpha;
  double power = alpha;  // alpha^(2k+1) / (2k+1)!
  double four_k = 1.0;
  for (int k = 1; k < 30; ++k) {
    power *= -alpha * alpha / ((2.0 * k) * (2.0 * k + 1.0));
    four_k *= 4.0;
    sum += power * (c_sin + four_k * c_sin2);
  }
  return sum;
}
}  // namespace

std::string to_string(BeamTheory theory) {
  return theory == BeamTheory::timoshenko ? "timoshenko" : "euler-bernoulli";
}

SectionFlexibility section_flexibility(const Section& section, const Material& material,
                                       BeamTheory theory) {
  const double E = material.youngs_modulus;
  const double G = material.shear_modulus();
  SectionFlexibility f;
  f.axial = 1.0 / (E * section.area);
  if (theory == BeamTheory::timoshenko) {
    if (!(section.shear_factor >= 1.0)) {
      throw InvalidInput(
          "shear_factor", "a value >= 1 for a timoshenko beam",
          section.shear_factor == 0.0 ? std::string("none") : format_value(section.shear_factor));
    }
    f.shear = section.shear_factor / (G * section.area);
  }
  f.torsion = 1.0 / (G * section.torsion_constant);
  f.bending_radial = 1.0 / (E * section.inertia_radial);
  f.bending_normal = 1.0 / (E * section.inertia_normal);
  return f;
}

CurvedBeam make_curved_beam(double radius, double arc_angle, const Section& section,
                            const Material& material, BeamTheory theory) {
  require_positive("radius", radius, "m");
  if (!std::isfinite(arc_angle) || arc_angle <= 0.0 || arc_angle >= 2.0 * kPi) {
    throw InvalidInput("arc angle", "a value in (0, 360) deg",
                       format_value(arc_angle * 180.0 / kPi) + " deg");
  }
  section_flexibility(section, material, theory);  // validates the shear factor
  return CurvedBeam{radius, arc_angle, section, material, theory};
}

Matrix6d curved_beam_tip_compliance(const CurvedBeam& beam) {
  // Eq. M9 (docs/model.md): the unit-load integrals of tools/derive_curved_beam.py, which are the
  // paper's eq. (1) with its misprints in s3, C16, C26, C45 and C55 corrected, the shear terms
  // carrying the form factor k, and the ordering changed to translation first.
  const SectionFlexibility f = section_flexibility(beam.section, beam.material, beam.theory);
  const double R = beam.radius;
  const double a = beam.arc_angle;
  const double sa = std::sin(a);
  const double half_versine = std::sin(a / 2.0);          // 1 - cos = 2 sin^2(a/2)
  const double s1 = sine_combination(a, 1.0, 0.0, 1.0);   // alpha + sin cos
  const double s2 = sine_combination(a, 1.0, 0.0, -1.0);  // alpha - sin cos
  const double s3 = sine_combination(a, 3.0, -4.0, 1.0);  // 3 alpha + sin cos - 4 sin
                                                          // (the paper prints sin cos / 2)
  const double one_minus_cos_sq = 4.0 * std::pow(half_versine, 4);  // (1 - cos)^2
  const double s5 = sine_combination(a, -1.0, 1.0, 0.0);            // sin - alpha
  const double s6 = -2.0 * half_versine * half_versine;             // cos - 1
  const double s7 = sine_combination(a, -1.0, 2.0, -1.0);           // 2 sin - alpha - sin cos
  const double sin_sq = sa * sa;

  // Paper ordering (theta1, theta2, theta3, u1, u2, u3), eq. (1) corrected.
  Matrix6d C = Matrix6d::Zero();
  C(0, 0) = R / 2.0 * (s1 * f.torsion + s2 * f.bending_radial);
  C(0, 1) = -sin_sq * R / 2.0 * (f.torsion - f.bending_radial);
  C(0, 5) = R * R / 2.0 * (s2 * f.bending_radial - s7 * f.torsion);
  C(1, 1) = R / 2.0 * (s2 * f.torsion + s1 * f.bending_radial);
  C(1, 5) = R * R / 2.0 * (one_minus_cos_sq * f.torsion + sin_sq * f.bending_radial);
  C(2, 2) = R * a * f.bending_normal;
  C(2, 3) = s5 * R * R * f.bending_normal;
  C(2, 4) = s6 * R * R * f.bending_normal;
  C(3, 3) = R / 2.0 * (s1 * f.axial + s2 * f.shear) + s3 * R * R * R / 2.0 * f.bending_normal;
  C(3, 4) = -sin_sq * R / 2.0 * (f.axial - f.shear) +
            one_minus_cos_sq * R * R * R / 2.0 * f.bending_normal;
  C(4, 4) = R / 2.0 * (s2 * f.axial + s1 * f.shear) + s2 * R * R * R / 2.0 * f.bending_normal;
  C(5, 5) = R * a * f.shear + R * R * R / 2.0 * (s3 * f.torsion + s2 * f.bending_radial);
  C = C.selfadjointView<Eigen::Upper>();
  return rotation_first_to_translation_first(C);
}

Vector3d arc_start_point(const CurvedBeam& beam, const ArcPlacement& placement) {
  return placement.centre + beam.radius * placement.start_direction;
}

Vector3d arc_tip_point(const CurvedBeam& beam, const ArcPlacement& placement) {
  return placement.centre + beam.radius * (rotation_about(placement.normal, beam.arc_angle) *
                                           placement.start_direction);
}

Matrix3d arc_tip_frame(const CurvedBeam& beam, const ArcPlacement& placement) {
  const Vector3d e3 = placement.normal.normalized();
  const Vector3d e2 = (arc_tip_point(beam, placement) - placement.centre).normalized();
  const Vector3d e1 = -e3.cross(e2);
  Matrix3d R;
  R.col(0) = e1;
  R.col(1) = e2;
  R.col(2) = e1.cross(e2);
  return R;
}

Matrix6d curved_beam_global_tip_compliance(const CurvedBeam& beam, const ArcPlacement& placement) {
  return rotate_6x6(curved_beam_tip_compliance(beam), arc_tip_frame(beam, placement));
}

}  // namespace msa
