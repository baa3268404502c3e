// The readings of a 6x6 stiffness (msa/engine/stiffness_matrix.hpp) against closed forms: a
// diagonal K and its rotations, rank-deficient K built from their null spaces, and the
// invariances they must have (units, frames).
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <Eigen/QR>
#include <algorithm>
#include <cmath>
#include <random>

#include "msa/constants.hpp"
#include "msa/engine/stiffness_matrix.hpp"
#include "msa/errors.hpp"

namespace msa::engine {
namespace {

Matrix6d diagonal(double t1, double t2, double t3, double r1, double r2, double r3) {
  Vector6d d;
  d << t1, t2, t3, r1, r2, r3;
  return d.asDiagonal();
}

// The same stiffness seen in axes turned by R (twists and wrenches both turn by diag(R, R)).
Matrix6d turned(const Matrix6d& K, const Matrix3d& R) {
  Matrix6d T = Matrix6d::Zero();
  T.topLeftCorner<3, 3>() = R;
  T.bottomRightCorner<3, 3>() = R;
  return T * K * T.transpose();
}

Matrix3d rotation(double a, const Vector3d& axis) {
  return Eigen::AngleAxisd(a, axis.normalized()).toRotationMatrix();
}

TEST(StiffnessMatrix, IndicesOfADiagonalStiffnessAreItsEntries) {
  const Matrix6d K = diagonal(3e5, 1e5, 2e5, 40.0, 10.0, 20.0);
  const StiffnessIndices indices = stiffness_indices(K);
  EXPECT_EQ(indices.translational_eigenvalues, Vector3d(1e5, 2e5, 3e5));
  EXPECT_EQ(indices.rotational_eigenvalues, Vector3d(10.0, 20.0, 40.0));
  // The worst deflections are the largest compliances: 1 / the smallest stiffnesses.
  EXPECT_DOUBLE_EQ(indices.worst_force_deflection, 1.0 / 1e5);
  EXPECT_DOUBLE_EQ(indices.worst_moment_deflection, 1.0 / 10.0);
  EXPECT_NEAR(std::abs(indices.translational_directions.col(0).dot(Vector3d::UnitY())), 1.0, 1e-15);
}

TEST(StiffnessMatrix, IndicesDoNotDependOnTheAxes) {
  const Matrix6d K = diagonal(3e5, 1e5, 2e5, 40.0, 10.0, 20.0);
  const Matrix3d R = rotation(0.7, Vector3d(1.0, -2.0, 0.5));
  const StiffnessIndices a = stiffness_indices(K);
  const StiffnessIndices b = stiffness_indices(turned(K, R));
  // Eigenvalues of a rotated symmetric 3x3: the same up to the eigen solver's rounding, a few
  // hundred ulps of the largest at most (1e-10 relative leaves a wide margin).
  EXPECT_LT((a.translational_eigenvalues - b.translational_eigenvalues).norm(), 1e-10 * 3e5);
  EXPECT_LT((a.rotational_eigenvalues - b.rotational_eigenvalues).norm(), 1e-10 * 40.0);
  EXPECT_NEAR(a.worst_force_deflection, b.worst_force_deflection, 1e-10 * 1e-5);
  EXPECT_NEAR(a.worst_moment_deflection, b.worst_moment_deflection, 1e-10 * 0.1);
  // The directions turn with the axes.
  EXPECT_NEAR(std::abs(b.rotational_directions.col(0).dot(R * Vector3d::UnitY())), 1.0, 1e-12);
}

// A coupled K (a diagonal stiffness seen from a point 0.3 m away: translations and rotations
// mix), where (K^-1)_tt is not (K_tt)^-1: the worst deflections against a search over unit
// forces and moments, each deflection computed by solving K dt = (F; 0) with a separate LU.
TEST(StiffnessMatrix, WorstDeflectionsOfACoupledStiffnessMatchADirectSearch) {
  const Matrix6d D = diagonal(3e5, 1e5, 2e5, 40.0, 10.0, 20.0);
  Matrix6d T = Matrix6d::Identity();  // twist at O from twist at p: dp_O = dp_p + p x dphi
  const Vector3d p(0.3, -0.1, 0.2);
  Matrix3d P;
  P << 0, -p.z(), p.y(), p.z(), 0, -p.x(), -p.y(), p.x(), 0;
  T.topRightCorner<3, 3>() = P;
  const Matrix6d K = T.transpose() * D * T;
  const StiffnessIndices indices = stiffness_indices(K);
  const Matrix3d coupled = K.inverse().topLeftCorner<3, 3>();
  const Matrix3d uncoupled = K.topLeftCorner<3, 3>().inverse();
  ASSERT_GT((coupled - uncoupled).norm(), 0.1 * uncoupled.norm());  // really coupled
  const Eigen::FullPivLU<Matrix6d> lu(K);
  double worst_force = 0.0, worst_moment = 0.0;
  // Directions on a fine latitude-longitude grid of the unit sphere; the maximum of a quadratic
  // form over it is within (1 - cos(step))^-1 ~ 2e-5 of the true maximum at 0.4 deg spacing.
  const int n = 450;
  for (int a = 0; a <= n; ++a) {
    const double theta = kPi * a / n;
    for (int b = 0; b < 2 * n; ++b) {
      const double phi = kPi * b / n;
      const Vector3d u(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi),
                       std::cos(theta));
      Vector6d force = Vector6d::Zero(), moment = Vector6d::Zero();
      force.head<3>() = u;
      moment.tail<3>() = u;
      worst_force = std::max(worst_force, lu.solve(force).head<3>().norm());
      worst_moment = std::max(worst_moment, lu.solve(moment).tail<3>().norm());
    }
  }
  EXPECT_NEAR(indices.worst_force_deflection, worst_force, 1e-4 * worst_force);
  EXPECT_NEAR(indices.worst_moment_deflection, worst_moment, 1e-4 * worst_moment);
  EXPECT_GE(indices.worst_force_deflection, worst_force * (1.0 - 1e-12));  // the search is below
}

TEST(StiffnessMatrix, DeflectionSolvesTheStiffnessEquation) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Matrix6d A;
  for (int i = 0; i < 36; ++i) {
    A(i) = u(rng);
  }
  const Matrix6d K = A * A.transpose() + 0.5 * Matrix6d::Identity();
  Vector6d W;
  for (int i = 0; i < 6; ++i) {
    W(i) = u(rng);
  }
  const Vector6d dt = output_deflection(K, W);
  // K dt = W to the rounding of a 6x6 Cholesky solve (cond(K) < 1e3 here).
  EXPECT_LT((K * dt - W).norm(), 1e-12 * W.norm() * K.norm());
  EXPECT_THROW(output_deflection(diagonal(1, 1, 1, 1, 1, 0), W), SingularConfiguration);
  EXPECT_THROW(stiffness_indices(diagonal(1, 1, 1, 1, 1, -1)), SingularConfiguration);
}

// K = sum of k_i a_i a_i^T over r < 6 random directions has rank r, and its null space is the
// orthogonal complement of the a_i, whatever the units (translations scaled by 1e6).
TEST(StiffnessMatrix, RankAndNullSpaceOfDeficientStiffnesses) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int r = 0; r <= 6; ++r) {
    Matrix6d K = Matrix6d::Zero();
    Eigen::Matrix<double, 6, Eigen::Dynamic> directions(6, r);
    for (int i = 0; i < r; ++i) {
      Vector6d a;
      for (int k = 0; k < 6; ++k) {
        a(k) = u(rng);
      }
      directions.col(i) = a;
      K += (1.0 + 10.0 * (u(rng) + 1.0)) * a * a.transpose();
    }
    Vector6d units;
    units << 1e6, 1e6, 1e6, 1.0, 1.0, 1.0;  // N/m next to N m/rad
    const Matrix6d scaled = units.asDiagonal() * K * units.asDiagonal();
    for (const bool is_scaled : {false, true}) {
      const Matrix6d& M = is_scaled ? scaled : K;
      if (r == 0) {
        continue;  // the zero matrix: no scale to judge a rank against
      }
      EXPECT_EQ(stiffness_rank(M), r) << r;
      const Matrix6Xd N = stiffness_null_space(M);
      ASSERT_EQ(N.cols(), 6 - r);
      // A basis: independent columns (rank 6 - r, judged on the unit columns).
      if (N.cols() > 0) {
        EXPECT_EQ(Eigen::FullPivLU<Eigen::MatrixXd>(Eigen::MatrixXd(N)).rank(), 6 - r);
      }
      for (int k = 0; k < N.cols(); ++k) {
        EXPECT_NEAR(N.col(k).norm(), 1.0, 1e-12);
        // M n = 0 relative to M's size: the null space is exact to the SVD's rounding.
        EXPECT_LT((M * N.col(k)).norm(), 1e-9 * M.norm()) << r;
        // K = sum k_i a_i a_i^T (k_i > 0): K x = 0 exactly when every a_i . x = 0, and the
        // scaled M = U K U has the null space U^-1 of K's: a_i . (U n) = 0.
        const Vector6d x = is_scaled ? Vector6d(units.asDiagonal() * N.col(k)) : N.col(k);
        EXPECT_LT((directions.transpose() * x).norm(), 1e-8 * x.norm()) << r;
      }
    }
    if (r < 6) {
      EXPECT_THROW(require_nonsingular_stiffness(K, "no leg resists"), SingularConfiguration);
    } else {
      EXPECT_NO_THROW(require_nonsingular_stiffness(K, "no leg resists"));
    }
  }
}

TEST(StiffnessMatrix, TheSingularVerdictNamesWhatResists) {
  try {
    require_nonsingular_stiffness(diagonal(1, 1, 1, 1, 1, 0), "nothing resists");
    FAIL();
  } catch (const SingularConfiguration& error) {
    EXPECT_EQ(std::string(error.what())
                  .rfind("K_C is singular: the pose has a motion that "
                         "nothing resists (a pivot",
                         0),
              0u)
        << error.what();
  }
}

}  // namespace
}  // namespace msa::engine
