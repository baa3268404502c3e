#pragma once
/// @file
/// The general MSA structure model (docs/model.md, section 5.5): any number of nodes, elements
/// between any two of them, grounded nodes and one or more output nodes. Nodes may be shared by
/// several elements, so closed loops (parallelograms, elastic platforms, whole parallel robots in
/// one model) are allowed. The chain model (engine/model.hpp) is the fast special case.
///
/// Unknowns (eq. M30): the nodes joined by rigid links and welds form rigid bodies, each moving
/// with the 6-dof twist q_b of a reference node (an output node when the body has one):
/// dt_n = D(p_n - p_ref) q_b (eq. 4 used as an elimination, exact, and consistent around closed
/// rigid loops). Flexible elements add their 12x12 stiffness (eqs. 3, M10); a joint between two
/// bodies adds 6 - p constraint rows lambda^r (dt_j - dt_i) = 0 with Lagrange multipliers (its
/// constraint wrench, eq. 6) and, when elastic, the spring K_e on its free motion (eq. 5). The
/// symmetric system [K G^T; G 0] over (interior unknowns, output twists) is condensed onto the
/// outputs with a sparse LU: K_out = D - B^T A^-1 B (eq. 9 of the paper, generalised; M31).
///
/// A Structure is immutable once built; work buffers and the last factorisation live in
/// StructureData.

#include <memory>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "msa/engine/model.hpp"
#include "msa/errors.hpp"
#include "msa/types.hpp"

namespace msa::engine {

/// A flexible element given by its free-free 12x12 stiffness in global axes,
/// [W_i; W_j] = K [dt_i; dt_j]; symmetric positive semi-definite, with the rigid motions
/// dt_j = D(p_j - p_i) dt_i in its null space.
struct ElementStiffness {
  Matrix12d stiffness;
};

using StructureElementKind = std::variant<RigidLink, FlexibleLink, ElementStiffness, JointElement>;

struct StructureElement {
  int first_node = 0;
  int second_node = 0;
  StructureElementKind kind;
  std::string label;  ///< for messages, e.g. "element 'rod 1a'"
};

/// A structure that cannot be condensed: an internal mobility (the message names the free motion)
/// or dependent constraints. `elements` and `nodes` are those involved (indices), so that a file
/// reader can point at them.
class StructureSingular : public SingularConfiguration {
 public:
  /// What makes the structure singular: a motion with the outputs held that nothing resists,
  /// dependent constraints (an over-constrained rigid loop, or an output held rigidly), or a
  /// joint between two bodies that are each grounded or an output.
  enum class Kind { mobility, dependent_constraints, rigid_output };

  StructureSingular(const std::string& message, std::vector<int> elements, std::vector<int> nodes,
                    Kind kind = Kind::mobility)
      : SingularConfiguration(message),
        elements_(std::move(elements)),
        nodes_(std::move(nodes)),
        kind_(kind) {}
  const std::vector<int>& elements() const { return elements_; }
  const std::vector<int>& nodes() const { return nodes_; }
  Kind kind() const { return kind_; }

 private:
  std::vector<int> elements_;
  std::vector<int> nodes_;
  Kind kind_;
};

class StructureBuilder;

class Structure {
 public:
  int node_count() const { return static_cast<int>(positions_.size()); }
  int element_count() const { return static_cast<int>(elements_.size()); }
  const Vector3d& position(int node) const { return positions_[node]; }
  const std::string& node_label(int node) const { return node_labels_[node]; }
  const StructureElement& element(int index) const { return elements_[index]; }
  bool is_grounded(int node) const { return grounded_[node]; }
  /// The output nodes, in the order of the condensed stiffness's 6x6 blocks.
  const std::vector<int>& output_nodes() const { return outputs_; }

  /// The rigid body (see the file comment) each node belongs to, and its reference node.
  int body_of(int node) const { return body_of_node_[node]; }
  int body_count() const { return static_cast<int>(body_reference_.size()); }
  int body_reference(int body) const { return body_reference_[body]; }
  bool body_is_grounded(int body) const { return body_grounded_[body]; }

 private:
  friend class StructureBuilder;
  friend Structure moved_structure(const Structure& structure, std::vector<Vector3d> positions,
                                   std::vector<StructureElementKind> kinds);
  std::vector<Vector3d> positions_;
  std::vector<std::string> node_labels_;
  std::vector<bool> grounded_;
  std::vector<StructureElement> elements_;
  std::vector<int> outputs_;
  std::vector<int> body_of_node_;
  std::vector<int> body_reference_;
  std::vector<bool> body_grounded_;
};

/// Builds a Structure; every add_* validates its arguments (InvalidInput naming the element).
class StructureBuilder {
 public:
  /// A node at `position` (m, global frame); returns its index. The label names it in messages
  /// (default "node N", N from 0).
  int add_node(const Vector3d& position, std::string label = "");
  /// Rigid link between two nodes (eq. 4).
  StructureBuilder& add_rigid_link(int i, int j, std::string label = "rigid link");
  /// Flexible link given by its compliance when clamped at i, at j, global axes (eq. M10).
  StructureBuilder& add_flexible_link(int i, int j, const Matrix6d& compliance_at_j,
                                      std::string label = "flexible link");
  /// Flexible element given by its free-free 12x12 stiffness, global axes.
  StructureBuilder& add_element_stiffness(int i, int j, const Matrix12d& stiffness,
                                          std::string label = "element");
  /// Joint between two nodes at the same point (1e-9 m, relative to the structure's size).
  StructureBuilder& add_joint(int i, int j, const Joint& joint, std::string label = "joint");
  /// The node does not move.
  StructureBuilder& ground(int node);
  /// Adds an output node (where the external wrench acts and the stiffness is reported).
  StructureBuilder& add_output(int node);

  /// Checks the whole structure (an output and a grounded node exist, no output is grounded or
  /// rigidly joined to another output, every node belongs to an element and is connected to the
  /// ground or an output) and forms the rigid bodies. Throws InvalidInput.
  Structure build() const;

  int node_count() const { return static_cast<int>(structure_.positions_.size()); }

 private:
  void check_node(int node, const std::string& label, const char* end) const;
  void check_ends(int i, int j, const std::string& label) const;
  Structure structure_;
};

/// The same structure (topology, labels, grounded and output nodes, rigid bodies) with its nodes
/// at `positions` and its elements' kinds replaced by `kinds` (each the same alternative as
/// before, a joint with as many free twists): a robot's structure carried to another pose by
/// rigid motions of its parts (msa/parallel/kinematics.hpp, structure_at), without the builder's
/// checks of each element, which such motions keep true (a joint's two nodes at one point, a
/// stiffness's rigid motions in its null space: the caller's to keep), some 10 times faster for
/// a Delta robot. Throws InvalidInput on a count or kind that differs.
Structure moved_structure(const Structure& structure, std::vector<Vector3d> positions,
                          std::vector<StructureElementKind> kinds);

/// A chain (engine/model.hpp) as a structure: the same nodes and elements, node 0 grounded, the
/// output node the output. Its condensed stiffness is the chain's Cartesian stiffness.
Structure chain_structure(const Model& chain);

/// Adds a chain's nodes and elements to `builder`, its base node grounded; returns the index of
/// its output node (the caller decides what it is joined to). Node labels get `prefix`.
int add_chain(StructureBuilder& builder, const Model& chain, const std::string& prefix = "");

/// The interior system's factorisation and buffers (opaque), sized for one structure and reused
/// across calls: the sparsity pattern is analysed once, so repeated condensations of structures
/// with the same topology (a robot over a workspace) only refactorise.
class StructureData {
 public:
  StructureData();
  ~StructureData();
  StructureData(StructureData&&) noexcept;
  StructureData& operator=(StructureData&&) noexcept;

  struct Impl;
  Impl& impl() { return *impl_; }
  const Impl& impl() const { return *impl_; }

 private:
  std::unique_ptr<Impl> impl_;
};

/// The stiffness at the output nodes, (6 m) x (6 m) for m outputs, ordered by output and, within
/// each, translation first, global axes at each output's position: W_out = K dt_out.
/// Throws StructureSingular naming the free motion and the elements involved when the
/// structure has an internal mobility (a motion with the outputs held that nothing resists).
MatrixXd condensed_stiffness(const Structure& structure, StructureData& data);

/// The 6x6 stiffness at the single output node (InvalidInput if there are several).
Matrix6d output_stiffness(const Structure& structure, StructureData& data);

/// The state of the structure when the outputs deflect by dt_out (6 m entries), from the last
/// condensation in `data` (call condensed_stiffness first; std::logic_error otherwise).
struct StructureState {
  std::vector<Vector6d> node_deflections;  ///< every node, global axes at the node (m, rad)
  /// Per element, the wrench it applies on its second node's side (global axes, at the second
  /// node; N, N m): the element's internal force. Zero for rigid links and welds, whose forces
  /// the rigid-body elimination does not resolve.
  std::vector<Vector6d> element_wrenches;
};
StructureState structure_state(const Structure& structure, const StructureData& data,
                               const VectorXd& dt_out);

/// A twist as a screw (M32): a rotation about an axis with a pitch, or a pure translation.
struct Screw {
  bool translation = false;           ///< a pure translation (no rotation beside it, see below)
  Vector3d axis = Vector3d::Zero();   ///< unit: the rotation's axis, or the translation's direction
  Vector3d point = Vector3d::Zero();  ///< the axis point nearest to `near` (m); zero if translation
  double pitch = 0.0;                 ///< translation along the axis per radian (m/rad)
};

/// The screw of `twist` (dp at the point `at`, m; dphi, rad): a translation when the rotation
/// moves points `length` away by less than 1e-3 of the translation, else the rotation's axis
/// (the points x with dp + dphi x (x - at) parallel to dphi) through its point nearest to `near`.
Screw twist_screw(const Vector6d& twist, const Vector3d& at, const Vector3d& near, double length);

/// "a rotation about the axis (a, b, c) through (x, y, z) m[ with pitch p m/rad]" or "a
/// translation along (a, b, c)": 3 significant digits, residue below 1e-9 of `length` shown as 0.
std::string describe_screw(const Screw& screw, double length);

/// The structure's size for such judgements: the largest distance of a node from the first
/// (m), at least 1 mm.
double structure_length(const Structure& structure);

}  // namespace msa::engine
