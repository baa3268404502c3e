#pragma once
/// @file
/// The MSA model of one serial chain (docs/model.md, section 5; the paper's eqs. (2)-(8)).
///
/// Nodes 0..n-1 carry a deflection dt_k = (dp; dphi) and a wrench W_k = (F; M), both 6-vectors in
/// global axes at the node's position (m, rad; N, N m). Element k joins node k (its first node) to
/// node k+1 (its second). Node 0 is fixed to the rigid base (eq. 2); the external wrench is applied
/// at node n-1, the output node (eq. 7). W_k is the wrench applied to the element on one side of
/// node k by the element on the other side, so the 12 n equations close the 12 n unknowns.
///
/// Links (rigid or flexible) and joints alternate, as in the paper's node numbering: ChainBuilder
/// inserts a weld between two consecutive links and a zero-length rigid link between two
/// consecutive joints. The engine knows nothing of any particular robot.
///
/// A Model is immutable once built; results and work buffers live in Data (engine/stiffness.hpp).

#include <string>
#include <variant>
#include <vector>

#include "msa/elements/joint.hpp"
#include "msa/types.hpp"

namespace msa::engine {

/// Rigid link between its nodes (eq. 4): dt_j = D(d) dt_i, W_i + D(d)^T W_j = 0, d = p_j - p_i.
struct RigidLink {};

/// Flexible link (eq. 3): compliance of the element clamped at its first node, at its second node,
/// global axes, translation first (m/N, 1/N, 1/(N m)); symmetric positive definite.
struct FlexibleLink {
  Matrix6d compliance_at_second_node;
};

/// Joint (eqs. 5, 6) at a single point: both its nodes share one position.
using JointElement = Joint;

using ElementKind = std::variant<RigidLink, FlexibleLink, JointElement>;

struct Element {
  ElementKind kind;
  std::string label;  ///< free text for messages, e.g. "proximal link"
};

class ChainBuilder;

class Model {
 public:
  int node_count() const { return static_cast<int>(positions_.size()); }
  int element_count() const { return static_cast<int>(elements_.size()); }
  /// Position of node k in the global frame, m.
  const Vector3d& position(int node) const { return positions_[node]; }
  /// Element k joins node k and node k + 1.
  const Element& element(int index) const { return elements_[index]; }
  int output_node() const { return node_count() - 1; }
  /// Size of the square system of eq. (8): 12 unknowns per node.
  int unknown_count() const { return 12 * node_count(); }

 private:
  friend class ChainBuilder;
  std::vector<Vector3d> positions_;
  std::vector<Element> elements_;
};

/// Builds a chain from the rigid base outward. Each add_* appends one element and its second node.
class ChainBuilder {
 public:
  /// @param base_position position of node 0, fixed to the rigid base (m, global frame)
  explicit ChainBuilder(const Vector3d& base_position);

  /// Rigid link to a new node at `to` (m).
  ChainBuilder& add_rigid_link(const Vector3d& to, std::string label = "rigid link");
  /// Flexible link to a new node at `to` (m); compliance as in FlexibleLink.
  ChainBuilder& add_flexible_link(const Vector3d& to, const Matrix6d& compliance_at_to,
                                  std::string label = "flexible link");
  /// Joint at the current end point; adds a node at the same position.
  ChainBuilder& add_joint(const Joint& joint, std::string label = "joint");

  /// Finishes the chain: the last node becomes the output node. If the last element is a joint,
  /// a zero-length rigid link is appended so that the external wrench acts on a body.
  /// Throws InvalidInput for an empty chain.
  Model build() const;

 private:
  bool last_is_joint() const;
  bool last_is_link() const;
  Model model_;
};

}  // namespace msa::engine
