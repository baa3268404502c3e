// The spherical robot in the nonlinear model (M44-M47): at zero load its tangent is K_C, at a
// small load its deflection is the linear one, and under a patient's push the two part.
#include <gtest/gtest.h>

#include <cstdlib>
#include <vector>

#include "msa/constants.hpp"
#include "msa/engine/nonlinear.hpp"
#include "msa/io/design_yaml.hpp"
#include "msa/robot/pose_indices.hpp"
#include "msa/spatial.hpp"
#include "msa/spm/batch.hpp"
#include "msa/spm/robot_structure.hpp"
#include "msa/spm/stiffness.hpp"
#include "support/cli_runner.hpp"
#include "support/examples.hpp"
#include "support/matchers.hpp"

namespace msa::spm {
namespace robot_nonlinear_test {

Matrix3d orientation_zyx_deg(double z, double y, double x) {
  const double d = 3.14159265358979323846 / 180.0;
  return (Eigen::AngleAxisd(z * d, Vector3d::UnitZ()) *
          Eigen::AngleAxisd(y * d, Vector3d::UnitY()) * Eigen::AngleAxisd(x * d, Vector3d::UnitX()))
      .toRotationMatrix();
}

// Every example design at home and at an oblique pose: the structure's joints (revolute, the
// actuators elastic), its rigid platform and its curved links (one co-rotational element each,
// their exact stiffness at rest) give back the linear K_C. Two solvers of the same linear
// equations at rest: 1e-10, the chain solvers' own agreement bar (M33).
TEST(RobotNonlinear, UnloadedTangentIsTheLinearStiffness) {
  int compared = 0;
  for (const Design& design : test::example_designs()) {
    for (const Matrix3d& Q : {Matrix3d(Matrix3d::Identity()), orientation_zyx_deg(20, -15, 10)}) {
      RobotStiffness linear;
      try {
        linear = robot_stiffness(design, Q, default_mode(design), engine::Solver::dense, 1e-3);
      } catch (const std::exception&) {
        continue;
      }
      const engine::Structure s = robot_structure(design, Q, linear.theta);
      const engine::NonlinearSolution solution = engine::solve_nonlinear(s, Vector6d::Zero());
      ASSERT_TRUE(solution.tangent_stiffness.has_value()) << design.name;
      EXPECT_TRUE(test::near_diagonal_scaled(*solution.tangent_stiffness, linear.K, 1e-10))
          << design.name;
      ++compared;
    }
  }
  EXPECT_GE(compared, 7);  // every example at both poses but one that cannot reach (7 of 8)
}

TEST(RobotNonlinear, ASmallLoadGivesTheLinearDeflection) {
  const Design design = test::example_designs().front();
  const Matrix3d Q = orientation_zyx_deg(20, -15, 10);
  const RobotStiffness linear =
      robot_stiffness(design, Q, default_mode(design), engine::Solver::dense, 1e-3);
  const engine::Structure s = robot_structure(design, Q, linear.theta);
  // A push along the platform axis at a handle 0.12 m above O, as the wrench at O.
  const Vector3d axis = Q.col(2);
  const Vector3d handle = 0.12 * axis;
  const auto wrench_at_O = [&](double newtons) {
    const Vector3d F = newtons * axis;
    Vector6d W;
    W << F, handle.cross(F);
    return W;
  };
  const Vector6d small = wrench_at_O(1e-3);
  const engine::NonlinearSolution a = engine::solve_nonlinear(s, small);
  ASSERT_EQ(a.status, engine::NonlinearStatus::converged) << a.message;
  const Vector6d linear_small = linear.K.ldlt().solve(small);
  // The nonlinear part grows with the deflection over the links' size: 1e-5 relative here.
  EXPECT_LT((a.output_deflection - linear_small).norm(), 1e-4 * linear_small.norm());
}

// Splitting each curved link into arcs (exact compliances in series) leaves K_C as it is, and
// under a patient's push the nonlinear deflection settles as the arcs get shorter: 10 N sideways
// at a handle 0.12 m above O at home (O moves by about 24 mm and the platform turns by 18 deg in
// the linear model).
TEST(RobotNonlinear, SplitLinksKeepKcAndTheLoadedDeflectionConverges) {
  // A convergence study (1, 2 and 4 arcs per link, 30 s under the sanitizers), whose code the
  // other tests here run sanitized (MSA_SANITIZED, make sanitize).
  if (std::getenv("MSA_SANITIZED") != nullptr) {
    GTEST_SKIP() << "a convergence study: run unsanitized";
  }
  const Design design = test::example_designs().front();
  const Matrix3d Q = Matrix3d::Identity();
  const RobotStiffness linear =
      robot_stiffness(design, Q, default_mode(design), engine::Solver::dense, 1e-3);
  const Vector3d handle = 0.12 * Q.col(2);
  const Vector3d F = 10.0 * Q.col(0);
  Vector6d W;
  W << F, handle.cross(F);
  std::vector<Vector6d> deflections;
  for (const int segments : {1, 2, 4}) {
    const engine::Structure s =
        robot_structure(design, Q, linear.theta, RobotStructureOptions{segments, Vector3d::Zero()});
    engine::StructureData data;
    // A series of exact arcs is the exact arc: rounding only (1e-10, as M33).
    EXPECT_TRUE(test::near_diagonal_scaled(engine::output_stiffness(s, data), linear.K, 1e-10))
        << segments;
    const engine::NonlinearSolution solution = engine::solve_nonlinear(s, W);
    ASSERT_EQ(solution.status, engine::NonlinearStatus::converged) << solution.message;
    deflections.push_back(solution.output_deflection);
  }
  const Vector6d linear_deflection = linear.K.ldlt().solve(W);
  const auto size = [](const Vector6d& t) { return t.head<3>().norm() + 0.1 * t.tail<3>().norm(); };
  // Halving the arcs again changes the answer by a quarter as much (second order), and by
  // 2e-3 of it at four arcs a link (measured 1.2e-3); the linear answer is 10 % away.
  const double first = size(deflections[1] - deflections[0]);
  const double second = size(deflections[2] - deflections[1]);
  EXPECT_LT(second, 0.5 * first);
  EXPECT_LT(second, 2e-3 * size(deflections[2]));
  EXPECT_GT(size(deflections[2] - linear_deflection), 0.05 * size(deflections[2]));
}

// The output at a point of the platform (the tool point): the linear structure gives K_C
// transported there (M3), for the rigid and the elastic platform, and the nonlinear one agrees
// at zero load.
TEST(RobotNonlinear, AnOutputPointOnThePlatformIsKcTransported) {
  std::vector<Design> designs = test::example_designs();
  designs.push_back(io::load_design(test::kExamples + "wrist-rehab-elastic-platform.yaml"));
  ASSERT_TRUE(has_elastic_platform(designs.back()));
  int compared = 0;
  for (const Design& design : designs) {
    const Matrix3d Q = orientation_zyx_deg(15, 10, -5);
    RobotStiffness linear;
    try {
      linear = robot_stiffness(design, Q, default_mode(design), engine::Solver::dense, 1e-3);
    } catch (const std::exception&) {
      continue;
    }
    RobotStructureOptions options;
    options.output_point = Vector3d(0.01, -0.02, 0.12);  // platform frame, m
    const engine::Structure s = robot_structure(design, Q, linear.theta, options);
    engine::StructureData data;
    const Matrix6d expected = transport_stiffness(linear.K, Q * options.output_point);
    EXPECT_TRUE(test::near_diagonal_scaled(engine::output_stiffness(s, data), expected, 1e-10))
        << design.name;
    const engine::NonlinearSolution solution = engine::solve_nonlinear(s, Vector6d::Zero());
    ASSERT_TRUE(solution.tangent_stiffness.has_value());
    EXPECT_TRUE(test::near_diagonal_scaled(*solution.tangent_stiffness, expected, 1e-10))
        << design.name;
    ++compared;
  }
  EXPECT_GE(compared, 5);  // the examples that reach the pose, the elastic platform among them
}

// The large-displacement indices (M49) through the batch, against a direct solve and the linear
// deflection computed here: loaded-deflection is the solution's |dp| and linear-error the scaled
// difference. The batch takes the whole load as its largest step and the direct solve ten
// steps: two paths to the same equilibrium, each converged to Newton's tolerance (1e-10 of the
// load and of the size), so 1e-12 m and 1e-10 relative. The linear model's error is of
// first order in the load: halving the load halves it (to 5 %: the second-order remainder at
// 1.5 and 3 N sideways is 2 %); a load past the structure's limit makes the pose singular.
TEST(RobotNonlinear, LargeDisplacementIndicesThroughTheBatch) {
  const Design design = io::load_design(test::kExamples + "wrist-rehab.yaml");
  // Under the sanitizers (MSA_SANITIZED, each solve ~75 times slower) one pose and one arc per
  // link: the comparison is of two paths through the same model, whatever its arcs.
  const bool sanitized = std::getenv("MSA_SANITIZED") != nullptr;
  std::vector<Vector3d> zyx{Vector3d(0.2, -0.1, 0.15)};
  if (!sanitized) {
    zyx.push_back(Vector3d::Zero());
  }
  robot::BatchRequest request;
  request.point = design.tool_point;
  request.large_displacement = true;
  request.link_segments = sanitized ? 1 : 4;
  request.deflection = true;
  const BatchPlan plan = make_batch_plan(design);
  const auto run = [&](double force) {
    request.wrench = Vector6d::Zero();
    request.wrench(0) = force;
    std::vector<robot::PoseResult> results;
    evaluate_batch(plan, zyx, default_mode(design), request, 2, results);
    return results;
  };
  const std::vector<robot::PoseResult> results = run(3.0);
  for (std::size_t k = 0; k < zyx.size(); ++k) {
    ASSERT_EQ(results[k].status, robot::PoseStatus::ok);
    const Matrix3d Q = orientation_from_zyx(zyx[k](0), zyx[k](1), zyx[k](2));
    const RobotStiffness linear =
        robot_stiffness(design, Q, default_mode(design), engine::Solver::dense, 1e-6);
    RobotStructureOptions options;
    options.link_segments = request.link_segments;
    options.output_point = design.tool_point;
    const engine::NonlinearSolution solution =
        engine::solve_nonlinear(robot_structure(design, Q, linear.theta, options), request.wrench);
    const Vector6d lin =
        platform_deflection(transport_stiffness(linear.K, Q * design.tool_point), request.wrench);
    const double R = design.distal.radius;
    Vector6d d = solution.output_deflection, e = lin - solution.output_deflection;
    d.tail<3>() *= R;
    e.tail<3>() *= R;
    EXPECT_NEAR(results[k].loaded_deflection, solution.output_deflection.head<3>().norm(), 1e-12);
    EXPECT_NEAR(results[k].linear_error, e.norm() / d.norm(), 1e-10);
    EXPECT_GT(results[k].linear_error, 0.02);  // 3 N at the handle: a few percent
  }
  if (!sanitized) {
    const std::vector<robot::PoseResult> half = run(1.5);
    for (std::size_t k = 0; k < zyx.size(); ++k) {
      EXPECT_NEAR(results[k].linear_error / half[k].linear_error, 2.0, 0.1);
    }
    // 20 N along the platform axis at the handle: the map's path (the whole load as one step,
    // the path control at half the prediction) reaches the equilibrium of the default path (ten
    // steps, a quarter); the linear model is 4 % off at home and over 10 % at the tilted pose.
    // The difference is Newton's tolerance (1e-10 of the deflection), checked with a margin of
    // 10.
    request.point = design.tool_point;
    for (std::size_t k = 0; k < zyx.size(); ++k) {
      const Matrix3d Q = orientation_from_zyx(zyx[k](0), zyx[k](1), zyx[k](2));
      request.wrench = Vector6d::Zero();
      request.wrench.head<3>() = 20.0 * Q.col(2);
      std::vector<robot::PoseResult> axial;
      evaluate_batch(plan, {zyx[k]}, default_mode(design), request, 1, axial);
      ASSERT_EQ(axial[0].status, robot::PoseStatus::ok);
      RobotStructureOptions options;
      options.link_segments = request.link_segments;
      options.output_point = design.tool_point;
      const RobotStiffness linear =
          robot_stiffness(design, Q, default_mode(design), engine::Solver::dense, 1e-6);
      const engine::NonlinearSolution careful = engine::solve_nonlinear(
          robot_structure(design, Q, linear.theta, options), request.wrench);
      ASSERT_EQ(careful.status, engine::NonlinearStatus::converged) << careful.message;
      EXPECT_NEAR(axial[0].loaded_deflection, careful.output_deflection.head<3>().norm(),
                  1e-9 * axial[0].loaded_deflection);
      EXPECT_GT(axial[0].linear_error, k == 0 ? 0.1 : 0.03) << "pose " << k;
    }
  }
  // 20 N sideways 0.12 m above O (the wrench at O) is past the limit point (about 15 N at home,
  // tests/apps/nonlinear_commands_test.cpp): that pose is limit-point, not singular (it is no
  // kinematic singularity), and no index but the load limits is given there.
  request.point = Vector3d::Zero();
  request.wrench << 20.0, 0.0, 0.0, 0.0, 2.4, 0.0;
  request.link_segments = 1;
  std::vector<robot::PoseResult> past;
  evaluate_batch(plan, {Vector3d::Zero()}, default_mode(design), request, 1, past);
  EXPECT_EQ(past[0].status, robot::PoseStatus::limit_point);
  EXPECT_EQ(to_string(past[0].status), "limit-point");
  EXPECT_FALSE(robot::index_defined(*robot::find_pose_index("loaded-deflection"), past[0].status));
  EXPECT_TRUE(robot::index_defined(*robot::find_pose_index("critical-load"), past[0].status));
}

// The linear error of the robot's path at a multiple s of `wrench` solved directly (the default
// path: ten steps, the path control at a quarter; a different path from the map's), and the
// solution.
struct DirectSolve {
  engine::NonlinearSolution solution;
  double linear_error = 0.0;
};
DirectSolve solve_directly(const Design& design, const Vector3d& zyx, const Vector3d& point,
                           const Vector6d& wrench, double s, int link_segments) {
  const Matrix3d Q = orientation_from_zyx(zyx(0), zyx(1), zyx(2));
  const RobotStiffness linear =
      robot_stiffness(design, Q, default_mode(design), engine::Solver::dense, 1e-6);
  RobotStructureOptions options;
  options.link_segments = link_segments;
  options.output_point = point;
  DirectSolve direct;
  direct.solution =
      engine::solve_nonlinear(robot_structure(design, Q, linear.theta, options), s * wrench);
  Vector6d lin = platform_deflection(transport_stiffness(linear.K, Q * point), s * wrench);
  Vector6d d = direct.solution.output_deflection;
  lin.tail<3>() *= design.distal.radius;
  d.tail<3>() *= design.distal.radius;
  direct.linear_error = (lin - d).norm() / d.norm();
  return direct;
}

// critical-load and linear-valid-load (M50, M51) against direct solves at multiples of the
// wrench bracketing them (the default path, ten steps: another path through the model): 20 N
// down at the default design's handle, whose structure buckles below it at 20 deg of extension. The
// direct solves' own limit (located to 1e-6 of their load) agrees with the map path's (to
// kLoadLimitTolerance of the wrench, 0.02 N) within 0.05 N; the linear error is below the
// tolerance 1 % under linear-valid-load and above it 1 % over (the bisection's 1e-3, with the
// error's growth of about 1 in 1 per unit of load: margin 10).
TEST(RobotNonlinear, CriticalAndLinearValidLoadsAgreeWithDirectSolves) {
  const Design design = io::load_design(test::kExamples + "wrist-rehab.yaml");
  const int segments = test::sanitized() ? 1 : 4;
  robot::BatchRequest request;
  request.point = design.tool_point;
  request.link_segments = segments;
  for (const char* name : {"critical-load", "linear-valid-load"}) {
    robot::request_index(request, *robot::find_pose_index(name));
  }
  request.wrench << 0.0, 0.0, -20.0, 0.0, 0.0, 0.0;
  // Y = -20 deg (extension): the map's limit there is about 15 N, its linear validity 1.8 N.
  const Vector3d home(0.0, -20.0 * kDegree, 0.0);
  std::vector<robot::PoseResult> results;
  evaluate_batch(make_batch_plan(design), {home}, default_mode(design), request, 1, results);
  const robot::PoseResult& r = results[0];
  ASSERT_EQ(r.status, robot::PoseStatus::limit_point);
  EXPECT_EQ(r.critical_load_bounded, 0.0);
  ASSERT_GT(r.critical_load, 1.0);
  ASSERT_LT(r.critical_load, 20.0);
  const DirectSolve full =
      solve_directly(design, home, design.tool_point, request.wrench, 1.0, segments);
  ASSERT_EQ(full.solution.status, engine::NonlinearStatus::limit_point);
  EXPECT_NEAR(r.critical_load, 20.0 * *full.solution.critical_load_factor, 0.05);
  const double s_critical = r.critical_load / 20.0;
  EXPECT_EQ(
      solve_directly(design, home, design.tool_point, request.wrench, 0.99 * s_critical, segments)
          .solution.status,
      engine::NonlinearStatus::converged);
  EXPECT_EQ(
      solve_directly(design, home, design.tool_point, request.wrench, 1.01 * s_critical, segments)
          .solution.status,
      engine::NonlinearStatus::limit_point);
  // The linear model's validity, within the critical load.
  ASSERT_GT(r.linear_valid_load, 0.0);
  ASSERT_LT(r.linear_valid_load, r.critical_load);
  const double s_valid = r.linear_valid_load / 20.0;
  const DirectSolve below =
      solve_directly(design, home, design.tool_point, request.wrench, 0.99 * s_valid, segments);
  const DirectSolve above =
      solve_directly(design, home, design.tool_point, request.wrench, 1.01 * s_valid, segments);
  ASSERT_EQ(above.solution.status, engine::NonlinearStatus::converged);
  EXPECT_LT(below.linear_error, request.linear_tolerance);
  EXPECT_GT(above.linear_error, request.linear_tolerance);
  // A tolerance twice as wide lets the linear model go further.
  request.linear_tolerance = 0.1;
  std::vector<robot::PoseResult> wider;
  evaluate_batch(make_batch_plan(design), {home}, default_mode(design), request, 1, wider);
  EXPECT_GT(wider[0].linear_valid_load, r.linear_valid_load);
  EXPECT_EQ(wider[0].critical_load, r.critical_load);
}

// A load far below any limit (0.02 N at the handle): no limit point below the cap, so
// critical-load is the cap, 100 x 0.02 N, flagged as a lower bound; the pose is ok, with the
// same loaded-deflection as without the load limits (the wrench is a step's end of both paths).
TEST(RobotNonlinear, CriticalLoadIsTheCapWhenNoLimitIsMet) {
  const Design design = io::load_design(test::kExamples + "wrist-rehab.yaml");
  robot::BatchRequest request;
  request.point = design.tool_point;
  request.link_segments = test::sanitized() ? 1 : 4;
  robot::request_index(request, *robot::find_pose_index("loaded-deflection"));
  request.wrench << 0.0, 0.0, -0.02, 0.0, 0.0, 0.0;
  const BatchPlan plan = make_batch_plan(design);
  std::vector<robot::PoseResult> plain, limits;
  const std::vector<Vector3d> zyx{Vector3d(0.2, -0.1, 0.15)};
  evaluate_batch(plan, zyx, default_mode(design), request, 1, plain);
  robot::request_index(request, *robot::find_pose_index("critical-load"));
  evaluate_batch(plan, zyx, default_mode(design), request, 1, limits);
  ASSERT_EQ(limits[0].status, robot::PoseStatus::ok);
  EXPECT_EQ(limits[0].critical_load_bounded, 1.0);
  EXPECT_DOUBLE_EQ(limits[0].critical_load, robot::kLoadFactorCap * 0.02);
  EXPECT_EQ(limits[0].loaded_deflection, plain[0].loaded_deflection);
  EXPECT_EQ(limits[0].linear_error, plain[0].linear_error);
  // A pure moment: the load is the moment's magnitude, in N m.
  request.wrench << 0.0, 0.0, 0.0, 0.0, 0.0, 0.01;
  EXPECT_EQ(robot::index_unit(*robot::find_pose_index("critical-load"), request), "N m");
  EXPECT_DOUBLE_EQ(robot::load_magnitude(request.wrench), 0.01);
}

}  // namespace robot_nonlinear_test
}  // namespace msa::spm
