#include "msa/elements/straight_beam.hpp"

#include <cmath>

#include "msa/errors.hpp"

namespace msa {

StraightBeam make_straight_beam(double length, const Section& section, const Material& material,
                                BeamTheory theory) {
  require_positive("length", length, "m");
  section_flexibility(section, material, theory);  // validates the shear factor
  return StraightBeam{length, section, material, theory};
}

namespace {

// Bending in one principal plane: the 4x4 block over (v_i, theta_i, v_j, theta_j) (eq. M11).
// sign = +1 for the x-y plane (v, theta_z), -1 for the x-z plane (w, theta_y), where a positive
// slope dw/dx is a negative rotation about y.
Eigen::Matrix4d bending_block(double EI, double L, double phi, double sign) {
  const double c = EI / ((1.0 + phi) * L * L * L);
  Eigen::Matrix4d k;
  k << 12.0, sign * 6.0 * L, -12.0, sign * 6.0 * L,                               //
      sign * 6.0 * L, (4.0 + phi) * L * L, -sign * 6.0 * L, (2.0 - phi) * L * L,  //
      -12.0, -sign * 6.0 * L, 12.0, -sign * 6.0 * L,                              //
      sign * 6.0 * L, (2.0 - phi) * L * L, -sign * 6.0 * L, (4.0 + phi) * L * L;
  return c * k;
}

void scatter(Matrix12d& K, const Eigen::Matrix4d& block, const int (&dofs)[4]) {
  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c < 4; ++c) {
      K(dofs[r], dofs[c]) += block(r, c);
    }
  }
}

}  // namespace

Matrix12d straight_beam_local_stiffness(const StraightBeam& beam) {
  const double L = beam.length;
  const double E = beam.material.youngs_modulus;
  const double G = beam.material.shear_modulus();
  const Section& s = beam.section;
  const SectionFlexibility f = section_flexibility(s, beam.material, beam.theory);
  // Phi = 12 E I k / (G A L^2) = 12 (E I) (k / (G A)) / L^2.
  const double phi_y = 12.0 * E * s.inertia_normal * f.shear / (L * L);
  const double phi_z = 12.0 * E * s.inertia_radial * f.shear / (L * L);

  Matrix12d K = Matrix12d::Zero();
  const double axial = E * s.area / L;
  const double torsion = G * s.torsion_constant / L;
  K(0, 0) = K(6, 6) = axial;
  K(0, 6) = K(6, 0) = -axial;
  K(3, 3) = K(9, 9) = torsion;
  K(3, 9) = K(9, 3) = -torsion;
  scatter(K, bending_block(E * s.inertia_normal, L, phi_y, +1.0), {1, 5, 7, 11});
  scatter(K, bending_block(E * s.inertia_radial, L, phi_z, -1.0), {2, 4, 8, 10});
  return K;
}

Matrix6d straight_beam_tip_compliance(const StraightBeam& beam) {
  const double L = beam.length;
  const SectionFlexibility f = section_flexibility(beam.section, beam.material, beam.theory);
  Matrix6d C = Matrix6d::Zero();
  C(0, 0) = L * f.axial;
  C(1, 1) = L * L * L / 3.0 * f.bending_normal + L * f.shear;
  C(1, 5) = C(5, 1) = L * L / 2.0 * f.bending_normal;
  C(2, 2) = L * L * L / 3.0 * f.bending_radial + L * f.shear;
  C(2, 4) = C(4, 2) = -L * L / 2.0 * f.bending_radial;
  C(3, 3) = L * f.torsion;
  C(4, 4) = L * f.bending_radial;
  C(5, 5) = L * f.bending_normal;
  return C;
}

Matrix3d straight_beam_frame(const Vector3d& p_i, const Vector3d& p_j, const Vector3d& y_hint) {
  const Vector3d axis = p_j - p_i;
  if (!(axis.norm() > 0.0)) {
    throw InvalidInput("beam end points", "two distinct points", "coincident points");
  }
  const Vector3d x = axis.normalized();
  const Vector3d y_raw = y_hint - y_hint.dot(x) * x;
  if (!(y_raw.norm() > 1e-9 * y_hint.norm())) {
    throw InvalidInput("beam y axis hint", "a vector not parallel to the beam", "a parallel one");
  }
  Matrix3d R;
  R.col(0) = x;
  R.col(1) = y_raw.normalized();
  R.col(2) = x.cross(R.col(1));
  return R;
}

Matrix12d straight_beam_global_stiffness(const StraightBeam& beam, const Matrix3d& R_B_local) {
  Matrix12d T = Matrix12d::Zero();
  for (int block = 0; block < 4; ++block) {
    T.block<3, 3>(3 * block, 3 * block) = R_B_local.transpose();
  }
  return T.transpose() * straight_beam_local_stiffness(beam) * T;
}

}  // namespace msa
