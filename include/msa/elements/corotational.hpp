#pragma once
/// @file
/// A flexible element for large displacements and rotations with small strains: the
/// co-rotational formulation (docs/model.md, section 8: M40-M43).
///
/// The element's rigid motion is carried by a frame that follows it (its chord and the mean of
/// its end triads); what is left, the deformation seen in that frame, is small and is resisted by
/// the element's linear stiffness. Any linear element works: a straight beam (M11) or a curved
/// link's exact stiffness (eq. 3 through M10), so a curved link split into n arcs keeps its exact
/// linear stiffness at rest for every n, and only the large rotation of each arc is approximated
/// by the frame.
///
/// Node states are the position and the rotation from rest (R = I at rest). Increments are
/// spatial: dp in global axes and R <- exp([dphi]x) R with dphi in global axes, so that the
/// generalised forces conjugate to (dp; dphi) are the force and the moment (F; M), global axes,
/// at the node, as everywhere else in msa (translation first).

#include <string>

#include "msa/types.hpp"

namespace msa {

using Vector12d = Eigen::Matrix<double, 12, 1>;

/// The element at rest: its linear stiffness in local axes and the local axes themselves.
struct CorotationalElement {
  /// Free-free 12x12 stiffness in the local axes at rest, per end (translation; rotation).
  Matrix12d local_stiffness;
  /// The local axes at rest, as the columns of R_global_local: x along the chord from the first
  /// node to the second, y normal to it (from a hint), z = x cross y.
  Matrix3d rest_frame;
  double rest_length = 0.0;  ///< chord length at rest, m
  /// An element of no length (M41a, make_point_spring_element): no chord, its frame the ends'
  /// mean rotation, six deformations resisted by point_stiffness.
  bool zero_length = false;
  /// Its stiffness on the deformations (relative translation; relative rotation) in the frame.
  Matrix6d point_stiffness = Matrix6d::Zero();
  /// Its chord at rest (global axes, m), within rounding of zero.
  Vector3d rest_chord = Vector3d::Zero();
};

/// Builds the element from its free-free stiffness in global axes at rest (symmetric, with the
/// rigid motions in its null space) and its end points. `y_hint` must not be parallel to the
/// chord. Throws InvalidInput for coincident ends or a parallel hint.
CorotationalElement make_corotational_element(const Matrix12d& global_stiffness,
                                              const Vector3d& p_i, const Vector3d& p_j,
                                              const Vector3d& y_hint);

/// An element of no length (M41a): a spring between two coincident points (a compliant mount),
/// from its free-free stiffness in global axes at rest and its chord (zero, or within rounding of
/// it). Its frame is the mean of its ends' rotations, so it needs no chord; at rest its tangent
/// is `global_stiffness`.
CorotationalElement make_point_spring_element(const Matrix12d& global_stiffness,
                                              const Vector3d& chord);

/// A node's state: where it is and how it has rotated since rest.
struct NodeState {
  Vector3d position = Vector3d::Zero();
  Matrix3d rotation = Matrix3d::Identity();
};

/// An element's end fixed to a rigid body (docs/model.md, M30): the body's state (that of its
/// reference node) and the end's offset from the reference at rest (global axes, m). The end
/// moves with the body, x = x_ref + R d0 and R_end = R, so the element's derivatives are those of
/// the body's state. A node that is its own body has offset zero.
struct BodyEnd {
  NodeState body;
  Vector3d offset = Vector3d::Zero();
};

/// The element's strain energy, its internal force and its tangent at a state (M41-M43).
struct CorotationalResponse {
  double energy = 0.0;  ///< J
  /// The generalised forces (F_i; M_i; F_j; M_j), global axes at the nodes: the work-conjugates
  /// of the spatial increments (dp_i; dphi_i; dp_j; dphi_j), i.e. the wrenches the element
  /// needs applied at its nodes to stay in this state.
  Vector12d internal_force = Vector12d::Zero();
  /// d internal_force / d (dp_i; dphi_i; dp_j; dphi_j): material part plus geometric part. At rest
  /// it is the linear stiffness in global axes. Away from rest its rotation blocks are not
  /// symmetric (spatial increments of rotations do not commute, M43).
  Matrix12d tangent = Matrix12d::Zero();
  /// The largest rotation of an end relative to the element's frame (rad): a measure of how far
  /// the element is from the small deformations its linear stiffness assumes.
  double largest_local_rotation = 0.0;
};

/// Throws InvalidInput when an end has rotated by more than 150 deg relative to the element's
/// frame (the rotation's logarithm loses precision near 180 deg): the element must be split.
CorotationalResponse corotational_response(const CorotationalElement& element, const NodeState& i,
                                           const NodeState& j);

/// The same with the ends on rigid bodies: forces and tangent are those of the bodies' states,
/// (F; M about the body's reference node) and d/d(dp_ref; dphi_ref).
CorotationalResponse corotational_response(const CorotationalElement& element, const BodyEnd& i,
                                           const BodyEnd& j);

/// The rotation vector (axis times angle, rad) of a rotation matrix, for angles below 180 deg.
Vector3d rotation_vector(const Matrix3d& R);

/// The rotation matrix exp([phi]x) of a rotation vector (Rodrigues).
Matrix3d rotation_matrix(const Vector3d& phi);

}  // namespace msa
