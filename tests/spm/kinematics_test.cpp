// Kinematics of the spherical manipulator: IK/FK consistency over all modes, the Jacobian against
// finite differences, the convention's check value, the Agile Eye's assembly-mode structure.
#include "msa/spm/kinematics.hpp"
#include "msa/constants.hpp"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <random>

#include "msa/io/design_yaml.hpp"
#include "msa/spatial.hpp"
#include "msa/spm/stiffness.hpp"
#include "support/examples.hpp"
#include "support/matchers.hpp"
#include "support/random.hpp"

namespace msa::spm {
namespace {
Design angles_only(double alpha1, double alpha2, double beta1, double beta2) {
  Design d;
  d.name = "kinematics";
  d.alpha1 = alpha1 * kDegree;
  d.alpha2 = alpha2 * kDegree;
  d.beta1 = beta1 * kDegree;
  d.beta2 = beta2 * kDegree;
  return d;
}

std::vector<Design> designs() {
  return {angles_only(90, 90, 54.7356103, 54.7356103), angles_only(50, 75, 40, 30),
          angles_only(50, 90, 0, 90), angles_only(70, 60, 20, 45)};
}

std::vector<WorkingMode> all_modes() {
  std::vector<WorkingMode> modes;
  for (int bits = 0; bits < 8; ++bits) {
    modes.push_back({bits & 1 ? -1 : 1, bits & 2 ? -1 : 1, bits & 4 ? -1 : 1});
  }
  return modes;
}

TEST(SpmKinematics, ConventionCheckValue) {
  const Design design = angles_only(90, 90, 54.7356103, 54.7356103);
  const InverseKinematics ik = inverse_kinematics(design, Matrix3d::Identity(), {+1, +1, +1});
  ASSERT_TRUE(ik.all_reachable());
  for (double theta : ik.theta) {
    EXPECT_NEAR(theta / kDegree, -90.0, 1e-6);
  }
}

TEST(SpmKinematics, InverseAndForwardAreConsistentInEveryMode) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> angle(-40 * kDegree, 40 * kDegree);
  int checked = 0, round_trips = 0;
  for (const Design& design : designs()) {
    for (int trial = 0; trial < 40; ++trial) {
      const Matrix3d Q = test::random_orientation(angle, rng);
      for (const WorkingMode& mode : all_modes()) {
        const InverseKinematics ik = inverse_kinematics(design, Q, mode);
        if (!ik.all_reachable()) {
          continue;
        }
        ++checked;
        // The leg equations hold and the mode is the one asked for.
        EXPECT_EQ(working_mode(design, Q, ik.theta), mode);
        const std::vector<AssemblyMode> solutions = forward_kinematics(design, ik.theta);
        ASSERT_LE(solutions.size(), 8u);
        bool found = false;
        for (const AssemblyMode& s : solutions) {
          found = found || (s.Q - Q).cwiseAbs().maxCoeff() < 1e-9;
          // IK(FK(theta)) = theta in each solution's own working mode.
          // The sensitivity of theta to Q is |J| ~ 1 / det[u, w, v]: a solution near a serial
          // singularity (det 1e-8 occurs among the eight) is exact to rounding in Q, not in theta.
          // At a serial singularity theta is not a function of Q: the Agile Eye has, for every
          // theta, the four assembly modes with v_i = +-u_i (w_i is perpendicular to both), where
          // any theta closes the loops; IK cannot return theta there, so they are skipped.
          const double serial = singularity_measures(design, s.Q, ik.theta).serial;
          if (serial < 1e-9) {
            continue;
          }
          const InverseKinematics back = inverse_kinematics(design, s.Q, s.mode);
          ASSERT_TRUE(back.all_reachable());
          ++round_trips;
          for (int i = 0; i < 3; ++i) {
            EXPECT_NEAR(wrap_angle(back.theta[i] - ik.theta[i]), 0.0,
                        1e-12 / std::min(serial, 1e-3))
                << "serial measure " << serial;
          }
          EXPECT_NEAR(s.Q.determinant(), 1.0, 1e-12);
        }
        EXPECT_TRUE(found) << "FK(IK(Q)) misses Q";
      }
    }
  }
  EXPECT_GT(checked, 500);
  EXPECT_GT(round_trips, checked);  // the singular skips must not swallow the round trips
}

TEST(SpmKinematics, AgileEyeHasEightAssemblyModesClosedUnderHalfTurns) {
  // With alpha2 = 90 deg and mutually orthogonal platform axes, w_i . v_i = 0 and v_i . v_j = 0
  // survive flipping the signs of any two v's: the half turn about the third v_k, Q -> R_k(pi) Q.
  // So the assembly modes come in fours; the Agile Eye has eight real ones for every input
  // (Bonev, Chablat and Wenger, "Working and assembly modes of the Agile Eye", ICRA 2006).
  // The exact angle atan(sqrt 2) here: the design file's 54.7356103 deg leaves v_i . v_j ~ 1e-9.
  const double beta = std::atan(std::sqrt(2.0)) / kDegree;
  const Design design = angles_only(90, 90, beta, beta);
  std::mt19937 rng(8);
  std::uniform_real_distribution<double> angle(-180 * kDegree, 180 * kDegree);
  for (int trial = 0; trial < 100; ++trial) {
    const std::vector<double> theta{angle(rng), angle(rng), angle(rng)};
    const std::vector<AssemblyMode> solutions = forward_kinematics(design, theta);
    ASSERT_EQ(solutions.size(), 8u) << trial;
    // Four of them, whatever theta, are the self-motion configurations v_i = +-u_i (w_i is
    // perpendicular to both, so every leg closes for any theta_i): serial-singular.
    int self_motion = 0;
    for (const AssemblyMode& s : solutions) {
      bool aligned = true;
      for (int i = 0; i < 3; ++i) {
        aligned =
            aligned &&
            std::abs(std::abs((s.Q * leg_axes(design, i).v_platform).dot(leg_axes(design, i).u)) -
                     1.0) < 1e-9;
      }
      self_motion += aligned ? 1 : 0;
    }
    EXPECT_EQ(self_motion, 4) << trial;
    for (const AssemblyMode& s : solutions) {
      for (int k = 0; k < 3; ++k) {
        const Vector3d v = s.Q * leg_axes(design, k).v_platform;
        const Matrix3d turned = rotation_about(v, 3.14159265358979323846) * s.Q;
        bool found = false;
        for (const AssemblyMode& other : solutions) {
          found = found || (other.Q - turned).cwiseAbs().maxCoeff() < 1e-8;
        }
        EXPECT_TRUE(found);
      }
    }
  }
}

TEST(SpmKinematics, JacobianMatchesFiniteDifferencesOfInverseKinematics) {
  // Central differences with step 1e-6 rad: truncation ~1e-12, rounding ~1e-10; tolerance 1e-7.
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> angle(-30 * kDegree, 30 * kDegree);
  int checked = 0;
  for (int trial = 0; trial < 40; ++trial) {
    const Design design = designs()[trial % designs().size()];
    const Matrix3d Q = test::random_orientation(angle, rng);
    const WorkingMode mode = default_mode(design);
    const InverseKinematics ik = inverse_kinematics(design, Q, mode);
    if (!ik.all_reachable()) {
      continue;
    }
    ++checked;
    const MatrixXd J = velocity_jacobian(design, Q, ik.theta);
    const double h = 1e-6;
    for (int axis = 0; axis < 3; ++axis) {
      const Vector3d omega = Vector3d::Unit(axis);
      const auto plus = inverse_kinematics(design, rotation_about(omega, h) * Q, mode);
      const auto minus = inverse_kinematics(design, rotation_about(omega, -h) * Q, mode);
      for (int i = 0; i < 3; ++i) {
        const double numeric = wrap_angle(plus.theta[i] - minus.theta[i]) / (2.0 * h);
        EXPECT_NEAR(J(i, axis), numeric, 1e-7 * std::max(1.0, std::abs(numeric)));
      }
    }
  }
  EXPECT_GT(checked, 20);
}

// --- Actuation singularities (issue 27, item 10; docs/model.md, M19) ---------------------------

// A design of the middle-actuated example's angles (60, 80, 30, 45) with the given actuation.
Design actuated(std::vector<Actuation> actuation) {
  Design d = angles_only(60, 80, 30, 45);
  d.actuation = std::move(actuation);
  return d;
}

// The actuated joint coordinates at Q: theta_i for a base-actuated leg, and for a middle-actuated
// one the angle of joint 3-4, phi_i about w_i from the proximal link's plane (u_i, w_i) to the
// distal link's (w_i, v_i): it grows as the distal link turns about w_i relative to the proximal.
std::vector<double> actuated_coordinates(const Design& d, const Matrix3d& Q,
                                         const WorkingMode& mode) {
  const InverseKinematics ik = inverse_kinematics(d, Q, mode);
  std::vector<double> q(3);
  for (int i = 0; i < 3; ++i) {
    if (d.actuation[i] == Actuation::base) {
      q[i] = ik.theta[i];
      continue;
    }
    const Vector3d u = leg_axes(d, i).u;
    const Vector3d w = intermediate_axis(d, i, ik.theta[i]);
    const Vector3d v = Q * leg_axes(d, i).v_platform;
    const Vector3d a = u - u.dot(w) * w, b = v - v.dot(w) * w;
    q[i] = std::atan2(w.dot(a.cross(b)), a.dot(b));
  }
  return q;
}

// Forward kinematics for any actuation: the orientation near Q0 whose actuated coordinates are
// `target`, by Newton's method on actuated_coordinates. Its step uses velocity_jacobian, but the
// Q it converges to meets the coordinates to ~1e-15 whatever steps brought it there, so finite
// differences of it test the Jacobian independently (a wrong J would not converge to 1e-14).
Matrix3d forward_near(const Design& d, const Matrix3d& Q0, const WorkingMode& mode,
                      const std::vector<double>& target) {
  Matrix3d Q = Q0;
  for (int iteration = 0; iteration < 50; ++iteration) {
    const std::vector<double> q = actuated_coordinates(d, Q, mode);
    Vector3d residual;
    for (int i = 0; i < 3; ++i) {
      residual(i) = wrap_angle(target[i] - q[i]);
    }
    if (residual.cwiseAbs().maxCoeff() < 1e-14) {
      return Q;
    }
    const Matrix3d J = velocity_jacobian(d, Q, inverse_kinematics(d, Q, mode).theta);
    const Vector3d step = J.fullPivLu().solve(residual);  // omega (rad) giving that change
    Q = rotation_about(step.normalized(), step.norm()) * Q;
  }
  ADD_FAILURE() << "forward kinematics did not converge";
  return Q;
}

TEST(SpmKinematics, ActuationJacobianMatchesFiniteDifferencesOfForwardKinematics) {
  // omega = A^-1 B q_dot: central differences of the forward kinematics of each actuation (step
  // 1e-6 rad: truncation ~1e-12, the coordinates met to 1e-14 give ~1e-8), tolerance 1e-6.
  // Base actuation also through the library's forward_kinematics (M20), an independent solver.
  std::mt19937 rng(27);
  std::uniform_real_distribution<double> angle(-30 * kDegree, 30 * kDegree);
  const std::vector<std::vector<Actuation>> actuations{
      {Actuation::base, Actuation::base, Actuation::base},
      {Actuation::middle, Actuation::middle, Actuation::middle},
      {Actuation::base, Actuation::middle, Actuation::base}};
  int checked = 0;
  for (int trial = 0; trial < 24; ++trial) {
    const Design d = actuated(actuations[trial % 3]);
    const Matrix3d Q0 = test::random_orientation(angle, rng);
    const WorkingMode mode = default_mode(d);
    const InverseKinematics ik = inverse_kinematics(d, Q0, mode);
    if (!ik.all_reachable() || singularity_measures(d, Q0, ik.theta).parallel < 0.05 ||
        singularity_measures(d, Q0, ik.theta).serial < 0.05) {
      continue;
    }
    ++checked;
    const Matrix3d forward = velocity_jacobian(d, Q0, ik.theta).inverse();  // A^-1 B
    const std::vector<double> q0 = actuated_coordinates(d, Q0, mode);
    const double h = 1e-6;
    for (int k = 0; k < 3; ++k) {
      std::vector<double> plus = q0, minus = q0;
      plus[k] += h;
      minus[k] -= h;
      const Eigen::AngleAxisd turn(forward_near(d, Q0, mode, plus) *
                                   forward_near(d, Q0, mode, minus).transpose());
      const Vector3d omega = turn.angle() * turn.axis() / (2.0 * h);
      EXPECT_LT((omega - forward.col(k)).norm(), 1e-6 * std::max(1.0, forward.col(k).norm()))
          << "trial " << trial << " input " << k << ": " << omega.transpose() << " against "
          << forward.col(k).transpose();
      if (d.actuation != actuations[0]) {
        // The test tells the actuations apart: base actuation's rows do not fit these legs.
        Design as_base = d;
        as_base.actuation = actuations[0];
        const Matrix3d base_forward = velocity_jacobian(as_base, Q0, ik.theta).inverse();
        EXPECT_GT((omega - base_forward.col(k)).norm() + (forward - base_forward).norm(), 1e-3);
      } else {
        std::vector<double> theta_plus = ik.theta, theta_minus = ik.theta;
        theta_plus[k] += h;
        theta_minus[k] -= h;
        const auto nearest = [&](const std::vector<double>& theta) {
          Matrix3d best = Q0;
          double distance = 1e300;
          for (const AssemblyMode& s : forward_kinematics(d, theta)) {
            if ((s.Q - Q0).norm() < distance) {
              distance = (s.Q - Q0).norm();
              best = s.Q;
            }
          }
          return best;
        };
        const Eigen::AngleAxisd library(nearest(theta_plus) * nearest(theta_minus).transpose());
        EXPECT_LT((library.angle() * library.axis() / (2.0 * h) - forward.col(k)).norm(),
                  1e-6 * std::max(1.0, forward.col(k).norm()));
      }
    }
  }
  EXPECT_GE(checked, 12);
}

TEST(SpmKinematics, ParallelMeasureFollowsTheActuation) {
  // The middle-actuated example's angles at home: u_i and v_i lie in leg i's vertical plane, so
  // the rows u_i x v_i of A for middle actuation are horizontal (rank 2): singular, while the
  // base-actuation rows w_i x v_i are not. Mixed actuation takes each leg's own row.
  const Design base = actuated({Actuation::base, Actuation::base, Actuation::base});
  const Design middle = actuated({Actuation::middle, Actuation::middle, Actuation::middle});
  const Design mixed = actuated({Actuation::middle, Actuation::base, Actuation::base});
  const Matrix3d home = Matrix3d::Identity();
  const std::vector<double> theta = inverse_kinematics(base, home, default_mode(base)).theta;
  EXPECT_GT(singularity_measures(base, home, theta).parallel, 0.5);
  EXPECT_LT(singularity_measures(middle, home, theta).parallel, 1e-12);
  // Mixed, by hand: |det| of the unit rows (u_1 x v_1, w_2 x v_2, w_3 x v_3).
  Matrix3d rows;
  for (int i = 0; i < 3; ++i) {
    const Vector3d u = leg_axes(base, i).u, v = home * leg_axes(base, i).v_platform;
    const Vector3d w = intermediate_axis(base, i, theta[i]);
    rows.row(i) = (i == 0 ? u.cross(v) : w.cross(v)).normalized().transpose();
  }
  EXPECT_NEAR(singularity_measures(mixed, home, theta).parallel, std::abs(rows.determinant()),
              1e-14);
}

TEST(SpmKinematics, StiffnessVanishesWhereTheActuationsParallelMeasureDoes) {
  // Towards the middle-actuated example's singular home along a turn about z (t = 2, 1, 0.5 deg):
  // the parallel measure falls linearly (halves, to 1 %) and K_C's smallest eigenvalue, the
  // uncontrolled rotation's stiffness, quadratically (quarters, to 2 %): the measure and K_C
  // see the same singularity. The base-actuation measure stays above 0.5 there.
  const Design d = io::load_design(test::kExamples + "middle-actuated.yaml");
  ASSERT_EQ(d.actuation, std::vector<Actuation>(3, Actuation::middle));
  Design example = d;
  example.actuation.assign(3, Actuation::base);
  double previous_measure = 0.0, previous_eigenvalue = 0.0;
  for (const double t : {2.0, 1.0, 0.5}) {
    const Matrix3d Q = orientation_from_zyx(t * kDegree, 0.0, 0.0);
    const RobotStiffness k = robot_stiffness(d, Q, default_mode(d), engine::Solver::dense);
    const double measure = singularity_measures(d, Q, k.theta).parallel;
    const double eigenvalue = Eigen::SelfAdjointEigenSolver<Matrix6d>(k.K).eigenvalues()(0);
    EXPECT_GT(singularity_measures(example, Q, k.theta).parallel, 0.5);
    if (previous_measure > 0.0) {
      EXPECT_NEAR(measure / previous_measure, 0.5, 0.005) << t;
      EXPECT_NEAR(eigenvalue / previous_eigenvalue, 0.25, 0.005) << t;
    }
    previous_measure = measure;
    previous_eigenvalue = eigenvalue;
  }
  EXPECT_LT(previous_measure, 0.01);
}

TEST(SpmKinematics, UnreachablePosesAreReportedPerLeg) {
  const Design design = angles_only(30, 30, 20, 20);
  // A 60 deg tilt is beyond the reach alpha1 + alpha2 of every leg's cone here.
  const InverseKinematics ik =
      inverse_kinematics(design, orientation_from_zyx(0, 80 * kDegree, 0), default_mode(design));
  EXPECT_FALSE(ik.all_reachable());
  int unreachable = 0;
  for (bool reachable : ik.reachable) {
    unreachable += reachable ? 0 : 1;
  }
  EXPECT_GE(unreachable, 1);
  EXPECT_THROW(inverse_kinematics(design, Matrix3d::Identity(), {1, 1}), InvalidInput);
}

TEST(SpmKinematics, SingularityMeasures) {
  // The Agile Eye at home, by hand: u_1 = (s, 0, -c), w_1 = (0, 1, 0), v_1 = (s, 0, c) with
  // s = sqrt(2/3), c = sqrt(1/3): det[u, w, v] = 2 s c = 2 sqrt(2) / 3; w_1 x v_1 = (c, 0, -s) and
  // its copies at 120 deg have det = (3 sqrt(3) / 2) c^2 s = sqrt(2) / 2.
  const Design agile = angles_only(90, 90, 54.7356103, 54.7356103);
  const auto ik = inverse_kinematics(agile, Matrix3d::Identity(), default_mode(agile));
  const robot::SingularityMeasures home =
      singularity_measures(agile, Matrix3d::Identity(), ik.theta);
  EXPECT_NEAR(home.serial, 2.0 * std::sqrt(2.0) / 3.0, 1e-9);
  EXPECT_NEAR(home.parallel, std::sqrt(2.0) / 2.0, 1e-9);
  // alpha1 = alpha2 = beta2 = 90, beta1 = 0 is parallel-singular at home (issue 3).
  const Design flat = angles_only(90, 90, 0, 90);
  const auto ik_flat = inverse_kinematics(flat, Matrix3d::Identity(), default_mode(flat));
  ASSERT_TRUE(ik_flat.all_reachable());
  EXPECT_LT(singularity_measures(flat, Matrix3d::Identity(), ik_flat.theta).parallel, 1e-12);
  // The default design's angles are well conditioned there.
  const Design wrist = angles_only(50, 90, 0, 90);
  const auto ik_wrist = inverse_kinematics(wrist, Matrix3d::Identity(), default_mode(wrist));
  EXPECT_GT(singularity_measures(wrist, Matrix3d::Identity(), ik_wrist.theta).parallel, 0.1);
}

TEST(SpmKinematics, EulerAnglesRoundTripAndWrapping) {
  const Vector3d zyx(0.3, -0.7, 2.1);
  // The written-out Z-Y-X product against the elementary rotations of spatial.hpp.
  EXPECT_TRUE(test::near_max_relative(orientation_from_zyx(zyx(0), zyx(1), zyx(2)),
                                      rotation_z(zyx(0)) * rotation_y(zyx(1)) * rotation_x(zyx(2)),
                                      1e-15));
  EXPECT_TRUE(test::near_max_relative(
      zyx_from_orientation(orientation_from_zyx(zyx(0), zyx(1), zyx(2))), zyx, 1e-14));
  EXPECT_DOUBLE_EQ(wrap_angle(3.14159265358979323846), 3.14159265358979323846);
  EXPECT_DOUBLE_EQ(wrap_angle(-3.14159265358979323846), 3.14159265358979323846);
  EXPECT_NEAR(wrap_angle(7.0), 7.0 - 2 * 3.14159265358979323846, 1e-15);
}

}  // namespace
}  // namespace msa::spm
