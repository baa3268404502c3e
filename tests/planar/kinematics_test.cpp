// Kinematics of the planar 3-RRR (docs/planar-3rrr.md, sections 2-5): inverse and forward
// kinematics in every working and assembly mode, the Jacobian against finite differences of the
// inverse kinematics, and the singularity measures.
#include "msa/planar/kinematics.hpp"
#include "msa/constants.hpp"

#include <gtest/gtest.h>

#include <Eigen/LU>
#include <cmath>
#include <random>

#include "msa/errors.hpp"
#include "msa/planar/stiffness.hpp"
#include "support/planar_designs.hpp"

namespace msa::planar {
namespace {
using test::actuation_schemes;
using test::with_actuation;

std::string scheme_name(const Design& design) {
  std::string name;
  for (const Actuation a : design.actuation) {
    name += to_string(a) + " ";
  }
  return name;
}

// Random poses in a fixed order of draws (x, then y, then phi), around the workspace centre.
std::vector<Pose> random_poses(int count, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> position(-0.12, 0.12);
  std::uniform_real_distribution<double> angle(-0.6, 0.6);
  std::vector<Pose> poses;
  for (int k = 0; k < count; ++k) {
    const double x = position(rng);
    const double y = position(rng);
    const double phi = angle(rng);
    poses.emplace_back(x, y, phi);
  }
  return poses;
}

// Whether (design, pose, mode) is reachable and at least `margin` from both singularities.
bool well_conditioned(const Design& design, const Pose& pose, const WorkingMode& mode,
                      double margin) {
  const InverseKinematics ik = inverse_kinematics(design, pose, mode);
  if (!ik.all_reachable()) {
    return false;
  }
  const robot::SingularityMeasures m = singularity_measures(design, pose, ik);
  return m.serial > margin && m.parallel > margin;
}

TEST(PlanarKinematics, WorkingModeTextRoundTrips) {
  const auto modes = all_working_modes();
  EXPECT_EQ(to_string(modes[0]), "+++");
  EXPECT_EQ(to_string(modes[5]), "-+-");
  EXPECT_EQ(to_string(modes[7]), "---");
  for (const WorkingMode& mode : modes) {
    EXPECT_EQ(parse_working_mode(to_string(mode)), mode);
  }
  for (const char* bad : {"", "++", "++++", "+0+", "+ -", "abc"}) {
    EXPECT_THROW(parse_working_mode(bad), InvalidInput) << bad;
  }
}

TEST(PlanarKinematics, InverseKinematicsClosesEveryLegInEveryWorkingMode) {
  const Design design = default_design();
  int checked = 0;
  for (const Pose& pose : random_poses(40, 11)) {
    for (const WorkingMode& mode : all_working_modes()) {
      const InverseKinematics ik = inverse_kinematics(design, pose, mode);
      for (int i = 0; i < kLegs; ++i) {
        const LegConfiguration& leg = ik.legs[i];
        if (!leg.reachable) {
          continue;
        }
        ++checked;
        EXPECT_NEAR((leg.B - leg.A).norm(), design.proximal.length, 1e-12);
        EXPECT_NEAR((leg.C - leg.B).norm(), design.distal.length, 1e-12);
        EXPECT_EQ(elbow_sign(leg), mode[i]);
        // The joint angles add up to the platform's orientation: theta + q + q_C = phi.
        EXPECT_NEAR(wrap_angle(leg.theta + leg.middle_angle + leg.platform_angle - pose.z()), 0.0,
                    1e-12);
        EXPECT_NEAR((leg.C - platform_point(design, i, pose)).norm(), 0.0, 1e-15);
      }
    }
  }
  EXPECT_GT(checked, 500);
}

TEST(PlanarKinematics, OutOfReachIsReported) {
  const Design design = default_design();
  // Leg 1 (A at (0, 0.5), c at (0, 0.1)) is stretched at P = (0, -0.4): |C - A| = l1 + l2.
  const InverseKinematics ik = inverse_kinematics(design, Pose(0.0, -0.41, 0.0), {1, 1, 1});
  EXPECT_FALSE(ik.legs[0].reachable);
  EXPECT_TRUE(ik.legs[1].reachable);
  EXPECT_FALSE(ik.all_reachable());
  EXPECT_THROW(robot_stiffness(design, Pose(0.0, -0.41, 0.0), {1, 1, 1}, engine::Solver::fast),
               Unreachable);
}

// For every actuation scheme, random poses in every working mode: the forward kinematics of the
// actuated angles returns the pose among its solutions, and each solution closes all three loops
// (its inverse kinematics in its working mode gives back the actuated angles).
TEST(PlanarKinematics, ForwardKinematicsRoundTripsInEveryWorkingAndAssemblyMode) {
  for (const Design& design : actuation_schemes()) {
    int round_trips = 0;
    int solutions_checked = 0;
    for (const Pose& pose : random_poses(25, 7)) {
      for (const WorkingMode& mode : all_working_modes()) {
        if (!well_conditioned(design, pose, mode, 1e-3)) {
          continue;
        }
        const Vector3d q = actuated_angles(design, inverse_kinematics(design, pose, mode));
        const std::vector<AssemblyMode> solutions = forward_kinematics(design, q);
        EXPECT_LE(solutions.size(), 6u);  // the sextic
        bool found = false;
        for (const AssemblyMode& s : solutions) {
          ++solutions_checked;
          ASSERT_TRUE(s.ik.all_reachable());
          const Vector3d q_back = actuated_angles(design, s.ik);
          for (int i = 0; i < kLegs; ++i) {
            EXPECT_NEAR(wrap_angle(q_back(i) - q(i)), 0.0, 1e-9) << scheme_name(design);
            // The loop closures themselves, in metres.
            const LegConfiguration& leg = s.ik.legs[i];
            EXPECT_NEAR((leg.C - leg.B).norm(), design.distal.length, 1e-10);
            EXPECT_NEAR((leg.B - leg.A).norm(), design.proximal.length, 1e-10);
            if (design.actuation[i] == Actuation::base) {
              EXPECT_NEAR(wrap_angle(leg.theta - q(i)), 0.0, 1e-9);
            }
          }
          if ((s.pose.head<2>() - pose.head<2>()).norm() < 1e-8 &&
              std::abs(wrap_angle(s.pose.z() - pose.z())) < 1e-8) {
            found = true;
            EXPECT_EQ(s.mode, mode) << scheme_name(design) << to_string(mode);
          }
        }
        EXPECT_TRUE(found) << scheme_name(design) << " mode " << to_string(mode) << " pose "
                           << pose.transpose();
        ++round_trips;
      }
    }
    EXPECT_GT(round_trips, 100) << scheme_name(design);
    EXPECT_GT(solutions_checked, round_trips) << scheme_name(design);
  }
}

// Completeness: Newton's method on the three loop closures from many random starts (an
// independent solver written here) finds no pose that forward_kinematics misses.
TEST(PlanarKinematics, ForwardKinematicsFindsEverySolutionThatNewtonFinds) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> start_position(-0.6, 0.6);
  std::uniform_real_distribution<double> start_angle(-kPi, kPi);
  int most_solutions = 0;
  for (const Design& design : actuation_schemes()) {
    for (const Pose& pose : random_poses(6, 3)) {
      const WorkingMode mode{1, -1, 1};
      if (!well_conditioned(design, pose, mode, 1e-3)) {
        continue;
      }
      const Vector3d q = actuated_angles(design, inverse_kinematics(design, pose, mode));
      const std::vector<AssemblyMode> solutions = forward_kinematics(design, q);
      most_solutions = std::max(most_solutions, static_cast<int>(solutions.size()));
      // The distance constraints |C_i - G_i| = L_i of each leg (as forward_kinematics states
      // them, docs/planar-3rrr.md section 3).
      std::array<Vector3d, kLegs> G;
      std::array<double, kLegs> L{};
      for (int i = 0; i < kLegs; ++i) {
        const Vector3d A = base_point(design, i);
        const double l1 = design.proximal.length;
        const double l2 = design.distal.length;
        if (design.actuation[i] == Actuation::base) {
          G[i] = A + l1 * planar_direction(q(i));
          L[i] = l2;
        } else {
          G[i] = A;
          L[i] = std::sqrt(l1 * l1 + l2 * l2 + 2 * l1 * l2 * std::cos(q(i)));
        }
      }
      for (int start = 0; start < 300; ++start) {
        const double x0 = start_position(rng);
        const double y0 = start_position(rng);
        const double phi0 = start_angle(rng);
        Pose p(x0, y0, phi0);
        for (int it = 0; it < 60; ++it) {
          Vector3d r;
          Matrix3d J;
          for (int i = 0; i < kLegs; ++i) {
            const Vector3d d = platform_point(design, i, p) - G[i];
            const Vector3d arm = platform_point(design, i, p) - Vector3d(p.x(), p.y(), 0.0);
            r(i) = d.squaredNorm() - L[i] * L[i];
            J.row(i) << 2 * d.x(), 2 * d.y(), 2 * (d.x() * -arm.y() + d.y() * arm.x());
          }
          p -= J.fullPivLu().solve(r);
        }
        bool closes = true;
        for (int i = 0; i < kLegs; ++i) {
          closes = closes && std::abs((platform_point(design, i, p) - G[i]).norm() - L[i]) < 1e-12;
        }
        if (!closes) {
          continue;
        }
        bool listed = false;
        for (const AssemblyMode& s : solutions) {
          listed = listed || ((s.pose.head<2>() - p.head<2>()).norm() < 1e-7 &&
                              std::abs(wrap_angle(s.pose.z() - p.z())) < 1e-7);
        }
        EXPECT_TRUE(listed) << scheme_name(design) << " Newton found " << p.transpose();
      }
    }
  }
  EXPECT_GE(most_solutions, 2);
  RecordProperty("most_assembly_modes", most_solutions);
}

// Actuated angles at which the default design (base actuation) has the full six assembly modes
// of the sextic, found by a random search of the angles: each closes all loops, they come in
// several working modes and with both signs of det A.
TEST(PlanarKinematics, SixAssemblyModes) {
  const Design design = default_design();
  const Vector3d q(-1.7037, 1.16756, 2.22578);
  const std::vector<AssemblyMode> solutions = forward_kinematics(design, q);
  ASSERT_EQ(solutions.size(), 6u);
  int positive = 0;
  for (const AssemblyMode& s : solutions) {
    positive += s.parallel_sign > 0 ? 1 : 0;
    for (int i = 0; i < kLegs; ++i) {
      const LegConfiguration& leg = s.ik.legs[i];
      EXPECT_NEAR(wrap_angle(leg.theta - q(i)), 0.0, 1e-9);
      EXPECT_NEAR((leg.C - (leg.A + design.proximal.length * planar_direction(q(i)))).norm(),
                  design.distal.length, 1e-10);
    }
  }
  EXPECT_EQ(positive, 3);
  for (std::size_t k = 1; k < solutions.size(); ++k) {
    EXPECT_LT(solutions[k - 1].pose.z(), solutions[k].pose.z());  // sorted by phi
  }
}

TEST(PlanarKinematics, JacobianMatchesFiniteDifferencesOfInverseKinematics) {
  for (const Design& design : actuation_schemes()) {
    int checked = 0;
    for (const Pose& pose : random_poses(20, 21)) {
      for (const WorkingMode& mode : all_working_modes()) {
        if (!well_conditioned(design, pose, mode, 0.05)) {
          continue;
        }
        const InverseKinematics ik = inverse_kinematics(design, pose, mode);
        const Matrix3d J = velocity_jacobian(design, pose, ik);
        // A x_dot = B theta_dot holds by construction of J = B^-1 A.
        const JacobianMatrices m = jacobian_matrices(design, pose, ik);
        EXPECT_LT((m.B * J - m.A).norm(), 1e-12 * m.A.norm());
        Matrix3d numeric;
        const double h = 1e-6;  // central differences: error O(h^2) ~ 1e-12 relative
        for (int k = 0; k < 3; ++k) {
          Pose plus = pose;
          Pose minus = pose;
          plus(k) += h;
          minus(k) -= h;
          const Vector3d q_plus = actuated_angles(design, inverse_kinematics(design, plus, mode));
          const Vector3d q_minus = actuated_angles(design, inverse_kinematics(design, minus, mode));
          for (int i = 0; i < kLegs; ++i) {
            numeric(i, k) = wrap_angle(q_plus(i) - q_minus(i)) / (2 * h);
          }
        }
        EXPECT_LT((numeric - J).norm(), 1e-7 * J.norm())
            << scheme_name(design) << to_string(mode) << "\n"
            << J << "\n"
            << numeric;
        ++checked;
      }
    }
    EXPECT_GT(checked, 20) << scheme_name(design);
  }
}

TEST(PlanarKinematics, MeasuresAtHomeAndInvariance) {
  // At home with base actuation the distal lines make 60 deg with the legs' radial lines: the
  // moment arms are all r_p sin 60 deg and the lines 120 deg apart, so parallel = sin 60 deg; the
  // elbows are at 120 deg (equilateral triangles A B C), serial = sin 120 deg.
  Design design = default_design();
  const InverseKinematics ik = inverse_kinematics(design, Pose::Zero(), {1, 1, 1});
  const robot::SingularityMeasures m = singularity_measures(design, Pose::Zero(), ik);
  EXPECT_NEAR(m.serial, std::sqrt(3.0) / 2.0, 1e-12);
  EXPECT_NEAR(m.parallel, std::sqrt(3.0) / 2.0, 1e-12);
  // With middle actuation the lines A_i C_i all pass through the centre at home: parallel
  // singular.
  design.actuation.fill(Actuation::middle);
  EXPECT_LT(singularity_measures(design, Pose::Zero(), ik).parallel, 1e-12);
  EXPECT_THROW(robot_stiffness(design, Pose::Zero(), {1, 1, 1}, engine::Solver::fast, 1e-6),
               SingularConfiguration);
}

TEST(PlanarKinematics, StretchedLegIsSerialSingular) {
  const Design design = default_design();
  const Pose pose(0.0, -0.4, 0.0);  // leg 1 stretched: |C - A| = l1 + l2 (see OutOfReach)
  const InverseKinematics ik = inverse_kinematics(design, pose, {1, 1, 1});
  ASSERT_TRUE(ik.all_reachable());
  EXPECT_LT(singularity_measures(design, pose, ik).serial, 1e-6);
  EXPECT_THROW(robot_stiffness(design, pose, {1, 1, 1}, engine::Solver::fast, 1e-6),
               SingularConfiguration);
  // Approaching it, the measure goes to zero like sqrt of the distance.
  double previous = 1.0;
  for (const double y : {-0.3, -0.39, -0.399, -0.3999}) {
    const double serial = singularity_measures(design, Pose(0, y, 0),
                                               inverse_kinematics(design, Pose(0, y, 0), {1, 1, 1}))
                              .serial;
    EXPECT_LT(serial, previous);
    previous = serial;
  }
  EXPECT_LT(previous, 0.05);
}

// A parallel singularity found by bisection of det A along phi: the measure vanishes there and
// K_C loses rank (the three distal lines are concurrent: a rotation about their common point is
// resisted by no leg, links flexible or not).
TEST(PlanarKinematics, ParallelSingularityFoundByBisection) {
  const Design design = default_design();
  const WorkingMode mode{1, 1, 1};
  const auto det_a = [&](double phi) {
    const Pose pose(0.02, 0.01, phi);
    const InverseKinematics ik = inverse_kinematics(design, pose, mode);
    return ik.all_reachable() ? jacobian_matrices(design, pose, ik).A.determinant() : NAN;
  };
  // Scan for a sign change of det A.
  double low = NAN, high = NAN;
  for (double phi = 0.0; phi < 1.5 && std::isnan(low); phi += 0.01) {
    if (det_a(phi) * det_a(phi + 0.01) < 0.0) {
      low = phi;
      high = phi + 0.01;
    }
  }
  ASSERT_FALSE(std::isnan(low)) << "no parallel singularity on the scanned path";
  for (int it = 0; it < 60; ++it) {
    const double middle = 0.5 * (low + high);
    (det_a(low) * det_a(middle) <= 0.0 ? high : low) = middle;
  }
  const Pose singular(0.02, 0.01, 0.5 * (low + high));
  const InverseKinematics ik = inverse_kinematics(design, singular, mode);
  const robot::SingularityMeasures m = singularity_measures(design, singular, ik);
  EXPECT_LT(m.parallel, 1e-12);
  EXPECT_GT(m.serial, 1e-3);
  EXPECT_THROW(robot_stiffness(design, singular, mode, engine::Solver::fast, 1e-6),
               SingularConfiguration);
  EXPECT_THROW(robot_stiffness(design, singular, mode, engine::Solver::dense, 1e-6),
               SingularConfiguration);
  // Even without a threshold, the engine's rank test refuses the singular K_C.
  EXPECT_THROW(robot_stiffness(design, singular, mode, engine::Solver::fast, 0.0),
               SingularConfiguration);
}

}  // namespace
}  // namespace msa::planar
