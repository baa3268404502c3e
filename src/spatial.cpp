#include "msa/spatial.hpp"

#include <cmath>

#include "msa/constants.hpp"

namespace msa {

double wrap_angle(double angle) {
  double wrapped = std::remainder(angle, 2.0 * kPi);  // in [-pi, pi]
  if (wrapped <= -kPi) {
    wrapped += 2.0 * kPi;
  }
  return wrapped;
}

Matrix3d skew(const Vector3d& v) {
  Matrix3d S;
  S << 0.0, -v.z(), v.y(),  //
      v.z(), 0.0, -v.x(),   //
      -v.y(), v.x(), 0.0;
  return S;
}

Matrix6d rigid_transfer(const Vector3d& d) {
  // dp_B = dp_A + dphi x d = dp_A + [d]x^T dphi (small rotations).
  Matrix6d D = Matrix6d::Identity();
  D.topRightCorner<3, 3>() = skew(d).transpose();
  return D;
}

Matrix6d block_rotation(const Matrix3d& R_GF) {
  Matrix6d T = Matrix6d::Zero();
  T.topLeftCorner<3, 3>() = R_GF;
  T.bottomRightCorner<3, 3>() = R_GF;
  return T;
}

Matrix6d transport_compliance(const Matrix6d& C_A, const Vector3d& d) {
  const Matrix6d D = rigid_transfer(d);
  return D * C_A * D.transpose();
}

Matrix6d transport_stiffness(const Matrix6d& K_A, const Vector3d& d) {
  // D(d)^-1 = D(-d).
  const Matrix6d D_inverse = rigid_transfer(-d);
  return D_inverse.transpose() * K_A * D_inverse;
}

Matrix6d rotate_6x6(const Matrix6d& M_F, const Matrix3d& R_GF) {
  const Matrix6d T = block_rotation(R_GF);
  return T * M_F * T.transpose();
}

Matrix6d rotation_first_to_translation_first(const Matrix6d& M_rotation_first) {
  Matrix6d M;
  M.topLeftCorner<3, 3>() = M_rotation_first.bottomRightCorner<3, 3>();
  M.topRightCorner<3, 3>() = M_rotation_first.bottomLeftCorner<3, 3>();
  M.bottomLeftCorner<3, 3>() = M_rotation_first.topRightCorner<3, 3>();
  M.bottomRightCorner<3, 3>() = M_rotation_first.topLeftCorner<3, 3>();
  return M;
}

Matrix3d rotation_x(double angle) {
  return Eigen::AngleAxisd(angle, Vector3d::UnitX()).toRotationMatrix();
}
Matrix3d rotation_y(double angle) {
  return Eigen::AngleAxisd(angle, Vector3d::UnitY()).toRotationMatrix();
}
Matrix3d rotation_z(double angle) {
  return Eigen::AngleAxisd(angle, Vector3d::UnitZ()).toRotationMatrix();
}
Matrix3d rotation_about(const Vector3d& axis, double angle) {
  return Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix();
}

}  // namespace msa
