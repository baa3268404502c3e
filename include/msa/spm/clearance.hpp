#pragma once
/// @file
/// Clearance between the curved links of different legs at a pose (docs/model.md, M29), for
/// design studies: each link's centreline is a circular arc about O (the arcs on which M21 places
/// the links), its section is enclosed in a circle, and the clearance is the smallest distance
/// between the centrelines of two links of different legs less the two enclosing radii.
///
/// The distance between two arcs about O is exact (up to rounding, no sampling): four
/// point-to-arc distances and one crossing test (M29 gives the argument). A ClearancePlan, made
/// once per design, makes a pose cost a fixed amount of work without heap allocation.

#include <array>
#include <limits>
#include <vector>

#include "msa/section.hpp"
#include "msa/spm/batch.hpp"
#include "msa/spm/design.hpp"
#include "msa/spm/kinematics.hpp"
#include "msa/types.hpp"

namespace msa::spm {

/// A circular arc about O: the points radius (cos t start + sin t in_plane), t in [0, angle].
struct Arc {
  double radius = 0.0;                    ///< m, >= 0
  Vector3d start = Vector3d::UnitX();     ///< unit direction of the first end
  Vector3d in_plane = Vector3d::UnitY();  ///< unit, perpendicular to start: where the arc runs
  double angle = 0.0;                     ///< rad, in [0, pi]
};

/// The short great-circle arc of radius `radius` (m) from the direction `start` to the direction
/// `end` (any non-zero lengths), angle in [0, pi]. Coincident directions give a point (angle 0);
/// antipodal ones, which any half circle joins, the half circle through start.unitOrthogonal().
/// Throws InvalidInput for a zero or non-finite direction or a negative or non-finite radius.
Arc arc_between(double radius, const Vector3d& start, const Vector3d& end);

/// The exact minimum distance (m) between two arcs about O (M29). Throws InvalidInput unless the
/// radii are finite and >= 0, the angles in [0, pi] and the directions finite and non-zero
/// (start and in_plane are re-orthonormalised).
double arc_distance(const Arc& a, const Arc& b);

/// The same for the short arcs from start_a to end_a (radius_a) and from start_b to end_b
/// (radius_b), as arc_between() makes them.
double arc_distance(double radius_a, const Vector3d& start_a, const Vector3d& end_a,
                    double radius_b, const Vector3d& start_b, const Vector3d& end_b);

/// The radius (m) of the circle that encloses a section (M29): rectangle
/// sqrt(radial^2 + normal^2) / 2, circle diameter / 2, tube outer diameter / 2, custom the
/// rectangle of the same area and in-plane second moment (depth radial_depth(), width A / depth);
/// 0 for a custom section of zero area.
double enclosing_radius(const Section& section);

/// The closest pair of links of different legs at a pose.
struct Clearance {
  /// The smallest distance between the surfaces of links of different legs (m): the centreline
  /// distance less the enclosing radii of the two sections; negative when the enclosing tubes
  /// overlap. +infinity for fewer than 2 legs.
  double distance = std::numeric_limits<double>::infinity();
  int leg_a = -1;  ///< the pair's legs (from 0), leg_a < leg_b; -1 for fewer than 2 legs
  int leg_b = -1;
  bool proximal_a = false;  ///< whether leg_a's link of the pair is its proximal link (else distal)
  bool proximal_b = false;
};

/// The pose-independent data of a design for link_clearance: built once, no heap allocation.
struct ClearancePlan {
  int legs = 0;
  double proximal_radius = 0.0;            ///< R1, m
  double distal_radius = 0.0;              ///< R2, m
  double proximal_enclosing_radius = 0.0;  ///< enclosing_radius(proximal section), m
  double distal_enclosing_radius = 0.0;    ///< m
  double cos_alpha1 = 1.0, sin_alpha1 = 0.0;
  std::array<LegAxes, kMaxBatchLegs> axes{};
};

/// Throws InvalidInput for more than kMaxBatchLegs legs, fewer than 1, or a negative or
/// non-finite radius or section dimension (zero sizes are allowed: the centreline distance).
ClearancePlan make_clearance_plan(const Design& design);

/// The clearance at platform orientation Q with actuated angles theta (rad, the first
/// plan.legs entries, e.g. PoseResult::theta; from the inverse kinematics, so that the loops
/// close). Links of the same leg are not compared; of equally close pairs the first in the order
/// (leg_a, leg_b, proximal_a before distal, proximal_b before distal) is reported. A non-finite
/// theta or Q gives a NaN distance (legs -1). No heap allocation. Only the curved links count
/// (not the joints, the rigid segment R1 w_i -> R2 w_i or the platform). With coaxial motors
/// (beta1 = 0, examples/wrist-rehab.yaml) every proximal link starts at R1 u_i = -R1 z_B: the
/// model's proximal links would meet there by construction, while a real build stacks them
/// along the common axis, so proximal pairs of coaxial legs are not compared (M29).
Clearance link_clearance(const ClearancePlan& plan, const Matrix3d& Q,
                         const std::array<double, kMaxBatchLegs>& theta);

/// Whether two legs' motor axes coincide (to 1e-9): their proximal links are then stacked along
/// the common axis in a real build, and link_clearance does not compare them.
bool coaxial_motors(const LegAxes& a, const LegAxes& b);

/// The same for any number of legs, theta one angle per leg (inverse_kinematics().theta).
/// Throws InvalidInput unless theta has design.legs finite entries (a non-finite Q gives NaN).
Clearance link_clearance(const Design& design, const Matrix3d& Q, const std::vector<double>& theta);

}  // namespace msa::spm
