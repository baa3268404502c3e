// The large-motion model of a structure (docs/model.md, section 8: M44, M47): six unknowns per
// free rigid body, co-rotational elements between bodies, the joints' exact constraints with
// their multipliers, and the assembly of the Lagrangian's gradient and Jacobian.
#include <Eigen/SparseCore>
#include <algorithm>
#include <variant>

#include "msa/elements/flexible_link.hpp"
#include "nonlinear_internal.hpp"

namespace msa::engine::nonlinear_detail {

namespace {

// Two points closer than this times the larger of 1 m and the structure's size are one point, as
// a joint's two nodes are (docs/mechanism-file.md, Conventions).
constexpr double kCoincidentPoints = 1e-9;

// A vector not parallel to the chord, for the element's rest frame: the global axis least
// aligned with it.
Vector3d frame_hint(const Vector3d& chord) {
  Eigen::Index axis = 0;
  chord.cwiseAbs().minCoeff(&axis);
  return Vector3d::Unit(axis);
}

// Adds the 12 x 12 block M of two bodies' unknowns (rows a, columns b; -1: grounded).
void add_body_block(std::vector<Eigen::Triplet<double>>& triplets, const int (&rows)[2],
                    const int (&cols)[2], const Matrix12d& M) {
  for (int a = 0; a < 2; ++a) {
    for (int b = 0; b < 2; ++b) {
      if (rows[a] < 0 || cols[b] < 0) {
        continue;
      }
      for (int r = 0; r < 6; ++r) {
        for (int c = 0; c < 6; ++c) {
          triplets.emplace_back(rows[a] + r, cols[b] + c, M(6 * a + r, 6 * b + c));
        }
      }
    }
  }
}

void store_jacobian(JacobianStorage& storage, int size) {
  // The assembly emits the same sequence every time for one structure: its triplets follow the
  // model's elements and joints, whatever their values (zeros included). A work buffer reused
  // for another structure keeps the layout when the sequence of positions is the same (another
  // pose of one robot).
  const auto same_positions = [&] {
    if (storage.positions.size() != storage.triplets.size() || storage.matrix.rows() != size) {
      return false;
    }
    for (std::size_t t = 0; t < storage.triplets.size(); ++t) {
      if (storage.positions[t].first != storage.triplets[t].row() ||
          storage.positions[t].second != storage.triplets[t].col()) {
        return false;
      }
    }
    return true;
  };
  if (storage.layout == 0 || !same_positions()) {
    storage.matrix.resize(size, size);
    storage.matrix.setFromTriplets(storage.triplets.begin(), storage.triplets.end());
    storage.matrix.makeCompressed();
    const int* outer = storage.matrix.outerIndexPtr();
    const int* inner = storage.matrix.innerIndexPtr();
    storage.slot.clear();
    storage.slot.reserve(storage.triplets.size());
    for (const Eigen::Triplet<double>& t : storage.triplets) {
      const int* first = inner + outer[t.col()];
      const int* last = inner + outer[t.col() + 1];
      storage.slot.push_back(static_cast<int>(std::lower_bound(first, last, t.row()) - inner));
    }
    storage.positions.clear();
    storage.positions.reserve(storage.triplets.size());
    for (const Eigen::Triplet<double>& t : storage.triplets) {
      storage.positions.emplace_back(t.row(), t.col());
    }
    ++storage.layout;
    return;
  }
  double* values = storage.matrix.valuePtr();
  std::fill(values, values + storage.matrix.nonZeros(), 0.0);
  for (std::size_t t = 0; t < storage.triplets.size(); ++t) {
    values[storage.slot[t]] += storage.triplets[t].value();
  }
}

}  // namespace

double nonlinear_structure_size(const Structure& s) {
  double size = 0.0;
  for (int n = 0; n < s.node_count(); ++n) {
    size = std::max(size, (s.position(n) - s.position(0)).norm());
  }
  return std::max(size, 1e-3);
}

LargeMotionModel make_large_motion_model(const Structure& s) {
  LargeMotionModel m;
  m.first.assign(s.body_count(), -1);
  for (int b = 0; b < s.body_count(); ++b) {
    m.rest.push_back(s.position(s.body_reference(b)));
    if (!s.body_is_grounded(b)) {
      m.first[b] = m.twists;
      m.twists += 6;
    }
  }
  m.size = m.twists;
  const double size = nonlinear_structure_size(s);
  const auto offset = [&](int node) {
    return Vector3d(s.position(node) - s.position(s.body_reference(s.body_of(node))));
  };
  for (int e = 0; e < s.element_count(); ++e) {
    const StructureElement& element = s.element(e);
    const int i = element.first_node;
    const int j = element.second_node;
    const int bi = s.body_of(i);
    const int bj = s.body_of(j);
    if (bi == bj) {
      continue;  // inside one rigid body: no strain (M30)
    }
    if (const auto* joint = std::get_if<JointElement>(&element.kind)) {
      if (m.first[bi] < 0 && m.first[bj] < 0) {
        continue;  // between grounded bodies: nothing moves
      }
      LargeMotionJoint record{bi, bj, offset(i), offset(j), joint, m.size, 6 - joint->free_count()};
      m.size += record.count;
      m.joints.push_back(record);
      continue;
    }
    Matrix12d K;
    if (const auto* link = std::get_if<FlexibleLink>(&element.kind)) {
      K = flexible_link_stiffness(link->compliance_at_second_node, s.position(j) - s.position(i));
    } else {
      K = std::get<ElementStiffness>(element.kind).stiffness;
    }
    const Vector3d chord = s.position(j) - s.position(i);
    // An element of no length (a compliant mount between two coincident nodes, within the
    // tolerance that makes a joint's two nodes one point) has no chord to follow: a point
    // spring whose frame is its ends' mean rotation (M41a).
    if (chord.norm() <= kCoincidentPoints * std::max(1.0, size)) {
      m.elements.push_back({bi, bj, offset(i), offset(j), make_point_spring_element(K, chord)});
      continue;
    }
    m.elements.push_back(
        {bi, bj, offset(i), offset(j),
         make_corotational_element(K, s.position(i), s.position(j), frame_hint(chord))});
  }
  m.output_body = s.body_of(s.output_nodes().front());
  return m;
}

// The gradient of the Lagrangian U + mu^T g (elements' and springs' forces, constraint forces)
// in the twist rows and the constraints in the multiplier rows, and its Jacobian (M44, M47).
void assemble_large_motion(const LargeMotionModel& m, const std::vector<NodeState>& bodies,
                           const VectorXd& multipliers, VectorXd& gradient,
                           JacobianStorage& storage) {
  gradient.setZero(m.size);
  std::vector<Eigen::Triplet<double>>& triplets = storage.triplets;
  triplets.clear();
  triplets.reserve((m.elements.size() + m.joints.size()) * 144 + m.joints.size() * 144);
  const auto add_forces = [&](const int(&ends)[2], const Vector12d& f) {
    for (int a = 0; a < 2; ++a) {
      if (ends[a] >= 0) {
        gradient.segment<6>(ends[a]) += f.segment<6>(6 * a);
      }
    }
  };
  for (const LargeMotionElement& e : m.elements) {
    const CorotationalResponse r =
        corotational_response(e.element, BodyEnd{bodies[e.first_body], e.first_offset},
                              BodyEnd{bodies[e.second_body], e.second_offset});
    const int ends[2] = {m.first[e.first_body], m.first[e.second_body]};
    add_forces(ends, r.internal_force);
    add_body_block(triplets, ends, ends, r.tangent);
  }
  for (const LargeMotionJoint& joint : m.joints) {
    const JointResponse r =
        joint_response(*joint.joint, BodyEnd{bodies[joint.first_body], joint.first_offset},
                       BodyEnd{bodies[joint.second_body], joint.second_offset});
    const int ends[2] = {m.first[joint.first_body], m.first[joint.second_body]};
    const auto mu = multipliers.segment(joint.first_row - m.twists, joint.count);
    Vector12d force = r.spring_force;
    Matrix12d tangent = r.spring_tangent;
    for (int k = 0; k < joint.count; ++k) {
      force += mu(k) * r.jacobian.row(k).transpose();
      tangent += mu(k) * r.curvature[static_cast<std::size_t>(k)];
      gradient(joint.first_row + k) = r.value(k);
      for (int a = 0; a < 2; ++a) {
        if (ends[a] < 0) {
          continue;
        }
        for (int c = 0; c < 6; ++c) {
          const double entry = r.jacobian(k, 6 * a + c);
          triplets.emplace_back(joint.first_row + k, ends[a] + c, entry);
          triplets.emplace_back(ends[a] + c, joint.first_row + k, entry);
        }
      }
    }
    add_forces(ends, force);
    add_body_block(triplets, ends, ends, tangent);
  }
  store_jacobian(storage, m.size);
}

void apply_increment(const LargeMotionModel& m, const VectorXd& increment,
                     std::vector<NodeState>& bodies) {
  for (std::size_t b = 0; b < bodies.size(); ++b) {
    const int first = m.first[b];
    if (first >= 0) {
      bodies[b].position += increment.segment<3>(first);
      bodies[b].rotation = rotation_matrix(increment.segment<3>(first + 3)) * bodies[b].rotation;
    }
  }
}

}  // namespace msa::engine::nonlinear_detail
