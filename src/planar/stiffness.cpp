#include "msa/planar/stiffness.hpp"

#include <cmath>
#include <vector>

#include "msa/errors.hpp"
#include "msa/spatial.hpp"

namespace msa::planar {

namespace {
const Vector3d kZ = Vector3d::UnitZ();
constexpr int kInPlane[3] = {0, 1, 5};
constexpr int kOutOfPlane[3] = {2, 3, 4};

Matrix3d block(const Matrix6d& K, const int (&indices)[3]) {
  Matrix3d b;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) {
      b(r, c) = K(indices[r], indices[c]);
    }
  }
  return b;
}
}  // namespace

Matrix6d link_compliance(const StraightBeam& beam, const Vector3d& from, const Vector3d& to) {
  // Local y is the in-plane normal z x (to - from), so local z = x cross y = +z: the section's
  // "radial" side lies in the plane and its "normal" side out of it (design.hpp).
  const Matrix3d R = straight_beam_frame(from, to, kZ.cross(to - from));
  return rotate_6x6(straight_beam_tip_compliance(beam), R);
}

engine::Model leg_model(const Design& design, int leg, const Pose& pose,
                        const LegConfiguration& configuration) {
  if (!configuration.reachable) {
    throw Unreachable("leg " + std::to_string(leg + 1) + " cannot reach the pose");
  }
  const bool base = design.actuation[leg] == Actuation::base;
  const double k = design.actuator_stiffness;
  const double k_passive = design.passive_joint_stiffness;
  const Vector3d& A = configuration.A;
  const Vector3d& B = configuration.B;
  const Vector3d& C = configuration.C;
  const Vector3d P(pose.x(), pose.y(), 0.0);
  return engine::ChainBuilder(A)
      .add_joint(revolute_joint(kZ, base ? k : k_passive), "joint A")
      .add_flexible_link(B, link_compliance(proximal_beam(design), A, B), "proximal link A-B")
      .add_joint(revolute_joint(kZ, base ? k_passive : k), "joint B")
      .add_flexible_link(C, link_compliance(distal_beam(design), B, C), "distal link B-C")
      .add_joint(revolute_joint(kZ, k_passive), "joint C")
      .add_rigid_link(P, "platform C-P")
      .build();
}

RobotStiffness robot_stiffness(const Design& design, const Pose& pose, const WorkingMode& mode,
                               engine::Solver solver, double singularity_threshold,
                               LegDetail detail) {
  RobotStiffness result;
  result.ik = checked_inverse_kinematics(design, pose, mode);
  result.actuated = actuated_angles(design, result.ik);
  result.measures = singularity_measures(design, pose, result.ik);
  if (!(result.measures.serial >= singularity_threshold) || result.measures.serial == 0.0) {
    throw SingularConfiguration(
        "the pose is serial-singular (min |sin q_i| = " + format_value(result.measures.serial) +
        ", threshold " + format_value(singularity_threshold) + ")");
  }
  if (!(result.measures.parallel >= singularity_threshold) || result.measures.parallel == 0.0) {
    throw SingularConfiguration("the pose is parallel-singular (parallel measure " +
                                format_value(result.measures.parallel) + ", threshold " +
                                format_value(singularity_threshold) + ")");
  }
  // Eq. (10): every leg's chain ends at P, so K_C is the sum of the legs' stiffnesses there.
  for (int i = 0; i < kLegs; ++i) {
    const engine::Model chain = leg_model(design, i, pose, result.ik.legs[i]);
    engine::Data data(chain);
    result.legs[i].K = engine::cartesian_stiffness(chain, data, solver);
    result.K += result.legs[i].K;
    // The rank is a 6x6 SVD, about as costly as the leg's stiffness: only when asked.
    result.legs[i].rank =
        detail == LegDetail::ranks ? engine::stiffness_rank(result.legs[i].K) : -1;
  }
  engine::require_nonsingular_stiffness(result.K, "no leg resists");
  return result;
}

Matrix3d in_plane_block(const Matrix6d& K) {
  return block(K, kInPlane);
}

Matrix3d out_of_plane_block(const Matrix6d& K) {
  return block(K, kOutOfPlane);
}

Matrix3d actuator_only_stiffness(const Design& design, const Pose& pose,
                                 const InverseKinematics& ik) {
  // Virtual work with rigid links: the actuators' torques tau = k dq balance the wrench
  // W = J^T tau for the deflection dq = J dx, so W = J^T diag(k) J dx.
  const Matrix3d J = velocity_jacobian(design, pose, ik);
  return design.actuator_stiffness * J.transpose() * J;
}

}  // namespace msa::planar
