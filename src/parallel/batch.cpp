// The generic parallel robot over many poses (msa/parallel/batch.hpp).
#include "msa/parallel/batch.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/QR>
#include <Eigen/SVD>

#include "kinematic_equations.hpp"
#include "msa/errors.hpp"
#include "msa/robot/large_displacement.hpp"

namespace msa::parallel {

namespace {

// The equations of a leg group's joints (its `locked` rows too: every actuator's, zero where
// the actuator is another leg's) and their Jacobian in the twists of the leg's bodies, then the
// platform's (the last six columns), at `bodies`.
MatrixXd leg_jacobian(const BatchPlan& plan, const std::vector<BodyMotion>& bodies,
                      const KinematicModel::Group& group, const VectorXd* locked) {
  const KinematicModel& model = plan.model;
  std::vector<int> column(static_cast<std::size_t>(model.body_count), -1);
  for (std::size_t k = 0; k < group.bodies.size(); ++k) {
    column[static_cast<std::size_t>(group.bodies[k])] = 6 * static_cast<int>(k);
  }
  column[static_cast<std::size_t>(model.platform)] = 6 * static_cast<int>(group.bodies.size());
  detail::EquationSet set;
  set.joints = &group.joints;
  set.joint_rows = group.rows;
  set.columns = 6 * static_cast<int>(group.bodies.size()) + 6;
  set.actuator_goal = locked;
  VectorXd residual;
  MatrixXd jacobian;
  detail::evaluate(plan.design, model, bodies, column, set, residual, jacobian);
  return jacobian;
}

// What the measures need of one leg (the numbers of singular values that count are those of the
// reference assembly, BatchPlan's ranks).
struct LegMeasure {
  double serial = 1.0;  ///< sigma_r / sigma_1 of the leg's equations, platform held
  MatrixXd constraint;  ///< the platform twists the leg allows with its actuators locked: W t = 0
  int serial_rank = 0;
  int locked_rank = 0;
  int constraint_rank = 0;
};

double rank_ratio(const VectorXd& sigma, int rank) {
  if (rank <= 0) {
    return 1.0;  // nothing that could lose rank
  }
  if (!(sigma.size() > 0 && sigma(0) > 0.0) || rank > sigma.size()) {
    return 0.0;
  }
  return std::clamp(sigma(rank - 1) / sigma(0), 0.0, 1.0);
}

// The number of singular values above detail::kRankTolerance of the largest (the equations are
// scaled to O(1)).
int numerical_rank(const VectorXd& sigma) {
  int rank = 0;
  while (rank < sigma.size() && sigma(rank) > detail::kRankTolerance * sigma(0)) {
    ++rank;
  }
  return rank;
}

// The singular values of M, largest first: at the reference assembly (`accurate`, once per
// design, for the ranks) by an SVD; at a pose from the eigenvalues of M^T M, several times
// cheaper for these small matrices and accurate to about sqrt(eps) ~ 1e-8 of the largest:
// enough for measures compared with a threshold of 1e-6, not for ranks, which come from the
// reference.
VectorXd singular_values(const MatrixXd& M, bool accurate) {
  if (M.size() == 0) {
    // No equations (a robot whose only joints join the base to the platform has no leg bodies,
    // so no leg constrains the platform through them): no singular value, nothing to lose.
    return VectorXd();
  }
  if (accurate) {
    return Eigen::JacobiSVD<MatrixXd>(M).singularValues();
  }
  const MatrixXd gram = M.transpose() * M;
  const Eigen::SelfAdjointEigenSolver<MatrixXd> eigen(gram, Eigen::EigenvaluesOnly);
  return eigen.eigenvalues().reverse().cwiseMax(0.0).cwiseSqrt();
}

// One leg: A (its bodies' columns) and B (the platform's) of its equations. Serial: A's joint
// rows. Locked: with the actuators' rows, the combinations y of rows with y^T A = 0 (A's left
// null space beyond `locked_rank`: the last columns of Q of A's pivoted QR) leave y^T B t = 0 on
// the platform's twist t: the leg's constraint (and actuation) directions (M53).
LegMeasure leg_measure(const BatchPlan& plan, const std::vector<BodyMotion>& bodies, std::size_t g,
                       const VectorXd& locked, int serial_rank, int locked_rank,
                       int constraint_rank) {
  const KinematicModel::Group& group = plan.model.groups[g];
  const MatrixXd J = leg_jacobian(plan, bodies, group, &locked);
  const Eigen::Index n = 6 * static_cast<Eigen::Index>(group.bodies.size());
  LegMeasure measure;
  // Negative ranks: the reference assembly, where they are found (accurately).
  const bool reference = serial_rank < 0;
  const VectorXd sigma = singular_values(J.topLeftCorner(group.rows, n), reference);
  measure.serial_rank = reference ? numerical_rank(sigma) : serial_rank;
  measure.serial = rank_ratio(sigma, measure.serial_rank);
  const Eigen::ColPivHouseholderQR<MatrixXd> qr(J.leftCols(n));
  measure.locked_rank =
      reference ? numerical_rank(singular_values(J.leftCols(n), true)) : locked_rank;
  const MatrixXd Q = qr.householderQ();
  const MatrixXd constraint =
      Q.rightCols(J.rows() - measure.locked_rank).transpose() * J.rightCols(6);
  // An orthonormal basis of the directions the leg constrains (the row space of `constraint`,
  // of its reference rank): every leg counts alike in the parallel measure, whatever the scale
  // of its equations.
  measure.constraint_rank =
      reference ? numerical_rank(singular_values(constraint, true)) : constraint_rank;
  if (measure.constraint_rank == 0 || constraint.rows() == 0) {
    measure.constraint.resize(0, 6);  // a leg that constrains nothing (a passive 6-dof leg)
    return measure;
  }
  const Eigen::ColPivHouseholderQR<MatrixXd> rows(constraint.transpose());
  const MatrixXd basis = rows.householderQ();
  measure.constraint = basis.leftCols(measure.constraint_rank).transpose();
  return measure;
}

// The robot's measures and the ranks they used (negative ranks: found here, the reference's);
// `stacked` gets the legs' platform constraints when not null.
robot::SingularityMeasures measures_with_ranks(const BatchPlan& plan,
                                               const std::vector<BodyMotion>& bodies,
                                               std::vector<int>& serial_ranks,
                                               std::vector<int>& locked_ranks,
                                               std::vector<int>& constraint_ranks,
                                               int& platform_rank, MatrixXd* stacked = nullptr) {
  const VectorXd locked = VectorXd::Zero(static_cast<Eigen::Index>(plan.design.actuators.size()));
  robot::SingularityMeasures measures;
  measures.serial = 1.0;
  std::vector<MatrixXd> constraints;
  Eigen::Index rows = 0;
  for (std::size_t g = 0; g < plan.model.groups.size(); ++g) {
    const LegMeasure leg =
        leg_measure(plan, bodies, g, locked, serial_ranks[g], locked_ranks[g], constraint_ranks[g]);
    serial_ranks[g] = leg.serial_rank;
    locked_ranks[g] = leg.locked_rank;
    constraint_ranks[g] = leg.constraint_rank;
    measures.serial = std::min(measures.serial, leg.serial);
    rows += leg.constraint.rows();
    constraints.push_back(leg.constraint);
  }
  MatrixXd W(rows, 6);
  Eigen::Index row = 0;
  for (const MatrixXd& c : constraints) {
    W.middleRows(row, c.rows()) = c;
    row += c.rows();
  }
  const VectorXd sigma = singular_values(W, platform_rank < 0);
  if (stacked != nullptr) {
    *stacked = W;
  }
  if (platform_rank < 0) {
    platform_rank = numerical_rank(sigma);
  }
  measures.parallel = rank_ratio(sigma, platform_rank);
  return measures;
}

}  // namespace

BatchPlan make_batch_plan(Design design) {
  validate(design);
  BatchPlan plan{std::move(design), {}, {}, {}, {}, -1};
  plan.model = kinematic_model(plan.design);
  const std::size_t legs = plan.model.groups.size();
  plan.leg_ranks.assign(legs, -1);
  plan.locked_ranks.assign(legs, -1);
  plan.constraint_ranks.assign(legs, -1);
  const std::vector<BodyMotion> reference(static_cast<std::size_t>(plan.model.body_count));
  measures_with_ranks(plan, reference, plan.leg_ranks, plan.locked_ranks, plan.constraint_ranks,
                      plan.platform_rank);
  return plan;
}

robot::SingularityMeasures singularity_measures(const BatchPlan& plan, const Assembly& assembly) {
  std::vector<int> serial = plan.leg_ranks;
  std::vector<int> locked = plan.locked_ranks;
  std::vector<int> constraint = plan.constraint_ranks;
  int platform = plan.platform_rank;
  return measures_with_ranks(plan, assembly.bodies, serial, locked, constraint, platform);
}

MatrixXd locked_platform_constraints(const BatchPlan& plan, const Assembly& assembly) {
  std::vector<int> serial = plan.leg_ranks;
  std::vector<int> locked = plan.locked_ranks;
  std::vector<int> constraint = plan.constraint_ranks;
  int platform = plan.platform_rank;
  MatrixXd W;
  measures_with_ranks(plan, assembly.bodies, serial, locked, constraint, platform, &W);
  return W;
}

void evaluate_pose(const BatchPlan& plan, const robot::Pose& pose,
                   const robot::BatchRequest& request, PoseWork& work, robot::PoseResult& result) {
  if (request.large_displacement && !request.point.isZero()) {
    throw InvalidInput("point", "the platform point P (a parallel design has no tool point)",
                       "a point off P");
  }
  if (request.indices && request.conditioning) {
    throw InvalidInput("index", "an index a parallel design computes (not conditioning yet)",
                       "conditioning");
  }
  if (plan.design.actuators.size() > static_cast<std::size_t>(robot::kMaxActuatedJoints)) {
    throw InvalidInput("actuators", "at most 8 actuated joints over many poses",
                       std::to_string(plan.design.actuators.size()));
  }
  result = robot::PoseResult{};
  Assembly assembly;
  try {
    assembly = inverse_kinematics(plan.design, plan.model, pose, work.kinematics);
  } catch (const Unreachable&) {
    result.status = robot::PoseStatus::unreachable;
    return;
  }
  for (Eigen::Index k = 0; k < assembly.actuators.size(); ++k) {
    result.theta[static_cast<std::size_t>(k)] = assembly.actuators(k);
  }
  result.singularity = singularity_measures(plan, assembly);
  if (result.singularity.serial < request.singularity_threshold ||
      result.singularity.parallel < request.singularity_threshold) {
    result.status = robot::PoseStatus::singular;
    return;
  }
  const engine::Structure structure = structure_at(plan.design, plan.model, assembly);
  try {
    result.K = engine::output_stiffness(structure, work.structure);
  } catch (const SingularConfiguration&) {
    result.status = robot::PoseStatus::singular;
    return;
  }
  const FullPose& p = assembly.pose;
  const Matrix3d Q = orientation(p(3), p(4), p(5));
  if (request.indices || request.deflection) {
    robot::fill_pose_indices(request, Q, result);
  }
  if (request.large_displacement && result.status == robot::PoseStatus::ok) {
    // The robot's size scales its rotations in linear-error (M49).
    robot::fill_large_displacement_indices(structure, Q, plan.model.size, request, result);
  }
}

void evaluate_batch(const BatchPlan& plan, const std::vector<robot::Pose>& poses,
                    const robot::BatchRequest& request, int threads,
                    std::vector<robot::PoseResult>& results,
                    const std::function<void(std::size_t)>& progress) {
  results.resize(poses.size());
  robot::evaluate_in_blocks(
      poses.size(), threads, 1,
      [&](std::size_t begin, std::size_t end) {
        // One work buffer per block call: evaluate_in_blocks calls with at most `step` (1) poses,
        // so a thread-local one keeps the pattern analysed once per thread.
        thread_local PoseWork work;
        for (std::size_t k = begin; k < end; ++k) {
          evaluate_pose(plan, poses[k], request, work, results[k]);
        }
      },
      progress);
}

}  // namespace msa::parallel
