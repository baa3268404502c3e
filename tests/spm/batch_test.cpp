// The batch kernel (M23) against the engine's dense solver, its statuses, and thread invariance.
#include "msa/spm/batch.hpp"
#include "msa/constants.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <cstring>
#include <random>
#include <set>

#include "msa/errors.hpp"
#include "msa/io/design_yaml.hpp"
#include "support/examples.hpp"
#include "support/matchers.hpp"
#include "support/random.hpp"

namespace msa::spm {
namespace {
// The four example designs, the non-symmetric one with R1 != R2 and a middle-actuated leg.
using test::example_designs;

TEST(Batch, FastKernelAgreesWithTheDenseEngineOnRandomPoses) {
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> angle(-30 * kDegree, 30 * kDegree);
  for (const Design& design : example_designs()) {
    const BatchPlan plan = make_batch_plan(design);
    robot::BatchRequest request;
    request.indices = true;
    int checked = 0;
    for (int trial = 0; trial < 60; ++trial) {
      const Matrix3d Q = test::random_orientation(angle, rng);
      for (const WorkingMode& mode : {WorkingMode{1, 1, 1}, WorkingMode{1, -1, 1}}) {
        robot::PoseResult fast;
        evaluate_pose(plan, Q, mode, request, fast);
        if (!inverse_kinematics(design, Q, mode).all_reachable()) {
          EXPECT_EQ(fast.status, robot::PoseStatus::unreachable);
          continue;
        }
        if (fast.status != robot::PoseStatus::ok) {
          continue;  // a singular pose: covered below
        }
        ++checked;
        const RobotStiffness dense = robot_stiffness(design, Q, mode, engine::Solver::dense);
        // The bar: 1e-10 relative; measured ~1e-14.
        EXPECT_TRUE(test::near_max_relative(fast.K, dense.K, 1e-10)) << design.name;
        for (int i = 0; i < 3; ++i) {
          EXPECT_NEAR(fast.theta[i], dense.theta[i], 1e-12);
        }
        // The indices of the batch path against stiffness_indices() of the same K: the
        // compliance-based ones amplify a 1e-11 difference of K by its condition number, so they
        // are compared on one K, to rounding.
        const engine::StiffnessIndices indices = engine::stiffness_indices(fast.K);
        EXPECT_NEAR(fast.worst_force_deflection / indices.worst_force_deflection, 1.0, 1e-12);
        EXPECT_NEAR(fast.worst_moment_deflection / indices.worst_moment_deflection, 1.0, 1e-12);
        EXPECT_TRUE(test::near_max_relative(fast.rotational_eigenvalues,
                                            indices.rotational_eigenvalues, 1e-12));
        EXPECT_TRUE(test::near_max_relative(fast.translational_eigenvalues,
                                            indices.translational_eigenvalues, 1e-12));
      }
    }
    EXPECT_GT(checked, 40) << design.name;
  }
}

TEST(Batch, StatusesForUnreachableAndSingularPoses) {
  Design flat = example_designs()[0];
  flat.alpha1 = 90 * kDegree;  // 90/90/0/90: parallel-singular at home
  const BatchPlan plan = make_batch_plan(flat);
  robot::PoseResult result;
  evaluate_pose(plan, Matrix3d::Identity(), {1, 1, 1}, robot::BatchRequest{}, result);
  EXPECT_EQ(result.status, robot::PoseStatus::singular);
  Design short_arcs = example_designs()[1];
  short_arcs.alpha1 = short_arcs.alpha2 = 30 * kDegree;
  evaluate_pose(make_batch_plan(short_arcs), orientation_from_zyx(0, 80 * kDegree, 0), {1, 1, 1},
                robot::BatchRequest{}, result);
  EXPECT_EQ(result.status, robot::PoseStatus::unreachable);
}

TEST(Batch, ResultsDoNotDependOnTheThreadCount) {
  const BatchPlan plan = make_batch_plan(example_designs()[0]);
  std::vector<Vector3d> poses;
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> angle(-40 * kDegree, 40 * kDegree);
  for (int k = 0; k < 5000; ++k) {
    poses.push_back(test::draw_three(angle, rng));
  }
  robot::BatchRequest request;
  request.indices = true;
  request.conditioning = true;
  std::vector<robot::PoseResult> one, two, five;
  evaluate_batch(plan, poses, {1, 1, 1}, request, 1, one);
  evaluate_batch(plan, poses, {1, 1, 1}, request, 2, two);
  evaluate_batch(plan, poses, {1, 1, 1}, request, 5, five);
  ASSERT_EQ(one.size(), poses.size());
  ASSERT_EQ(two.size(), poses.size());
  ASSERT_EQ(five.size(), poses.size());
  int ok = 0;
  for (std::size_t k = 0; k < poses.size(); ++k) {
    // The vectorised lanes of the batch against the scalar kernel of evaluate_pose(): the same
    // formulas, so equal to rounding (1e-13 relative; fused multiply-adds may differ).
    robot::PoseResult single;
    evaluate_pose(plan, orientation_from_zyx(poses[k](0), poses[k](1), poses[k](2)), {1, 1, 1},
                  request, single);
    ASSERT_EQ(single.status, one[k].status) << k;
    if (single.status == robot::PoseStatus::ok) {
      EXPECT_TRUE(test::near_max_relative(one[k].K, single.K, 1e-13));
      EXPECT_NEAR(single.theta[1], one[k].theta[1], 1e-13);
    }
    EXPECT_EQ(std::memcmp(one[k].K.data(), two[k].K.data(), sizeof(double) * 36), 0);
    EXPECT_EQ(std::memcmp(one[k].K.data(), five[k].K.data(), sizeof(double) * 36), 0);
    // The kinematic conditioning (M28) is computed in scalar arithmetic on both paths: bit for
    // bit, lanes against evaluate_pose() too.
    EXPECT_EQ(std::memcmp(&single.conditioning, &one[k].conditioning, sizeof(double)), 0) << k;
    EXPECT_EQ(std::memcmp(&one[k].conditioning, &two[k].conditioning, sizeof(double)), 0) << k;
    EXPECT_EQ(std::memcmp(&one[k].conditioning, &five[k].conditioning, sizeof(double)), 0) << k;
    EXPECT_EQ(one[k].status, two[k].status);
    EXPECT_EQ(one[k].status, five[k].status);
    ok += one[k].status == robot::PoseStatus::ok ? 1 : 0;
  }
  EXPECT_GT(ok, 1000);
}

}  // namespace
}  // namespace msa::spm

namespace msa::spm {
namespace {

// The status of a pose must not depend on the solver nor on the fields asked for (issue 9, 5):
// special angles (0, +-90, +-180, a hair below 90, 45) put legs on workspace boundaries, on serial
// and parallel singularities and on exactly rank-deficient stiffnesses, where the solvers' rounding
// differs most. Every example design, every working mode, fields theta/K alone and with indices.
TEST(Batch, StatusDoesNotDependOnSolverOrFieldsOnSpecialAngles) {
  const double special[] = {0.0,  90.0,  -90.0, 180.0, -180.0, 89.999999, -89.999999,
                            45.0, -45.0, 30.0,  120.0, 1e-9,   135.0};
  std::vector<Vector3d> poses;
  for (double z : special) {
    for (double y : special) {
      for (double x : special) {
        poses.emplace_back(z * kDegree, y * kDegree, x * kDegree);
      }
    }
  }
  ASSERT_EQ(poses.size(), 2197u);
  int compared = 0, singular = 0, unreachable = 0, ok = 0;
  // Every working mode; under the sanitizers (make sanitize sets MSA_SANITIZED, where the dense
  // solver is ~10 times slower) one mode per design, a different one each (all +, all -, mixed):
  // the same code paths.
  const bool sanitized = std::getenv("MSA_SANITIZED") != nullptr;
  const int sanitized_modes[] = {0, 7, 2, 5};
  int design_number = 0;
  for (const Design& design : example_designs()) {
    const BatchPlan plan = make_batch_plan(design);
    const int first_mode = sanitized ? sanitized_modes[design_number++ % 4] : 0;
    for (int bits = first_mode; bits < (sanitized ? first_mode + 1 : 8); ++bits) {
      const WorkingMode mode{bits & 1 ? -1 : 1, bits & 2 ? -1 : 1, bits & 4 ? -1 : 1};
      std::vector<robot::PoseResult> reference;
      robot::BatchRequest request;
      request.solver = engine::Solver::dense;
      request.indices = true;
      evaluate_batch(plan, poses, mode, request, 2, reference);
      // The reference is dense with indices; against it: fast with and without, dense without
      // (not under the sanitizers: the dense solver's path without indices is the reference's).
      for (const auto& [solver, indices] :
           {std::pair{engine::Solver::fast, false}, std::pair{engine::Solver::fast, true},
            std::pair{engine::Solver::dense, false}}) {
        if (sanitized && solver == engine::Solver::dense) {
          continue;
        }
        {
          robot::BatchRequest other;
          other.solver = solver;
          other.indices = indices;
          std::vector<robot::PoseResult> results;
          evaluate_batch(plan, poses, mode, other, 2, results);
          ASSERT_EQ(results.size(), poses.size());
          for (std::size_t k = 0; k < poses.size(); ++k) {
            ASSERT_EQ(results[k].status, reference[k].status)
                << design.name << " mode " << to_string(mode) << " pose "
                << (poses[k] / kDegree).transpose() << " solver " << engine::to_string(solver)
                << " indices " << indices;
            ++compared;
          }
        }
      }
      for (const robot::PoseResult& r : reference) {
        singular += r.status == robot::PoseStatus::singular ? 1 : 0;
        unreachable += r.status == robot::PoseStatus::unreachable ? 1 : 0;
        ok += r.status == robot::PoseStatus::ok ? 1 : 0;
      }
    }
  }
  RecordProperty("poses_compared", compared);
  RecordProperty("singular", singular);
  RecordProperty("unreachable", unreachable);
  // The grid must exercise all three statuses, or it proves nothing.
  EXPECT_GT(singular, 100);
  EXPECT_GT(unreachable, 100);
  EXPECT_GT(ok, 100);
}

// The single-pose commands (robot_stiffness) give the batch's verdict.
TEST(Batch, RobotStiffnessAgreesWithBatchStatus) {
  const Design middle = example_designs()[2];
  const BatchPlan plan = make_batch_plan(middle);
  robot::PoseResult result;
  robot::BatchRequest request;
  evaluate_pose(plan, Matrix3d::Identity(), default_mode(middle), request, result);
  EXPECT_EQ(result.status, robot::PoseStatus::singular);
  for (const engine::Solver solver : {engine::Solver::fast, engine::Solver::dense}) {
    EXPECT_THROW(robot_stiffness(middle, Matrix3d::Identity(), default_mode(middle), solver),
                 SingularConfiguration);
  }
}

}  // namespace
}  // namespace msa::spm

namespace msa::spm {
namespace {

// An exception in a worker thread (here: E I overflows, so the link compliance is exactly zero
// and the dense solver refuses it: a design the library accepts but a design file would refuse)
// reaches the caller as that exception, after every worker stopped; it never ends the process
// (issue 9, 1).
TEST(Batch, WorkerExceptionsReachTheCaller) {
  Design design = example_designs()[0];
  for (LinkDesign* link : {&design.proximal, &design.distal}) {
    link->material = make_material(1.7e308, 0.3);
    link->section = circle_section(10.0);
  }
  const BatchPlan plan = make_batch_plan(design);
  std::vector<Vector3d> poses(5000, Vector3d(0.1, 0.05, -0.02));
  robot::BatchRequest request;
  request.solver = engine::Solver::dense;
  robot::PoseResult one;
  ASSERT_THROW(evaluate_pose(plan, orientation_from_zyx(0.1, 0.05, -0.02), default_mode(design),
                             request, one),
               InvalidInput);  // the premise: one pose throws
  std::vector<robot::PoseResult> results;
  for (const int threads : {1, 2, 7}) {
    bool thrown = false;
    try {
      evaluate_batch(plan, poses, default_mode(design), request, threads, results);
    } catch (const std::exception&) {
      thrown = true;
    }
    EXPECT_TRUE(thrown) << threads << " threads";
  }
}

// Indices at a tool point, against a computation that never transports K: unit forces f applied
// at p are the wrench (f; p x f) at O, the platform's deflection is C_O of that, and the point
// moves by dp + dphi x p (rigid platform). The worst such motion is the largest singular value of
// the 3x3 map f -> dp_p. Tolerance 1e-9 relative: two solves of a matrix with condition number
// up to ~1e5 (the wrist design's K spans N/m to N m/rad).
TEST(Batch, IndicesAtAToolPointAgreeWithRigidBodyMotionUnderForcesThere) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> angle(-25 * kDegree, 25 * kDegree), coordinate(-0.1, 0.1);
  for (const Design& design : example_designs()) {
    const BatchPlan plan = make_batch_plan(design);
    int checked = 0;
    for (int trial = 0; trial < 20; ++trial) {
      const Matrix3d Q = test::random_orientation(angle, rng);
      const Vector3d point = test::draw_three(coordinate, rng);
      robot::BatchRequest at_o, at_point;
      at_o.indices = at_point.indices = true;
      at_point.point = point;
      robot::PoseResult o, tool;
      evaluate_pose(plan, Q, default_mode(design), at_o, o);
      evaluate_pose(plan, Q, default_mode(design), at_point, tool);
      if (o.status != robot::PoseStatus::ok) {
        continue;
      }
      ASSERT_EQ(tool.status, robot::PoseStatus::ok);
      EXPECT_EQ(tool.K, o.K);  // K itself stays at O
      const Matrix6d C = o.K.inverse();
      const Vector3d p = Q * point;
      Matrix3d motion;
      for (int k = 0; k < 3; ++k) {
        const Vector3d f = Vector3d::Unit(k);
        Vector6d wrench;
        wrench << f, p.cross(f);
        const Vector6d t = C * wrench;
        motion.col(k) = t.head<3>() + t.tail<3>().cross(p);
      }
      const double worst = Eigen::JacobiSVD<Matrix3d>(motion).singularValues()(0);
      EXPECT_NEAR(tool.worst_force_deflection, worst, 1e-9 * worst);
      // A pure moment turns the platform the same wherever it acts.
      EXPECT_NEAR(tool.worst_moment_deflection, o.worst_moment_deflection,
                  1e-9 * o.worst_moment_deflection);
      // The effective stiffnesses are bounded by the block eigenvalues (Schur complement:
      // C_rr^-1 = K_rr - K_rt K_tt^-1 K_tr <= K_rr), at O and at the point.
      for (const robot::PoseResult* r : {&o, &tool}) {
        EXPECT_LE(robot::find_pose_index("effective-rot-stiffness")->value(*r),
                  r->rotational_eigenvalues(0) * (1 + 1e-12));
        EXPECT_LE(robot::find_pose_index("effective-trans-stiffness")->value(*r),
                  r->translational_eigenvalues(0) * (1 + 1e-12));
      }
      ++checked;
    }
    EXPECT_GT(checked, 5) << design.name;
  }
}

TEST(Batch, EveryPoseIndexHasAUnitAMeaningAndAUniqueName) {
  std::set<std::string> names;
  for (const robot::PoseIndex& index : robot::pose_indices()) {
    EXPECT_TRUE(names.insert(index.name).second) << index.name;
    EXPECT_GT(std::strlen(index.unit), 0u);
    EXPECT_GT(std::strlen(index.meaning), 10u);
    EXPECT_EQ(robot::find_pose_index(index.name), &index);
  }
  EXPECT_EQ(robot::find_pose_index("min-rot-stiffnes"), nullptr);
  robot::PoseResult r;
  r.worst_moment_deflection = 0.25;
  r.worst_force_deflection = 0.002;
  EXPECT_EQ(robot::find_pose_index("effective-rot-stiffness")->value(r), 4.0);
  EXPECT_EQ(robot::find_pose_index("effective-trans-stiffness")->value(r), 500.0);
}

}  // namespace
}  // namespace msa::spm
