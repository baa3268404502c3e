// The nonlinear static solution (M44-M46) against independent computations: the linear
// structure model at zero load (a different assembly and solver), closed forms (a cantilever
// rolled into a circle by a tip moment, Euler's buckling load) and the elastica integrated as an
// ODE by shooting (a different model altogether: the inextensible Euler-Bernoulli rod).
#include "msa/engine/nonlinear.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <functional>

#include "msa/constants.hpp"
#include "msa/elements/curved_beam.hpp"
#include "msa/elements/joint.hpp"
#include "msa/elements/straight_beam.hpp"
#include "msa/engine/structure.hpp"
#include "msa/errors.hpp"
#include "msa/section.hpp"
#include "msa/spatial.hpp"
#include "support/matchers.hpp"

namespace msa::engine {
namespace nonlinear_test {

// 10 mm along local y, 20 mm along z: bending in the x-y plane (about z) is about the weaker axis,
// so that the in-plane tests below are not lateral-torsional buckling problems.
const Section kSection = rectangle_section(0.01, 0.02);
const Material kSteel = make_material(210e9, 0.3);

// Bending stiffness about local z (deflection in the local x-y plane): E * b h^3 / 12 with the
// 20 mm side in y.
double bending_stiffness_z() {
  return kSteel.youngs_modulus * kSection.inertia_normal;
}

void add_beam(StructureBuilder& b, const std::vector<Vector3d>& points, int i, int j,
              const Vector3d& hint, BeamTheory theory) {
  const Vector3d& p = points[i];
  const Vector3d& q = points[j];
  const StraightBeam beam = make_straight_beam((q - p).norm(), kSection, kSteel, theory);
  b.add_element_stiffness(i, j,
                          straight_beam_global_stiffness(beam, straight_beam_frame(p, q, hint)));
}

// `count` straight elements from a to b (y hint for the sections), node 0 clamped, the last
// node the output.
Structure cantilever(int count, const Vector3d& a, const Vector3d& b_end, const Vector3d& hint,
                     BeamTheory theory = BeamTheory::euler_bernoulli) {
  StructureBuilder b;
  std::vector<Vector3d> points;
  for (int k = 0; k <= count; ++k) {
    points.push_back(a + (b_end - a) * (static_cast<double>(k) / count));
    b.add_node(points.back());
  }
  for (int k = 0; k < count; ++k) {
    add_beam(b, points, k, k + 1, hint, theory);
  }
  b.ground(0).add_output(count);
  return b.build();
}

TEST(Nonlinear, UnloadedTangentIsTheLinearCondensedStiffness) {
  // A space frame with a closed loop: an oblique cantilever whose tip is braced back to a second
  // clamped node by two more beams, Timoshenko elements.
  StructureBuilder b;
  const std::vector<Vector3d> points{Vector3d(0, 0, 0), Vector3d(0.2, 0.1, 0.3),
                                     Vector3d(0.4, 0.2, 0.5), Vector3d(0.5, -0.3, 0.0),
                                     Vector3d(0.45, -0.05, 0.25)};
  for (const Vector3d& p : points) {
    b.add_node(p);
  }
  const Vector3d hint = Vector3d::UnitX();
  add_beam(b, points, 0, 1, hint, BeamTheory::timoshenko);
  add_beam(b, points, 1, 2, hint, BeamTheory::timoshenko);
  add_beam(b, points, 3, 4, Vector3d::UnitZ(), BeamTheory::timoshenko);
  add_beam(b, points, 4, 2, Vector3d::UnitZ(), BeamTheory::timoshenko);
  add_beam(b, points, 1, 4, Vector3d::UnitZ(), BeamTheory::timoshenko);
  b.ground(0).ground(3).add_output(2);
  const Structure s = b.build();
  StructureData data;
  const Matrix6d expected = output_stiffness(s, data);
  const NonlinearSolution solution = solve_nonlinear(s, Vector6d::Zero());
  EXPECT_EQ(solution.status, NonlinearStatus::converged);
  EXPECT_EQ(solution.output_deflection.norm(), 0.0);
  // Two factorisations of the same matrix (SparseLU on the twists against the structure model's
  // equilibrated one): rounding only, relative to each entry's diagonal.
  ASSERT_TRUE(solution.tangent_stiffness.has_value());
  EXPECT_TRUE(test::near_diagonal_scaled(*solution.tangent_stiffness, expected, 1e-10));
}

TEST(Nonlinear, ASmallLoadGivesTheLinearDeflection) {
  const Structure c = cantilever(6, Vector3d(0, 0, 0), Vector3d(0.3, 0.4, 0.5), Vector3d::UnitZ(),
                                 BeamTheory::timoshenko);
  StructureData data;
  const Matrix6d K = output_stiffness(c, data);
  Vector6d W;
  W << 0.3, -0.2, 0.1, 0.01, 0.02, -0.015;  // N, N m: deflections of about 1e-6 m
  const NonlinearSolution solution = solve_nonlinear(c, W);
  const Vector6d linear = K.ldlt().solve(W);
  // The nonlinear part grows as the square of the deflection over the length: 1e-5 relative.
  EXPECT_LT((solution.output_deflection - linear).norm(), 1e-4 * linear.norm());
}

TEST(Nonlinear, ATipMomentRollsTheCantileverIntoACircle) {
  // M = 2 pi EI / L bends each element by 2 pi / n at constant curvature with no axial force:
  // the nodes lie on a closed regular polygon (side L/n), the tip back at the root, turned once.
  const int n = 16;
  const double L = 1.0;
  const Structure c = cantilever(n, Vector3d(0, 0, 0), Vector3d(L, 0, 0), Vector3d::UnitY());
  Vector6d W = Vector6d::Zero();
  W(5) = 2.0 * kPi * bending_stiffness_z() / L;
  NonlinearOptions options;
  options.load_steps = 16;
  const NonlinearSolution solution = solve_nonlinear(c, W, options);
  ASSERT_EQ(solution.status, NonlinearStatus::converged) << solution.message;
  EXPECT_EQ(solution.steps.size(), 16u);  // no step lost or added to rounding
  // Newton's tolerance (1e-10 of the load) on a structure 1 m long.
  EXPECT_LT(solution.nodes[n].position.norm(), 1e-8 * L);
  EXPECT_LT((solution.nodes[n].rotation - Matrix3d::Identity()).norm(), 1e-8);
  const double circumradius = (L / n) / (2.0 * std::sin(kPi / n));
  const Vector3d centre(0.0, circumradius, 0.0);
  for (int k = 0; k <= n; ++k) {
    EXPECT_NEAR((solution.nodes[k].position - centre).norm(), circumradius, 1e-8) << k;
  }
  EXPECT_NEAR(solution.nodes[n / 2].position.y(), 2.0 * circumradius, 1e-8);
}

TEST(Nonlinear, OneLoadStepIsSplitWhereThePathBends) {
  // The same roll into a circle asked in one step: the path control (M45) halves the step
  // wherever Newton's correction exceeds a quarter of the Euler prediction, so the path is
  // still followed and the polygon closes as before.
  const int n = 16;
  const Structure c = cantilever(n, Vector3d(0, 0, 0), Vector3d(1.0, 0, 0), Vector3d::UnitY());
  Vector6d W = Vector6d::Zero();
  W(5) = 2.0 * kPi * bending_stiffness_z();
  NonlinearOptions options;
  options.load_steps = 1;
  const NonlinearSolution solution = solve_nonlinear(c, W, options);
  ASSERT_EQ(solution.status, NonlinearStatus::converged) << solution.message;
  EXPECT_GT(solution.steps.size(), 4u);
  EXPECT_LT(solution.nodes[n].position.norm(), 1e-8);
  EXPECT_LT((solution.nodes[n].rotation - Matrix3d::Identity()).norm(), 1e-8);
  // A path nearly straight is taken in one step: 1 % of that moment turns the tip by 3.6 deg.
  const NonlinearSolution small = solve_nonlinear(c, 0.01 * W, options);
  ASSERT_EQ(small.status, NonlinearStatus::converged) << small.message;
  EXPECT_EQ(small.steps.size(), 1u);
  // The split is the path control's: a quarter of the roll, which Newton takes in one step
  // with the control off, is split with it on.
  options.largest_correction = 1e9;
  const NonlinearSolution uncontrolled = solve_nonlinear(c, 0.25 * W, options);
  options.largest_correction = 0.25;
  const NonlinearSolution controlled = solve_nonlinear(c, 0.25 * W, options);
  ASSERT_EQ(uncontrolled.status, NonlinearStatus::converged) << uncontrolled.message;
  ASSERT_EQ(controlled.status, NonlinearStatus::converged) << controlled.message;
  EXPECT_EQ(uncontrolled.steps.size(), 1u);
  EXPECT_GE(controlled.steps.size(), 2u);
  // The same equilibrium either way (Newton's tolerance on a structure 1 m long).
  EXPECT_LT((controlled.nodes[n].position - uncontrolled.nodes[n].position).norm(), 1e-8);
}

// The elastica: EI theta'' = -P cos(theta), theta(0) = 0, theta'(L) = 0 (a tip force P along +y
// on a cantilever along +x), by RK4 and bisection on theta'(0). Returns (x, y, theta) at the tip.
Vector3d elastica_tip(double P_over_EI, double L) {
  const auto integrate = [&](double curvature_at_root) {
    Eigen::Vector4d state(0.0, curvature_at_root, 0.0, 0.0);  // theta, theta', x, y
    const auto rate = [&](const Eigen::Vector4d& z) {
      return Eigen::Vector4d(z(1), -P_over_EI * std::cos(z(0)), std::cos(z(0)), std::sin(z(0)));
    };
    const int steps = 4000;
    const double h = L / steps;
    for (int k = 0; k < steps; ++k) {
      const Eigen::Vector4d k1 = rate(state);
      const Eigen::Vector4d k2 = rate(state + 0.5 * h * k1);
      const Eigen::Vector4d k3 = rate(state + 0.5 * h * k2);
      const Eigen::Vector4d k4 = rate(state + h * k3);
      state += h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
    }
    return state;
  };
  double low = 0.0;
  double high = P_over_EI * L;
  for (int k = 0; k < 200 && high - low > 1e-15; ++k) {
    const double middle = 0.5 * (low + high);
    (integrate(middle)(1) > 0.0 ? high : low) = middle;
  }
  const Eigen::Vector4d tip = integrate(0.5 * (low + high));
  return {tip(2), tip(3), tip(0)};
}

TEST(Nonlinear, TipForceFollowsTheElastica) {
  // A convergence study of the numerics (16 and 32 elements, 40 s under the sanitizers): the
  // sanitizers guard memory and undefined behaviour, which the other tests here exercise on the
  // same code (MSA_SANITIZED, make sanitize).
  if (std::getenv("MSA_SANITIZED") != nullptr) {
    GTEST_SKIP() << "a convergence study: run unsanitized";
  }
  const double L = 1.0;
  const double load_parameter = 3.0;  // P L^2 / EI: tip rotation about 1 rad
  const double P = load_parameter * bending_stiffness_z() / (L * L);
  const Vector3d expected = elastica_tip(P / bending_stiffness_z(), L);
  Vector6d W = Vector6d::Zero();
  W(1) = P;
  double previous_error = 0.0;
  for (const int n : {8, 16, 32}) {
    const Structure c = cantilever(n, Vector3d(0, 0, 0), Vector3d(L, 0, 0), Vector3d::UnitY());
    const NonlinearSolution solution = solve_nonlinear(c, W);
    ASSERT_EQ(solution.status, NonlinearStatus::converged) << solution.message;
    // Ten steps of 0.1, whose sum rounds below 1: still ten, the last at exactly 1.
    ASSERT_EQ(solution.steps.size(), 10u);
    EXPECT_EQ(solution.steps.back().load_factor, 1.0);
    const Vector3d tip(solution.nodes[n].position.x(), solution.nodes[n].position.y(),
                       solution.output_deflection(5));
    const double error = (tip - expected).norm();
    // The elements are extensible (EA finite): axial strain P/(EA) ~ 1e-6 separates them from the
    // inextensible elastica; the discretisation error falls as 1/n^2.
    if (n == 32) {
      EXPECT_LT(error, 2e-4 * L) << tip.transpose() << " vs " << expected.transpose();
      EXPECT_GT(previous_error / error, 3.0) << "second-order convergence";
    }
    previous_error = error;
  }
  // The linear answer is far off at this load: P L^3 / (3 EI) = L, against about 0.67 L.
  EXPECT_GT(std::abs(expected.y() - load_parameter / 3.0 * L), 0.2 * L);
}

TEST(Nonlinear, TheSolutionTurnsWithTheProblem) {
  const Matrix3d Q = Eigen::AngleAxisd(0.7, Vector3d(1, 2, -1).normalized()).toRotationMatrix();
  const double L = 0.5;
  const Structure plain = cantilever(8, Vector3d(0, 0, 0), Vector3d(L, 0, 0), Vector3d::UnitY());
  const Structure turned = cantilever(8, Vector3d(0, 0, 0), Q * Vector3d(L, 0, 0), Q.col(1));
  Vector6d W;
  W << 20.0, 300.0, -150.0, 5.0, -8.0, 12.0;  // N, N m
  Vector6d W_turned;
  W_turned << Q * W.head<3>(), Q * W.tail<3>();
  const NonlinearSolution a = solve_nonlinear(plain, W);
  const NonlinearSolution b = solve_nonlinear(turned, W_turned);
  ASSERT_EQ(a.status, NonlinearStatus::converged) << a.message;
  ASSERT_EQ(b.status, NonlinearStatus::converged) << b.message;
  EXPECT_GT(a.output_deflection.tail<3>().norm(), 0.1);  // 7 deg and 2 cm: far from linear
  // Newton's tolerance and the rounding of Q.
  EXPECT_LT((Q * a.output_deflection.head<3>() - b.output_deflection.head<3>()).norm(), 1e-9);
  EXPECT_LT((Q * a.output_deflection.tail<3>() - b.output_deflection.tail<3>()).norm(), 1e-9);
  Matrix6d T = Matrix6d::Zero();
  T.topLeftCorner<3, 3>() = Q;
  T.bottomRightCorner<3, 3>() = Q;
  EXPECT_TRUE(test::near_diagonal_scaled(T * a.tangent_compliance * T.transpose(),
                                         b.tangent_compliance, 1e-8));
}

TEST(Nonlinear, AColumnBucklesAtEulersLoadAndIsReported) {
  // A cantilever column under an axial compression of 1.5 times Euler's P_cr = pi^2 EI / (4 L^2)
  // (the weaker axis): the tangent stops being positive definite at P_cr, and the solver stops
  // there rather than follow the unstable straight branch.
  const double L = 1.0;
  const int n = 16;
  const Structure c = cantilever(n, Vector3d(0, 0, 0), Vector3d(L, 0, 0), Vector3d::UnitY());
  const double EI_weak =
      kSteel.youngs_modulus * std::min(kSection.inertia_radial, kSection.inertia_normal);
  const double P_cr = kPi * kPi * EI_weak / (4.0 * L * L);
  Vector6d W = Vector6d::Zero();
  W(0) = -1.5 * P_cr;
  const NonlinearSolution solution = solve_nonlinear(c, W);
  ASSERT_EQ(solution.status, NonlinearStatus::limit_point) << solution.message;
  ASSERT_TRUE(solution.critical_load_factor.has_value());
  // 16 cubic elements approximate the buckling load to about 1e-5 (the error of the consistent
  // geometric stiffness falls as 1/n^4); the axial shortening, 1e-5, moves it a little more.
  EXPECT_NEAR(*solution.critical_load_factor * 1.5, 1.0, 1e-3);
  EXPECT_LT(solution.load_factor, *solution.critical_load_factor);
  EXPECT_NE(solution.message.find("positive definite"), std::string::npos);
}

// The angle phi of an arm on a rotational spring under a force across it at rest: the spring's
// moment k phi balances F a cos(phi), so phi = ratio cos(phi) with ratio = F a / k (Newton).
double hinged_arm_angle(double ratio) {
  double phi = 0.5;
  for (int it = 0; it < 50; ++it) {
    phi -= (phi - ratio * std::cos(phi)) / (1.0 + ratio * std::sin(phi));
  }
  return phi;
}

// A rigid arm of length a on an elastic hinge (spring k about z) under a fixed force F normal to
// the arm at rest: k phi = F a cos(phi). No flexible element at all: the joint's large-rotation
// law (M47) and the rigid body's offset (the hinge node is not the body's reference) alone; the
// tip (node 2) is the output.
Structure spring_hinged_arm(double a, double k) {
  StructureBuilder b;
  b.add_node(Vector3d(0.1, 0.2, 0.0), "base");
  b.add_node(Vector3d(0.1, 0.2, 0.0), "arm root");
  b.add_node(Vector3d(0.1 + a, 0.2, 0.0), "arm tip");
  b.add_joint(0, 1, revolute_joint(Vector3d::UnitZ(), k), "hinge");
  b.add_rigid_link(1, 2, "arm");
  b.ground(0).add_output(2);
  return b.build();
}

// The arm of spring_hinged_arm under the force across it.
TEST(Nonlinear, ASpringHingeTurnsAsItsClosedForm) {
  const double a = 0.3;
  const double k = 50.0;                        // N m/rad
  for (const double ratio : {0.2, 1.0, 3.0}) {  // F a / k
    const Structure s = spring_hinged_arm(a, k);
    Vector6d W = Vector6d::Zero();
    W(1) = ratio * k / a;
    const NonlinearSolution solution = solve_nonlinear(s, W);
    ASSERT_EQ(solution.status, NonlinearStatus::converged) << solution.message;
    const double phi = hinged_arm_angle(ratio);
    // Newton's tolerance, 1e-10 of the load.
    EXPECT_NEAR(solution.output_deflection(5), phi, 1e-9) << ratio;
    EXPECT_NEAR(solution.nodes[2].position.x(), 0.1 + a * std::cos(phi), 1e-9);
    EXPECT_NEAR(solution.nodes[2].position.y(), 0.2 + a * std::sin(phi), 1e-9);
    EXPECT_LT((solution.nodes[1].position - Vector3d(0.1, 0.2, 0.0)).norm(),
              1e-12);  // the hinge stays
    // The loaded compliance: the hinge lets the arm turn only, so a small extra wrench dW turns
    // it by dphi = (s . dW) / (k + F a sin(phi)), s = (a t; e_z) the twist of the tip per
    // radian (t the path's tangent), from the derivative of k phi = F a cos(phi): C = s s^T /
    // (k + F a sin(phi)), of rank one, and no finite stiffness.
    Vector6d path;
    path << a * Vector3d(-std::sin(phi), std::cos(phi), 0.0), Vector3d::UnitZ();
    const Matrix6d expected = path * path.transpose() / (k + W(1) * a * std::sin(phi));
    EXPECT_TRUE(test::near_max_relative(solution.tangent_compliance, expected, 1e-8));
    EXPECT_FALSE(solution.tangent_stiffness.has_value());
  }
}

// A compliant mount of no length (M41a) as the hinge: a point spring between the base and the
// arm's root, at one point, soft about z (k) and 1e6 times stiffer in every other direction. Its
// frame is the ends' mean rotation, so a turn phi about z is its relative rotation psi = phi e_z
// exactly, of energy k phi^2 / 2: the arm turns as the spring hinge's closed form
// k phi = F a cos(phi), and its root shifts by the stiff translations' compliance times F. And
// at a small load it is the linear model.
TEST(Nonlinear, AZeroLengthMountTurnsAsItsClosedFormAndIsLinearAtSmallLoads) {
  const double a = 0.3;
  const double k = 50.0;  // N m/rad
  const auto mounted_arm = [&] {
    StructureBuilder b;
    b.add_node(Vector3d(0.1, 0.2, 0.0), "base");
    b.add_node(Vector3d(0.1, 0.2, 0.0), "arm root");
    b.add_node(Vector3d(0.1 + a, 0.2, 0.0), "arm tip");
    Matrix6d C = Matrix6d::Identity() * 1e-6 / k;  // m/N, rad/(N m): the stiff directions
    C(5, 5) = 1.0 / k;
    b.add_flexible_link(0, 1, C, "mount");
    b.add_rigid_link(1, 2, "arm");
    b.ground(0).add_output(2);
    return b.build();
  };
  const Structure s = mounted_arm();
  for (const double ratio : {0.2, 1.0, 3.0}) {  // F a / k
    Vector6d W = Vector6d::Zero();
    W(1) = ratio * k / a;
    const NonlinearSolution solution = solve_nonlinear(s, W);
    ASSERT_EQ(solution.status, NonlinearStatus::converged) << solution.message;
    const double phi = hinged_arm_angle(ratio);
    // The moment about the root is F a cos(phi) whatever the root's shift, so phi is the closed
    // form's to Newton's tolerance (1e-10 of the load); the root moves by the mount's isotropic
    // translational compliance times F (the same in every frame), the tip a from it.
    EXPECT_NEAR(solution.output_deflection(5), phi, 1e-9) << ratio;
    const Vector3d root(0.1, 0.2 + 1e-6 / k * W(1), 0.0);
    EXPECT_LT((solution.nodes[1].position - root).norm(), 1e-12);
    EXPECT_NEAR(solution.nodes[2].position.x(), root.x() + a * std::cos(phi), 1e-9);
    EXPECT_NEAR(solution.nodes[2].position.y(), root.y() + a * std::sin(phi), 1e-9);
  }
  // A small load: the linear model (M31) to the load's square, 1e-6 relative at 1e-6 of k / a.
  Vector6d W;
  W << 0.3, -0.2, 0.5, 0.01, -0.02, 0.03;
  W *= 1e-6 * k / a;
  const NonlinearSolution small = solve_nonlinear(s, W);
  ASSERT_EQ(small.status, NonlinearStatus::converged) << small.message;
  StructureData data;
  const Vector6d linear = output_stiffness(s, data).ldlt().solve(W);
  EXPECT_TRUE(test::near_max_relative(small.output_deflection, linear, 1e-6));
}

// The work budget (M45): a solution makes at most newton_iteration_budget Newton iterations,
// failed steps and the bisection included, and stops short of the load when they run out.
TEST(Nonlinear, TheNewtonIterationsStayWithinTheBudget) {
  StructureBuilder b;
  b.add_node(Vector3d::Zero(), "base");
  b.add_node(Vector3d::Zero(), "arm root");
  b.add_node(Vector3d(0.3, 0.0, 0.0), "arm tip");
  b.add_joint(0, 1, revolute_joint(Vector3d::UnitZ(), 50.0), "hinge");
  b.add_rigid_link(1, 2, "arm");
  b.ground(0).add_output(2);
  const Structure s = b.build();
  Vector6d W = Vector6d::Zero();
  W(1) = 3.0 * 50.0 / 0.3;  // turns the arm by 74 deg
  NonlinearOptions options;
  EXPECT_EQ(newton_iteration_budget(options), 10 * 10 + 400);
  const NonlinearSolution whole = solve_nonlinear(s, W, options);
  ASSERT_EQ(whole.status, NonlinearStatus::converged) << whole.message;
  EXPECT_GT(whole.newton_iterations, 10);
  EXPECT_LE(whole.newton_iterations, newton_iteration_budget(options));
  // A budget of 12 iterations runs out within the first steps: diverged, at the last
  // equilibrium reached, naming the budget.
  options.max_total_iterations = 12;
  const NonlinearSolution cut = solve_nonlinear(s, W, options);
  EXPECT_EQ(cut.status, NonlinearStatus::diverged);
  EXPECT_EQ(cut.newton_iterations, 12);
  EXPECT_LT(cut.load_factor, 1.0);
  EXPECT_NE(cut.message.find("budget of 12 Newton iterations"), std::string::npos) << cut.message;
  // More load steps than the documented maximum are refused.
  options.load_steps = kMaxLoadSteps + 1;
  EXPECT_THROW(solve_nonlinear(s, W, options), InvalidInput);
}

// A square column has two buckling modes at one load, whose two eigenvalues cross zero
// together and leave the determinant's sign as it was: the LDL^T test must see them, with a
// joint in the structure too (the test of K + rho G^T G, M46).
TEST(Nonlinear, ASquareColumnWithAHingeBucklesAtEulersLoad) {
  const Section square = rectangle_section(0.01, 0.01);
  const double L = 1.0;
  const int n = 16;
  StructureBuilder b;
  std::vector<Vector3d> points;
  for (int k = 0; k <= n; ++k) {
    points.push_back(Vector3d(L * k / n, 0, 0));
    b.add_node(points.back());
  }
  for (int k = 0; k < n; ++k) {
    const StraightBeam beam =
        make_straight_beam(L / n, square, kSteel, BeamTheory::euler_bernoulli);
    b.add_element_stiffness(
        k, k + 1,
        straight_beam_global_stiffness(
            beam, straight_beam_frame(points[k], points[k + 1], Vector3d::UnitY())));
  }
  const int cap = b.add_node(points[n], "cap");
  b.add_joint(n, cap, revolute_joint(Vector3d::UnitX(), 1e3), "torsion hinge");
  b.ground(0).add_output(cap);
  const double P_cr = kPi * kPi * kSteel.youngs_modulus * square.inertia_normal / (4.0 * L * L);
  Vector6d W = Vector6d::Zero();
  W(0) = -1.5 * P_cr;
  const NonlinearSolution solution = solve_nonlinear(b.build(), W);
  ASSERT_EQ(solution.status, NonlinearStatus::limit_point) << solution.message;
  EXPECT_NEAR(*solution.critical_load_factor * 1.5, 1.0, 1e-3);  // as the rectangular column
  // The state reported is the last stable one, at the load factor reported.
  EXPECT_LT(solution.load_factor, *solution.critical_load_factor);
  EXPECT_GT(solution.load_factor, *solution.critical_load_factor - 1e-5);
}

// A work buffer reused from one structure to the next (a map's poses) changes nothing: the same
// bits as new buffers, whether the pattern is the last one's (another cantilever of the same
// topology), a new one (a shorter cantilever under a force alone: the symmetric tangent's LDL^T;
// a column capped by a torsion hinge: the joint's multipliers and G^T G in that LDL^T) or an old
// one again.
TEST(Nonlinear, AReusedWorkBufferGivesTheSameBitsAsANewOne) {
  Vector6d W;
  W << 0.0, -400.0, 150.0, 30.0, 0.0, 20.0;  // a tip moment: the unsymmetric tangent
  Vector6d push = Vector6d::Zero();
  push(0) = -2000.0;
  push(1) = 50.0;
  StructureBuilder hinged;
  std::vector<Vector3d> points;
  for (int k = 0; k <= 6; ++k) {
    points.push_back(Vector3d(0.8 * k / 6, 0.0, 0.0));
    hinged.add_node(points.back());
  }
  for (int k = 0; k < 6; ++k) {
    add_beam(hinged, points, k, k + 1, Vector3d::UnitY(), BeamTheory::timoshenko);
  }
  const int cap = hinged.add_node(points.back(), "cap");
  hinged.add_joint(6, cap, revolute_joint(Vector3d::UnitX(), 50.0), "torsion hinge");
  hinged.ground(0).add_output(cap);
  Vector6d squeeze = Vector6d::Zero();
  squeeze(0) = -0.5 * kPi * kPi * bending_stiffness_z() / (4.0 * 0.8 * 0.8) * 0.25;
  squeeze(2) = 30.0;
  const std::vector<std::pair<Structure, Vector6d>> problems = {
      {cantilever(8, Vector3d::Zero(), Vector3d(1.0, 0.0, 0.0), Vector3d::UnitY()), W},
      {cantilever(8, Vector3d::Zero(), Vector3d(0.8, 0.3, 0.1), Vector3d::UnitZ()), W},
      {cantilever(5, Vector3d::Zero(), Vector3d(0.0, 0.0, 1.0), Vector3d::UnitX()), push},
      {hinged.build(), squeeze},
      {cantilever(8, Vector3d::Zero(), Vector3d(1.0, 0.0, 0.0), Vector3d::UnitY()), W}};
  NonlinearData work;
  for (std::size_t k = 0; k < problems.size(); ++k) {
    const NonlinearSolution fresh = solve_nonlinear(problems[k].first, problems[k].second);
    const NonlinearSolution reused =
        solve_nonlinear(problems[k].first, problems[k].second, NonlinearOptions{}, work);
    ASSERT_EQ(fresh.status, NonlinearStatus::converged) << fresh.message;
    EXPECT_EQ(reused.status, fresh.status);
    EXPECT_EQ(reused.steps.size(), fresh.steps.size()) << "problem " << k;
    for (int r = 0; r < 6; ++r) {
      EXPECT_EQ(reused.output_deflection(r), fresh.output_deflection(r)) << "problem " << k;
      for (int c = 0; c < 6; ++c) {
        EXPECT_EQ(reused.tangent_compliance(r, c), fresh.tangent_compliance(r, c))
            << "problem " << k;
      }
    }
  }
}

// A shallow clamped arch under a load at its apex far above its limit load: the solver must
// not step over the limit onto the snapped-through branch and call that converged.
TEST(Nonlinear, AShallowArchSnapsThroughAndIsReportedNotJumped) {
  StructureBuilder b;
  std::vector<Vector3d> points;
  const int n = 4;
  const Vector3d A(-1, 0, 0);
  const Vector3d C(0, 0.05, 0);
  const Vector3d B(1, 0, 0);
  for (int k = 0; k <= n; ++k) {
    points.push_back(A + (C - A) * (static_cast<double>(k) / n));
  }
  for (int k = 1; k <= n; ++k) {
    points.push_back(C + (B - C) * (static_cast<double>(k) / n));
  }
  for (const Vector3d& p : points) {
    b.add_node(p);
  }
  for (int k = 0; k + 1 < static_cast<int>(points.size()); ++k) {
    add_beam(b, points, k, k + 1, Vector3d::UnitZ(), BeamTheory::euler_bernoulli);
  }
  b.ground(0).ground(2 * n).add_output(n);
  const Structure s = b.build();
  // The limit load, from a load just above it located by bisection (1 kN).
  Vector6d W = Vector6d::Zero();
  W(1) = -1e3;
  const NonlinearSolution located = solve_nonlinear(s, W);
  ASSERT_EQ(located.status, NonlinearStatus::limit_point) << located.message;
  const double limit = *located.critical_load_factor * 1e3;
  // 30 kN, 150 times more: still the same limit (within the smallest step tried, 1/2560 of
  // the load), the apex short of the snap (its height is 50 mm).
  W(1) = -3e4;
  const NonlinearSolution pushed = solve_nonlinear(s, W);
  ASSERT_EQ(pushed.status, NonlinearStatus::limit_point) << pushed.message;
  EXPECT_NEAR(*pushed.critical_load_factor * 3e4, limit, 3e4 / 2560.0);
  EXPECT_GT(pushed.output_deflection(1), -0.05);
  // In one load step (as the map's indices ask, M49): the path control and the tangent's sign
  // still stop it at the limit (within the smallest step, 1/256 of the load), not past the snap.
  NonlinearOptions one_step;
  one_step.load_steps = 1;
  const NonlinearSolution jumped = solve_nonlinear(s, W, one_step);
  ASSERT_EQ(jumped.status, NonlinearStatus::limit_point) << jumped.message;
  EXPECT_NEAR(*jumped.critical_load_factor * 3e4, limit, 3e4 / 256.0);
  EXPECT_GT(jumped.output_deflection(1), -0.05);
}

TEST(Nonlinear, AMechanismIsNamedNotBuckled) {
  // A bar between two ball joints spins freely about its axis: the linear model's mobility
  // report, not a limit point.
  StructureBuilder b;
  const std::vector<Vector3d> points{Vector3d(0, 0, 0), Vector3d(0, 0, 0), Vector3d(0.5, 0.1, 0),
                                     Vector3d(0.5, 0.1, 0), Vector3d(0.5, 0.6, 0.2)};
  for (const Vector3d& p : points) {
    b.add_node(p);
  }
  b.add_joint(0, 1, spherical_joint(), "ball 1");
  add_beam(b, points, 1, 2, Vector3d::UnitZ(), BeamTheory::timoshenko);
  b.add_joint(2, 3, spherical_joint(), "ball 2");
  add_beam(b, points, 3, 4, Vector3d::UnitZ(), BeamTheory::timoshenko);
  b.ground(0).ground(4).add_output(3);
  const Structure mechanism = b.build();
  EXPECT_THROW(solve_nonlinear(mechanism, Vector6d::Zero()), StructureSingular);
  // Without the linear test first (the map's path), the singular unloaded tangent still calls
  // for it, and the mobility is named the same.
  NonlinearOptions unchecked;
  unchecked.check_mobility = false;
  Vector6d W = Vector6d::Zero();
  W(1) = 10.0;
  EXPECT_THROW(solve_nonlinear(mechanism, W, unchecked), StructureSingular);
}

TEST(Nonlinear, BadRequestsAreRefused) {
  const Structure c = cantilever(2, Vector3d(0, 0, 0), Vector3d(1, 0, 0), Vector3d::UnitY());
  Vector6d W = Vector6d::Zero();
  W(0) = std::nan("");
  EXPECT_THROW(solve_nonlinear(c, W), InvalidInput);
  NonlinearOptions options;
  options.load_steps = 0;
  EXPECT_THROW(solve_nonlinear(c, Vector6d::Zero(), options), InvalidInput);
  options = NonlinearOptions{};
  options.critical_tolerance = 1e-20;  // below the spacing of doubles near 1: would never end
  EXPECT_THROW(solve_nonlinear(c, Vector6d::Zero(), options), InvalidInput);
  options = NonlinearOptions{};
  options.largest_correction = 0.0;  // every step would be rejected down to the smallest
  EXPECT_THROW(solve_nonlinear(c, Vector6d::Zero(), options), InvalidInput);
  options = NonlinearOptions{};
  options.final_load_factor = 0.5;  // short of the wrench, whose equilibrium the path must give
  EXPECT_THROW(solve_nonlinear(c, Vector6d::Zero(), options), InvalidInput);
  options = NonlinearOptions{};
  options.watch_tolerance = 0.0;  // a bisection that would never end
  EXPECT_THROW(solve_nonlinear(c, Vector6d::Zero(), options), InvalidInput);
  // Two outputs: the condensed stiffness would be 12 x 12.
  StructureBuilder b;
  b.add_node(Vector3d(0, 0, 0));
  b.add_node(Vector3d(1, 0, 0));
  b.add_node(Vector3d(2, 0, 0));
  const Matrix12d K = straight_beam_global_stiffness(
      make_straight_beam(1.0, kSection, kSteel, BeamTheory::timoshenko),
      straight_beam_frame(Vector3d(0, 0, 0), Vector3d(1, 0, 0), Vector3d::UnitY()));
  b.add_element_stiffness(0, 1, K).add_element_stiffness(1, 2, K);
  b.ground(0).add_output(1).add_output(2);
  EXPECT_THROW(solve_nonlinear(b.build(), Vector6d::Zero()), InvalidInput);
}

// The textbook check of a curved element at large deflection (Bathe and Bolourchi 1979, and
// Simo and Vu-Quoc 1986, Cardona and Geradin 1988 after them): a 45 deg arc of radius 100 in
// the x-y plane, clamped at the origin, a 1 x 1 section (A = 1, I = 1/12), E = 1e7, G = 5e6
// (shear factor 1.2), 8 elements (here exact arcs, M9, each co-rotational), loaded at
// its tip by 600 out of the plane. The published tip positions are (47.2, 15.9, 53.4) (Bathe
// and Bolourchi), (47.23, 15.79, 53.37) (Simo and Vu-Quoc) and, converged with shear,
// (47.06, 15.57, 53.58): within 0.5 of each, about 0.8 % of the tip's 63 units of travel. The
// linear solution (z = 98, no inward motion) is far outside. The torsion constant is the
// square's Saint-Venant constant (M6: 0.1406, GJ = 7.03e5), as the references' GJ = 705,000
// (Simo and Vu-Quoc: 0.141 G), not the polar moment 1/6 (GJ = 8.33e5, 18 % stiffer in torsion)
// an earlier version of this test used.
TEST(Nonlinear, TheBatheBolourchiBendReachesItsPublishedTipPosition) {
  const double radius = 100.0;
  const double J = rectangle_torsion_constant(1.0, 1.0);
  ASSERT_NEAR(J, 0.1406, 1e-4);  // M6 for a square
  const CurvedBeam whole =
      make_curved_beam(radius, kPi / 4.0, custom_section(1.0, 1.0 / 12.0, 1.0 / 12.0, J, 1.2),
                       make_material(1e7, 0.0), BeamTheory::timoshenko);
  constexpr int kElements = 8;
  CurvedBeam piece = whole;
  piece.arc_angle = whole.arc_angle / kElements;
  ArcPlacement arc;  // centre (0, 100, 0), from the origin towards +x about +z
  arc.centre = Vector3d(0.0, radius, 0.0);
  arc.start_direction = -Vector3d::UnitY();
  arc.normal = Vector3d::UnitZ();
  StructureBuilder b;
  b.add_node(arc_start_point(whole, arc));
  for (int k = 0; k < kElements; ++k) {
    ArcPlacement part = arc;
    part.start_direction = rotation_about(arc.normal, k * piece.arc_angle) * arc.start_direction;
    b.add_node(arc_tip_point(piece, part));
    b.add_flexible_link(k, k + 1, curved_beam_global_tip_compliance(piece, part));
  }
  b.ground(0).add_output(kElements);
  const Structure s = b.build();
  const Vector3d rest_tip = arc_tip_point(whole, arc);
  ASSERT_LT((rest_tip - Vector3d(70.71, 29.29, 0.0)).norm(), 0.01);
  Vector6d load = Vector6d::Zero();
  load(2) = 600.0;
  NonlinearOptions options;
  options.load_steps = 20;
  const NonlinearSolution solution = solve_nonlinear(s, load, options);
  ASSERT_EQ(solution.status, NonlinearStatus::converged) << solution.message;
  const Vector3d tip = rest_tip + solution.output_deflection.head<3>();
  for (const Vector3d& published :
       {Vector3d(47.2, 15.9, 53.4), Vector3d(47.23, 15.79, 53.37), Vector3d(47.06, 15.57, 53.58)}) {
    EXPECT_LT((tip - published).cwiseAbs().maxCoeff(), 0.5) << tip.transpose();
  }
}

// The path followed on past the wrench (final_load_factor, M50): a column loaded to a quarter of
// Euler's load and followed to 100 times it meets its limit at Euler's load (the closed form
// pi^2 EI / (4 L^2), to the 1e-3 of the discretisation and of the bisection's tolerance), and the
// wrench itself is a step's end whose state is that of the path stopped there.
TEST(Nonlinear, ThePathGoesOnPastTheWrenchToItsLimit) {
  const double L = 1.0;
  const Structure c = cantilever(16, Vector3d(0, 0, 0), Vector3d(L, 0, 0), Vector3d::UnitY());
  const double EI_weak =
      kSteel.youngs_modulus * std::min(kSection.inertia_radial, kSection.inertia_normal);
  const double P_cr = kPi * kPi * EI_weak / (4.0 * L * L);
  Vector6d W = Vector6d::Zero();
  W(0) = -0.25 * P_cr;
  NonlinearOptions options;
  options.load_steps = 1;
  options.largest_correction = 0.5;
  options.max_halvings = 12;
  const NonlinearSolution to_the_wrench = solve_nonlinear(c, W, options);
  ASSERT_EQ(to_the_wrench.status, NonlinearStatus::converged) << to_the_wrench.message;
  options.final_load_factor = 100.0;
  options.critical_tolerance = 1e-3;
  const NonlinearSolution past = solve_nonlinear(c, W, options);
  ASSERT_EQ(past.status, NonlinearStatus::limit_point) << past.message;
  EXPECT_NEAR(*past.critical_load_factor * 0.25, 1.0, 1e-3);
  // Steps of up to 100 times the wrench, doubling: a few dozen Newton iterations, not hundreds.
  EXPECT_LT(past.newton_iterations, 150);
  int at_the_wrench = 0;
  for (const LoadStep& step : past.steps) {
    if (step.load_factor == 1.0) {
      ++at_the_wrench;
      EXPECT_TRUE(
          test::near_max_relative(step.output_deflection, to_the_wrench.output_deflection, 1e-12));
    }
  }
  EXPECT_EQ(at_the_wrench, 1);
  // Without a limit below the final load: converged there, as a solve under that load.
  W(0) = -0.002 * P_cr;
  options.final_load_factor = 50.0;
  const NonlinearSolution whole = solve_nonlinear(c, W, options);
  ASSERT_EQ(whole.status, NonlinearStatus::converged) << whole.message;
  EXPECT_EQ(whole.load_factor, 50.0);
  options.final_load_factor = 1.0;
  const NonlinearSolution direct = solve_nonlinear(c, 50.0 * W, options);
  // Two paths of different steps to one equilibrium, each to Newton's tolerance (1e-10).
  EXPECT_TRUE(test::near_max_relative(whole.output_deflection, direct.output_deflection, 1e-8));
}

// A watched quantity (M51): the hinged arm of ASpringHingeTurnsAsItsClosedForm turns by phi with
// k phi = F a cos(phi); watching phi - 0.5 rad along the path, the crossing is where
// F a / k = 0.5 / cos(0.5), located to the watch tolerance below it, and every step's recorded
// output rotation is the closed form's at its load factor.
TEST(Nonlinear, AWatchedQuantityCrossesWhereItsClosedFormSays) {
  const double a = 0.3;
  const double k = 50.0;
  const Structure s = spring_hinged_arm(a, k);
  const double ratio = 0.2;  // F a / k of the wrench
  Vector6d W = Vector6d::Zero();
  W(1) = ratio * k / a;
  NonlinearOptions options;
  options.load_steps = 1;
  options.final_load_factor = 10.0;
  options.watch = [](double, const Vector6d& d) { return d(5) - 0.5; };
  const NonlinearSolution solution = solve_nonlinear(s, W, options);
  ASSERT_EQ(solution.status, NonlinearStatus::converged) << solution.message;
  ASSERT_TRUE(solution.watch_crossing.has_value());
  const double crossing = 0.5 / std::cos(0.5) / ratio;
  EXPECT_LE(*solution.watch_crossing, crossing * (1.0 + 1e-9));
  EXPECT_GE(*solution.watch_crossing, crossing * (1.0 - options.watch_tolerance));
  ASSERT_GE(solution.steps.size(), 2u);
  for (const LoadStep& step : solution.steps) {
    EXPECT_NEAR(step.output_deflection(5), hinged_arm_angle(ratio * step.load_factor), 1e-9);
  }
  // Never crossed: no crossing reported.
  options.watch = [](double, const Vector6d& d) { return d(5) - 2.0; };
  EXPECT_FALSE(solve_nonlinear(s, W, options).watch_crossing.has_value());
}

}  // namespace nonlinear_test
}  // namespace msa::engine
