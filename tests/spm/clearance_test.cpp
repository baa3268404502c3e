// Link clearance (docs/model.md, M29): the exact arc-arc distance against a dense sampling with
// zoomed refinement on random arc pairs, hand-computed cases, degenerate input, and
// link_clearance on the example designs against dense point samples of the links placed as the
// stiffness model places them (M21), its 120-degree symmetry and the zero-section limit.
#include "msa/spm/clearance.hpp"
#include "msa/constants.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <random>
#include <vector>

#include "msa/errors.hpp"
#include "msa/io/design_yaml.hpp"
#include "msa/spatial.hpp"
#include "msa/spm/kinematics.hpp"
#include "support/examples.hpp"
#include "support/random.hpp"

namespace msa::spm {
namespace {
Vector3d point_on(const Arc& arc, double t) {
  return arc.radius * (std::cos(t) * arc.start + std::sin(t) * arc.in_plane);
}

/// The minimum of f over [lo, hi] by golden-section search (100 steps: the bracket shrinks to
/// 1e-21 of its width), exact for a unimodal f; the smallest value evaluated, ends included, so
/// never below the true minimum.
template <class F>
double golden_minimum(const F& f, double lo, double hi) {
  const double ratio = (std::sqrt(5.0) - 1.0) / 2.0;
  double best = std::min(f(lo), f(hi));
  double x1 = hi - ratio * (hi - lo), x2 = lo + ratio * (hi - lo);
  double f1 = f(x1), f2 = f(x2);
  for (int step = 0; step < 100; ++step) {
    best = std::min(best, std::min(f1, f2));
    if (f1 <= f2) {
      hi = x2, x2 = x1, f2 = f1;
      x1 = hi - ratio * (hi - lo), f1 = f(x1);
    } else {
      lo = x1, x1 = x2, f1 = f2;
      x2 = lo + ratio * (hi - lo), f2 = f(x2);
    }
  }
  return std::min(best, std::min(f1, f2));
}

/// Brute-force minimum distances between two arcs, by two methods that share nothing with
/// arc_distance's (no projection, no crossing test):
/// - `grid`: the minimum over an n x n grid of the parameters (ends included). The true minimum
///   lies within half a spacing (in each parameter) of a grid point, and moving along an arc of
///   radius R by dt moves the point by at most R dt, so grid - exact <= `grid_bound` =
///   (R_a h_a + R_b h_b) / 2, rigorously.
/// - `refined`: g(s) = min_t |a(s) - b(t)| by golden section over the whole of b (for a fixed
///   point the distance to a circle is R-scaled |cos| of the angle to one direction, so it has
///   at most one extremum on an arc shorter than pi: unimodal), sampled at n values of s; each
///   local minimum of the samples refined by golden section between its neighbours. Exact to
///   rounding unless g has two local minima within one spacing (it is smooth with few extrema).
/// Every value either evaluates is a distance between two points of the arcs, so neither is
/// below the true minimum.
struct BruteForce {
  double grid, grid_bound, refined;
};
BruteForce brute_force_distance(const Arc& a, const Arc& b, int n) {
  BruteForce result;
  const double ha = a.angle / (n - 1);
  const double hb = b.angle / (n - 1);
  result.grid_bound = 0.5 * (a.radius * ha + b.radius * hb);
  std::vector<Vector3d> pb(n);
  for (int j = 0; j < n; ++j) {
    pb[j] = point_on(b, j * hb);
  }
  result.grid = std::numeric_limits<double>::infinity();
  for (int i = 0; i < n; ++i) {
    const Vector3d pa = point_on(a, i * ha);
    for (int j = 0; j < n; ++j) {
      result.grid = std::min(result.grid, (pa - pb[j]).norm());
    }
  }
  auto g = [&](double s) {
    const Vector3d pa = point_on(a, s);
    return golden_minimum([&](double t) { return (pa - point_on(b, t)).norm(); }, 0.0, b.angle);
  };
  std::vector<double> samples(n);
  for (int i = 0; i < n; ++i) {
    samples[i] = g(i * ha);
  }
  result.refined = *std::min_element(samples.begin(), samples.end());
  for (int i = 0; i < n; ++i) {
    const bool left = i == 0 || samples[i] <= samples[i - 1];
    const bool right = i == n - 1 || samples[i] <= samples[i + 1];
    if (left && right) {
      result.refined = std::min(
          result.refined, golden_minimum(g, std::max(0, i - 1) * ha, std::min(n - 1, i + 1) * ha));
    }
  }
  return result;
}

Vector3d random_direction(std::mt19937& rng) {
  std::normal_distribution<double> normal(0.0, 1.0);
  const double z = normal(rng), y = normal(rng), x = normal(rng);
  return Vector3d(x, y, z).normalized();
}

/// An arc of the given radius and angle from a random start in a random plane.
Arc random_arc(double radius, double angle, std::mt19937& rng) {
  const Vector3d start = random_direction(rng);
  Arc arc;
  arc.radius = radius;
  arc.start = start;
  arc.in_plane = start.cross(random_direction(rng)).normalized().cross(start);
  arc.angle = angle;
  return arc;
}

/// An arc through the direction x: x is at the parameter `at` (in [0, angle]).
Arc arc_through(double radius, const Vector3d& x, double angle, double at, std::mt19937& rng) {
  const Vector3d tangent = x.cross(random_direction(rng)).normalized();
  Arc arc;
  arc.radius = radius;
  arc.start = std::cos(at) * x - std::sin(at) * tangent;
  arc.in_plane = std::sin(at) * x + std::cos(at) * tangent;
  arc.angle = angle;
  return arc;
}

TEST(Clearance, ArcDistanceMatchesBruteForceOnRandomPairs) {
  std::mt19937 rng(2024);
  std::uniform_real_distribution<double> radius(0.05, 0.3);
  std::uniform_real_distribution<double> angle(1e-3, kPi - 1e-3);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  double worst_coarse = 0.0, worst_refined = 0.0, worst_below = 0.0;
  int crossings = 0;
  constexpr int kPairs = 300;
  constexpr double kRefined = 1e-14;  // m
  for (int trial = 0; trial < kPairs; ++trial) {
    const double ra = radius(rng);
    const double rb = trial % 3 == 0 ? ra : radius(rng);  // a third on one sphere
    Arc a, b;
    bool crossing = false;
    switch (trial % 6) {
      case 0: {  // crossing arcs: both through one direction, inside both
        const Vector3d x = random_direction(rng);
        const double alpha = angle(rng), beta = angle(rng);
        a = arc_through(ra, x, alpha, unit(rng) * alpha, rng);
        b = arc_through(rb, x, beta, unit(rng) * beta, rng);
        crossing = true;
        ++crossings;
        break;
      }
      case 1: {  // nearly crossing: the second arc's plane tilted a little off the crossing
        const Vector3d x = random_direction(rng);
        const double alpha = angle(rng), beta = angle(rng);
        a = arc_through(ra, x, alpha, unit(rng) * alpha, rng);
        b = arc_through(rb, (x + 1e-3 * random_direction(rng)).normalized(), beta, unit(rng) * beta,
                        rng);
        break;
      }
      case 2: {  // on one great circle (overlapping or not), the same or opposite sense
        a = random_arc(ra, angle(rng), rng);
        b = a;
        b.radius = rb;
        const double shift = (unit(rng) - 0.5) * 2.0 * kPi;
        b.start = std::cos(shift) * a.start + std::sin(shift) * a.in_plane;
        b.in_plane = (unit(rng) < 0.5 ? 1.0 : -1.0) * a.start.cross(a.in_plane).cross(b.start);
        b.angle = angle(rng);
        break;
      }
      case 3: {  // nearly one great circle: b's plane tilted by 1e-7 rad about a's start
        a = random_arc(ra, angle(rng), rng);
        const Matrix3d tilt = rotation_about(a.start, 1e-7);
        b = a;
        b.radius = rb;
        const double shift = (unit(rng) - 0.5) * 2.0 * kPi;
        b.start = tilt * (std::cos(shift) * a.start + std::sin(shift) * a.in_plane);
        b.in_plane = tilt * (-std::sin(shift) * a.start + std::cos(shift) * a.in_plane);
        b.angle = angle(rng);
        break;
      }
      case 4:  // long arcs, near 180 degrees
        a = random_arc(ra, kPi - 1e-6 * unit(rng), rng);
        b = random_arc(rb, kPi - 0.1 * unit(rng), rng);
        break;
      default:
        a = random_arc(ra, angle(rng), rng);
        b = random_arc(rb, angle(rng), rng);
        break;
    }
    const BruteForce brute = brute_force_distance(a, b, 201);
    const double exact = arc_distance(a, b);
    ASSERT_TRUE(std::isfinite(exact));
    // Every brute-force value is a distance between points of the arcs: the exact minimum can
    // exceed them only by rounding (the distances are ~0.1 m, their rounding ~1e-17 m).
    EXPECT_LE(exact, brute.grid + 1e-12) << "trial " << trial;
    EXPECT_LE(exact, brute.refined + 1e-12) << "trial " << trial;
    // The grid is within its resolution of the minimum (rigorous, see above).
    EXPECT_LE(brute.grid - exact, brute.grid_bound) << "trial " << trial;
    // The refined search reaches the minimum itself: golden section locates a smooth minimum to
    // sqrt(eps) in the parameter, i.e. to eps in the distance (~1e-17 m), a cone-shaped one (a
    // crossing on one sphere) to eps in the parameter; 1e-14 m leaves room for the rounding of
    // the points' coordinates.
    EXPECT_LE(brute.refined - exact, kRefined) << "trial " << trial;
    if (crossing) {
      // By construction: the radial gap, to the rounding of the constructed arcs (1e-16).
      EXPECT_NEAR(exact, std::abs(ra - rb), 1e-15) << "trial " << trial;
    }
    worst_coarse = std::max(worst_coarse, (brute.grid - exact) / brute.grid_bound);
    worst_refined = std::max(worst_refined, brute.refined - exact);
    worst_below = std::max(worst_below, exact - std::min(brute.grid, brute.refined));
  }
  EXPECT_EQ(crossings, kPairs / 6);
  std::printf(
      "arc_distance vs brute force, %d pairs: refined brute - exact <= %.3g m, exact - "
      "brute <= %.3g m, coarse gap <= %.3g of its bound\n",
      kPairs, worst_refined, worst_below, worst_coarse);
}

TEST(Clearance, ArcDistanceKnownCases) {
  const Vector3d x = Vector3d::UnitX(), y = Vector3d::UnitY(), z = Vector3d::UnitZ();
  auto on_equator = [](double longitude) {
    return Vector3d(std::cos(longitude), std::sin(longitude), 0.0);
  };
  auto at = [](double longitude, double latitude) {
    return Vector3d(std::cos(latitude) * std::cos(longitude),
                    std::cos(latitude) * std::sin(longitude), std::sin(latitude));
  };
  // Concentric spheres, overlapping directions: the radial gap. B starts inside A's directions.
  EXPECT_NEAR(arc_distance(0.1, x, y, 0.25, on_equator(30 * kDegree), z), 0.15, 1e-16);
  // Crossing on different spheres: the radial gap too.
  EXPECT_NEAR(arc_distance(0.1, x, y, 0.25, at(45 * kDegree, -20 * kDegree),
                           at(45 * kDegree, 20 * kDegree)),
              0.15, 1e-16);
  // Crossing on one sphere: zero exactly (the crossing test returns a zero chord).
  EXPECT_EQ(arc_distance(0.15, x, y, 0.15, at(45 * kDegree, -20 * kDegree),
                         at(45 * kDegree, 20 * kDegree)),
            0.0);
  // Touching at a shared end (coaxial motors: every proximal link starts at R1 u = -R1 z).
  EXPECT_EQ(arc_distance(0.15, -z, x, 0.15, -z, y), 0.0);
  // One great circle, disjoint: the chord of the 30 degree gap between A's end and B's start.
  EXPECT_NEAR(arc_distance(0.15, x, on_equator(30 * kDegree), 0.15, on_equator(60 * kDegree), y),
              2 * 0.15 * std::sin(15 * kDegree), 1e-16);
  // The same arcs run the other way round (ends swapped): the same distance.
  EXPECT_NEAR(arc_distance(0.15, on_equator(30 * kDegree), x, 0.15, y, on_equator(60 * kDegree)),
              2 * 0.15 * std::sin(15 * kDegree), 1e-16);
  // A meridian arc above the equator arc: B's lower end at latitude 10 deg projects inside A,
  // chord 2 sin(5 deg); with radii 0.1 and 0.2: sqrt((Ra - Rb)^2 + Ra Rb chord^2).
  const double chord = 2 * std::sin(5 * kDegree);
  EXPECT_NEAR(
      arc_distance(0.1, x, y, 0.2, at(45 * kDegree, 10 * kDegree), at(45 * kDegree, 80 * kDegree)),
      std::sqrt(0.01 + 0.02 * chord * chord), 1e-16);
  // End to end: A on the equator to longitude 30, B on the meridian 60 from latitude 20 to 50;
  // each end projects outside the other arc, so the closest pair is (A's end, B's start):
  // cos(angle) = cos 20 cos 30.
  const double end_to_end =
      2 * 0.15 * std::sin(0.5 * std::acos(std::cos(20 * kDegree) * std::cos(30 * kDegree)));
  EXPECT_NEAR(arc_distance(0.15, x, on_equator(30 * kDegree), 0.15, at(60 * kDegree, 20 * kDegree),
                           at(60 * kDegree, 50 * kDegree)),
              end_to_end, 1e-16);
  // Arcs about one centre lie in planes through O, never parallel unless they are one plane.
  // Opposite quarter circles of one great circle: 90 degrees apart (chord R sqrt 2).
  EXPECT_NEAR(arc_distance(0.15, x, y, 0.15, -x, -y), 0.15 * std::sqrt(2.0), 1e-16);
  // An arc of radius 0 (the point O): the other arc's radius.
  EXPECT_NEAR(arc_distance(0.0, x, y, 0.2, z, -x), 0.2, 1e-16);
  // Symmetric in its arguments.
  EXPECT_EQ(
      arc_distance(0.1, x, y, 0.2, at(45 * kDegree, 10 * kDegree), at(45 * kDegree, 80 * kDegree)),
      arc_distance(0.2, at(45 * kDegree, 10 * kDegree), at(45 * kDegree, 80 * kDegree), 0.1, x, y));
}

TEST(Clearance, DegenerateArcsGiveFiniteExactDistances) {
  const Vector3d x = Vector3d::UnitX(), y = Vector3d::UnitY(), z = Vector3d::UnitZ();
  // Coincident ends: a point. Distance from the point z to the quarter circle x -> y: chord of 90.
  EXPECT_NEAR(arc_distance(0.15, z, z, 0.15, x, y), 0.15 * std::sqrt(2.0), 1e-16);
  const Arc point = arc_between(0.15, z, z);
  EXPECT_EQ(point.angle, 0.0);
  // A point on the other arc: zero. The direction (1, 1, 0) on the quarter circle.
  EXPECT_NEAR(arc_distance(0.15, Vector3d(1, 1, 0), Vector3d(1, 1, 0), 0.15, x, y), 0.0, 1e-16);
  // A point arc whose direction is the start's antipode: the whole arc is 180 deg away, except
  // the arc's own points. -x against the quarter circle x -> y: 90 deg to y, chord R sqrt 2.
  EXPECT_NEAR(arc_distance(0.15, -x, -x, 0.15, x, y), 0.15 * std::sqrt(2.0), 1e-16);
  // Antipodal ends: a half circle through start.unitOrthogonal(), finite and consistent.
  const Arc half = arc_between(0.15, x, -x);
  EXPECT_NEAR(half.angle, kPi, 1e-15);
  EXPECT_NEAR(half.in_plane.dot(x), 0.0, 1e-16);
  EXPECT_NEAR(half.in_plane.norm(), 1.0, 1e-15);
  const double to_half = arc_distance(0.15, x, -x, 0.15, y, z);
  EXPECT_TRUE(std::isfinite(to_half));
  EXPECT_NEAR(to_half, arc_distance(half, arc_between(0.15, y, z)), 1e-16);
  // Nearly antipodal (179.99999 deg) and nearly coincident (1e-9 rad) ends.
  const Vector3d far(std::cos(kPi - 1e-7), std::sin(kPi - 1e-7), 0.0);
  const Arc long_arc = arc_between(0.15, x, far);
  EXPECT_NEAR(long_arc.angle, kPi - 1e-7, 1e-15);
  EXPECT_NEAR(long_arc.in_plane.dot(y), 1.0, 1e-15);
  // The point at latitude 5 deg above y lies 5 deg off the long arc's plane, near its middle.
  const Vector3d above(0.0, std::cos(5 * kDegree), std::sin(5 * kDegree));
  EXPECT_NEAR(arc_distance(0.15, x, far, 0.15, above, above), 2 * 0.15 * std::sin(2.5 * kDegree),
              1e-16);
  // The 1e-9 rad arc's far end is the closest to the quarter circle y -> z (whose plane has the
  // normal x): chord^2 = cos^2 + (1 - sin)^2 = 2 - 2 sin(1e-9).
  const Vector3d near_x(std::cos(1e-9), std::sin(1e-9), 0.0);
  EXPECT_NEAR(arc_distance(0.15, x, near_x, 0.15, y, z),
              0.15 * std::sqrt(2.0 - 2.0 * std::sin(1e-9)), 1e-16);
  // Exactly parallel planes (one great circle, opposite normals) with the arcs overlapping.
  EXPECT_EQ(arc_distance(0.15, x, y, 0.15, y, x), 0.0);
  // Unnormalised directions are accepted; zero ones and bad radii or angles are refused.
  EXPECT_NEAR(arc_distance(0.15, 3 * x, 2 * y, 0.15, 5 * z, -7 * x), 0.15 * std::sqrt(2.0), 1e-16);
  EXPECT_THROW(arc_distance(0.15, Vector3d::Zero(), y, 0.15, z, x), InvalidInput);
  EXPECT_THROW(arc_distance(-0.1, x, y, 0.15, z, x), InvalidInput);
  Arc bad = arc_between(0.15, x, y);
  bad.angle = 4.0;
  EXPECT_THROW(arc_distance(bad, point), InvalidInput);
  bad.angle = 1.0;
  bad.in_plane = 2 * x;
  EXPECT_THROW(arc_distance(bad, point), InvalidInput);
}

/// A link's centreline as M21 places it (ArcPlacement): the beam's arc of the design angle from
/// R start, turned about normal = (start x end) / |start x end|. As an Arc: in_plane =
/// normal x start (a rotation by t about the normal takes start to cos t start + sin t
/// normal x start).
Arc model_arc(double radius, const Vector3d& start, const Vector3d& end, double angle) {
  const Vector3d normal = start.cross(end).normalized();
  Arc arc;
  arc.radius = radius;
  arc.start = start;
  arc.in_plane = normal.cross(start);
  arc.angle = angle;
  return arc;
}

/// n points of the model's arc, by rotation_about as curved_beam.cpp places the tip.
std::vector<Vector3d> link_samples(const Arc& arc, int n) {
  const Vector3d normal = arc.start.cross(arc.in_plane);
  std::vector<Vector3d> points;
  for (int k = 0; k < n; ++k) {
    points.push_back(arc.radius * (rotation_about(normal, arc.angle * k / (n - 1)) * arc.start));
  }
  return points;
}

struct BruteForceClearance {
  double distance = std::numeric_limits<double>::infinity();  ///< from n x n point samples
  double bound = 0.0;  ///< its resolution: distance minus the true minimum is at most this
  double refined = std::numeric_limits<double>::infinity();  ///< brute_force_distance().refined
};

/// The minimum over the links of different legs of (distance - enclosing radii): from n points
/// sampled on each link, and from the refined search of brute_force_distance on the model's arcs.
BruteForceClearance brute_force_clearance(const Design& design, const Matrix3d& Q,
                                          const std::vector<double>& theta, int n) {
  std::vector<Arc> arcs;  // leg 0 proximal, leg 0 distal, leg 1 ...
  std::vector<std::vector<Vector3d>> samples;
  for (int leg = 0; leg < design.legs; ++leg) {
    const Vector3d u = leg_axes(design, leg).u;
    const Vector3d w = intermediate_axis(design, leg, theta[leg]);
    const Vector3d v = Q * leg_axes(design, leg).v_platform;
    arcs.push_back(model_arc(design.proximal.radius, u, w, design.alpha1));
    arcs.push_back(model_arc(design.distal.radius, w, v, design.alpha2));
    samples.push_back(link_samples(arcs[2 * leg], n));
    samples.push_back(link_samples(arcs[2 * leg + 1], n));
    // The model's arcs end where the links end, R1 w and R2 v: they run the short way (rounding
    // of the rotation and of the loop closure, ~1e-16 rad, times R = 0.15 m).
    EXPECT_LT((samples[2 * leg].back() - design.proximal.radius * w).norm(), 1e-15);
    EXPECT_LT((samples[2 * leg + 1].back() - design.distal.radius * v).norm(), 1e-15);
  }
  const double r[2] = {enclosing_radius(design.proximal.section),
                       enclosing_radius(design.distal.section)};
  const double R[2] = {design.proximal.radius, design.distal.radius};
  const double h[2] = {design.alpha1 / (n - 1), design.alpha2 / (n - 1)};
  BruteForceClearance result;
  for (int a = 0; a < design.legs; ++a) {
    for (int b = a + 1; b < design.legs; ++b) {
      for (int la = 0; la < 2; ++la) {
        for (int lb = 0; lb < 2; ++lb) {
          // Stacked proximal links of coaxial motors are not compared (M29).
          if (la == 0 && lb == 0 && (leg_axes(design, a).u - leg_axes(design, b).u).norm() < 1e-9) {
            continue;
          }
          double d = std::numeric_limits<double>::infinity();
          for (const Vector3d& p : samples[2 * a + la]) {
            for (const Vector3d& q : samples[2 * b + lb]) {
              d = std::min(d, (p - q).squaredNorm());
            }
          }
          result.distance = std::min(result.distance, std::sqrt(d) - r[la] - r[lb]);
          result.bound = std::max(result.bound, 0.5 * (R[la] * h[la] + R[lb] * h[lb]));
          const double refined =
              brute_force_distance(arcs[2 * a + la], arcs[2 * b + lb], 201).refined;
          result.refined = std::min(result.refined, refined - r[la] - r[lb]);
        }
      }
    }
  }
  return result;
}

/// Reachable poses in mode +++: home first, then random ones within 30 deg.
std::vector<std::pair<Matrix3d, std::vector<double>>> reachable_poses(const Design& design,
                                                                      int count, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> angle(-30 * kDegree, 30 * kDegree);
  std::vector<std::pair<Matrix3d, std::vector<double>>> poses;
  Matrix3d Q = Matrix3d::Identity();
  while (static_cast<int>(poses.size()) < count) {
    const InverseKinematics ik = inverse_kinematics(design, Q, default_mode(design));
    if (ik.all_reachable()) {
      poses.emplace_back(Q, ik.theta);
    }
    Q = test::random_orientation(angle, rng);
  }
  return poses;
}

Design default_design() {
  return io::load_design(std::string(MSA_SOURCE_DIR) + "/examples/wrist-rehab.yaml");
}

/// One pair's clearance from the public pieces: arc_between() of the link's end directions
/// (u_i -> w_i, w_i -> v_i), arc_distance(), enclosing_radius().
double pair_clearance(const Design& design, const Matrix3d& Q, const std::vector<double>& theta,
                      int leg_a, bool proximal_a, int leg_b, bool proximal_b) {
  auto arc_of = [&](int leg, bool proximal) {
    const Vector3d u = leg_axes(design, leg).u;
    const Vector3d w = intermediate_axis(design, leg, theta[leg]);
    const Vector3d v = Q * leg_axes(design, leg).v_platform;
    return proximal ? arc_between(design.proximal.radius, u, w)
                    : arc_between(design.distal.radius, w, v);
  };
  auto radius_of = [&](bool proximal) {
    return enclosing_radius(proximal ? design.proximal.section : design.distal.section);
  };
  return arc_distance(arc_of(leg_a, proximal_a), arc_of(leg_b, proximal_b)) -
         radius_of(proximal_a) - radius_of(proximal_b);
}

TEST(Clearance, EnclosingRadii) {
  EXPECT_NEAR(enclosing_radius(rectangle_section(0.010, 0.010)), 0.005 * std::sqrt(2.0), 1e-18);
  EXPECT_NEAR(enclosing_radius(rectangle_section(0.008, 0.020)),
              0.5 * std::sqrt(0.008 * 0.008 + 0.020 * 0.020), 1e-18);
  EXPECT_EQ(enclosing_radius(circle_section(0.012)), 0.006);
  EXPECT_EQ(enclosing_radius(tube_section(0.016, 0.002)), 0.008);
  // A custom section with a rectangle's constants encloses like that rectangle.
  const Section rectangle = rectangle_section(0.008, 0.020);
  const Section custom = custom_section(rectangle.area, rectangle.inertia_radial,
                                        rectangle.inertia_normal, rectangle.torsion_constant);
  EXPECT_NEAR(enclosing_radius(custom), enclosing_radius(rectangle), 1e-17);
  // The default design: 10 mm square links, r = 5 sqrt 2 mm.
  const Design design = default_design();
  EXPECT_NEAR(enclosing_radius(design.proximal.section), 0.005 * std::sqrt(2.0), 1e-18);
}

TEST(Clearance, LinkClearanceMatchesBruteForceOnTheExamples) {
  int poses_checked = 0;
  double worst_gap = 0.0, worst_refined = 0.0;
  for (const Design& design : test::example_designs()) {
    const ClearancePlan plan = make_clearance_plan(design);
    for (const auto& pose : reachable_poses(design, 12, 11)) {
      const Matrix3d& Q = pose.first;
      const std::vector<double>& theta = pose.second;
      const Clearance clearance = link_clearance(design, Q, theta);
      // n = 1001 samples per link: spacing alpha / 1000 (<= 2.4e-4 m of arc at R = 0.15 m), so
      // the sampled minimum is above the true one by at most (R_a h_a + R_b h_b) / 2 (half a
      // spacing on each link; Lipschitz constant R per radian), about 2.4e-4 m here. Every
      // brute-force value is a distance of two points of the links: never below the exact one
      // but for rounding (1e-12 is far above it).
      // Sanitized builds (MSA_SANITIZED, ten times slower) sample 301 points: the bound below
      // grows with the spacing, the check is the same.
      const BruteForceClearance brute =
          brute_force_clearance(design, Q, theta, std::getenv("MSA_SANITIZED") ? 301 : 1001);
      EXPECT_LE(clearance.distance, brute.distance + 1e-12) << design.name;
      EXPECT_LE(brute.distance - clearance.distance, brute.bound) << design.name;
      worst_gap = std::max(worst_gap, (brute.distance - clearance.distance) / brute.bound);
      // The refined search reaches the minimum to rounding (see the random pairs above).
      EXPECT_LE(clearance.distance, brute.refined + 1e-12) << design.name;
      EXPECT_LE(brute.refined - clearance.distance, 1e-14) << design.name;
      worst_refined = std::max(worst_refined, std::abs(brute.refined - clearance.distance));
      // The reported pair is of different legs, and the plan gives the same numbers bit for bit.
      EXPECT_LT(clearance.leg_a, clearance.leg_b);
      EXPECT_GE(clearance.leg_a, 0);
      std::array<double, kMaxBatchLegs> angles{};
      std::copy(theta.begin(), theta.end(), angles.begin());
      const Clearance planned = link_clearance(plan, Q, angles);
      EXPECT_EQ(planned.distance, clearance.distance);
      EXPECT_EQ(planned.leg_a, clearance.leg_a);
      EXPECT_EQ(planned.leg_b, clearance.leg_b);
      EXPECT_EQ(planned.proximal_a, clearance.proximal_a);
      EXPECT_EQ(planned.proximal_b, clearance.proximal_b);
      // The reported pair's own clearance, from arc_distance on its end directions.
      EXPECT_NEAR(clearance.distance,
                  pair_clearance(design, Q, theta, clearance.leg_a, clearance.proximal_a,
                                 clearance.leg_b, clearance.proximal_b),
                  1e-15);
      ++poses_checked;
    }
  }
  EXPECT_EQ(poses_checked, 48);
  std::printf(
      "link_clearance vs brute force, %d poses: sampled - exact <= %.3g of the bound, "
      "|refined - exact| <= %.3g m\n",
      poses_checked, worst_gap, worst_refined);
}

TEST(Clearance, DefaultDesignAtHome) {
  const Design design = default_design();
  const InverseKinematics ik =
      inverse_kinematics(design, Matrix3d::Identity(), default_mode(design));
  ASSERT_TRUE(ik.all_reachable());
  const Clearance clearance = link_clearance(design, Matrix3d::Identity(), ik.theta);
  // Coaxial motors (beta1 = 0): every proximal link starts at R1 u_i = -R1 z_B. Those stacked
  // pairs are not compared (M29), so the closest pair has a distal link, and the clearance is
  // the brute-force minimum over the other pairs: positive, a few centimetres.
  for (int a = 0; a < 3; ++a) {
    for (int b = a + 1; b < 3; ++b) {
      EXPECT_TRUE(coaxial_motors(leg_axes(design, a), leg_axes(design, b)));
    }
  }
  EXPECT_FALSE(clearance.proximal_a && clearance.proximal_b);
  EXPECT_GT(clearance.distance, 0.0);
  EXPECT_LT(clearance.distance, 0.15);
  const BruteForceClearance brute =
      brute_force_clearance(design, Matrix3d::Identity(), ik.theta, 1001);
  EXPECT_LE(brute.distance - clearance.distance, brute.bound);
  // Without the proximal links' common base point (beta1 = 20 deg), a positive clearance of a
  // few centimetres: the links of 150 mm arcs are 120 deg apart in azimuth.
  Design tilted = design;
  tilted.beta1 = 20 * kDegree;
  const InverseKinematics tilted_ik =
      inverse_kinematics(tilted, Matrix3d::Identity(), default_mode(tilted));
  ASSERT_TRUE(tilted_ik.all_reachable());
  const Clearance tilted_clearance = link_clearance(tilted, Matrix3d::Identity(), tilted_ik.theta);
  EXPECT_GT(tilted_clearance.distance, 0.0);
  EXPECT_LT(tilted_clearance.distance, 0.15);
}

/// Rotating a symmetric design's pose by Rz(120 deg) (Q -> Rz Q Rz^T) moves leg i onto leg i + 1:
/// the same clearance, the pair relabelled.
TEST(Clearance, SymmetricUnderTheLegRotation) {
  const Matrix3d Rz = rotation_z(2 * kPi / 3);
  for (const Design& design : {default_design(), test::example_designs()[1]}) {
    int checked = 0;
    for (const auto& pose : reachable_poses(design, 40, 3)) {
      const Matrix3d& Q = pose.first;
      const std::vector<double>& theta = pose.second;
      const Matrix3d turned = Rz * Q * Rz.transpose();
      const InverseKinematics ik = inverse_kinematics(design, turned, default_mode(design));
      ASSERT_TRUE(ik.all_reachable());
      // theta_{i+1} at the turned pose is theta_i (to rounding).
      for (int leg = 0; leg < 3; ++leg) {
        EXPECT_NEAR(wrap_angle(ik.theta[(leg + 1) % 3] - theta[leg]), 0.0, 1e-12);
      }
      const Clearance before = link_clearance(design, Q, theta);
      const Clearance after = link_clearance(design, turned, ik.theta);
      // Rounding of unit vectors (1e-16) times lengths of 0.15 m, through a few operations.
      EXPECT_NEAR(after.distance, before.distance, 1e-13) << design.name;
      // Every pair: leg i's link at Q is leg i + 1's at the turned pose.
      for (int a = 0; a < 3; ++a) {
        for (int b = a + 1; b < 3; ++b) {
          for (bool pa : {true, false}) {
            for (bool pb : {true, false}) {
              EXPECT_NEAR(
                  pair_clearance(design, turned, ik.theta, (a + 1) % 3, pa, (b + 1) % 3, pb),
                  pair_clearance(design, Q, theta, a, pa, b, pb), 1e-13);
            }
          }
        }
      }
      // The pair reported after the turn, taken back to Q, is a closest pair there. (Its labels
      // need not be the relabelled ones: pairs tie, e.g. the wrist's proximal links at their
      // common base point, or, with R1 = R2, a leg's two links at their common point R w_i.)
      EXPECT_NEAR(pair_clearance(design, Q, theta, (after.leg_a + 2) % 3, after.proximal_a,
                                 (after.leg_b + 2) % 3, after.proximal_b),
                  before.distance, 1e-13);
      ++checked;
    }
    EXPECT_EQ(checked, 40);
  }
}

/// Sections of zero size: the clearance is the centreline distance (the minimum of arc_distance
/// over the pairs); equal sections of radius r shift it by exactly -2 r.
TEST(Clearance, ZeroSectionsGiveTheCentrelineDistance) {
  for (const Design& design : {default_design(), test::example_designs()[1]}) {
    Design bare = design;
    Section point;
    point.shape = SectionShape::rectangle;  // dimensions {0, 0}
    bare.proximal.section = point;
    bare.distal.section = point;
    Design custom = design;  // custom sections of zero area: zero too
    custom.proximal.section = Section{};
    custom.distal.section = Section{};
    const double r = enclosing_radius(design.proximal.section);
    ASSERT_EQ(r, enclosing_radius(design.distal.section));
    for (const auto& pose : reachable_poses(design, 20, 5)) {
      const Matrix3d& Q = pose.first;
      const std::vector<double>& theta = pose.second;
      double centreline = std::numeric_limits<double>::infinity();
      for (int a = 0; a < 3; ++a) {
        for (int b = a + 1; b < 3; ++b) {
          for (bool pa : {true, false}) {
            for (bool pb : {true, false}) {
              if (pa && pb && coaxial_motors(leg_axes(design, a), leg_axes(design, b))) {
                continue;  // stacked, not compared (M29)
              }
              centreline = std::min(centreline, pair_clearance(bare, Q, theta, a, pa, b, pb));
            }
          }
        }
      }
      const Clearance zero = link_clearance(bare, Q, theta);
      EXPECT_NEAR(zero.distance, centreline, 1e-15);
      EXPECT_GE(zero.distance, 0.0);
      EXPECT_EQ(link_clearance(custom, Q, theta).distance, zero.distance);
      // Equal sections: the same pair is closest, 2 r nearer.
      EXPECT_NEAR(link_clearance(design, Q, theta).distance, zero.distance - 2 * r, 1e-15);
    }
  }
}

TEST(Clearance, RefusesBadInput) {
  const Design design = default_design();
  EXPECT_THROW(link_clearance(design, Matrix3d::Identity(), {0.0, 0.0}), InvalidInput);
  EXPECT_THROW(link_clearance(design, Matrix3d::Identity(),
                              {0.0, std::numeric_limits<double>::quiet_NaN(), 0.0}),
               InvalidInput);
  const ClearancePlan plan = make_clearance_plan(design);
  std::array<double, kMaxBatchLegs> theta{};
  theta[1] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_TRUE(std::isnan(link_clearance(plan, Matrix3d::Identity(), theta).distance));
  theta[1] = 0.0;
  Matrix3d broken = Matrix3d::Identity();
  broken(0, 0) = std::numeric_limits<double>::quiet_NaN();
  const Clearance unknown = link_clearance(plan, broken, theta);
  EXPECT_TRUE(std::isnan(unknown.distance));
  EXPECT_EQ(unknown.leg_a, -1);
  Design many = design;
  many.legs = kMaxBatchLegs + 1;
  EXPECT_THROW(make_clearance_plan(many), InvalidInput);
  // One leg: no pair.
  Design one = design;
  one.legs = 1;
  const Clearance none = link_clearance(one, Matrix3d::Identity(), {-90 * kDegree});
  EXPECT_EQ(none.distance, std::numeric_limits<double>::infinity());
  EXPECT_EQ(none.leg_a, -1);
}

}  // namespace
}  // namespace msa::spm
