// The generic parallel robot's kinematic equations and their analytic Jacobian
// (kinematic_equations.hpp; the equations in msa/parallel/kinematics.hpp).

#include "kinematic_equations.hpp"

#include <cmath>

#include "msa/spatial.hpp"

namespace msa::parallel::detail {

namespace {

/// Writes rows of the residual and Jacobian: left perturbation of body b by the twist (v, w) at
/// the origin (a current point y moves by v + w x y, a current direction d turns by w x d), the
/// unknowns scaled (v / size, w) and the length rows divided by size, so that every entry is
/// O(1) whatever the units.
class RowWriter {
 public:
  RowWriter(const std::vector<int>& column, double size, VectorXd& residual, MatrixXd& jacobian)
      : column_(column), size_(size), residual_(residual), jacobian_(jacobian) {}

  /// A length row (m): value and its derivatives d/dv, d/dw for body b.
  void length(int row, double value) { residual_(row) = value / size_; }
  void length_derivative(int row, int body, const Vector3d& dv, const Vector3d& dw) {
    const int c = column_[body];
    if (c >= 0) {
      jacobian_.block<1, 3>(row, c) += dv.transpose();
      jacobian_.block<1, 3>(row, c + 3) += dw.transpose() / size_;
    }
  }
  /// An angle (or dimensionless) row and its derivative d/dw for body b (no v dependence).
  void angle(int row, double value) { residual_(row) = value; }
  void angle_derivative(int row, int body, const Vector3d& dw) {
    const int c = column_[body];
    if (c >= 0) {
      jacobian_.block<1, 3>(row, c + 3) += dw.transpose();
    }
  }

 private:
  const std::vector<int>& column_;
  double size_;
  VectorXd& residual_;
  MatrixXd& jacobian_;
};

/// g_a c = g_b c: 3 length rows.
void coincidence_rows(RowWriter& w, int row, int a, int b, const Vector3d& ya, const Vector3d& yb) {
  const Vector3d r = ya - yb;
  for (int k = 0; k < 3; ++k) {
    const Vector3d e = Vector3d::Unit(k);
    w.length(row + k, r(k));
    // d(y_a)_k = e.(v_a + w_a x y_a) = e.v_a + w_a.(y_a x e).
    w.length_derivative(row + k, a, e, ya.cross(e));
    w.length_derivative(row + k, b, -e, -yb.cross(e));
  }
}

/// R_a = R_b: 1/2 sum_i (R_a e_i) x (R_b e_i) = 0, 3 rows; d/dw_a = 1/2 (A B^T - tr(A^T B) I),
/// d/dw_b = 1/2 (tr(A^T B) I - B A^T) (from (w x a) x b = a (w.b) - w (a.b)).
void rotation_rows(RowWriter& w, int row, int a, int b, const Matrix3d& A, const Matrix3d& B) {
  Vector3d r = Vector3d::Zero();
  for (int i = 0; i < 3; ++i) {
    r += 0.5 * A.col(i).cross(B.col(i));
  }
  const double trace = (A.transpose() * B).trace();
  const Matrix3d da = 0.5 * (A * B.transpose() - trace * Matrix3d::Identity());
  const Matrix3d db = 0.5 * (trace * Matrix3d::Identity() - B * A.transpose());
  for (int k = 0; k < 3; ++k) {
    w.angle(row + k, r(k));
    w.angle_derivative(row + k, a, da.row(k).transpose());
    w.angle_derivative(row + k, b, db.row(k).transpose());
  }
}

/// e.(y_b - y_a) for a direction e = R_a n turning with body a: d/dw_a = e x d - y_a x e,
/// d/dv_a = -e, d/dv_b = e, d/dw_b = y_b x e (d = y_b - y_a).
void slide_row(RowWriter& w, int row, int a, int b, const Vector3d& e, const Vector3d& ya,
               const Vector3d& yb, double goal) {
  const Vector3d d = yb - ya;
  w.length(row, e.dot(d) - goal);
  w.length_derivative(row, a, -e, e.cross(d) - ya.cross(e));
  w.length_derivative(row, b, e, yb.cross(e));
}

/// p.q for p turning with a, q with b: d/dw_a = p x q, d/dw_b = q x p.
void dot_row(RowWriter& w, int row, int a, int b, const Vector3d& p, const Vector3d& q,
             double goal) {
  w.angle(row, p.dot(q) - goal);
  w.angle_derivative(row, a, p.cross(q));
  w.angle_derivative(row, b, q.cross(p));
}

void joint_rows(RowWriter& w, int row, const KinematicJoint& j,
                const std::vector<BodyMotion>& bodies) {
  const BodyMotion& ga = bodies[j.body_a];
  const BodyMotion& gb = bodies[j.body_b];
  const Vector3d ya = ga.apply(j.point);
  const Vector3d yb = gb.apply(j.point);
  const int a = j.body_a;
  const int b = j.body_b;
  switch (j.kind) {
    case JointKind::rigid:
      rotation_rows(w, row, a, b, ga.rotation, gb.rotation);
      coincidence_rows(w, row + 3, a, b, ya, yb);
      break;
    case JointKind::revolute:
      coincidence_rows(w, row, a, b, ya, yb);
      dot_row(w, row + 3, a, b, ga.rotation * j.normal_1, gb.rotation * j.axis, 0.0);
      dot_row(w, row + 4, a, b, ga.rotation * j.normal_2, gb.rotation * j.axis, 0.0);
      break;
    case JointKind::prismatic:
      rotation_rows(w, row, a, b, ga.rotation, gb.rotation);
      slide_row(w, row + 3, a, b, ga.rotation * j.normal_1, ya, yb, 0.0);
      slide_row(w, row + 4, a, b, ga.rotation * j.normal_2, ya, yb, 0.0);
      break;
    case JointKind::universal:
      coincidence_rows(w, row, a, b, ya, yb);
      dot_row(w, row + 3, a, b, ga.rotation * j.axis, gb.rotation * j.axis_2, j.axis.dot(j.axis_2));
      break;
    case JointKind::spherical:
      coincidence_rows(w, row, a, b, ya, yb);
      break;
  }
}

/// The rows of the platform's chosen and kept coordinates at `goal`. Euler angles (ZYX):
/// dQ = [w]x Q, so dQ_ij = w.(q_j x e_i) with q_j Q's column j.
int platform_coordinate_rows(RowWriter& w, int row, const Design& design,
                             const KinematicModel& model, const std::vector<BodyMotion>& bodies,
                             const FullPose& goal) {
  const BodyMotion& g = bodies[model.platform];
  const Vector3d p = g.apply(model.point);
  const Matrix3d Q = g.rotation * model.reference_orientation;
  const Vector3d euler = euler_angles(Q);
  const auto dq = [&](int i, int j) { return Vector3d(Q.col(j).cross(Vector3d::Unit(i))); };
  const PoseSpecification& spec = design.pose;
  for (int k = 0; k < kCoordinateCount; ++k) {
    if (spec.role[k] == CoordinateRole::free) {
      continue;
    }
    if (k < 3) {
      const Vector3d e = Vector3d::Unit(k);
      w.length(row, p(k) - model.point(k) + spec.reference(k) - goal(k));
      w.length_derivative(row, model.platform, e, p.cross(e));
    } else {
      w.angle(row, wrap_angle(euler(k - 3) - goal(k)));
      Vector3d d;
      if (k == 3) {  // roll = atan2(Q21, Q22)
        d = (Q(2, 2) * dq(2, 1) - Q(2, 1) * dq(2, 2)) / (Q(2, 1) * Q(2, 1) + Q(2, 2) * Q(2, 2));
      } else if (k == 4) {  // pitch = -asin(Q20)
        d = -dq(2, 0) / std::sqrt(std::max(1e-300, 1.0 - Q(2, 0) * Q(2, 0)));
      } else {  // yaw = atan2(Q10, Q00)
        d = (Q(0, 0) * dq(1, 0) - Q(1, 0) * dq(0, 0)) / (Q(0, 0) * Q(0, 0) + Q(1, 0) * Q(1, 0));
      }
      w.angle_derivative(row, model.platform, d);
    }
    ++row;
  }
  return row;
}

/// An actuator's row: the joint's motion (joint_motion) minus the goal. Revolute:
/// theta = atan2(f, g), f = (R_a n2).(R_b n1), g = (R_a n1).(R_b n1).
void actuator_row(RowWriter& w, int row, const KinematicJoint& j,
                  const std::vector<BodyMotion>& bodies, double goal) {
  const BodyMotion& ga = bodies[j.body_a];
  const BodyMotion& gb = bodies[j.body_b];
  if (j.kind == JointKind::prismatic) {
    slide_row(w, row, j.body_a, j.body_b, ga.rotation * j.axis, ga.apply(j.point),
              gb.apply(j.point), goal);
    return;
  }
  const Vector3d e1 = ga.rotation * j.normal_1;
  const Vector3d e2 = ga.rotation * j.normal_2;
  const Vector3d m = gb.rotation * j.normal_1;
  const double f = e2.dot(m);
  const double g = e1.dot(m);
  const double n = f * f + g * g;
  w.angle(row, wrap_angle(std::atan2(f, g) - goal));
  w.angle_derivative(row, j.body_a, (g * e2.cross(m) - f * e1.cross(m)) / n);
  w.angle_derivative(row, j.body_b, (g * m.cross(e2) - f * m.cross(e1)) / n);
}

}  // namespace

int platform_rows(const PoseSpecification& pose) {
  int rows = 0;
  for (const CoordinateRole role : pose.role) {
    rows += role == CoordinateRole::free ? 0 : 1;
  }
  return rows;
}

void evaluate(const Design& design, const KinematicModel& model,
              const std::vector<BodyMotion>& bodies, const std::vector<int>& column,
              const EquationSet& set, VectorXd& residual, MatrixXd& jacobian,
              std::vector<RowBlock>* blocks) {
  const int rows = set.joint_rows + (set.platform_goal ? platform_rows(design.pose) : 0) +
                   (set.actuator_goal ? static_cast<int>(set.actuator_goal->size()) : 0);
  residual.resize(rows);
  jacobian.setZero(rows, set.columns);
  RowWriter w(column, model.size, residual, jacobian);
  int row = 0;
  for (const int k : *set.joints) {
    const KinematicJoint& j = model.joints[k];
    if (j.rows > 0) {
      joint_rows(w, row, j, bodies);
      if (blocks != nullptr) {
        blocks->push_back({row, j.rows, j.body_a, j.body_b});
      }
      row += j.rows;
    }
  }
  if (set.platform_goal != nullptr) {
    const int first = row;
    row = platform_coordinate_rows(w, row, design, model, bodies, *set.platform_goal);
    if (blocks != nullptr && row > first) {
      blocks->push_back({first, row - first, model.platform, model.platform});
    }
  }
  if (set.actuator_goal != nullptr) {
    for (Eigen::Index a = 0; a < set.actuator_goal->size(); ++a) {
      const KinematicJoint& j = model.joints[model.actuator_joint[a]];
      if (blocks != nullptr) {
        blocks->push_back({row, 1, j.body_a, j.body_b});
      }
      actuator_row(w, row++, j, bodies, (*set.actuator_goal)(a));
    }
  }
}

void normal_matrix(const MatrixXd& jacobian, const std::vector<RowBlock>& blocks,
                   const std::vector<int>& column, MatrixXd& normal) {
  normal.setZero(jacobian.cols(), jacobian.cols());
  for (const RowBlock& b : blocks) {
    const int ca = column[b.body_a];
    const int cb = b.body_b == b.body_a ? -1 : column[b.body_b];
    if (ca >= 0) {
      const auto Ja = jacobian.block(b.row, ca, b.rows, 6);
      normal.block<6, 6>(ca, ca).noalias() += Ja.transpose() * Ja;
    }
    if (cb >= 0) {
      const auto Jb = jacobian.block(b.row, cb, b.rows, 6);
      normal.block<6, 6>(cb, cb).noalias() += Jb.transpose() * Jb;
      if (ca >= 0) {
        const Matrix6d cross = jacobian.block(b.row, ca, b.rows, 6).transpose() * Jb;
        normal.block<6, 6>(ca, cb) += cross;
        normal.block<6, 6>(cb, ca) += cross.transpose();
      }
    }
  }
}

double joint_motion(const KinematicJoint& j, const std::vector<BodyMotion>& bodies) {
  const BodyMotion& ga = bodies[j.body_a];
  const BodyMotion& gb = bodies[j.body_b];
  if (j.kind == JointKind::prismatic) {
    return (ga.rotation * j.axis).dot(gb.apply(j.point) - ga.apply(j.point));
  }
  const Vector3d m = gb.rotation * j.normal_1;
  return std::atan2((ga.rotation * j.normal_2).dot(m), (ga.rotation * j.normal_1).dot(m));
}

FullPose platform_pose(const Design& design, const KinematicModel& model,
                       const std::vector<BodyMotion>& bodies) {
  const BodyMotion& g = bodies[model.platform];
  FullPose pose;
  pose.head<3>() = g.apply(model.point) - model.point + design.pose.reference.head<3>();
  pose.tail<3>() = euler_angles(g.rotation * model.reference_orientation);
  return pose;
}

BodyMotion platform_motion(const Design& design, const KinematicModel& model,
                           const FullPose& pose) {
  BodyMotion g;
  g.rotation = orientation(pose(3), pose(4), pose(5)) * model.reference_orientation.transpose();
  const Vector3d p = model.point + pose.head<3>() - design.pose.reference.head<3>();
  g.translation = p - g.rotation * model.point;
  return g;
}

}  // namespace msa::parallel::detail
