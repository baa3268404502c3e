// The kinematic model of a generic parallel robot: bodies, joints and legs' groups
// (msa/parallel/kinematics.hpp).

#include <numeric>
#include <variant>

#include <Eigen/LU>
#include <Eigen/SVD>

#include "kinematic_equations.hpp"
#include "msa/errors.hpp"
#include "msa/parallel/kinematics.hpp"

namespace msa::parallel {

namespace {

int model_root(std::vector<int>& parent, int k) {
  while (parent[k] != k) {
    parent[k] = parent[parent[k]];
    k = parent[k];
  }
  return k;
}

/// A unit vector perpendicular to the unit vector u.
Vector3d model_perpendicular(const Vector3d& u) {
  const Vector3d other = std::abs(u.x()) < 0.9 ? Vector3d::UnitX() : Vector3d::UnitY();
  return u.cross(other).normalized();
}

KinematicJoint model_joint(const engine::Structure& s, int element,
                           const std::vector<int>& body_of_node) {
  const engine::StructureElement& e = s.element(element);
  const auto& joint = std::get<engine::JointElement>(e.kind);
  KinematicJoint j;
  j.element = element;
  j.body_a = body_of_node[e.first_node];
  j.body_b = body_of_node[e.second_node];
  j.kind = joint.kind;
  j.point = s.position(e.first_node);
  const auto axis_of = [&](int column, bool translation) {
    const Vector3d a = translation ? Vector3d(joint.free_twists.col(column).head<3>())
                                   : Vector3d(joint.free_twists.col(column).tail<3>());
    if (!(a.norm() > 0.0)) {
      throw InvalidInput(e.label + " axis", "a non-zero axis", "zero");
    }
    return Vector3d(a.normalized());
  };
  switch (joint.kind) {
    case JointKind::rigid:
      j.rows = 6;
      break;
    case JointKind::revolute:
    case JointKind::prismatic:
      j.axis = axis_of(0, joint.kind == JointKind::prismatic);
      j.normal_1 = model_perpendicular(j.axis);
      j.normal_2 = j.axis.cross(j.normal_1);
      j.rows = 5;
      break;
    case JointKind::universal:
      j.axis = axis_of(0, false);
      j.axis_2 = axis_of(1, false);
      j.rows = 4;
      break;
    case JointKind::spherical:
      j.rows = 3;
      break;
  }
  if (j.body_a == j.body_b) {
    j.rows = 0;  // locked by a parallel non-joint path: no equation (its twists still turn)
  }
  return j;
}

/// The kinematic bodies: nodes joined by non-joint elements, every grounded node in one body.
std::vector<int> model_bodies(const engine::Structure& s, int& body_count) {
  const int n = s.node_count();
  std::vector<int> parent(n);
  std::iota(parent.begin(), parent.end(), 0);
  int grounded = -1;
  for (int k = 0; k < n; ++k) {
    if (s.is_grounded(k)) {
      if (grounded >= 0) {
        parent[model_root(parent, k)] = model_root(parent, grounded);
      }
      grounded = k;
    }
  }
  for (int e = 0; e < s.element_count(); ++e) {
    const engine::StructureElement& element = s.element(e);
    if (!std::holds_alternative<engine::JointElement>(element.kind)) {
      parent[model_root(parent, element.first_node)] = model_root(parent, element.second_node);
    }
  }
  std::vector<int> body_of_root(n, -1);
  std::vector<int> body_of_node(n);
  body_count = 0;
  for (int k = 0; k < n; ++k) {
    const int root = model_root(parent, k);
    if (body_of_root[root] < 0) {
      body_of_root[root] = body_count++;
    }
    body_of_node[k] = body_of_root[root];
  }
  return body_of_node;
}

/// A prismatic joint's second node is placed at its first node's point at a pose (the two
/// separate by the slide): that is a rigid offset only for links, so no other joint may use it.
void model_check_prismatic_nodes(const engine::Structure& s) {
  for (int e = 0; e < s.element_count(); ++e) {
    const auto* joint = std::get_if<engine::JointElement>(&s.element(e).kind);
    if (joint == nullptr || joint->kind != JointKind::prismatic) {
      continue;
    }
    const int node = s.element(e).second_node;
    for (int other = 0; other < s.element_count(); ++other) {
      const engine::StructureElement& o = s.element(other);
      if (other != e && std::holds_alternative<engine::JointElement>(o.kind) &&
          (o.first_node == node || o.second_node == node)) {
        throw InvalidInput(s.element(e).label,
                           "a prismatic joint whose second node is joined to links only",
                           "its node '" + s.node_label(node) + "' also in " + o.label);
      }
    }
  }
}

void model_groups(const Design& design, KinematicModel& m) {
  std::vector<int> parent(m.body_count);
  std::iota(parent.begin(), parent.end(), 0);
  const auto moving = [&](int b) { return b != m.ground && b != m.platform; };
  for (const KinematicJoint& j : m.joints) {
    if (j.rows > 0 && moving(j.body_a) && moving(j.body_b)) {
      parent[model_root(parent, j.body_a)] = model_root(parent, j.body_b);
    }
  }
  std::vector<int> group_of_root(m.body_count, -1);
  std::vector<int> group_of_body(m.body_count, -1);
  for (int b = 0; b < m.body_count; ++b) {
    if (!moving(b)) {
      continue;
    }
    const int root = model_root(parent, b);
    if (group_of_root[root] < 0) {
      group_of_root[root] = static_cast<int>(m.groups.size());
      m.groups.emplace_back();
    }
    group_of_body[b] = group_of_root[root];
    m.groups[group_of_body[b]].bodies.push_back(b);
  }
  for (int k = 0; k < static_cast<int>(m.joints.size()); ++k) {
    const KinematicJoint& j = m.joints[k];
    const int g = j.rows == 0                    ? -1
                  : group_of_body[j.body_a] >= 0 ? group_of_body[j.body_a]
                                                 : group_of_body[j.body_b];
    if (g >= 0) {
      m.groups[g].joints.push_back(k);
      m.groups[g].rows += j.rows;
    }
  }
  const engine::Structure& s = design.reference;
  for (int l = 0; l < static_cast<int>(design.legs.size()); ++l) {
    for (const int e : design.legs[l].elements) {
      const int g = group_of_body[m.body_of_node[s.element(e).first_node]];
      if (g >= 0 && m.groups[g].leg < 0) {
        m.groups[g].leg = l;
      }
    }
  }
}

KinematicUnknowns model_unknowns(const KinematicModel& m, const std::vector<int>& bodies) {
  KinematicUnknowns u;
  u.bodies = bodies;
  u.column.assign(m.body_count, -1);
  for (std::size_t k = 0; k < bodies.size(); ++k) {
    u.column[bodies[k]] = 6 * static_cast<int>(k);
  }
  u.columns = 6 * static_cast<int>(bodies.size());
  return u;
}

/// Each group's working-mode reference (kinematics.hpp, Group::left/right): the leading
/// singular vectors of its Jacobian at the reference assembly.
void model_sign_references(const Design& design, KinematicModel& m) {
  const std::vector<BodyMotion> identity(m.body_count);
  VectorXd residual;
  MatrixXd jacobian;
  for (KinematicModel::Group& g : m.groups) {
    const detail::EquationSet set{&g.joints, g.rows, g.unknowns.columns};
    detail::evaluate(design, m, identity, g.unknowns.column, set, residual, jacobian);
    Eigen::JacobiSVD<MatrixXd> svd(jacobian, Eigen::ComputeThinU | Eigen::ComputeThinV);
    const VectorXd& sigma = svd.singularValues();
    Eigen::Index rank = 0;
    while (rank < sigma.size() && sigma(rank) > detail::kRankTolerance * sigma(0)) {
      ++rank;
    }
    g.rank = static_cast<int>(rank);
    g.reference_sign = 1;
    if (rank == jacobian.rows()) {
      g.reference_sign *= svd.matrixU().determinant() > 0.0 ? 1 : -1;
    } else {
      g.left = svd.matrixU().leftCols(rank);
    }
    if (rank == jacobian.cols()) {
      g.reference_sign *= svd.matrixV().determinant() > 0.0 ? 1 : -1;
    } else {
      g.right = svd.matrixV().leftCols(rank);
    }
  }
}

}  // namespace

KinematicModel kinematic_model(const Design& design) {
  validate(design);
  const engine::Structure& s = design.reference;
  KinematicModel m;
  m.body_of_node = model_bodies(s, m.body_count);
  for (int k = 0; k < s.node_count(); ++k) {
    if (s.is_grounded(k)) {
      m.ground = m.body_of_node[k];
    }
  }
  m.output_node = s.output_nodes().front();
  m.platform = m.body_of_node[m.output_node];
  if (m.platform == m.ground) {
    throw InvalidInput("platform.point", "a platform that can move",
                       "P joined to the base by links only");
  }
  m.point = s.position(m.output_node);
  const FullPose& ref = design.pose.reference;
  m.reference_orientation = orientation(ref(3), ref(4), ref(5));
  m.size = engine::structure_length(s);
  model_check_prismatic_nodes(s);
  m.joint_of_element.assign(s.element_count(), -1);
  for (int e = 0; e < s.element_count(); ++e) {
    if (std::holds_alternative<engine::JointElement>(s.element(e).kind)) {
      m.joint_of_element[e] = static_cast<int>(m.joints.size());
      m.joints.push_back(model_joint(s, e, m.body_of_node));
    }
  }
  for (const Actuator& a : design.actuators) {
    m.actuator_joint.push_back(m.joint_of_element[a.element]);
  }
  model_groups(design, m);
  for (KinematicModel::Group& g : m.groups) {
    g.unknowns = model_unknowns(m, g.bodies);
  }
  std::vector<int> moving;
  for (int b = 0; b < m.body_count; ++b) {
    if (b != m.ground) {
      moving.push_back(b);
    }
  }
  m.moving = model_unknowns(m, moving);
  for (int k = 0; k < static_cast<int>(m.joints.size()); ++k) {
    if (m.joints[k].rows > 0) {
      m.all_joints.push_back(k);
      m.all_rows += m.joints[k].rows;
    }
  }
  model_sign_references(design, m);
  return m;
}

}  // namespace msa::parallel
