// The straight frame element: textbook 12x12 (eq. M11) against the cantilever closed form (M12)
// and the compliance-to-stiffness construction of the flexible link (M10).
#include "msa/elements/straight_beam.hpp"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

#include "msa/elements/flexible_link.hpp"
#include "msa/spatial.hpp"
#include "support/matchers.hpp"

namespace msa {
namespace {

StraightBeam steel_beam(BeamTheory theory) {
  return make_straight_beam(0.7, rectangle_section(0.03, 0.012), make_material(210e9, 0.3), theory);
}

Eigen::Matrix<double, 12, 6> rigid_body_modes(const Vector3d& d_ij) {
  Eigen::Matrix<double, 12, 6> modes;
  modes.topRows<6>().setIdentity();
  modes.bottomRows<6>() = rigid_transfer(d_ij);
  return modes;
}

TEST(StraightBeam, CantileverComplianceIsInverseOfK22) {
  for (BeamTheory theory : {BeamTheory::euler_bernoulli, BeamTheory::timoshenko}) {
    const StraightBeam beam = steel_beam(theory);
    const Matrix12d K = straight_beam_local_stiffness(beam);
    // Two independent closed forms; they agree to rounding (the 6x6 inverse loses ~cond * eps).
    EXPECT_TRUE(test::near_diagonal_scaled(end_compliance_from_stiffness(K),
                                           straight_beam_tip_compliance(beam), 1e-12));
  }
}

TEST(StraightBeam, TextbookStiffnessEqualsFlexibleLinkConstruction) {
  for (BeamTheory theory : {BeamTheory::euler_bernoulli, BeamTheory::timoshenko}) {
    const StraightBeam beam = steel_beam(theory);
    const Matrix12d from_compliance = flexible_link_stiffness(straight_beam_tip_compliance(beam),
                                                              Vector3d(beam.length, 0.0, 0.0));
    EXPECT_TRUE(
        test::near_diagonal_scaled(from_compliance, straight_beam_local_stiffness(beam), 1e-11));
  }
}

TEST(StraightBeam, EulerBernoulliTextbookEntries) {
  const StraightBeam beam = steel_beam(BeamTheory::euler_bernoulli);
  const Matrix12d K = straight_beam_local_stiffness(beam);
  const double L = beam.length;
  const double EI = 210e9 * beam.section.inertia_normal;
  EXPECT_NEAR(K(1, 1) / (12.0 * EI / (L * L * L)), 1.0, 1e-15);
  EXPECT_NEAR(K(5, 5) / (4.0 * EI / L), 1.0, 1e-15);
  EXPECT_NEAR(K(5, 11) / (2.0 * EI / L), 1.0, 1e-15);
  EXPECT_NEAR(K(0, 0) / (210e9 * beam.section.area / L), 1.0, 1e-15);
}

TEST(StraightBeam, SymmetricPsdWithRigidBodyNullSpace) {
  const StraightBeam beam = steel_beam(BeamTheory::timoshenko);
  const Matrix3d frame =
      straight_beam_frame(Vector3d(0.1, 0.2, 0.3), Vector3d(0.5, -0.1, 0.6), Vector3d(0, 0, 1));
  const Matrix12d K = straight_beam_global_stiffness(beam, frame);
  EXPECT_LT((K - K.transpose()).cwiseAbs().maxCoeff(), 1e-12 * K.cwiseAbs().maxCoeff());
  const Eigen::Matrix<double, 12, 6> modes = rigid_body_modes(frame.col(0) * beam.length);
  EXPECT_LT((K * modes).cwiseAbs().maxCoeff(), 1e-9 * K.cwiseAbs().maxCoeff());
  Eigen::SelfAdjointEigenSolver<Matrix12d> eigen(K);
  const double largest = eigen.eigenvalues().maxCoeff();
  int zero = 0;
  for (int k = 0; k < 12; ++k) {
    EXPECT_GT(eigen.eigenvalues()(k), -1e-12 * largest);
    zero += eigen.eigenvalues()(k) < 1e-12 * largest ? 1 : 0;
  }
  EXPECT_EQ(zero, 6);
  // Frame invariance: same spectrum as in local axes.
  Eigen::SelfAdjointEigenSolver<Matrix12d> local(straight_beam_local_stiffness(beam));
  EXPECT_TRUE(test::near_max_relative(eigen.eigenvalues(), local.eigenvalues(), 1e-12));
}

TEST(StraightBeam, RejectsBadInput) {
  const Section s = rectangle_section(0.01, 0.01);
  const Material m = make_material(70e9, 0.33);
  EXPECT_THROW(make_straight_beam(0.0, s, m, BeamTheory::timoshenko), InvalidInput);
  EXPECT_THROW(straight_beam_frame(Vector3d::Zero(), Vector3d::Zero(), Vector3d::UnitY()),
               InvalidInput);
  EXPECT_THROW(straight_beam_frame(Vector3d::Zero(), Vector3d::UnitX(), Vector3d::UnitX()),
               InvalidInput);
}

}  // namespace
}  // namespace msa
