#pragma once
/// @file
/// The curved link: a uniform circular-arc beam (docs/model.md, section 3; the paper's eq. (1)
/// with its misprints corrected).
///
/// Local "tip" frame (the paper's): origin at the loaded end P; e1 the tangent at P pointing into
/// the link (toward the clamped end); e2 the outward radial at P; e3 = e1 x e2, the normal of the
/// arc's plane. Section principal axes: radial and e3, at every point of the arc.

#include "msa/elements/beam_theory.hpp"
#include "msa/errors.hpp"
#include "msa/types.hpp"

namespace msa {

/// An arc of radius R (m) and opening angle (rad) in (0, 2 pi), uniform section and material.
struct CurvedBeam {
  double radius = 0.0;     ///< m
  double arc_angle = 0.0;  ///< rad
  Section section;
  Material material;
  BeamTheory theory = BeamTheory::timoshenko;
};

/// Validates and builds a CurvedBeam (throws InvalidInput with the offending value).
CurvedBeam make_curved_beam(double radius, double arc_angle, const Section& section,
                            const Material& material, BeamTheory theory);

/// Compliance of the arc clamped at one end and loaded at the other, at the loaded end, in the
/// tip frame, translation first: (u; theta) = C (F; M), units m/N, 1/N, 1/(N m) (eq. M9).
Matrix6d curved_beam_tip_compliance(const CurvedBeam& beam);

/// Where an arc lies in the global frame: the centre c, the unit vector from c to the clamped end,
/// and the unit normal n of the arc's plane, oriented so that the arc runs from the clamped end to
/// the tip by a right-handed rotation of arc_angle about n.
struct ArcPlacement {
  Vector3d centre = Vector3d::Zero();
  Vector3d start_direction = Vector3d::UnitX();  ///< unit, from c to the clamped end
  Vector3d normal = Vector3d::UnitZ();           ///< unit, perpendicular to start_direction
};

/// Global positions of the clamped end and the tip, m.
Vector3d arc_start_point(const CurvedBeam& beam, const ArcPlacement& placement);
Vector3d arc_tip_point(const CurvedBeam& beam, const ArcPlacement& placement);

/// Rotation R_B_tip whose columns are e1, e2, e3 of the tip frame expressed in the global frame.
/// e3 = n and e1 = -(n x e2) (the tangent at the tip pointing back along the arc).
Matrix3d arc_tip_frame(const CurvedBeam& beam, const ArcPlacement& placement);

/// The tip compliance expressed in the global frame (at the tip point), translation first.
Matrix6d curved_beam_global_tip_compliance(const CurvedBeam& beam, const ArcPlacement& placement);

}  // namespace msa
