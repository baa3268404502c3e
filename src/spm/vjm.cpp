#include "msa/spm/vjm.hpp"

#include <Eigen/LU>

#include "msa/elements/curved_beam.hpp"
#include "msa/errors.hpp"
#include "msa/spatial.hpp"

namespace msa::spm {

Matrix6d vjm_leg_stiffness(const Design& design, int leg, const Matrix3d& Q, double theta) {
  const LegGeometry g = leg_geometry(design, leg, Q, theta);
  const Vector3d& u = g.u;
  const Vector3d& w = g.w;
  const Vector3d& v = g.v;
  const bool base = design.actuation[leg] == Actuation::base;
  const double R1 = design.proximal.radius;
  const double R2 = design.distal.radius;
  // Virtual springs: the proximal link at its tip R1 w, the distal link at its tip R2 v (each
  // with its tip compliance), and the actuator about its axis through O.
  const Matrix6d C_proximal =
      curved_beam_global_tip_compliance(proximal_beam(design), g.proximal_arc);
  const Matrix6d C_distal = curved_beam_global_tip_compliance(distal_beam(design), g.distal_arc);
  // J_theta: how each virtual joint moves the end-effector point O (twists at O).
  Eigen::Matrix<double, 6, 13> J_theta = Eigen::Matrix<double, 6, 13>::Zero();
  J_theta.leftCols<6>() = rigid_transfer(-R1 * w);
  J_theta.middleCols<6>(6) = rigid_transfer(-R2 * v);
  J_theta.block<3, 1>(3, 12) = base ? u : w;
  Eigen::Matrix<double, 13, 13> compliance = Eigen::Matrix<double, 13, 13>::Zero();
  compliance.topLeftCorner<6, 6>() = C_proximal;
  compliance.block<6, 6>(6, 6) = C_distal;
  compliance(12, 12) = 1.0 / design.actuator_stiffness;
  const Matrix6d S0 = J_theta * compliance * J_theta.transpose();
  // J_q: the passive joints' twists at O.
  Eigen::Matrix<double, 6, 2> J_q = Eigen::Matrix<double, 6, 2>::Zero();
  J_q.block<3, 1>(3, 0) = base ? w : u;
  J_q.block<3, 1>(3, 1) = v;
  Eigen::Matrix<double, 8, 8> bordered = Eigen::Matrix<double, 8, 8>::Zero();
  bordered.topLeftCorner<6, 6>() = S0;
  bordered.topRightCorner<6, 2>() = J_q;
  bordered.bottomLeftCorner<2, 6>() = J_q.transpose();
  const Eigen::FullPivLU<Eigen::Matrix<double, 8, 8>> lu(bordered);
  if (!lu.isInvertible()) {
    throw SingularConfiguration("the VJM bordered system of leg " + std::to_string(leg + 1) +
                                " is singular");
  }
  const Eigen::Matrix<double, 8, 8> inverse = lu.inverse();
  const Matrix6d K = inverse.topLeftCorner<6, 6>();
  return 0.5 * (K + K.transpose());
}

RobotStiffness robot_stiffness_vjm(const Design& design, const Matrix3d& Q, const WorkingMode& mode,
                                   double singularity_threshold) {
  if (has_elastic_platform(design)) {
    // The VJM model is per leg, summed on a rigid platform (eq. 10).
    throw InvalidInput(
        "platform", "a rigid platform for the VJM model (use --solver dense or fast)", "elastic");
  }
  return robot_stiffness_from_legs(
      design, Q, mode, singularity_threshold,
      [&](int leg, double theta) { return vjm_leg_stiffness(design, leg, Q, theta); });
}

}  // namespace msa::spm
