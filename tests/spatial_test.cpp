// Spatial algebra: identities of the rigid transfer (eq. M2), transport (M3), the ordering swap.
#include "msa/spatial.hpp"

#include <gtest/gtest.h>

#include "support/matchers.hpp"

namespace msa {
namespace {

TEST(Spatial, SkewIsTheCrossProduct) {
  const Vector3d v(0.3, -1.2, 2.5);
  const Vector3d a(-0.7, 0.4, 1.1);
  EXPECT_TRUE(test::near_max_relative(skew(v) * a, v.cross(a), 1e-15));
  EXPECT_TRUE(test::near_max_relative(skew(v).transpose(), -skew(v), 0.0));
}

TEST(Spatial, RigidTransferMovesARigidBody) {
  // A rigid body rotating by a small dphi about A: point B moves by dphi x (p_B - p_A).
  const Vector3d d(0.2, -0.5, 0.9);
  Vector6d t_A;
  t_A << 1e-3, 2e-3, -1e-3, 0.01, -0.02, 0.03;
  const Vector6d t_B = rigid_transfer(d) * t_A;
  EXPECT_TRUE(
      test::near_max_relative(t_B.head<3>(), t_A.head<3>() + t_A.tail<3>().cross(d), 1e-15));
  EXPECT_EQ(t_B.tail<3>(), t_A.tail<3>());
  // Composition and inverse.
  const Vector3d e(-0.4, 0.1, 0.3);
  EXPECT_TRUE(
      test::near_max_relative(rigid_transfer(d) * rigid_transfer(e), rigid_transfer(d + e), 1e-15));
  EXPECT_TRUE(
      test::near_max_relative(rigid_transfer(d) * rigid_transfer(-d), Matrix6d::Identity(), 0.0));
  // Power is preserved: t_B . W_B = t_A . (D^T W_B).
  Vector6d W_B;
  W_B << 3.0, -1.0, 2.0, 0.5, 0.2, -0.1;
  EXPECT_NEAR(t_B.dot(W_B), t_A.dot(rigid_transfer(d).transpose() * W_B), 1e-15);
}

TEST(Spatial, TransportOfComplianceAndStiffnessAgree) {
  Matrix6d M = Matrix6d::Random();
  const Matrix6d C = M * M.transpose() + Matrix6d::Identity();
  const Vector3d d(0.3, 0.1, -0.2);
  EXPECT_TRUE(test::near_max_relative(transport_stiffness(C.inverse(), d),
                                      transport_compliance(C, d).inverse(), 1e-12));
}

TEST(Spatial, RotationFirstToTranslationFirst) {
  // Paper ordering (theta; u): entry (theta1, u3) = (0, 5) must land at (u3, theta1) = (2, 3).
  Matrix6d paper = Matrix6d::Zero();
  paper(0, 5) = 7.0;
  paper(3, 3) = 2.0;  // u1 u1
  paper(1, 1) = 5.0;  // theta2 theta2
  const Matrix6d ours = rotation_first_to_translation_first(paper);
  EXPECT_EQ(ours(3, 2), 7.0);
  EXPECT_EQ(ours(0, 0), 2.0);
  EXPECT_EQ(ours(4, 4), 5.0);
  EXPECT_EQ(ours.cwiseAbs().sum(), 14.0);
  // It is an involution.
  const Matrix6d random = Matrix6d::Random();
  EXPECT_EQ(rotation_first_to_translation_first(rotation_first_to_translation_first(random)),
            random);
}

TEST(Spatial, RotationsAreRightHanded) {
  const double a = 0.3;
  EXPECT_TRUE(test::near_max_relative(rotation_z(a) * Vector3d::UnitX(),
                                      Vector3d(std::cos(a), std::sin(a), 0.0), 1e-15));
  EXPECT_TRUE(test::near_max_relative(rotation_x(a) * Vector3d::UnitY(),
                                      Vector3d(0.0, std::cos(a), std::sin(a)), 1e-15));
  EXPECT_TRUE(test::near_max_relative(rotation_y(a) * Vector3d::UnitZ(),
                                      Vector3d(std::sin(a), 0.0, std::cos(a)), 1e-15));
  const Matrix3d R = rotation_about(Vector3d(1, 2, 3), 0.7);
  Matrix6d K = Matrix6d::Random();
  K = K * K.transpose();
  EXPECT_TRUE(test::near_max_relative(rotate_6x6(rotate_6x6(K, R), R.transpose()), K, 1e-14));
}

}  // namespace
}  // namespace msa
