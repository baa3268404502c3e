// Selection matrices of the joints (eqs. M13-M14).
#include "msa/elements/joint.hpp"

#include <gtest/gtest.h>

#include "msa/errors.hpp"
#include "support/matchers.hpp"

namespace msa {
namespace {

void expect_complementary(const Joint& joint, int free) {
  const auto lambda_r = constrained_selection(joint);
  EXPECT_EQ(joint.free_count(), free);
  EXPECT_EQ(lambda_r.rows(), 6 - free);
  // lambda_r S = 0 and lambda_r lambda_r^T = I: the constrained directions are exactly the
  // complement of the free ones.
  if (free > 0 && free < 6) {
    EXPECT_LT((lambda_r * joint.free_twists).cwiseAbs().maxCoeff(), 1e-15);
  }
  EXPECT_TRUE(test::near_max_relative(lambda_r * lambda_r.transpose(),
                                      MatrixXd::Identity(6 - free, 6 - free), 1e-15));
}

TEST(Joint, SelectionMatricesAreComplementary) {
  const Vector3d axis = Vector3d(1, 2, 2) / 3.0;
  expect_complementary(rigid_joint(), 0);
  expect_complementary(revolute_joint(axis, 10.0), 1);
  expect_complementary(prismatic_joint(axis), 1);
  expect_complementary(universal_joint(axis, Vector3d::UnitX()), 2);
  expect_complementary(spherical_joint(), 3);
  // The revolute's free twist is a pure rotation about its axis (lambda^e of eq. 5).
  const Joint r = revolute_joint(Vector3d(0, 0, 2), 5.0);
  Vector6d expected;
  expected << 0, 0, 0, 0, 0, 1;
  EXPECT_EQ(Vector6d(r.free_twists.col(0)), expected);
  EXPECT_TRUE(r.is_elastic());
  EXPECT_FALSE(revolute_joint(Vector3d::UnitZ()).is_elastic());
}

TEST(Joint, RejectsBadAxes) {
  EXPECT_THROW(revolute_joint(Vector3d::Zero()), InvalidInput);
  EXPECT_THROW(revolute_joint(Vector3d::UnitX(), -1.0), InvalidInput);
  EXPECT_THROW(universal_joint(Vector3d::UnitX(), -Vector3d::UnitX()), InvalidInput);
}

}  // namespace
}  // namespace msa
