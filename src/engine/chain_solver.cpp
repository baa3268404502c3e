// The structured solver (eq. M17): compliances summed at the output node, passive joints removed
// by a rank-p update. Fixed-size 6x6 arithmetic, no heap allocation.
#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

#include "msa/engine/stiffness.hpp"
#include "msa/errors.hpp"
#include "msa/spatial.hpp"

namespace msa::engine {

namespace {

// Whether the p x p matrix M (p <= 6) is numerically non-singular, judged on its unit-diagonal
// scaling M_ij / sqrt(M_ii M_jj) so that the verdict does not depend on units: 1e-10 is far above
// rounding (1e-16) and far below any pair of distinct joint axes.
bool is_well_conditioned(const MatrixUpTo6d& M) {
  const Eigen::Index p = M.rows();
  Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 6, 1> scale(p);
  for (Eigen::Index i = 0; i < p; ++i) {
    if (!(M(i, i) > 0.0)) {
      return false;
    }
    scale(i) = 1.0 / std::sqrt(M(i, i));
  }
  const MatrixUpTo6d scaled = scale.asDiagonal() * M * scale.asDiagonal();
  Eigen::SelfAdjointEigenSolver<MatrixUpTo6d> eigen(scaled, Eigen::EigenvaluesOnly);
  return eigen.eigenvalues().minCoeff() > 1e-10;
}

}  // namespace

Matrix6d cartesian_stiffness_fast(const Model& model) {
  const Vector3d& p_out = model.position(model.output_node());
  Matrix6d compliance = Matrix6d::Zero();  // of the elastic chain at the output node
  int free_count = 0;
  // Free twists of the passive joints at the output node.
  Eigen::Matrix<double, 6, 12> passive = Eigen::Matrix<double, 6, 12>::Zero();

  for (int k = 0; k < model.element_count(); ++k) {
    const ElementKind& kind = model.element(k).kind;
    if (const auto* link = std::get_if<FlexibleLink>(&kind)) {
      compliance +=
          transport_compliance(link->compliance_at_second_node, p_out - model.position(k + 1));
    } else if (const auto* joint = std::get_if<JointElement>(&kind)) {
      const int p = joint->free_count();
      if (p == 0) {
        continue;
      }
      const Matrix6d D = rigid_transfer(p_out - model.position(k));
      const Matrix6Xd S = D * joint->free_twists;
      if (joint->is_elastic()) {
        const MatrixUpTo6d joint_compliance =
            joint->stiffness.llt().solve(MatrixUpTo6d::Identity(p, p));
        compliance += S * joint_compliance * S.transpose();
      } else {
        if (free_count + p > 12) {
          throw SingularConfiguration("the chain has more passive freedoms than it can condense");
        }
        passive.middleCols(free_count, p) = S;
        free_count += p;
      }
    }
  }
  compliance = 0.5 * (compliance + compliance.transpose());
  Eigen::LLT<Matrix6d> llt(compliance);
  if (llt.info() != Eigen::Success) {
    throw SingularConfiguration(
        "the chain is rigid in some direction (no flexible element or elastic joint acts there)");
  }
  const Matrix6d K0 = llt.solve(Matrix6d::Identity());
  if (free_count == 0) {
    return K0;
  }
  if (free_count > 6) {
    throw SingularConfiguration("the passive joints of the chain are dependent");
  }
  const Matrix6Xd S = passive.leftCols(free_count);
  const Matrix6Xd K0_S = K0 * S;
  const MatrixUpTo6d M = S.transpose() * K0_S;
  if (!is_well_conditioned(M)) {
    throw SingularConfiguration("the passive joints of the chain are dependent");
  }
  const Matrix6d K = K0 - K0_S * M.llt().solve(K0_S.transpose());
  return 0.5 * (K + K.transpose());
}

}  // namespace msa::engine
