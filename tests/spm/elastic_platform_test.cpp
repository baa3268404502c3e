// The elastic platform (docs/model.md, M34): the design key `platform`, K_C from the whole
// structure, its limit at a rigid platform, the mechanism file, the batch path, the files.
#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <cmath>
#include <string>
#include <vector>

#include "msa/constants.hpp"
#include "msa/errors.hpp"
#include "msa/io/design_yaml.hpp"
#include "msa/io/mechanism_yaml.hpp"
#include "msa/spm/batch.hpp"
#include "msa/spm/robot_structure.hpp"
#include "msa/spm/stiffness.hpp"
#include "msa/spm/vjm.hpp"
#include "support/examples.hpp"

namespace msa::spm {
namespace {
using msa::test::kExamples;

double relative_difference(const MatrixXd& A, const MatrixXd& B) {
  return (A - B).norm() / B.norm();
}

Design rigid_design() {
  return io::load_design(kExamples + "wrist-rehab.yaml");
}

// The default design with 10 x 6 mm spokes of the links' material, E scaled by `stiffer`.
Design elastic_design(double stiffer = 1.0) {
  Design design = rigid_design();
  design.platform.type = PlatformDesign::Type::elastic;
  design.platform.section = rectangle_section(0.010, 0.006);
  design.platform.material = design.distal.material;
  design.platform.material.youngs_modulus *= stiffer;
  return design;
}

Matrix6d stiffness(const Design& design, const Matrix3d& Q) {
  return robot_stiffness(design, Q, default_mode(design), engine::Solver::dense).K;
}

TEST(ElasticPlatform, StiffeningThePlatformConvergesToTheRigidOneLikeOneOverE) {
  const Matrix3d Q = orientation_from_zyx(10 * kDegree, 5 * kDegree, -5 * kDegree);
  const Matrix6d rigid = stiffness(rigid_design(), Q);
  std::vector<double> gaps;
  for (const double factor : {1.0, 1e1, 1e2, 1e3, 1e4}) {
    gaps.push_back(relative_difference(stiffness(elastic_design(factor), Q), rigid));
  }
  // The platform's compliance is in series with the legs' and proportional to 1/E: once it is
  // small, K_C - K_rigid falls by 10 per decade of E.
  EXPECT_GT(gaps[0], 1e-2);  // a 10 x 6 mm polymer platform matters
  for (std::size_t k = 1; k < gaps.size(); ++k) {
    EXPECT_LT(gaps[k], gaps[k - 1]) << k;
  }
  EXPECT_NEAR(gaps[3] / gaps[4], 10.0, 0.5);
  EXPECT_NEAR(gaps[2] / gaps[3], 10.0, 1.0);
  EXPECT_LT(gaps[4], 1e-3);
}

TEST(ElasticPlatform, KIsSymmetricPositiveDefiniteAndSofterThanRigid) {
  const Design design = elastic_design();
  for (const Vector3d& zyx : {Vector3d(0, 0, 0), Vector3d(10, 5, -5), Vector3d(-20, 10, 15)}) {
    const Matrix3d Q = orientation_from_zyx(zyx(0) * kDegree, zyx(1) * kDegree, zyx(2) * kDegree);
    const RobotStiffness robot =
        robot_stiffness(design, Q, default_mode(design), engine::Solver::dense);
    EXPECT_LT((robot.K - robot.K.transpose()).norm(), 1e-14 * robot.K.norm());
    EXPECT_EQ(Eigen::LLT<Matrix6d>(robot.K).info(), Eigen::Success);
    // A compliance in series can only soften: K_rigid - K_elastic is positive semi-definite.
    const Matrix6d rigid = stiffness(rigid_design(), Q);
    const Eigen::SelfAdjointEigenSolver<Matrix6d> gap(rigid - robot.K);
    EXPECT_GT(gap.eigenvalues().minCoeff(), -1e-9 * rigid.norm());
    // The legs' K are those of a rigid platform, reported for information.
    ASSERT_EQ(robot.legs.size(), 3U);
    Matrix6d sum = Matrix6d::Zero();
    for (const LegStiffness& leg : robot.legs) {
      sum += leg.K;
      EXPECT_EQ(leg.rank, 4);
    }
    EXPECT_LT(relative_difference(sum, rigid), 1e-12);
  }
}

TEST(ElasticPlatform, MechanismFileGivesTheSameStiffness) {
  Design offset = elastic_design();
  offset.platform.hub = Vector3d(0.01, -0.005, 0.02);
  for (const Design& design : {elastic_design(), offset}) {
    for (const Vector3d& zyx : {Vector3d(0, 0, 0), Vector3d(10, 5, -5), Vector3d(-20, 10, 15)}) {
      const Matrix3d Q = orientation_from_zyx(zyx(0) * kDegree, zyx(1) * kDegree, zyx(2) * kDegree);
      const RobotStiffness robot =
          robot_stiffness(design, Q, default_mode(design), engine::Solver::dense);
      const std::string text = io::mechanism_to_yaml(design, Q, robot.theta);
      EXPECT_NE(text.find("platform spoke 1"), std::string::npos);
      EXPECT_EQ(text.find("platform hub") != std::string::npos, design.platform.hub.has_value());
      const io::Mechanism mechanism = io::parse_mechanism(text, "robot.yaml");
      engine::StructureData data;
      EXPECT_LT(relative_difference(engine::output_stiffness(mechanism.structure, data), robot.K),
                1e-10);
    }
  }
}

TEST(ElasticPlatform, ExampleMatchesTheHandWrittenMechanismFile) {
  // examples/mechanisms/wrist-rehab-elastic-platform.yaml: spokes from R2 v_i to O, 10 x 6 mm,
  // y hint z, the distal material: the example design's platform at home.
  const Design design = io::load_design(kExamples + "wrist-rehab-elastic-platform.yaml");
  ASSERT_TRUE(has_elastic_platform(design));
  const io::Mechanism mechanism =
      io::load_mechanism(kExamples + "mechanisms/wrist-rehab-elastic-platform.yaml");
  engine::StructureData data;
  EXPECT_LT(relative_difference(engine::output_stiffness(mechanism.structure, data),
                                stiffness(design, Matrix3d::Identity())),
            1e-10);
}

TEST(ElasticPlatform, BatchUsesTheStructureModel) {
  const Design design = elastic_design();
  const BatchPlan plan = make_batch_plan(design);
  const std::vector<Vector3d> zyx{Vector3d(0, 0, 0), Vector3d(0.2, 0.1, -0.1),
                                  Vector3d(-0.3, 0.2, 0.25)};
  for (const engine::Solver solver : {engine::Solver::fast, engine::Solver::dense}) {
    robot::BatchRequest request;
    request.solver = solver;
    request.indices = true;
    std::vector<robot::PoseResult> results;
    evaluate_batch(plan, zyx, default_mode(design), request, 2, results);
    ASSERT_EQ(results.size(), zyx.size());
    for (std::size_t k = 0; k < zyx.size(); ++k) {
      ASSERT_EQ(results[k].status, robot::PoseStatus::ok) << k;
      const Matrix3d Q = orientation_from_zyx(zyx[k](0), zyx[k](1), zyx[k](2));
      EXPECT_LT(relative_difference(results[k].K, stiffness(design, Q)), 1e-12) << k;
      EXPECT_GT(results[k].rotational_eigenvalues(0), 0.0);
    }
  }
}

// The batch reuses one factorisation per thread across poses (the sparse pattern analysed once):
// the results must not depend on that, on the thread count nor on the order of the poses.
TEST(ElasticPlatform, BatchResultsDoNotDependOnReuseOrThreads) {
  const Design design = elastic_design();
  const BatchPlan plan = make_batch_plan(design);
  std::vector<Vector3d> zyx;
  for (int k = 0; k < 24; ++k) {
    zyx.emplace_back(0.3 * std::sin(1.3 * k), 0.25 * std::cos(0.7 * k), 0.2 * std::sin(2.1 * k));
  }
  robot::BatchRequest request;
  std::vector<robot::PoseResult> one, two;
  evaluate_batch(plan, zyx, default_mode(design), request, 1, one);
  evaluate_batch(plan, zyx, default_mode(design), request, 2, two);
  std::vector<Vector3d> reversed(zyx.rbegin(), zyx.rend());
  std::vector<robot::PoseResult> backwards;
  evaluate_batch(plan, reversed, default_mode(design), request, 1, backwards);
  int ok = 0;
  for (std::size_t k = 0; k < zyx.size(); ++k) {
    ASSERT_EQ(one[k].status, two[k].status) << k;
    if (one[k].status != robot::PoseStatus::ok) {
      continue;
    }
    ++ok;
    // Bit for bit: the same matrix, the same ordering, the same arithmetic.
    EXPECT_TRUE(one[k].K == two[k].K) << k;
    EXPECT_TRUE(one[k].K == backwards[zyx.size() - 1 - k].K) << k;
    // And the same as a fresh factorisation, to the last bit (the same pattern gives the same
    // ordering, hence the same arithmetic).
    const Matrix3d Q = orientation_from_zyx(zyx[k](0), zyx[k](1), zyx[k](2));
    const InverseKinematics ik = inverse_kinematics(design, Q, default_mode(design));
    EXPECT_TRUE(one[k].K == elastic_platform_stiffness(design, Q, ik.theta)) << k;
  }
  EXPECT_GT(ok, 20);
}

// One thread's factorisation across designs: design A, then B with other numbers (the same
// pattern), then B' with middle actuation (another pattern), then A again: every K the same to the
// last bit as in a fresh process's first call (robot_stiffness's own fresh factorisation).
TEST(ElasticPlatform, BatchReuseAcrossDesignsIsExact) {
  const Design a = elastic_design();
  Design b = elastic_design(10.0);
  Design c = elastic_design();
  c.actuation.assign(c.legs, Actuation::middle);
  const std::vector<Vector3d> zyx{Vector3d(0.1, 0.05, -0.02), Vector3d(-0.2, 0.1, 0.15)};
  robot::BatchRequest request;
  request.solver = engine::Solver::dense;
  const auto run = [&](const Design& design) {
    std::vector<robot::PoseResult> results;
    evaluate_batch(make_batch_plan(design), zyx, default_mode(design), request, 1, results);
    return results;
  };
  for (const Design* design : std::vector<const Design*>{&a, &b, &c, &a, &c, &b}) {
    const std::vector<robot::PoseResult> results = run(*design);
    for (std::size_t k = 0; k < zyx.size(); ++k) {
      const Matrix3d Q = orientation_from_zyx(zyx[k](0), zyx[k](1), zyx[k](2));
      const InverseKinematics ik = inverse_kinematics(*design, Q, default_mode(*design));
      if (results[k].status != robot::PoseStatus::ok) {
        continue;  // (middle actuation may be singular here; the others are checked)
      }
      EXPECT_TRUE(results[k].K == elastic_platform_stiffness(*design, Q, ik.theta)) << k;
    }
  }
}

TEST(ElasticPlatform, VjmRefusesIt) {
  const Design design = elastic_design();
  try {
    robot_stiffness_vjm(design, Matrix3d::Identity(), default_mode(design), 0.0);
    ADD_FAILURE() << "accepted";
  } catch (const InvalidInput& error) {
    EXPECT_EQ(error.quantity(), "platform");
  }
}

TEST(ElasticPlatform, ValidationRefusesDegenerateSpokes) {
  Design design = elastic_design();
  design.platform.hub = design.distal.radius * leg_axes(design, 1).v_platform;
  EXPECT_THROW(validate_design(design), InvalidInput);
  // Leg 2's spoke along z_P: its section's y axis would be undefined.
  design.platform.hub = design.distal.radius * leg_axes(design, 1).v_platform + Vector3d(0, 0, 0.1);
  EXPECT_THROW(validate_design(design), InvalidInput);
  design.platform.hub = Vector3d(0, 0, 0.1);
  validate_design(design);
}

// ---- The design file ----

std::string with_platform(const std::string& platform) {
  std::string text = io::design_to_yaml(rigid_design());
  return text + platform;
}

std::string error_of(const std::string& text) {
  try {
    io::parse_design(text, "d.yaml");
  } catch (const io::DesignFileError& error) {
    return error.what();
  }
  ADD_FAILURE() << "accepted:\n" << text;
  return "";
}

TEST(ElasticPlatformFile, ReadsTheKey) {
  const Design elastic = io::parse_design(
      with_platform("platform:\n  type: elastic\n  section: {shape: rectangle, radial: 10 mm, "
                    "normal: 6 mm}\n  material: {E: 2 GPa, nu: 0.37}\n  hub: [0, 0, 5 mm]\n"),
      "d.yaml");
  ASSERT_TRUE(has_elastic_platform(elastic));
  EXPECT_DOUBLE_EQ(elastic.platform.section.area, 0.010 * 0.006);
  EXPECT_DOUBLE_EQ(elastic.platform.material.youngs_modulus, 2e9);
  ASSERT_TRUE(elastic.platform.hub.has_value());
  EXPECT_DOUBLE_EQ((*elastic.platform.hub)(2), 0.005);
  EXPECT_FALSE(has_elastic_platform(io::parse_design(with_platform("platform: rigid\n"), "d")));
  EXPECT_FALSE(
      has_elastic_platform(io::parse_design(with_platform("platform: {type: rigid}\n"), "d")));
  EXPECT_FALSE(has_elastic_platform(rigid_design()));
}

TEST(ElasticPlatformFile, LocatesBadKeys) {
  const std::string good =
      "platform:\n  type: elastic\n  section: {shape: rectangle, radial: 0.01, normal: 0.006}\n"
      "  material: {E: 2e9, nu: 0.37}\n";
  const auto located = [](const std::string& message, const std::string& key) {
    EXPECT_NE(message.find("d.yaml:"), std::string::npos) << message;
    EXPECT_NE(message.find("'" + key + "'"), std::string::npos) << message;
  };
  located(error_of(with_platform(good + "  colour: red\n")), "platform.colour");
  located(error_of(with_platform("platform: soft\n")), "platform");
  located(error_of(with_platform("platform: {type: flexible}\n")), "platform.type");
  located(error_of(with_platform("platform: {type: rigid, material: steel}\n")),
          "platform.material");
  located(error_of(with_platform("platform: {type: elastic, material: steel}\n")),
          "platform.section");
  located(error_of(with_platform(good + "  hub: [0, 0]\n")), "platform.hub");
  // The hub on leg 1's attachment point (R2 v_1 = (0.15, 0, 0) at home): a spoke of length 0.
  located(error_of(with_platform(good + "  hub: [0.15, 0, 0]\n")), "platform.hub");
  located(error_of(with_platform(
              "platform:\n  type: elastic\n  section: {shape: rectangle, radial: 0.01, normal: "
              "0.006}\n  material: {E: 2e20, nu: 0.37}\n")),
          "platform.material.E");
}

TEST(ElasticPlatformFile, WriterRoundTrips) {
  Design design = elastic_design();
  design.platform.hub = Vector3d(0.001, -0.002, 0.003);
  const std::string yaml = io::design_to_yaml(design);
  EXPECT_NE(yaml.find("platform:"), std::string::npos);
  for (const Design& back :
       {io::parse_design(yaml, "back.yaml"), io::parse_design(io::design_to_json(design), "j")}) {
    ASSERT_TRUE(has_elastic_platform(back));
    EXPECT_EQ(back.platform.section.area, design.platform.section.area);
    EXPECT_EQ(back.platform.section.inertia_normal, design.platform.section.inertia_normal);
    EXPECT_EQ(back.platform.material.youngs_modulus, design.platform.material.youngs_modulus);
    EXPECT_EQ(back.platform.material.density, design.platform.material.density);
    ASSERT_TRUE(back.platform.hub.has_value());
    EXPECT_EQ(*back.platform.hub, *design.platform.hub);
    EXPECT_EQ(io::design_to_yaml(back), yaml);
  }
  // The default hub stays the default; a rigid design is written without the key.
  EXPECT_FALSE(io::parse_design(io::design_to_yaml(elastic_design()), "d").platform.hub);
  EXPECT_EQ(io::design_to_yaml(rigid_design()).find("platform:"), std::string::npos);
  EXPECT_EQ(io::design_to_json(rigid_design()).find("platform"), std::string::npos);
}

}  // namespace
}  // namespace msa::spm
