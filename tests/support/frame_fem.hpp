#pragma once
// An independent frame finite-element model for the tests: straight 3-D beam elements assembled by
// the direct stiffness method (sparse), supports and joints by constraint elimination
// (u = T q: every node's 6 dofs written in a reduced set of generalised coordinates), and static
// condensation onto one node. It shares no code with the MSA engine (engine/), only the textbook
// straight-element stiffness (elements/straight_beam), which is tested on its own.

#include <vector>

#include "msa/elements/straight_beam.hpp"
#include "msa/types.hpp"

namespace msa::test {

class FrameModel {
 public:
  /// Adds a free node at `position` (m); returns its index.
  int add_node(const Vector3d& position);
  /// A straight beam element between two nodes; y_hint fixes its local y ("radial") axis.
  void add_beam(int i, int j, const StraightBeam& beam, const Vector3d& y_hint);
  /// An element given by its 12x12 global stiffness (e.g. a straight beam assembled elsewhere).
  void add_element(int i, int j, const Matrix12d& stiffness);
  /// Node does not move.
  void clamp(int node);
  /// `follower`'s motion equals that of `leader` (same point) plus S q, q new coordinates, with a
  /// spring K_e (p x p, zero for a passive joint) on q. `follower` must not be constrained yet.
  void add_hinge(int leader, int follower, const Matrix6Xd& free_twists,
                 const MatrixUpTo6d& stiffness);
  /// `follower` moves rigidly with `leader`: u_follower = D(p_follower - p_leader) u_leader.
  void add_rigid_tie(int leader, int follower);

  /// Stiffness at `node` (whose 6 dofs must be its own coordinates, not constrained), in global
  /// axes, with every other coordinate condensed out: K_oo - K_oi K_ii^-1 K_io.
  Matrix6d condensed_stiffness(int node) const;

  int node_count() const { return static_cast<int>(positions_.size()); }

 private:
  struct Beam {
    int i;
    int j;
    Matrix12d stiffness;
  };
  struct Hinge {
    int leader;
    int follower;
    Matrix6Xd free_twists;
    MatrixUpTo6d stiffness;
  };
  enum class NodeKind { free, clamped, hinged, tied };
  std::vector<Vector3d> positions_;
  std::vector<NodeKind> kinds_;
  std::vector<int> leaders_;  // for tied nodes
  std::vector<Beam> beams_;
  std::vector<Hinge> hinges_;
};

/// Compliance at the tip of a circular arc (clamped at `start`, radius R about the origin, in the
/// plane with unit normal n, opening `arc_angle` rad counter-clockwise about n), discretised into
/// `elements` straight chords, in global axes.
Matrix6d discretised_arc_tip_compliance(double radius, double arc_angle, const Vector3d& start_dir,
                                        const Vector3d& normal, const Section& section,
                                        const Material& material, BeamTheory theory, int elements);

}  // namespace msa::test
