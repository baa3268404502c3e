#pragma once
// A node's state after a spatial increment (docs/model.md, M42), for the finite differences of
// the large-displacement tests: positions add, rotations turn as exp([h e]x) R.

#include "msa/elements/corotational.hpp"

namespace msa::test {

/// Increments `node` by h along its local coordinate `local`: 0-2 the position's axes (m), 3-5
/// a turn about the global axes (rad).
inline void increment_spatially(NodeState& node, int local, double h) {
  if (local < 3) {
    node.position(local) += h;
  } else {
    node.rotation = rotation_matrix(h * Vector3d::Unit(local - 3)) * node.rotation;
  }
}

}  // namespace msa::test
