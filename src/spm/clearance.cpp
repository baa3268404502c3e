#include "msa/spm/clearance.hpp"
#include "msa/constants.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "msa/errors.hpp"

namespace msa::spm {

namespace {
/// An arc on the unit sphere about O, with what the distance needs precomputed: the points
/// cos t start + sin t in_plane, t in [0, angle]; end = cos angle start + sin angle in_plane;
/// normal = start x in_plane (M29).
struct UnitArc {
  Vector3d start;
  Vector3d in_plane;
  Vector3d end;
  Vector3d normal;
  double cos_angle;
  double sin_angle;
};

/// Whether the in-plane direction (x, y) (components along start and in_plane) lies within the
/// arc's angle [0, angle], angle in [0, pi], without trigonometry: y >= 0 and (x, y) not past
/// (cos angle, sin angle). The direction (-1, 0) (angle pi) is counted outside even for a half
/// circle, and for a point arc (angle 0) only (x >= 0, 0) is inside: where the test errs on a
/// boundary the closest point is an end, which point_arc_chord2 then takes.
bool in_sector(double x, double y, const UnitArc& arc) {
  return (y > 0.0 || (y == 0.0 && x >= 0.0)) && x * arc.sin_angle - y * arc.cos_angle >= 0.0;
}

/// The squared distance from the point p (unit, or nearly) to the closest point of the unit arc.
/// On the full circle it is the direction of p's projection onto the arc's plane (p . q(t) =
/// rho cos(t - phi) has one local maximum on the circle); if that lies outside the arc, the
/// restriction to the arc has no interior maximum, so the closest point is an end.
/// |p - q|^2 = z^2 + (1 - rho)^2 with z = p . normal and rho the in-plane length: accurate to
/// rounding for close points, unlike 2 (1 - p . q), which would lose half the digits.
double point_arc_chord2(const Vector3d& p, const UnitArc& arc) {
  const double x = p.dot(arc.start);
  const double y = p.dot(arc.in_plane);
  if (in_sector(x, y, arc)) {
    const double z = p.dot(arc.normal);
    const double gap = 1.0 - std::sqrt(x * x + y * y);
    return z * z + gap * gap;
  }
  return std::min((p - arc.start).squaredNorm(), (p - arc.end).squaredNorm());
}

/// Below this |n_a x n_b|^2 the arcs' planes are taken as one (no crossing test): the ends alone
/// then give the minimum within 1e-30 of a unit chord (M29).
constexpr double kParallelPlanes = 1e-60;

/// The minimum squared distance between two unit arcs (M29). f(s, t) = p(s) . q(t) has, over the
/// two full circles, maxima only where the great circles intersect (f = 1) and otherwise saddles
/// and minima, so the closest pair over the two arcs is either a crossing inside both arcs or the
/// closest point of one arc to an end of the other.
double arc_arc_chord2(const UnitArc& a, const UnitArc& b) {
  const double ends = std::min(std::min(point_arc_chord2(a.start, b), point_arc_chord2(a.end, b)),
                               std::min(point_arc_chord2(b.start, a), point_arc_chord2(b.end, a)));
  if (!(ends > 0.0)) {
    return ends;
  }
  Vector3d d = a.normal.cross(b.normal);
  const double d2 = d.squaredNorm();
  if (!(d2 > kParallelPlanes)) {
    // One great circle: overlapping arcs have an end of one inside the other (ends == 0 above).
    return ends;
  }
  d /= std::sqrt(d2);
  const double xa = d.dot(a.start), ya = d.dot(a.in_plane);
  const double xb = d.dot(b.start), yb = d.dot(b.in_plane);
  const bool crossing = (in_sector(xa, ya, a) && in_sector(xb, yb, b)) ||
                        (in_sector(-xa, -ya, a) && in_sector(-xb, -yb, b));
  return crossing ? 0.0 : ends;
}

/// The short arc from the unit direction start to the unit direction end. Two Gram-Schmidt passes
/// keep in_plane perpendicular to start when end is nearly +-start (one pass leaves a remainder
/// of rounding size and arbitrary direction); when end = +-start exactly, `fallback` (a unit
/// vector perpendicular to start) gives the plane.
UnitArc unit_arc_between(const Vector3d& start, const Vector3d& end, const Vector3d& fallback) {
  UnitArc arc;
  arc.start = start;
  arc.end = end;
  arc.cos_angle = start.dot(end);
  Vector3d p = end - arc.cos_angle * start;
  p -= start.dot(p) * start;
  arc.sin_angle = p.norm();
  arc.in_plane = arc.sin_angle > 0.0 ? Vector3d(p / arc.sin_angle) : fallback;
  arc.normal = start.cross(arc.in_plane);
  return arc;
}

/// |Ra p - Rb q|^2 = (Ra - Rb)^2 + Ra Rb |p - q|^2 for unit p, q: the closest pair of two arcs
/// about O does not depend on their radii (M29).
double centreline_distance(double radius_a, double radius_b, double chord2) {
  const double dr = radius_a - radius_b;
  return std::sqrt(dr * dr + radius_a * radius_b * chord2);
}

Vector3d checked_direction(const Vector3d& direction, const std::string& name) {
  const double norm = direction.norm();
  if (!(norm > 0.0) || !std::isfinite(norm)) {
    throw InvalidInput(name, "a finite non-zero direction",
                       "(" + format_value(direction.x()) + ", " + format_value(direction.y()) +
                           ", " + format_value(direction.z()) + ")");
  }
  return direction / norm;
}

void check_radius(const std::string& name, double radius) {
  if (!(radius >= 0.0) || !std::isfinite(radius)) {
    throw InvalidInput(name, "a finite radius >= 0 (m)", format_value(radius));
  }
}

UnitArc unit_arc(const Arc& arc, const std::string& name) {
  check_radius(name + ".radius", arc.radius);
  if (!(arc.angle >= 0.0 && arc.angle <= kPi)) {
    throw InvalidInput(name + ".angle", "an angle in [0, pi] (rad)", format_value(arc.angle));
  }
  const Vector3d e1 = checked_direction(arc.start, name + ".start");
  Vector3d e2 = arc.in_plane - e1.dot(arc.in_plane) * e1;
  e2 -= e1.dot(e2) * e1;
  e2 = checked_direction(e2, name + ".in_plane (its part perpendicular to start)");
  UnitArc unit;
  unit.start = e1;
  unit.in_plane = e2;
  unit.cos_angle = std::cos(arc.angle);
  unit.sin_angle = std::sin(arc.angle);
  unit.end = unit.cos_angle * e1 + unit.sin_angle * e2;
  unit.normal = e1.cross(e2);
  return unit;
}

/// What link_clearance needs of a design, indexed 0 = proximal, 1 = distal.
struct LinkGeometry {
  int legs = 0;
  double radius[2] = {0.0, 0.0};
  double enclosing[2] = {0.0, 0.0};
  double cos_alpha1 = 1.0, sin_alpha1 = 0.0;
};

LinkGeometry link_geometry(const Design& design) {
  if (!(design.alpha1 >= 0.0 && design.alpha1 <= kPi)) {
    throw InvalidInput("angles.alpha1", "an angle in [0, 180] deg", format_value(design.alpha1));
  }
  check_radius("proximal.radius", design.proximal.radius);
  check_radius("distal.radius", design.distal.radius);
  LinkGeometry geometry;
  geometry.legs = design.legs;
  geometry.radius[0] = design.proximal.radius;
  geometry.radius[1] = design.distal.radius;
  geometry.enclosing[0] = enclosing_radius(design.proximal.section);
  geometry.enclosing[1] = enclosing_radius(design.distal.section);
  check_radius("proximal.section (enclosing radius)", geometry.enclosing[0]);
  check_radius("distal.section (enclosing radius)", geometry.enclosing[1]);
  geometry.cos_alpha1 = std::cos(design.alpha1);
  geometry.sin_alpha1 = std::sin(design.alpha1);
  return geometry;
}

}  // namespace

bool coaxial_motors(const LegAxes& a, const LegAxes& b) {
  return (a.u - b.u).norm() < 1e-9;
}

namespace {

/// The clearance (M29) with the legs' axes and angles given, arcs[0 .. 2 legs) as scratch.
Clearance clearance_of(const LinkGeometry& geometry, const LegAxes* axes, const Matrix3d& Q,
                       const double* theta, UnitArc* arcs) {
  Clearance result;
  // Checked here: std::min and the comparisons below would let a NaN through as a number.
  bool finite = Q.allFinite();
  for (int leg = 0; leg < geometry.legs; ++leg) {
    finite = finite && std::isfinite(theta[leg]);
  }
  if (!finite) {
    result.distance = std::numeric_limits<double>::quiet_NaN();
    return result;
  }
  for (int leg = 0; leg < geometry.legs; ++leg) {
    const LegAxes& axis = axes[leg];
    // w = cos alpha1 u + sin alpha1 d, d = cos theta a + sin theta b (conventions.md): the
    // proximal arc runs from u toward d, in the plane of normal u x d = cos theta b - sin theta a
    // (u x a = b, u x b = -a), which is M21's u x w / |u x w|.
    const double c = std::cos(theta[leg]);
    const double s = std::sin(theta[leg]);
    UnitArc& proximal = arcs[2 * leg];
    proximal.start = axis.u;
    proximal.in_plane = c * axis.a + s * axis.b;
    proximal.end = geometry.cos_alpha1 * axis.u + geometry.sin_alpha1 * proximal.in_plane;
    proximal.normal = c * axis.b - s * axis.a;
    proximal.cos_angle = geometry.cos_alpha1;
    proximal.sin_angle = geometry.sin_alpha1;
    // The distal arc from w to v = Q v^P, the short way (M21: start w, normal w x v / |w x v|).
    // Where v = +-w (no closed loop), the proximal normal, perpendicular to w, gives a plane.
    arcs[2 * leg + 1] = unit_arc_between(proximal.end, Q * axis.v_platform, proximal.normal);
  }
  for (int a = 0; a < geometry.legs; ++a) {
    for (int b = a + 1; b < geometry.legs; ++b) {
      for (int link_a = 0; link_a < 2; ++link_a) {
        for (int link_b = 0; link_b < 2; ++link_b) {
          // Proximal links on one motor axis (coaxial motors, beta1 = 0) are stacked along it
          // in any real build; the model puts them on one sphere, where they would meet at
          // R1 u by construction. Such pairs are not compared (M29).
          if (link_a == 0 && link_b == 0 && coaxial_motors(axes[a], axes[b])) {
            continue;
          }
          const double chord2 = arc_arc_chord2(arcs[2 * a + link_a], arcs[2 * b + link_b]);
          const double distance =
              centreline_distance(geometry.radius[link_a], geometry.radius[link_b], chord2) -
              (geometry.enclosing[link_a] + geometry.enclosing[link_b]);
          if (distance < result.distance) {
            result.distance = distance;
            result.leg_a = a;
            result.leg_b = b;
            result.proximal_a = link_a == 0;
            result.proximal_b = link_b == 0;
          }
        }
      }
    }
  }
  return result;
}

}  // namespace

Arc arc_between(double radius, const Vector3d& start, const Vector3d& end) {
  check_radius("radius", radius);
  const Vector3d e1 = checked_direction(start, "start");
  const Vector3d e2 = checked_direction(end, "end");
  const UnitArc unit = unit_arc_between(e1, e2, e1.unitOrthogonal());
  Arc arc;
  arc.radius = radius;
  arc.start = unit.start;
  arc.in_plane = unit.in_plane;
  arc.angle = std::atan2(unit.sin_angle, unit.cos_angle);
  return arc;
}

double arc_distance(const Arc& a, const Arc& b) {
  const UnitArc unit_a = unit_arc(a, "a");
  const UnitArc unit_b = unit_arc(b, "b");
  return centreline_distance(a.radius, b.radius, arc_arc_chord2(unit_a, unit_b));
}

double arc_distance(double radius_a, const Vector3d& start_a, const Vector3d& end_a,
                    double radius_b, const Vector3d& start_b, const Vector3d& end_b) {
  check_radius("radius_a", radius_a);
  check_radius("radius_b", radius_b);
  const Vector3d sa = checked_direction(start_a, "start_a");
  const Vector3d sb = checked_direction(start_b, "start_b");
  const UnitArc a = unit_arc_between(sa, checked_direction(end_a, "end_a"), sa.unitOrthogonal());
  const UnitArc b = unit_arc_between(sb, checked_direction(end_b, "end_b"), sb.unitOrthogonal());
  return centreline_distance(radius_a, radius_b, arc_arc_chord2(a, b));
}

double enclosing_radius(const Section& section) {
  switch (section.shape) {
    case SectionShape::rectangle:
      return 0.5 * std::hypot(section.dimensions[0], section.dimensions[1]);
    case SectionShape::circle:
    case SectionShape::tube:
      return 0.5 * section.dimensions[0];
    case SectionShape::custom:
      break;
  }
  if (section.area == 0.0) {
    return 0.0;
  }
  // The rectangle of the same area and in-plane second moment: depth h (I_normal = A h^2 / 12),
  // width A / h.
  const double depth = radial_depth(section);
  const double radius = 0.5 * std::hypot(depth, section.area / depth);
  if (!std::isfinite(radius)) {
    throw InvalidInput("section", "a custom section with area > 0 and I_normal > 0",
                       "A = " + format_value(section.area) +
                           " m^2, I_normal = " + format_value(section.inertia_normal) + " m^4");
  }
  return radius;
}

ClearancePlan make_clearance_plan(const Design& design) {
  if (design.legs < 1 || design.legs > kMaxBatchLegs) {
    throw InvalidInput("legs", "1 to " + std::to_string(kMaxBatchLegs) + " legs",
                       std::to_string(design.legs));
  }
  const LinkGeometry geometry = link_geometry(design);
  ClearancePlan plan;
  plan.legs = design.legs;
  plan.proximal_radius = geometry.radius[0];
  plan.distal_radius = geometry.radius[1];
  plan.proximal_enclosing_radius = geometry.enclosing[0];
  plan.distal_enclosing_radius = geometry.enclosing[1];
  plan.cos_alpha1 = geometry.cos_alpha1;
  plan.sin_alpha1 = geometry.sin_alpha1;
  for (int leg = 0; leg < design.legs; ++leg) {
    plan.axes[leg] = leg_axes(design, leg);
  }
  return plan;
}

Clearance link_clearance(const ClearancePlan& plan, const Matrix3d& Q,
                         const std::array<double, kMaxBatchLegs>& theta) {
  LinkGeometry geometry;
  geometry.legs = plan.legs;
  geometry.radius[0] = plan.proximal_radius;
  geometry.radius[1] = plan.distal_radius;
  geometry.enclosing[0] = plan.proximal_enclosing_radius;
  geometry.enclosing[1] = plan.distal_enclosing_radius;
  geometry.cos_alpha1 = plan.cos_alpha1;
  geometry.sin_alpha1 = plan.sin_alpha1;
  std::array<UnitArc, 2 * kMaxBatchLegs> arcs;
  return clearance_of(geometry, plan.axes.data(), Q, theta.data(), arcs.data());
}

Clearance link_clearance(const Design& design, const Matrix3d& Q,
                         const std::vector<double>& theta) {
  if (design.legs < 1) {
    throw InvalidInput("legs", "at least 1 leg", std::to_string(design.legs));
  }
  if (static_cast<int>(theta.size()) != design.legs) {
    throw InvalidInput("theta", "one angle per leg (" + std::to_string(design.legs) + ")",
                       std::to_string(theta.size()) + " angles");
  }
  for (std::size_t leg = 0; leg < theta.size(); ++leg) {
    if (!std::isfinite(theta[leg])) {
      throw InvalidInput("theta[" + std::to_string(leg) + "]", "a finite angle (rad)",
                         format_value(theta[leg]));
    }
  }
  const LinkGeometry geometry = link_geometry(design);
  std::vector<LegAxes> axes;
  for (int leg = 0; leg < design.legs; ++leg) {
    axes.push_back(leg_axes(design, leg));
  }
  std::vector<UnitArc> arcs(2 * static_cast<std::size_t>(design.legs));
  return clearance_of(geometry, axes.data(), Q, theta.data(), arcs.data());
}

}  // namespace msa::spm
