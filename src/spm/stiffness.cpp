#include "msa/spm/stiffness.hpp"

#include <cmath>

#include "msa/elements/curved_beam.hpp"
#include "msa/errors.hpp"
#include "msa/spatial.hpp"
#include "msa/spm/robot_structure.hpp"

namespace msa::spm {

std::optional<engine::Solver> parse_solver(const std::string& name) {
  if (name == "dense") {
    return engine::Solver::dense;
  }
  if (name == "fast") {
    return engine::Solver::fast;
  }
  return std::nullopt;
}

namespace {
// A curved link as `segments` equal arcs, each with its exact compliance (eq. 1), from the
// chain's last node to the arc's tip `end` (given, so that one segment is the link as before, to
// the bit).
void add_curved_link(engine::ChainBuilder& chain, const CurvedBeam& beam,
                     const ArcPlacement& placement, int segments, const Vector3d& end,
                     const std::string& label) {
  CurvedBeam piece = beam;
  piece.arc_angle = beam.arc_angle / segments;
  for (int k = 0; k < segments; ++k) {
    ArcPlacement part = placement;
    part.start_direction =
        rotation_about(placement.normal, k * piece.arc_angle) * placement.start_direction;
    chain.add_flexible_link(k + 1 == segments ? end : arc_tip_point(piece, part),
                            curved_beam_global_tip_compliance(piece, part),
                            segments == 1 ? label : label + " part " + std::to_string(k + 1));
  }
}

// The leg's chain from the base to the platform side of joint 5-6 (at R2 v_i), open at its end.
engine::ChainBuilder leg_chain(const Design& design, int leg, const Matrix3d& Q, double theta,
                               int segments) {
  if (segments < 1 || segments > 1000) {
    throw InvalidInput("link segments", "a whole number from 1 to 1000", std::to_string(segments));
  }
  const LegGeometry g = leg_geometry(design, leg, Q, theta);
  const Vector3d& u = g.u;
  const Vector3d& w = g.w;
  const Vector3d& v = g.v;
  const CurvedBeam proximal = proximal_beam(design);
  const CurvedBeam distal = distal_beam(design);
  const bool base_actuated = design.actuation[leg] == Actuation::base;
  const double k = design.actuator_stiffness;
  engine::ChainBuilder chain(design.proximal.radius * u);
  chain.add_joint(revolute_joint(u, base_actuated ? k : 0.0), "joint 1-2");
  add_curved_link(chain, proximal, g.proximal_arc, segments, design.proximal.radius * w,
                  "proximal link 2-3");
  chain.add_joint(revolute_joint(w, base_actuated ? 0.0 : k), "joint 3-4");
  add_curved_link(chain, distal, g.distal_arc, segments, design.distal.radius * v,
                  "distal link 4-5");
  chain.add_joint(revolute_joint(v), "joint 5-6");
  return chain;
}
}  // namespace

engine::Model leg_model(const Design& design, int leg, const Matrix3d& Q, double theta,
                        int link_segments) {
  engine::ChainBuilder chain = leg_chain(design, leg, Q, theta, link_segments);
  return chain.add_rigid_link(Vector3d::Zero(), "platform 6-e").build();
}

engine::Model leg_model_to_platform(const Design& design, int leg, const Matrix3d& Q, double theta,
                                    int link_segments) {
  return leg_chain(design, leg, Q, theta, link_segments).build();
}

InverseKinematics checked_inverse_kinematics(const Design& design, const Matrix3d& Q,
                                             const WorkingMode& mode, double singularity_threshold,
                                             bool check_parallel) {
  const InverseKinematics ik = inverse_kinematics(design, Q, mode);
  if (!ik.all_reachable()) {
    std::string legs;
    for (int i = 0; i < design.legs; ++i) {
      if (!ik.reachable[i]) {
        legs += (legs.empty() ? "" : ", ") + std::to_string(i + 1);
      }
    }
    throw Unreachable("the orientation is out of reach of leg " + legs + " in working mode " +
                      to_string(mode));
  }
  const robot::SingularityMeasures measures = singularity_measures(design, Q, ik.theta);
  if (!(measures.serial >= singularity_threshold) || measures.serial == 0.0) {
    throw SingularConfiguration(
        "the pose is serial-singular (min |det[u_i, w_i, v_i]| = " + format_value(measures.serial) +
        ", threshold " + format_value(singularity_threshold) + ")");
  }
  if (check_parallel &&
      (!(measures.parallel >= singularity_threshold) || measures.parallel == 0.0)) {
    throw SingularConfiguration(
        "the pose is parallel-singular (|det[w_i x v_i]| = " + format_value(measures.parallel) +
        ", threshold " + format_value(singularity_threshold) + ")");
  }
  return ik;
}

RobotStiffness robot_stiffness_from_legs(
    const Design& design, const Matrix3d& Q, const WorkingMode& mode, double singularity_threshold,
    const std::function<Matrix6d(int leg, double theta)>& leg_stiffness) {
  const InverseKinematics ik =
      checked_inverse_kinematics(design, Q, mode, singularity_threshold, true);
  RobotStiffness result;
  result.theta = ik.theta;
  result.mode = mode;
  result.K.setZero();
  for (int i = 0; i < design.legs; ++i) {
    LegStiffness leg;
    leg.K = leg_stiffness(i, ik.theta[i]);
    leg.rank = engine::stiffness_rank(leg.K);
    leg.null_space = engine::stiffness_null_space(leg.K);
    result.K += leg.K;  // eq. (10)
    result.legs.push_back(leg);
  }
  // The same verdict as batch evaluation, whichever solver (M27).
  engine::require_nonsingular_stiffness(result.K, "no leg resists");
  return result;
}

RobotStiffness robot_stiffness(const Design& design, const Matrix3d& Q, const WorkingMode& mode,
                               engine::Solver solver, double singularity_threshold) {
  const auto leg_stiffness = [&](int leg, double theta) {
    const engine::Model model = leg_model(design, leg, Q, theta);
    engine::Data data(model);
    return engine::cartesian_stiffness(model, data, solver);
  };
  if (!has_elastic_platform(design)) {
    return robot_stiffness_from_legs(design, Q, mode, singularity_threshold, leg_stiffness);
  }
  // An elastic platform (M34): the legs no longer act in parallel on one body, so eq. (10) does
  // not hold; K_C is the whole structure's, condensed at O. The legs' K (on a rigid platform) are
  // kept for information.
  const InverseKinematics ik =
      checked_inverse_kinematics(design, Q, mode, singularity_threshold, true);
  RobotStiffness result;
  result.theta = ik.theta;
  result.mode = mode;
  for (int i = 0; i < design.legs; ++i) {
    LegStiffness leg;
    leg.K = leg_stiffness(i, ik.theta[i]);
    leg.rank = engine::stiffness_rank(leg.K);
    leg.null_space = engine::stiffness_null_space(leg.K);
    result.legs.push_back(leg);
  }
  result.K = elastic_platform_stiffness(design, Q, ik.theta);
  engine::require_nonsingular_stiffness(result.K, "neither the legs nor the platform resist");
  return result;
}

Matrix6d elastic_platform_stiffness(const Design& design, const Matrix3d& Q,
                                    const std::vector<double>& theta) {
  engine::StructureData data;
  return elastic_platform_stiffness(design, Q, theta, data);
}

Matrix6d elastic_platform_stiffness(const Design& design, const Matrix3d& Q,
                                    const std::vector<double>& theta, engine::StructureData& data) {
  const Matrix6d K = engine::output_stiffness(robot_structure(design, Q, theta), data);
  return 0.5 * (K + K.transpose());
}

MatrixXd velocity_jacobian(const Design& design, const Matrix3d& Q,
                           const std::vector<double>& theta) {
  MatrixXd J(design.legs, 3);
  for (int i = 0; i < design.legs; ++i) {
    const LegAxes axes = leg_axes(design, i);
    const Vector3d w = intermediate_axis(design, i, theta[i]);
    const Vector3d v = Q * axes.v_platform;
    const double det = axes.u.cross(w).dot(v);
    if (std::abs(det) < 1e-12) {
      throw SingularConfiguration("leg " + std::to_string(i + 1) + " is at a serial singularity");
    }
    // Row i of B^-1 A (M19): n_i^T / (a_i . n_i), a_i . n_i = det (base) or -det (middle).
    const Actuation actuation = leg_actuation(design, i);
    const Vector3d n = actuation_normal(actuation, axes.u, w, v);
    J.row(i) = n.transpose() / (actuation == Actuation::base ? det : -det);
  }
  return J;
}

}  // namespace msa::spm
