#pragma once
/// @file
/// A uniform straight 3-D frame element (docs/model.md, section 4).
///
/// Local frame: x from the first end i to the second end j; y the section's "radial" principal
/// axis, z = x cross y its "normal" axis. Local degrees of freedom per end, translation first:
/// (u_x, u_y, u_z, theta_x, theta_y, theta_z); element vector (end i; end j).

#include "msa/elements/beam_theory.hpp"
#include "msa/types.hpp"

namespace msa {

struct StraightBeam {
  double length = 0.0;  ///< m
  Section section;
  Material material;
  BeamTheory theory = BeamTheory::timoshenko;
};

/// Validates and builds a StraightBeam (throws InvalidInput with the offending value).
StraightBeam make_straight_beam(double length, const Section& section, const Material& material,
                                BeamTheory theory);

/// The textbook 12x12 stiffness in local axes (Przemieniecki, Theory of Matrix Structural Analysis,
/// 1968, eq. 5.116 with the shear parameters Phi = 12 E I k / (G A L^2)) (eq. M11).
Matrix12d straight_beam_local_stiffness(const StraightBeam& beam);

/// Cantilever compliance: clamped at i, loaded at j, at j in local axes (eq. M12), translation
/// first: L/(EA), L^3/(3EI) + kL/(GA), L^2/(2EI), L/(EI), L/(GJ).
Matrix6d straight_beam_tip_compliance(const StraightBeam& beam);

/// Local axes in the global frame as the columns of R_B_local, from the end points (m) and a
/// vector that is not parallel to the beam, whose component normal to the beam gives local y.
/// Throws InvalidInput for coincident points or a parallel y hint.
Matrix3d straight_beam_frame(const Vector3d& p_i, const Vector3d& p_j, const Vector3d& y_hint);

/// The local 12x12 stiffness expressed in global axes: T^T K_local T, T = diag(R^T, R^T, R^T, R^T).
Matrix12d straight_beam_global_stiffness(const StraightBeam& beam, const Matrix3d& R_B_local);

}  // namespace msa
