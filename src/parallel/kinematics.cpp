// The generic parallel robot's inverse and forward kinematics: Gauss-Newton on the joints'
// equations with branch continuation from the reference assembly (msa/parallel/kinematics.hpp).

#include "msa/parallel/kinematics.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <iomanip>
#include <numeric>
#include <sstream>

#include <Eigen/LU>

#include "kinematic_equations.hpp"
#include "msa/constants.hpp"
#include "msa/spatial.hpp"

namespace msa::parallel {

namespace {

/// Converged when every scaled residual is below this: 1e-12 of the robot's size for lengths,
/// 1e-12 rad for angles (the equations' rounding is some 1e-15).
constexpr double kConverged = 1e-12;
/// The intermediate steps of the continuation only need to stay on the branch: 1e-4 of the
/// robot's size (0.05 mm on a Delta) is a thousandth of a step, and Newton from there to the
/// next step's solution converges as from an exact one (a step or two fewer per step).
constexpr double kOnTheWay = 1e-4;
constexpr int kMaxIterations = 30;
/// Continuation steps: at most 10 % of the robot's size and 10 deg per step, halved at most
/// kMaxHalvings times when a step fails before the pose is declared out of reach.
constexpr double kStepLength = 0.1;
constexpr double kStepAngle = 10.0 * kDegree;
constexpr int kMaxHalvings = 3;

/// Applies the scaled step (v / size, w per body) as a left perturbation.
void apply_step(const KinematicUnknowns& u, const VectorXd& step, double size,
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

/// The minimum-norm least-squares step -J^+ r, from the normal equations damped by 1e-12 of
/// their largest entry: a direction J does not see (an idle motion) gets no step, as with the
/// pseudo-inverse, and the damping changes the others by (1e-12 / sigma^2) relative, nothing
/// for the scaled equations' singular values (sigma^2 >= 1e-6 away from a singularity).
void least_squares_step(const KinematicUnknowns& u, KinematicsWork& work) {
  detail::normal_matrix(work.jacobian, work.blocks, u.column, work.normal);
  const double damping = 1e-12 * std::max(1e-300, work.normal.diagonal().maxCoeff());
  work.normal.diagonal().array() += damping;
  work.step.noalias() = work.jacobian.transpose() * work.residual;
  work.solver.compute(work.normal);
  work.step = -work.solver.solve(work.step);
}

/// Gauss-Newton from `bodies` (updated in place): true when every residual is below
/// `tolerance`, then (when `polish`) one more step, the quadratic convergence's last digits. It
/// fails when the residual stalls (no 10 % decrease over four iterations) or grows tenfold: no
/// assembly near.
bool newton(const Design& design, const KinematicModel& model, const KinematicUnknowns& u,
            const detail::EquationSet& set, std::vector<BodyMotion>& bodies, KinematicsWork& work,
            double tolerance, bool polish) {
  double best = std::numeric_limits<double>::infinity();
  double first = -1.0;
  int stalled = 0;
  for (int iteration = 0; iteration < kMaxIterations; ++iteration) {
    work.blocks.clear();
    detail::evaluate(design, model, bodies, u.column, set, work.residual, work.jacobian,
                     &work.blocks);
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
    least_squares_step(u, work);
    apply_step(u, work.step, model.size, bodies);
    if (converged) {
      return true;
    }
  }
  return false;
}

/// sign det(U^T J V) of a group's Jacobian `work.jacobian` (its rows and columns): the
/// working mode (kinematics.hpp, Group).
int jacobian_sign(const KinematicModel::Group& g, KinematicsWork& work) {
  if (g.rank == 0) {
    return 1;
  }
  const MatrixXd& J = work.jacobian;
  if (g.left.size() == 0 && g.right.size() == 0) {
    work.reduced = J;
  } else if (g.left.size() == 0) {
    work.reduced.noalias() = J * g.right;
  } else if (g.right.size() == 0) {
    work.reduced.noalias() = g.left.transpose() * J;
  } else {
    work.reduced.noalias() = g.left.transpose() * J * g.right;
  }
  return work.reduced.partialPivLu().determinant() * g.reference_sign > 0.0 ? 1 : -1;
}

/// The group's sign at the current assembly (its Jacobian evaluated afresh).
int group_sign(const Design& design, const KinematicModel& model, const KinematicModel::Group& g,
               const std::vector<BodyMotion>& bodies, KinematicsWork& work) {
  const detail::EquationSet set{&g.joints, g.rows, g.unknowns.columns};
  detail::evaluate(design, model, bodies, g.unknowns.column, set, work.residual, work.jacobian);
  return jacobian_sign(g, work);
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

/// A step's outcome: solved, no solution near (the pose is beyond reach or the step too long),
/// or solved on another branch of `group` (it crossed a serial singularity).
struct StepOutcome {
  enum Kind { solved, no_solution, crossed } kind = solved;
  std::size_t group = 0;
};

/// Solves one step: per leg group with the platform placed when it is fully determined (no
/// free coordinate, inverse kinematics), else all bodies at once; then checks every leg's sign.
StepOutcome solve_step(const Design& design, const KinematicModel& model, const StepGoal& goal,
                       bool last, std::vector<BodyMotion>& bodies, KinematicsWork& work) {
  const double tolerance = last ? kConverged : kOnTheWay;
  const bool decoupled = !goal.by_actuators && detail::platform_rows(design.pose) == 6;
  if (decoupled) {
    bodies[model.platform] = detail::platform_motion(design, model, goal.pose);
    for (std::size_t g = 0; g < model.groups.size(); ++g) {
      const KinematicModel::Group& group = model.groups[g];
      const detail::EquationSet set{&group.joints, group.rows, group.unknowns.columns};
      if (!newton(design, model, group.unknowns, set, bodies, work, tolerance, last)) {
        return {StepOutcome::no_solution, g};
      }
      // The last Jacobian is the group's at the solution (or a polishing step before it).
      if (jacobian_sign(group, work) < 0) {
        return {StepOutcome::crossed, g};
      }
    }
    return {};
  }
  detail::EquationSet set{&model.all_joints, model.all_rows, model.moving.columns};
  if (goal.by_actuators) {
    set.actuator_goal = &goal.actuators;
  } else {
    set.platform_goal = &goal.pose;
  }
  if (!newton(design, model, model.moving, set, bodies, work, tolerance, last)) {
    return {StepOutcome::no_solution, 0};
  }
  for (std::size_t g = 0; g < model.groups.size(); ++g) {
    if (group_sign(design, model, model.groups[g], bodies, work) < 0) {
      return {StepOutcome::crossed, g};
    }
  }
  return {};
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
/// steps, each from the previous solution, halving a failed step; every leg keeps its
/// reference sign (else it crossed a serial singularity). Returns the bodies' motions or throws
/// Unreachable with `pose_text()` and why.
std::vector<BodyMotion> continuation(const Design& design, const KinematicModel& model,
                                     const StepGoal& start, const StepGoal& goal,
                                     const std::function<std::string()>& pose_text,
                                     KinematicsWork& work) {
  std::vector<BodyMotion> bodies(model.body_count);
  double done = 0.0;
  double step = 1.0 / step_count(model, start, goal, design);
  int halvings = 0;
  while (done < 1.0) {
    const double next = std::min(1.0, done + step);
    work.trial = bodies;
    const StepOutcome outcome =
        solve_step(design, model, interpolate(start, goal, next), next >= 1.0, work.trial, work);
    if (outcome.kind != StepOutcome::solved) {
      if (++halvings <= kMaxHalvings) {
        step *= 0.5;
        continue;
      }
      if (outcome.kind == StepOutcome::crossed) {
        throw Unreachable("the pose " + pose_text() + " is out of reach in the working mode: " +
                          group_name(design, model, outcome.group) +
                          " crosses a serial singularity on the way from the reference assembly");
      }
      throw Unreachable(
          "the pose " + pose_text() + " is out of reach: " +
          (model.groups.size() > 0 && detail::platform_rows(design.pose) == 6 && !goal.by_actuators
               ? "the equations of " + group_name(design, model, outcome.group) +
                     " have no solution on the way from the reference assembly (the leg cannot "
                     "reach its platform joint there)"
               : std::string("the loop equations have no solution on the way from the reference "
                             "assembly (no assembly of the legs reaches it)")));
    }
    bodies.swap(work.trial);
    done = next;
  }
  if (!goal.by_actuators) {
    const std::string failure = check_direct_joints(design, model, bodies, work);
    if (!failure.empty()) {
      throw Unreachable("the pose " + pose_text() + " is out of reach: " + failure);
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
                    VectorXd& residual, MatrixXd& jacobian, const VectorXd* actuators) {
  detail::EquationSet set{&model.all_joints, model.all_rows, model.moving.columns};
  set.platform_goal = &target;
  set.actuator_goal = actuators;
  detail::evaluate(design, model, bodies, model.moving.column, set, residual, jacobian);
}

namespace {

// "0.812 m" or "35.2 deg": an actuator's value as written, for messages.
std::string actuator_value_text(const Actuator& actuator, double value) {
  std::ostringstream text;
  text << std::setprecision(4) << (actuator.prismatic ? value : value / kDegree)
       << (actuator.prismatic ? " m" : " deg");
  return text.str();
}

// Unreachable unless every actuator's value lies within its range (Actuator::lower, upper).
void require_within_ranges(const Design& design, const Assembly& assembly, const Pose& pose) {
  for (std::size_t k = 0; k < design.actuators.size(); ++k) {
    const Actuator& a = design.actuators[k];
    const double value = assembly.actuators(static_cast<Eigen::Index>(k));
    if (value < a.lower || value > a.upper) {
      throw Unreachable("the pose " + describe_pose(design.pose, pose) +
                        " is out of reach: actuator '" + a.name + "' would be at " +
                        actuator_value_text(a, value) + ", outside its range " +
                        actuator_value_text(a, a.lower) + " .. " + actuator_value_text(a, a.upper));
    }
  }
}

}  // namespace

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
  Assembly assembly = make_assembly(
      design, model,
      continuation(
          design, model, start, goal, [&] { return describe_pose(design.pose, pose); }, work));
  require_within_ranges(design, assembly, pose);
  return assembly;
}

Assembly forward_kinematics(const Design& design, const KinematicModel& model,
                            const VectorXd& actuators, KinematicsWork& work) {
  if (actuators.size() != static_cast<Eigen::Index>(design.actuators.size())) {
    throw InvalidInput("actuators", std::to_string(design.actuators.size()) + " values",
                       std::to_string(actuators.size()));
  }
  for (Eigen::Index k = 0; k < actuators.size(); ++k) {
    // As the inverse kinematics: a value outside an actuator's range is no assembly of the robot.
    const Actuator& a = design.actuators[static_cast<std::size_t>(k)];
    if (actuators(k) < a.lower || actuators(k) > a.upper) {
      throw Unreachable("actuator '" + a.name + "' at " + actuator_value_text(a, actuators(k)) +
                        " is outside its range " + actuator_value_text(a, a.lower) + " .. " +
                        actuator_value_text(a, a.upper));
    }
  }
  StepGoal start;
  start.by_actuators = true;
  start.pose = design.pose.reference;
  start.actuators = VectorXd::Zero(actuators.size());
  StepGoal goal = start;
  for (Eigen::Index k = 0; k < actuators.size(); ++k) {
    const Actuator& a = design.actuators[static_cast<std::size_t>(k)];
    const double motion = actuators(k) - a.reference_value;
    goal.actuators(k) = a.prismatic ? motion : wrap_angle(motion);
  }
  const auto text = [&] {
    std::string t = "with actuators (";
    for (Eigen::Index k = 0; k < actuators.size(); ++k) {
      const bool prismatic = design.actuators[static_cast<std::size_t>(k)].prismatic;
      t += (k > 0 ? ", " : "") +
           format_value(prismatic ? actuators(k) * 1e3 : actuators(k) / kDegree) +
           (prismatic ? " mm" : " deg");
    }
    return t + ")";
  };
  return make_assembly(design, model, continuation(design, model, start, goal, text, work));
}

}  // namespace msa::parallel
