#pragma once
/// @file
/// Joints through their selection matrices (docs/model.md, eqs. M13-M14; the paper's eqs. (5),
/// (6)).
///
/// A joint between nodes i and j at the same point allows the relative twists in the span of its
/// free twists S (6 x p, unit columns, global axes). The paper's lambda^p (lambda^e for an actuated
/// joint) is S^T; its lambda^r is R^T with R (6 x (6-p)) an orthonormal basis of the complement of
/// span(S). An elastic joint resists the free motion with a p x p stiffness K_e (N m/rad or N/m);
/// a passive joint has K_e = 0.

#include <string>

#include "msa/types.hpp"

namespace msa {

enum class JointKind { rigid, revolute, prismatic, universal, spherical };

std::string to_string(JointKind kind);

struct Joint {
  JointKind kind = JointKind::rigid;
  Matrix6Xd free_twists;   ///< S, 6 x p, global axes
  MatrixUpTo6d stiffness;  ///< K_e, p x p, zero for a passive joint

  int free_count() const { return static_cast<int>(free_twists.cols()); }
  bool is_elastic() const { return stiffness.size() > 0 && stiffness.cwiseAbs().maxCoeff() > 0.0; }
};

/// A weld: no relative motion (p = 0).
Joint rigid_joint();
/// Rotation about the unit axis (global). Stiffness in N m/rad, 0 for passive.
Joint revolute_joint(const Vector3d& axis, double stiffness = 0.0);
/// Translation along the unit axis (global). Stiffness in N/m, 0 for passive.
Joint prismatic_joint(const Vector3d& axis, double stiffness = 0.0);
/// Rotations about two non-parallel axes (global); passive.
Joint universal_joint(const Vector3d& axis_1, const Vector3d& axis_2);
/// All three rotations; passive.
Joint spherical_joint();

/// lambda^r of eq. (6): an orthonormal basis of the complement of span(S), as rows ((6-p) x 6).
Eigen::Matrix<double, Eigen::Dynamic, 6, Eigen::RowMajor, 6, 6> constrained_selection(
    const Joint& joint);

}  // namespace msa
