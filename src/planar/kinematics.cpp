#include "msa/planar/kinematics.hpp"
#include "msa/constants.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>
#include <string>

#include "msa/errors.hpp"

namespace msa::planar {

namespace {
// The z component of the cross product of two vectors of the base plane.
double cross_z(const Vector3d& a, const Vector3d& b) {
  return a.x() * b.y() - a.y() * b.x();
}
}  // namespace

Vector3d planar_direction(double angle) {
  return Vector3d(std::cos(angle), std::sin(angle), 0.0);
}

Vector3d base_point(const Design& design, int leg) {
  return design.base_radius * planar_direction(design.base_angles[leg]);
}

Vector3d platform_point_local(const Design& design, int leg) {
  return design.platform_radius * planar_direction(design.platform_angles[leg]);
}

Matrix3d platform_rotation(const Pose& pose) {
  return Eigen::AngleAxisd(pose.z(), Vector3d::UnitZ()).matrix();
}

Vector3d platform_point(const Design& design, int leg, const Pose& pose) {
  return Vector3d(pose.x(), pose.y(), 0.0) +
         design.platform_radius * planar_direction(pose.z() + design.platform_angles[leg]);
}

LegConfiguration leg_inverse_kinematics(const Design& design, int leg, const Pose& pose,
                                        int sigma) {
  LegConfiguration result;
  result.A = base_point(design, leg);
  result.C = platform_point(design, leg, pose);
  const double l1 = design.proximal.length;
  const double l2 = design.distal.length;
  const Vector3d d = result.C - result.A;
  const double rho = d.norm();
  if (!(rho > kDegenerateIk * (l1 + l2))) {
    return result;
  }
  // The law of cosines in the triangle A B C: gamma is the angle at A between A C and A B.
  double cos_gamma = (l1 * l1 + rho * rho - l2 * l2) / (2.0 * l1 * rho);
  if (!(std::abs(cos_gamma) <= 1.0 + 1e-12)) {
    return result;
  }
  cos_gamma = std::clamp(cos_gamma, -1.0, 1.0);
  const double gamma = std::acos(cos_gamma);
  // B to the right of A C (clockwise, theta = psi - gamma) makes (B - A) x (C - B) point along +z:
  // sigma = +1.
  const double psi = std::atan2(d.y(), d.x());
  result.theta = wrap_angle(psi - (sigma < 0 ? -1.0 : 1.0) * gamma);
  result.B = result.A + l1 * planar_direction(result.theta);
  const Vector3d distal = result.C - result.B;
  const double beta = std::atan2(distal.y(), distal.x());
  result.middle_angle = wrap_angle(beta - result.theta);
  result.platform_angle = wrap_angle(pose.z() - beta);
  result.reachable = true;
  return result;
}

bool InverseKinematics::all_reachable() const {
  for (const LegConfiguration& leg : legs) {
    if (!leg.reachable) {
      return false;
    }
  }
  return true;
}

InverseKinematics inverse_kinematics(const Design& design, const Pose& pose,
                                     const WorkingMode& mode) {
  InverseKinematics ik;
  for (int i = 0; i < kLegs; ++i) {
    ik.legs[i] = leg_inverse_kinematics(design, i, pose, mode[i]);
  }
  return ik;
}

std::string describe_pose(const Pose& pose) {
  std::ostringstream out;
  out << std::setprecision(6) << "(x, y, phi) = (" << pose.x() * 1e3 << " mm, " << pose.y() * 1e3
      << " mm, " << wrap_angle(pose.z()) / kDegree + 0.0 << " deg)";  // + 0.0: no "-0"
  return out.str();
}

InverseKinematics checked_inverse_kinematics(const Design& design, const Pose& pose,
                                             const WorkingMode& mode) {
  InverseKinematics ik = inverse_kinematics(design, pose, mode);
  std::string legs;
  for (int i = 0; i < kLegs; ++i) {
    if (!ik.legs[i].reachable) {
      legs += (legs.empty() ? "" : ", ") + std::to_string(i + 1);
    }
  }
  if (!legs.empty()) {
    throw Unreachable("the pose " + describe_pose(pose) + " is out of reach of leg(s) " + legs +
                      " in working mode " + to_string(mode));
  }
  return ik;
}

Vector3d actuated_angles(const Design& design, const InverseKinematics& ik) {
  Vector3d q;
  for (int i = 0; i < kLegs; ++i) {
    q(i) = design.actuation[i] == Actuation::base ? ik.legs[i].theta : ik.legs[i].middle_angle;
  }
  return q;
}

int elbow_sign(const LegConfiguration& leg) {
  return cross_z(leg.B - leg.A, leg.C - leg.B) < 0.0 ? -1 : 1;
}

JacobianMatrices jacobian_matrices(const Design& design, const Pose& pose,
                                   const InverseKinematics& ik) {
  JacobianMatrices m;
  const Vector3d P(pose.x(), pose.y(), 0.0);
  const double l1 = design.proximal.length;
  const double l2 = design.distal.length;
  for (int i = 0; i < kLegs; ++i) {
    const LegConfiguration& leg = ik.legs[i];
    if (!leg.reachable) {
      throw SingularConfiguration("leg " + std::to_string(i + 1) + " cannot reach the pose");
    }
    // The constraint |C_i - G_i| = L_i differentiated: l . C_dot = (rate of L_i or of G_i
    // along l), with C_dot = P_dot + phi_dot z x (C_i - P).
    const bool base = design.actuation[i] == Actuation::base;
    const Vector3d line = (base ? leg.C - leg.B : leg.C - leg.A).normalized();
    m.A.row(i) << line.x(), line.y(), cross_z(leg.C - P, line);
    // Base: G_i = B_i moves by theta_dot z x (B_i - A_i). Middle: L_i^2 = l1^2 + l2^2 +
    // 2 l1 l2 cos q_i, so L_i L_i_dot = -l1 l2 sin(q_i) q_dot.
    m.B(i, i) = base ? cross_z(leg.B - leg.A, line)
                     : -l1 * l2 * std::sin(leg.middle_angle) / (leg.C - leg.A).norm();
  }
  return m;
}

Matrix3d velocity_jacobian(const Design& design, const Pose& pose, const InverseKinematics& ik) {
  const robot::SingularityMeasures measures = singularity_measures(design, pose, ik);
  if (!(measures.serial >= 1e-12)) {
    throw SingularConfiguration(
        "the pose is serial-singular (min |sin q_i| = " + format_value(measures.serial) + ")");
  }
  const JacobianMatrices m = jacobian_matrices(design, pose, ik);
  return m.B.diagonal().cwiseInverse().asDiagonal() * m.A;
}

robot::SingularityMeasures singularity_measures(const Design& design, const Pose& pose,
                                                const InverseKinematics& ik) {
  const JacobianMatrices m = jacobian_matrices(design, pose, ik);
  robot::SingularityMeasures measures;
  measures.serial = 1.0;
  for (const LegConfiguration& leg : ik.legs) {
    measures.serial = std::min(measures.serial, std::abs(std::sin(leg.middle_angle)));
  }
  Matrix3d scaled = m.A;
  scaled.col(2) /= design.platform_radius;
  // |det| <= sum_i |l_j x l_k| <= 3 sin(120 deg) (Laplace along the bounded third column).
  measures.parallel = std::abs(scaled.determinant()) / (1.5 * std::sqrt(3.0));
  return measures;
}

}  // namespace msa::planar
