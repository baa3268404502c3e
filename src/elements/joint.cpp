#include "msa/elements/joint.hpp"

#include <Eigen/QR>
#include <cmath>

#include "msa/errors.hpp"

namespace msa {

namespace {

Vector3d unit_axis(const Vector3d& axis, const char* quantity) {
  const double norm = axis.norm();
  if (!axis.allFinite() || !(norm > 0.0)) {
    throw InvalidInput(quantity, "a finite non-zero axis vector", "a zero or non-finite vector");
  }
  return axis / norm;
}

Joint make_joint(JointKind kind, const Matrix6Xd& free_twists, double stiffness) {
  if (!std::isfinite(stiffness) || stiffness < 0.0) {
    throw InvalidInput("joint stiffness", "a finite value >= 0", format_value(stiffness));
  }
  Joint joint;
  joint.kind = kind;
  joint.free_twists = free_twists;
  const Eigen::Index p = free_twists.cols();
  joint.stiffness = MatrixUpTo6d::Identity(p, p) * stiffness;
  return joint;
}

}  // namespace

std::string to_string(JointKind kind) {
  switch (kind) {
    case JointKind::rigid:
      return "rigid";
    case JointKind::revolute:
      return "revolute";
    case JointKind::prismatic:
      return "prismatic";
    case JointKind::universal:
      return "universal";
    case JointKind::spherical:
      return "spherical";
  }
  return "unknown";
}

Joint rigid_joint() {
  return make_joint(JointKind::rigid, Matrix6Xd(6, 0), 0.0);
}

Joint revolute_joint(const Vector3d& axis, double stiffness) {
  Matrix6Xd S = Matrix6Xd::Zero(6, 1);
  S.block<3, 1>(3, 0) = unit_axis(axis, "revolute axis");
  return make_joint(JointKind::revolute, S, stiffness);
}

Joint prismatic_joint(const Vector3d& axis, double stiffness) {
  Matrix6Xd S = Matrix6Xd::Zero(6, 1);
  S.block<3, 1>(0, 0) = unit_axis(axis, "prismatic axis");
  return make_joint(JointKind::prismatic, S, stiffness);
}

Joint universal_joint(const Vector3d& axis_1, const Vector3d& axis_2) {
  const Vector3d a = unit_axis(axis_1, "universal axis 1");
  const Vector3d b = unit_axis(axis_2, "universal axis 2");
  if (a.cross(b).norm() < 1e-9) {
    throw InvalidInput("universal axes", "two non-parallel axes", "parallel axes");
  }
  Matrix6Xd S = Matrix6Xd::Zero(6, 2);
  S.block<3, 1>(3, 0) = a;
  S.block<3, 1>(3, 1) = b;
  return make_joint(JointKind::universal, S, 0.0);
}

Joint spherical_joint() {
  Matrix6Xd S = Matrix6Xd::Zero(6, 3);
  S.bottomRows<3>().setIdentity();
  return make_joint(JointKind::spherical, S, 0.0);
}

Eigen::Matrix<double, Eigen::Dynamic, 6, Eigen::RowMajor, 6, 6> constrained_selection(
    const Joint& joint) {
  // The last 6 - p columns of the full Q of a QR factorisation of S span the orthogonal complement
  // of span(S); they are orthonormal.
  const Eigen::Index p = joint.free_twists.cols();
  Matrix6d Q = Matrix6d::Identity();
  if (p > 0) {
    Eigen::HouseholderQR<Matrix6Xd> qr(joint.free_twists);
    Q = qr.householderQ() * Matrix6d::Identity();
  }
  return Q.rightCols(6 - p).transpose();
}

}  // namespace msa
