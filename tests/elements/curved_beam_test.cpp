// The curved link's closed form (eq. M9) against independent computations.
#include "msa/elements/curved_beam.hpp"
#include "msa/constants.hpp"

#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <cmath>
#include <sstream>

#include "msa/elements/straight_beam.hpp"
#include "msa/spatial.hpp"
#include "support/frame_fem.hpp"
#include "support/matchers.hpp"
#include "support/quadrature.hpp"

namespace msa {
namespace {
// The 20 x 10 mm aluminium link of ../shared/docs/paper-notes.md, R = 0.1 m.
CurvedBeam aluminium_link(double arc_angle, BeamTheory theory) {
  return make_curved_beam(0.1, arc_angle, rectangle_section(0.020, 0.010),
                          make_material(70e9, 0.33), theory);
}

// Castigliano by quadrature, written from the statics of the arc and nothing of the library but
// the section constants: for a tip wrench w = (F; M) in the tip frame, the resultants at the
// section phi from the tip are s = B(phi) w, and C = int B^T H B R dphi.
Matrix6d castigliano_compliance(const CurvedBeam& beam) {
  const double R = beam.radius;
  const double E = beam.material.youngs_modulus;
  const double G = E / (2.0 * (1.0 + beam.material.poisson_ratio));
  const Section& s = beam.section;
  const double shear = beam.theory == BeamTheory::timoshenko ? s.shear_factor / (G * s.area) : 0.0;
  Matrix6d H = Matrix6d::Zero();
  H.diagonal() << 1.0 / (E * s.area), shear, shear, 1.0 / (G * s.torsion_constant),
      1.0 / (E * s.inertia_radial), 1.0 / (E * s.inertia_normal);
  const auto integrand = [&](double phi) -> MatrixXd {
    const Vector3d e1 = Vector3d::UnitX();
    const Vector3d e2 = Vector3d::UnitY();
    const Vector3d e3 = Vector3d::UnitZ();
    // Tip P at the origin, centre at -R e2; the section phi from P toward the clamp.
    const Vector3d position = R * std::sin(phi) * e1 + R * (std::cos(phi) - 1.0) * e2;
    const Vector3d tangent = std::cos(phi) * e1 - std::sin(phi) * e2;
    const Vector3d radial = std::sin(phi) * e1 + std::cos(phi) * e2;
    const Vector3d axes[3] = {tangent, radial, e3};
    Matrix6d B = Matrix6d::Zero();
    for (int load = 0; load < 6; ++load) {
      const Vector3d force = load < 3 ? Vector3d(Vector3d::Unit(load)) : Vector3d(Vector3d::Zero());
      const Vector3d couple =
          load < 3 ? Vector3d(Vector3d::Zero()) : Vector3d(Vector3d::Unit(load - 3));
      const Vector3d moment = couple + (-position).cross(force);  // about the section centroid
      for (int k = 0; k < 3; ++k) {
        B(k, load) = force.dot(axes[k]);
        B(3 + k, load) = moment.dot(axes[k]);
      }
    }
    return B.transpose() * H * B * R;
  };
  // 16 panels of 16 points integrate these trigonometric polynomials to rounding level.
  return test::integrate_matrix(integrand, 0.0, beam.arc_angle, 16, 16);
}

class CurvedBeamAngles : public ::testing::TestWithParam<double> {};

TEST_P(CurvedBeamAngles, MatchesCastiglianoQuadrature) {
  for (BeamTheory theory : {BeamTheory::euler_bernoulli, BeamTheory::timoshenko}) {
    for (const Section& section : {rectangle_section(0.020, 0.010), rectangle_section(0.008, 0.020),
                                   tube_section(0.02, 0.002), circle_section(0.012)}) {
      const CurvedBeam beam =
          make_curved_beam(0.15, GetParam() * kDegree, section, make_material(70e9, 0.33), theory);
      // Both sides are exact to rounding (~1e-15 relative); 1e-10 is the bar and leaves
      // room for cancellation in the small coupling terms.
      const Matrix6d closed_form = curved_beam_tip_compliance(beam);
      const Matrix6d quadrature = castigliano_compliance(beam);
      std::ostringstream text;
      text << test::diagonal_scaled_error(closed_form, quadrature);
      RecordProperty(to_string(theory) + "_" + to_string(section.shape), text.str());
      EXPECT_TRUE(test::near_diagonal_scaled(closed_form, quadrature, 1e-10))
          << GetParam() << " deg, " << to_string(theory) << ", " << to_string(section.shape);
    }
  }
}

TEST_P(CurvedBeamAngles, SymmetricPositiveDefinite) {
  for (BeamTheory theory : {BeamTheory::euler_bernoulli, BeamTheory::timoshenko}) {
    const Matrix6d C = curved_beam_tip_compliance(aluminium_link(GetParam() * kDegree, theory));
    ASSERT_TRUE(C.allFinite());  // LLT takes a NaN pivot for a success
    EXPECT_EQ((C - C.transpose()).cwiseAbs().maxCoeff(), 0.0);
    EXPECT_EQ(Eigen::LLT<Matrix6d>(C).info(), Eigen::Success);
  }
}

class PaperArcAngles : public ::testing::TestWithParam<double> {};

TEST_P(PaperArcAngles, DiscretisedFrameConvergesAtSecondOrder) {
  // A chain of N straight chords (tests/support/frame_fem): the chord polygon approximates the arc
  // to O(1/N^2), so the error must fall by 4 per halving and be below 1e-5 at N = 512.
  const CurvedBeam beam = aluminium_link(GetParam() * kDegree, BeamTheory::timoshenko);
  const Vector3d start(1.0, 0.0, 0.0);
  const Vector3d normal(0.0, 0.0, 1.0);
  const Matrix6d exact = curved_beam_global_tip_compliance(beam, {Vector3d::Zero(), start, normal});
  double previous = 0.0;
  for (int n : {64, 128, 256, 512}) {
    const Matrix6d fem = test::discretised_arc_tip_compliance(
        beam.radius, beam.arc_angle, start, normal, beam.section, beam.material, beam.theory, n);
    const double error = test::diagonal_scaled_error(fem, exact);
    if (previous > 0.0) {
      EXPECT_GT(previous / error, 3.6) << "N = " << n;
      EXPECT_LT(previous / error, 4.4) << "N = " << n;
    }
    previous = error;
  }
  EXPECT_LT(previous, 1e-5);
}

// The angles, and a very short and a reflex arc for the closed form itself.
INSTANTIATE_TEST_SUITE_P(Angles, CurvedBeamAngles,
                         ::testing::Values(30.0, 60.0, 90.0, 120.0, 170.0, 0.5, 250.0));
INSTANTIATE_TEST_SUITE_P(Angles, PaperArcAngles, ::testing::Values(30.0, 60.0, 90.0, 120.0, 170.0));

TEST(CurvedBeam, MacNealHarderCurvedCantilever) {
  // MacNeal and Harder, "A proposed standard set of problems to test finite element accuracy",
  // Finite Elements in Analysis and Design 1 (1985) 3-20, curved beam: 90 deg arc, inner radius
  // 4.12 in, outer 4.32 in, thickness 0.1 in, E = 1e7 psi, nu = 0.25, unit tip loads. Reference
  // tip deflections 0.08734 in (in plane, load along the tip's radial) and 0.5022 in (out of
  // plane). Inch-pound units throughout. Thin-beam theory omits the curvature correction of a
  // deep section (h/R = 0.047), so the issue allows 2 % in plane and 1 % out of plane.
  const CurvedBeam beam = make_curved_beam(4.22, kPi / 2.0, rectangle_section(0.2, 0.1),
                                           make_material(1e7, 0.25), BeamTheory::timoshenko);
  const Matrix6d C = curved_beam_tip_compliance(beam);
  EXPECT_NEAR(C(1, 1) / 0.08734, 1.0, 0.02);
  EXPECT_NEAR(C(2, 2) / 0.5022, 1.0, 0.01);
}

TEST(CurvedBeam, StraightLimitIsTheCantilever) {
  // At fixed length L = R alpha and R -> infinity the arc becomes a straight cantilever. Tip
  // frames: e1 = -x (into the link), e2 = y, e3 = -z, so the straight compliance is seen through
  // diag(-1, 1, -1). The curvature terms vanish like alpha: the largest, the in-plane coupling
  // C(u1, u2) ~ alpha L^3 / (8 E I), is alpha L sqrt(3 A / I) / 8 ~ 28 alpha of its diagonal
  // scale for this slender section, hence the bound 50 alpha.
  const double length = 0.3;
  const Section section = rectangle_section(0.012, 0.008);
  const Material material = make_material(200e9, 0.3);
  for (BeamTheory theory : {BeamTheory::euler_bernoulli, BeamTheory::timoshenko}) {
    const Matrix6d straight = rotate_6x6(
        straight_beam_tip_compliance(make_straight_beam(length, section, material, theory)),
        Eigen::Vector3d(-1.0, 1.0, -1.0).asDiagonal().toDenseMatrix());
    for (double alpha : {1e-2, 1e-4, 1e-7}) {
      const Matrix6d curved = curved_beam_tip_compliance(
          make_curved_beam(length / alpha, alpha, section, material, theory));
      EXPECT_TRUE(test::near_diagonal_scaled(curved, straight, 50.0 * alpha)) << alpha;
    }
    // The textbook numbers themselves: L^3 / (3 E I) (+ k L / (G A)) for the transverse load.
    const double expected_u2 =
        std::pow(length, 3) / (3.0 * 200e9 * section.inertia_normal) +
        (theory == BeamTheory::timoshenko ? 1.2 * length / (200e9 / 2.6 * section.area) : 0.0);
    const Matrix6d curved = curved_beam_tip_compliance(
        make_curved_beam(length / 1e-7, 1e-7, section, material, theory));
    EXPECT_NEAR(curved(1, 1) / expected_u2, 1.0, 1e-6);
  }
}

TEST(CurvedBeam, SeriesAndDirectFormulasMeetAtOneRadian) {
  // The s_k switch from their Taylor series to the direct formula at 1 rad: no jump.
  const Matrix6d below =
      curved_beam_tip_compliance(aluminium_link(1.0 - 1e-13, BeamTheory::timoshenko));
  const Matrix6d above =
      curved_beam_tip_compliance(aluminium_link(1.0 + 1e-13, BeamTheory::timoshenko));
  EXPECT_TRUE(test::near_diagonal_scaled(below, above, 1e-12));
}

TEST(CurvedBeam, PaperNotesTorsionExample) {
  // paper-notes.md: for a 20 x 10 mm rectangle J = 4.574e-9 m^4, not Iy + Iz = 8.333e-9.
  const Section s = rectangle_section(0.020, 0.010);
  EXPECT_NEAR(s.torsion_constant, 4.574e-9, 0.001e-9);
  EXPECT_NEAR(s.inertia_radial + s.inertia_normal, 8.333e-9, 0.001e-9);
}

TEST(CurvedBeam, GlobalPlacementIsFrameInvariant) {
  const CurvedBeam beam = aluminium_link(75.0 * kDegree, BeamTheory::timoshenko);
  const ArcPlacement placement{Vector3d::Zero(), Vector3d(1.0, 0.0, 0.0), Vector3d(0.0, 0.0, 1.0)};
  const Matrix3d R = rotation_about(Vector3d(0.3, -0.5, 0.8), 1.1);
  const ArcPlacement rotated{Vector3d::Zero(), R * placement.start_direction, R * placement.normal};
  const Matrix6d C = curved_beam_global_tip_compliance(beam, placement);
  const Matrix6d C_rotated = curved_beam_global_tip_compliance(beam, rotated);
  EXPECT_TRUE(test::near_diagonal_scaled(C_rotated, rotate_6x6(C, R), 1e-13));

  const Matrix3d frame = arc_tip_frame(beam, rotated);
  EXPECT_TRUE(test::near_max_relative(frame.transpose() * frame, Matrix3d::Identity(), 1e-15));
  EXPECT_NEAR(frame.determinant(), 1.0, 1e-15);
  const Vector3d tip = arc_tip_point(beam, rotated);
  const Vector3d start = arc_start_point(beam, rotated);
  EXPECT_NEAR((tip.normalized() - frame.col(1)).norm(), 0.0, 1e-15);  // e2 outward radial
  EXPECT_GT(frame.col(0).dot(start - tip), 0.0);                      // e1 into the link
  EXPECT_NEAR(frame.col(0).dot(tip), 0.0, 1e-15);                     // e1 tangent
}

TEST(CurvedBeam, RejectsNonPhysicalInput) {
  const Section s = rectangle_section(0.01, 0.01);
  const Material m = make_material(2e9, 0.37);
  EXPECT_THROW(make_curved_beam(-0.1, 1.0, s, m, BeamTheory::timoshenko), InvalidInput);
  EXPECT_THROW(make_curved_beam(0.1, 0.0, s, m, BeamTheory::timoshenko), InvalidInput);
  EXPECT_THROW(make_curved_beam(0.1, 2.0 * kPi, s, m, BeamTheory::timoshenko), InvalidInput);
  EXPECT_THROW(make_curved_beam(0.1, std::nan(""), s, m, BeamTheory::timoshenko), InvalidInput);
  const Section no_shear = custom_section(1e-4, 1e-9, 1e-9, 1e-9);
  EXPECT_THROW(make_curved_beam(0.1, 1.0, no_shear, m, BeamTheory::timoshenko), InvalidInput);
  EXPECT_NO_THROW(make_curved_beam(0.1, 1.0, no_shear, m, BeamTheory::euler_bernoulli));
}

}  // namespace
}  // namespace msa
