// The generic parallel robot's inverse and forward kinematics: Gauss-Newton on the joints'
// equations with branch continuation from the reference assembly (msa/parallel/kinematics.hpp).

#include "msa/parallel/kinematics.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include <Eigen/LU>

#include "kinematic_equations.hpp"
#include "msa/constants.hpp"
#include "msa/spatial.hpp"

namespace msa::parallel {

namespace {

/// Converged when every scaled residual is below this: 1e-12 of the robot's size for lengths,
/// 1e-12 rad for angles (the equations' rounding is some 1e-15).
constexpr double kConverged = 1e-12;
/// The intermediate steps of the continuation only need to stay on the branch: 1e-8 (Newton
/// from there to the next step's solution is as quadratic as from an exact one).
constexpr double kOnTheWay = 1e-8;
constexpr int kMaxIterations = 30;
/// Continuation steps: at most 10 % of the robot's size and 10 deg per step, halved at most
/// kMaxHalvings times when a step fails before the pose is declared out of reach.
constexpr double kStepLength = 0.1;
constexpr double kStepAngle = 10.0 * kDegree;
constexpr int kMaxHalvings = 3;

/// The unknowns of one solve: the bodies and their columns.
struct Unknowns {
  std::vector<int> bodies;
  std::vector<int> column;  ///< per body of the model, -1 when held
};

Unknowns solve_unknowns(const KinematicModel& model, const std::vector<int>& bodies) {
  Unknowns u;
  u.bodies = bodies;
  u.column.assign(model.body_count, -1);
  for (std::size_t k = 0; k < bodies.size(); ++k) {
    u.column[bodies[k]] = 6 * static_cast<int>(k);
  }
  return u;
}

/// Applies the scaled step (v / size, w per body) as a left perturbation.
void apply_step(const Unknowns& u, const VectorXd& step, double size,
                std::vector<BodyMotion>& bodies) {
  for (const int b : u.bodies) {
    const int c = u.column[b];
    const Vector3d v = step.segment<3>(c) * size;
    const Vector3d w = step.segment<3>(c + 3);
    const double angle = w.norm();
    const Matrix3d turn =
        angle > 0.0 ? Matrix3d(Eigen::AngleAxisd(angle, w / angle)) : Matrix3d::Identity();
    bodies[b].rotation = turn * bodies[b].rotation;
    bodies[b].translation = turn * bodies[b].translation + v;
  }
}

/// Gauss-Newton from `bodies` (updated in place): true when every residual is below
/// `tolerance`, then (when `polish`) one more step, the quadratic convergence's last digits. It
/// fails when the residual stalls (no 10 % decrease over four iterations) or grows tenfold: no
/// assembly near.
bool newton(const Design& design, const KinematicModel& model, const Unknowns& u,
            const detail::EquationSet& set, std::vector<BodyMotion>& bodies, KinematicsWork& work,
            double tolerance, bool polish) {
  double best = std::numeric_limits<double>::infinity();
  double first = -1.0;
  int stalled = 0;
  for (int iteration = 0; iteration < kMaxIterations; ++iteration) {
    detail::evaluate(design, model, bodies, u.column, set, work.residual, work.jacobian);
    const double norm = work.residual.size() ? work.residual.cwiseAbs().maxCoeff() : 0.0;
    if (!std::isfinite(norm)) {
      return false;
    }
    const bool converged = norm < tolerance;
    if (converged && !(polish && norm > 1e-15)) {
      return true;
    }
    if (first < 0.0) {
      first = norm;
    }
    if (norm > 10.0 * first + 1e-3) {
      return false;
    }
    if (norm < 0.9 * best) {
      best = norm;
      stalled = 0;
    } else if (++stalled >= 4) {
      return false;
    }
    work.solver.setThreshold(detail::kRankTolerance);
    work.solver.compute(work.jacobian);
    work.step = -work.solver.solve(work.residual);
    apply_step(u, work.step, model.size, bodies);
    if (converged) {
      return true;
    }
  }
  return false;
}

/// det(U^T J V) of a group's Jacobian at the current assembly: its sign (the working mode).
int group_sign(const Design& design, const KinematicModel& model, const KinematicModel::Group& g,
               const std::vector<BodyMotion>& bodies, KinematicsWork& work) {
  const Unknowns u = solve_unknowns(model, g.bodies);
  const detail::EquationSet set{&g.joints, g.rows, 6 * static_cast<int>(g.bodies.size())};
  detail::evaluate(design, model, bodies, u.column, set, work.residual, work.jacobian);
  const MatrixXd reduced = g.left.transpose() * work.jacobian * g.right;
  const double det = reduced.size() ? reduced.partialPivLu().determinant() : 1.0;
  return det > 0.0 ? 1 : -1;
}

std::string group_name(const Design& design, const KinematicModel& model, std::size_t g) {
  const int leg = model.groups[g].leg;
  return leg >= 0 ? "leg '" + design.legs[leg].name + "'" : "leg group " + std::to_string(g + 1);
}

/// One continuation step's solve at `goal` (platform coordinates or actuator motions).
struct StepGoal {
  FullPose pose;
  VectorXd actuators;
  bool by_actuators = false;
};

/// Solves one step: per leg group with the platform placed when it is fully determined (no
/// free coordinate, inverse kinematics), else all bodies at once. Returns "" or why it failed.
std::string solve_step(const Design& design, const KinematicModel& model, const StepGoal& goal,
                       bool last, std::vector<BodyMotion>& bodies, KinematicsWork& work) {
  const double tolerance = last ? kConverged : kOnTheWay;
  const bool decoupled = !goal.by_actuators && detail::platform_rows(design.pose) == 6;
  if (decoupled) {
    bodies[model.platform] = detail::platform_motion(design, model, goal.pose);
    for (std::size_t g = 0; g < model.groups.size(); ++g) {
      const KinematicModel::Group& group = model.groups[g];
      const Unknowns u = solve_unknowns(model, group.bodies);
      const detail::EquationSet set{&group.joints, group.rows,
                                    6 * static_cast<int>(u.bodies.size())};
      if (!newton(design, model, u, set, bodies, work, tolerance, last)) {
        return "the equations of " + group_name(design, model, g) + " have no solution near";
      }
    }
    return "";
  }
  std::vector<int> moving;
  for (int b = 0; b < model.body_count; ++b) {
    if (b != model.ground) {
      moving.push_back(b);
    }
  }
  std::vector<int> all(model.joints.size());
  std::iota(all.begin(), all.end(), 0);
  int rows = 0;
  for (const KinematicJoint& j : model.joints) {
    rows += j.rows;
  }
  const Unknowns u = solve_unknowns(model, moving);
  detail::EquationSet set{&all, rows, 6 * static_cast<int>(moving.size())};
  if (goal.by_actuators) {
    set.actuator_goal = &goal.actuators;
  } else {
    set.platform_goal = &goal.pose;
  }
  return newton(design, model, u, set, bodies, work, tolerance, last)
             ? ""
             : "the loop equations have no solution near";
}

/// Checks the joints that no leg group holds (between the base and the platform directly).
std::string check_direct_joints(const Design& design, const KinematicModel& model,
                                const std::vector<BodyMotion>& bodies, KinematicsWork& work) {
  std::vector<int> direct;
  int rows = 0;
  for (int k = 0; k < static_cast<int>(model.joints.size()); ++k) {
    const KinematicJoint& j = model.joints[k];
    const bool fixed_a = j.body_a == model.ground || j.body_a == model.platform;
    const bool fixed_b = j.body_b == model.ground || j.body_b == model.platform;
    if (j.rows > 0 && fixed_a && fixed_b) {
      direct.push_back(k);
      rows += j.rows;
    }
  }
  if (direct.empty()) {
    return "";
  }
  const std::vector<int> none(model.body_count, -1);
  const detail::EquationSet set{&direct, rows, 0};
  detail::evaluate(design, model, bodies, none, set, work.residual, work.jacobian);
  return work.residual.cwiseAbs().maxCoeff() < kConverged
             ? ""
             : "the platform's joint to the base does not allow it";
}

/// The number of continuation steps from the reference to `goal`.
int step_count(const KinematicModel& model, const StepGoal& start, const StepGoal& goal,
               const Design& design) {
  double steps = 1.0;
  if (goal.by_actuators) {
    for (std::size_t a = 0; a < design.actuators.size(); ++a) {
      const double d = std::abs(goal.actuators(a) - start.actuators(a));
      steps = std::max(
          steps, design.actuators[a].prismatic ? d / (kStepLength * model.size) : d / kStepAngle);
    }
  } else {
    steps = std::max(
        steps, (goal.pose.head<3>() - start.pose.head<3>()).norm() / (kStepLength * model.size));
    steps = std::max(
        steps, (goal.pose.tail<3>() - start.pose.tail<3>()).cwiseAbs().maxCoeff() / kStepAngle);
  }
  return static_cast<int>(std::ceil(steps - 1e-9));
}

StepGoal interpolate(const StepGoal& start, const StepGoal& goal, double f) {
  StepGoal g = goal;
  g.pose = start.pose + f * (goal.pose - start.pose);
  if (goal.by_actuators) {
    g.actuators = start.actuators + f * (goal.actuators - start.actuators);
  }
  return g;
}

/// The continuation (kinematics.hpp's file comment): from the reference assembly to `goal` in
/// steps, each from the previous solution, halving a failed step; after each step every leg
/// keeps its reference sign (else it crossed a serial singularity). Returns the bodies' motions
/// or throws Unreachable with `pose_text` and why.
std::vector<BodyMotion> continuation(const Design& design, const KinematicModel& model,
                                     const StepGoal& start, const StepGoal& goal,
                                     const std::string& pose_text, KinematicsWork& work) {
  std::vector<BodyMotion> bodies(model.body_count);
  const double base_step = 1.0 / step_count(model, start, goal, design);
  double done = 0.0;
  double step = base_step;
  int halvings = 0;
  while (done < 1.0) {
    const double next = std::min(1.0, done + step);
    work.trial = bodies;
    const std::string failure =
        solve_step(design, model, interpolate(start, goal, next), next >= 1.0, work.trial, work);
    if (!failure.empty()) {
      if (++halvings > kMaxHalvings) {
        throw Unreachable("the pose " + pose_text + " is out of reach: " + failure);
      }
      step *= 0.5;
      continue;
    }
    for (std::size_t g = 0; g < model.groups.size(); ++g) {
      if (group_sign(design, model, model.groups[g], work.trial, work) < 0) {
        throw Unreachable("the pose " + pose_text +
                          " is out of reach in the working mode: " + group_name(design, model, g) +
                          " crosses a serial singularity on the way from the reference assembly");
      }
    }
    bodies.swap(work.trial);
    done = next;
  }
  if (!goal.by_actuators) {
    const std::string failure = check_direct_joints(design, model, bodies, work);
    if (!failure.empty()) {
      throw Unreachable("the pose " + pose_text + " is out of reach: " + failure);
    }
  }
  return bodies;
}

Assembly make_assembly(const Design& design, const KinematicModel& model,
                       std::vector<BodyMotion> bodies) {
  Assembly a;
  a.bodies = std::move(bodies);
  a.pose = detail::platform_pose(design, model, a.bodies);
  a.actuators.resize(static_cast<Eigen::Index>(design.actuators.size()));
  for (std::size_t k = 0; k < design.actuators.size(); ++k) {
    a.actuators(static_cast<Eigen::Index>(k)) =
        design.actuators[k].reference_value +
        detail::joint_motion(model.joints[model.actuator_joint[k]], a.bodies);
  }
  a.leg_signs.assign(model.groups.size(), 1);
  return a;
}

}  // namespace

void loop_equations(const Design& design, const KinematicModel& model,
                    const std::vector<BodyMotion>& bodies, const FullPose& target,
                    VectorXd& residual, MatrixXd& jacobian) {
  std::vector<int> moving;
  for (int b = 0; b < model.body_count; ++b) {
    if (b != model.ground) {
      moving.push_back(b);
    }
  }
  std::vector<int> all(model.joints.size());
  std::iota(all.begin(), all.end(), 0);
  int rows = 0;
  for (const KinematicJoint& j : model.joints) {
    rows += j.rows;
  }
  const Unknowns u = solve_unknowns(model, moving);
  detail::EquationSet set{&all, rows, 6 * static_cast<int>(moving.size())};
  set.platform_goal = &target;
  detail::evaluate(design, model, bodies, u.column, set, residual, jacobian);
}

Assembly inverse_kinematics(const Design& design, const KinematicModel& model, const Pose& pose,
                            KinematicsWork& work) {
  StepGoal start;
  start.pose = design.pose.reference;
  StepGoal goal;
  goal.pose = full_pose(design.pose, pose);
  // Angles the short way round: the residuals compare them modulo 2 pi.
  for (int k = 3; k < kCoordinateCount; ++k) {
    goal.pose(k) = start.pose(k) + wrap_angle(goal.pose(k) - start.pose(k));
  }
  return make_assembly(
      design, model,
      continuation(design, model, start, goal, describe_pose(design.pose, pose), work));
}

Assembly forward_kinematics(const Design& design, const KinematicModel& model,
                            const VectorXd& actuators, KinematicsWork& work) {
  if (actuators.size() != static_cast<Eigen::Index>(design.actuators.size())) {
    throw InvalidInput("actuators", std::to_string(design.actuators.size()) + " values",
                       std::to_string(actuators.size()));
  }
  StepGoal start;
  start.by_actuators = true;
  start.pose = design.pose.reference;
  start.actuators = VectorXd::Zero(actuators.size());
  StepGoal goal = start;
  std::string text = "(";
  for (Eigen::Index k = 0; k < actuators.size(); ++k) {
    const Actuator& a = design.actuators[static_cast<std::size_t>(k)];
    const double motion = actuators(k) - a.reference_value;
    goal.actuators(k) = a.prismatic ? motion : wrap_angle(motion);
    text += (k > 0 ? ", " : "") +
            format_value(a.prismatic ? actuators(k) * 1e3 : actuators(k) / kDegree) +
            (a.prismatic ? " mm" : " deg");
  }
  return make_assembly(
      design, model,
      continuation(design, model, start, goal, "with actuators " + text + ")", work));
}

}  // namespace msa::parallel
