// The generic parallel robot over many poses (msa/parallel/batch.hpp): the same results on any
// number of threads, the statuses, the singularity measures against the hexapod's line geometry
// (Gosselin's Jacobian), and the indices against the robot layer's from the pose's own K.
#include "msa/parallel/batch.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <iterator>
#include <random>

#include "msa/constants.hpp"
#include "msa/errors.hpp"
#include "msa/io/parallel_design_yaml.hpp"
#include "support/examples.hpp"

namespace msa::parallel {
namespace {

using msa::test::kExamples;

BatchPlan plan_of(const std::string& file) {
  return make_batch_plan(io::load_parallel_design(kExamples + "parallel/" + file));
}

// Poses around the reference assembly: lengths within +-3 cm, angles within +-6 deg.
std::vector<robot::Pose> poses_near_reference(const BatchPlan& plan, int count, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const PoseSpecification& spec = plan.design.pose;
  std::vector<robot::Pose> poses(static_cast<std::size_t>(count));
  for (robot::Pose& pose : poses) {
    pose.resize(static_cast<Eigen::Index>(spec.chosen.size()));
    for (std::size_t k = 0; k < spec.chosen.size(); ++k) {
      const bool angle = is_angle(spec.chosen[k]);
      pose(static_cast<Eigen::Index>(k)) =
          spec.reference(static_cast<int>(spec.chosen[k])) + (angle ? 0.1 : 0.03) * unit(rng);
    }
  }
  return poses;
}

TEST(ParallelBatch, ResultsDoNotDependOnTheThreadCount) {
  for (const char* file : {"hexapod.yaml", "delta.yaml", "3prs.yaml"}) {
    SCOPED_TRACE(file);
    const BatchPlan plan = plan_of(file);
    std::vector<robot::Pose> poses = poses_near_reference(plan, 24, 1);
    poses.push_back(poses.front());
    poses.back()(0) += 10.0;  // 10 m away: out of reach of the Delta's rods
    robot::BatchRequest request;
    request.indices = true;
    std::vector<robot::PoseResult> one, two;
    evaluate_batch(plan, poses, request, 1, one);
    evaluate_batch(plan, poses, request, 2, two);
    ASSERT_EQ(one.size(), poses.size());
    for (std::size_t k = 0; k < poses.size(); ++k) {
      EXPECT_EQ(one[k].status, two[k].status);
      EXPECT_EQ(one[k].K, two[k].K);  // bit for bit
      EXPECT_EQ(one[k].theta, two[k].theta);
    }
    if (std::string(file) == "delta.yaml") {
      EXPECT_EQ(one.back().status, robot::PoseStatus::unreachable);
    }
    EXPECT_EQ(one.front().status, robot::PoseStatus::ok);
  }
}

// Each result's indices are the robot layer's of its own K (fill_pose_indices at the pose's
// orientation), its actuators' values those of the inverse kinematics: the batch adds nothing of
// its own.
TEST(ParallelBatch, APoseIsItsInverseKinematicsAndStiffness) {
  const BatchPlan plan = plan_of("hexapod.yaml");
  const std::vector<robot::Pose> poses = poses_near_reference(plan, 5, 2);
  robot::BatchRequest request;
  request.indices = true;
  std::vector<robot::PoseResult> results;
  evaluate_batch(plan, poses, request, 1, results);
  KinematicsWork work;
  engine::StructureData data;
  for (std::size_t k = 0; k < poses.size(); ++k) {
    const Assembly assembly = inverse_kinematics(plan.design, plan.model, poses[k], work);
    EXPECT_EQ(results[k].K, stiffness_at(plan.design, plan.model, assembly, data));
    for (Eigen::Index a = 0; a < assembly.actuators.size(); ++a) {
      EXPECT_EQ(results[k].theta[static_cast<std::size_t>(a)], assembly.actuators(a));
    }
    robot::PoseResult expected;
    expected.K = results[k].K;
    const FullPose& p = assembly.pose;
    robot::fill_pose_indices(request, orientation(p(3), p(4), p(5)), expected);
    EXPECT_EQ(results[k].worst_force_deflection, expected.worst_force_deflection);
    EXPECT_EQ(results[k].rotational_eigenvalues, expected.rotational_eigenvalues);
  }
}

// The parallel measure's rows for a 6-UPS hexapod: with its actuator locked a leg keeps its
// length, u . (v + w x A) = 0 for the velocity of its platform joint A along its direction u,
// i.e. the row (size u, A x u) in the scaled twist (v / size, w) (Gosselin 1990's line
// coordinates): each leg's row must be parallel to it, to rounding (1e-12).
TEST(ParallelBatch, TheHexapodsLockedLegsConstrainAlongTheirLines) {
  const BatchPlan plan = plan_of("hexapod.yaml");
  const double size = plan.model.size;
  KinematicsWork work;
  for (const robot::Pose& pose : poses_near_reference(plan, 10, 3)) {
    const Assembly assembly = inverse_kinematics(plan.design, plan.model, pose, work);
    const engine::Structure structure = structure_at(plan.design, plan.model, assembly);
    const MatrixXd W = locked_platform_constraints(plan, assembly);
    ASSERT_EQ(W.cols(), 6);
    // Each leg's line: its base node (grounded) to its platform node (the one rigidly joined
    // to P): the actuator's axis, after the motion.
    int matched = 0;
    for (const Actuator& actuator : plan.design.actuators) {
      const Joint& joint =
          std::get<Joint>(structure.element(actuator.element).kind);  // the prismatic joint
      const Vector3d u = joint.free_twists.col(0).head<3>().normalized();
      const Vector3d on_line = structure.position(structure.element(actuator.element).first_node);
      Vector6d line;
      line << size * u, on_line.cross(u);  // A x u is the same for any point A of the line
      line.normalize();
      for (Eigen::Index r = 0; r < W.rows(); ++r) {
        const Vector6d row = W.row(r).transpose().normalized();
        if (std::abs(std::abs(row.dot(line)) - 1.0) < 1e-12) {
          ++matched;
          break;
        }
      }
    }
    EXPECT_EQ(matched, 6);
    const robot::SingularityMeasures measures = singularity_measures(plan, assembly);
    EXPECT_GT(measures.parallel, 0.0);
    EXPECT_LE(measures.parallel, 1.0);
    EXPECT_GT(measures.serial, 0.0);
    EXPECT_LE(measures.serial, 1.0);
  }
}

}  // namespace
}  // namespace msa::parallel

namespace msa::parallel {
namespace {

std::string hexapod_text() {
  std::ifstream file(kExamples + "parallel/hexapod.yaml");
  return std::string(std::istreambuf_iterator<char>(file), std::istreambuf_iterator<char>());
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return at == std::string::npos ? text : text.replace(at, from.size(), to);
}

// The hexapod's 200 mm stroke (range: [0.45 m, 0.65 m]): the platform 0.7 m up needs 0.724 m
// legs (sqrt of the joint circles' offset squared plus 0.7^2, by the file's geometry), out of
// it; 0.6 m up needs 0.629 m, within it.
TEST(ParallelRanges, ALegBeyondItsStrokeIsUnreachable) {
  const BatchPlan plan = plan_of("hexapod.yaml");
  robot::Pose high(6), within(6);
  high << 0, 0, 0.7, 0, 0, 0;
  within << 0, 0, 0.6, 0, 0, 0;
  KinematicsWork work;
  try {
    inverse_kinematics(plan.design, plan.model, high, work);
    ADD_FAILURE() << "no Unreachable";
  } catch (const Unreachable& error) {
    EXPECT_NE(std::string(error.what())
                  .find("actuator 'actuator a 1' would be at 0.7243 m, "
                        "outside its range 0.45 m .. 0.65 m"),
              std::string::npos)
        << error.what();
  }
  const Assembly assembly = inverse_kinematics(plan.design, plan.model, within, work);
  const double offset = (Vector3d(0.289778, 0.077646, 0) - Vector3d(0.106066, 0.106066, 0)).norm();
  EXPECT_NEAR(assembly.actuators(0), std::hypot(offset, 0.6), 1e-5);  // the file's 6 digits
  std::vector<robot::PoseResult> results;
  evaluate_batch(plan, {high, within}, robot::BatchRequest{}, 1, results);
  EXPECT_EQ(results[0].status, robot::PoseStatus::unreachable);
  EXPECT_EQ(results[1].status, robot::PoseStatus::ok);
}

TEST(ParallelRanges, ARangeIsReadAndCheckedWhereItIsWritten) {
  const std::string text = hexapod_text();
  const Design design = io::parse_parallel_design(text, "h.yaml");
  EXPECT_EQ(design.actuators.front().lower, 0.45);
  EXPECT_EQ(design.actuators.front().upper, 0.65);
  const auto error_of = [](const std::string& bad) {
    try {
      io::parse_parallel_design(bad, "h.yaml");
    } catch (const io::DesignFileError& error) {
      return std::string(error.what());
    }
    return std::string("no error");
  };
  const std::string range = "range: [0.45 m, 0.65 m]}";
  EXPECT_NE(error_of(replaced(text, range, "range: [0.65 m, 0.45 m]}")).find("expected min < max"),
            std::string::npos);
  EXPECT_NE(error_of(replaced(text, range, "range: [0.55 m, 0.65 m]}"))
                .find("expected a range containing the actuator's value in the reference"),
            std::string::npos);
  EXPECT_NE(error_of(replaced(text, range, "range: [0.45 m]}")).find("expected [min, max]"),
            std::string::npos);
  EXPECT_NE(error_of(replaced(text, "{joint: spherical, name: platform joint a}",
                              "{joint: spherical, name: platform joint a, range: [0, 1]}"))
                .find("only an actuated joint has a 'range'"),
            std::string::npos);
}

}  // namespace
}  // namespace msa::parallel
