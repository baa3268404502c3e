// The generic parallel robot at a pose: the reference structure carried rigidly by its bodies'
// motions (msa/parallel/kinematics.hpp).

#include <utility>
#include <variant>

#include "msa/parallel/kinematics.hpp"
#include "msa/spatial.hpp"

namespace msa::parallel {

namespace {

/// diag(R, R, R, R) K diag(R, R, R, R)^T for a 12x12 element stiffness.
Matrix12d rotate_12x12(const Matrix12d& K, const Matrix3d& R) {
  Matrix12d T = Matrix12d::Zero();
  for (int k = 0; k < 4; ++k) {
    T.block<3, 3>(3 * k, 3 * k) = R;
  }
  return T * K * T.transpose();
}

/// The joint's free twists turned with its bodies: revolute (0; R_a u), prismatic (R_a u; 0),
/// universal (0; R_a u1), (0; R_b u2) (design.hpp: the first turns with the first node's body);
/// a spherical joint's rotations span every axis and a weld has none: unchanged.
engine::JointElement turned_joint(const engine::JointElement& joint, const Matrix3d& Ra,
                                  const Matrix3d& Rb) {
  engine::JointElement turned = joint;
  if (joint.kind == JointKind::spherical || joint.kind == JointKind::rigid) {
    return turned;
  }
  for (int c = 0; c < joint.free_count(); ++c) {
    const Matrix3d& R = (joint.kind == JointKind::universal && c == 1) ? Rb : Ra;
    turned.free_twists.col(c).head<3>() = R * joint.free_twists.col(c).head<3>();
    turned.free_twists.col(c).tail<3>() = R * joint.free_twists.col(c).tail<3>();
  }
  return turned;
}

}  // namespace

engine::Structure structure_at(const Design& design, const KinematicModel& model,
                               const Assembly& assembly) {
  const engine::Structure& s = design.reference;
  const std::vector<BodyMotion>& g = assembly.bodies;
  // Nodes carried by their bodies; a prismatic joint's second node at its first node's point
  // (the joint is at one point for the engine, eqs. 5-6): a rigid offset of body b's node.
  std::vector<Vector3d> position(s.node_count());
  std::vector<Vector3d> carried(s.node_count());
  for (int n = 0; n < s.node_count(); ++n) {
    carried[n] = position[n] = g[model.body_of_node[n]].apply(s.position(n));
  }
  for (const KinematicJoint& j : model.joints) {
    if (j.kind == JointKind::prismatic) {
      const engine::StructureElement& e = s.element(j.element);
      position[e.second_node] = position[e.first_node];
    }
  }
  std::vector<engine::StructureElementKind> kinds;
  kinds.reserve(static_cast<std::size_t>(s.element_count()));
  for (int k = 0; k < s.element_count(); ++k) {
    const engine::StructureElement& e = s.element(k);
    const Matrix3d& R = g[model.body_of_node[e.first_node]].rotation;
    if (std::holds_alternative<engine::RigidLink>(e.kind)) {
      kinds.emplace_back(engine::RigidLink{});
    } else if (const auto* flexible = std::get_if<engine::FlexibleLink>(&e.kind)) {
      // The compliance at the second node turns with the body (C' = diag(R,R) C diag(R,R)^T)
      // and moves with the node when it is offset (eq. M3); a moved first node is a rigid
      // offset the element's D(p_j - p_i) already accounts for (eq. M10).
      Matrix6d C = rotate_6x6(flexible->compliance_at_second_node, R);
      const Vector3d offset = position[e.second_node] - carried[e.second_node];
      if (offset.squaredNorm() > 0.0) {
        C = transport_compliance(C, offset);
      }
      kinds.emplace_back(engine::FlexibleLink{C});
    } else if (const auto* stiffness = std::get_if<engine::ElementStiffness>(&e.kind)) {
      Matrix12d K = rotate_12x12(stiffness->stiffness, R);
      // Offset ends: the element's twists at its carried ends are D(carried - placed) times
      // those at the placed nodes (eq. M2).
      const Vector3d di = carried[e.first_node] - position[e.first_node];
      const Vector3d dj = carried[e.second_node] - position[e.second_node];
      if (di.squaredNorm() > 0.0 || dj.squaredNorm() > 0.0) {
        Matrix12d T = Matrix12d::Identity();
        T.block<6, 6>(0, 0) = rigid_transfer(di);
        T.block<6, 6>(6, 6) = rigid_transfer(dj);
        K = T.transpose() * K * T;
      }
      kinds.emplace_back(engine::ElementStiffness{K});
    } else {
      const auto& joint = std::get<engine::JointElement>(e.kind);
      kinds.emplace_back(turned_joint(joint, R, g[model.body_of_node[e.second_node]].rotation));
    }
  }
  // Every node and element carried rigidly keeps what the builder checked of the reference.
  return engine::moved_structure(s, std::move(position), std::move(kinds));
}

Matrix6d stiffness_at(const Design& design, const KinematicModel& model, const Assembly& assembly,
                      engine::StructureData& data) {
  return engine::output_stiffness(structure_at(design, model, assembly), data);
}

}  // namespace msa::parallel
