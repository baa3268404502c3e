#pragma once
/// @file
/// The fixed-size Eigen types used throughout msa, declared once (docs/conventions.md).
///
/// 6-vectors are translation first: a deflection (twist) is (dp; dphi) in (m; rad), a wrench is
/// (F; M) in (N; N m). Their product t^T W is work (J).

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace msa {

using Vector3d = Eigen::Vector3d;
using Matrix3d = Eigen::Matrix3d;
using Vector6d = Eigen::Matrix<double, 6, 1>;
using Matrix6d = Eigen::Matrix<double, 6, 6>;
using Matrix12d = Eigen::Matrix<double, 12, 12>;
using VectorXd = Eigen::VectorXd;
using MatrixXd = Eigen::MatrixXd;

/// A set of at most six 6-vectors stored as columns, without heap allocation
/// (e.g. the free twists of a joint).
using Matrix6Xd = Eigen::Matrix<double, 6, Eigen::Dynamic, Eigen::ColMajor, 6, 6>;
/// A square matrix of size at most 6 without heap allocation (e.g. a joint's stiffness).
using MatrixUpTo6d = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::ColMajor, 6, 6>;

}  // namespace msa
