#include "msa/elements/flexible_link.hpp"

#include <Eigen/Cholesky>

#include "msa/errors.hpp"
#include "msa/spatial.hpp"

namespace msa {

void require_symmetric_positive_definite(const std::string& quantity, const Matrix6d& M) {
  const double scale = M.cwiseAbs().maxCoeff();
  if (!M.allFinite() || !(scale > 0.0)) {
    throw InvalidInput(quantity, "a finite non-zero symmetric positive definite 6x6 matrix",
                       "a zero or non-finite matrix");
  }
  // 1e-12: far above the rounding of a rotated matrix, far below any modelling asymmetry.
  if ((M - M.transpose()).cwiseAbs().maxCoeff() > 1e-12 * scale) {
    throw InvalidInput(quantity, "a symmetric 6x6 matrix", "an asymmetric one");
  }
  Eigen::LLT<Matrix6d> llt(M);
  if (llt.info() != Eigen::Success) {
    throw InvalidInput(quantity, "a positive definite 6x6 matrix", "an indefinite one");
  }
}

Matrix12d flexible_link_stiffness(const Matrix6d& compliance_at_j, const Vector3d& d_ij) {
  require_symmetric_positive_definite("link compliance", compliance_at_j);
  const Matrix6d K22 = compliance_at_j.llt().solve(Matrix6d::Identity());
  const Matrix6d D = rigid_transfer(d_ij);
  Matrix12d K;
  K.bottomRightCorner<6, 6>() = K22;
  K.bottomLeftCorner<6, 6>() = -K22 * D;
  K.topRightCorner<6, 6>() = K.bottomLeftCorner<6, 6>().transpose();
  K.topLeftCorner<6, 6>() = D.transpose() * K22 * D;
  return K;
}

Matrix6d end_compliance_from_stiffness(const Matrix12d& stiffness) {
  const Matrix6d K22 = stiffness.bottomRightCorner<6, 6>();
  return K22.llt().solve(Matrix6d::Identity());
}

}  // namespace msa
