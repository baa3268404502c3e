// Design studies of the planar 3-RRR (docs/design-studies.md, "The planar 3-RRR"): the study
// file with the planar robot's keys and coordinates, the evaluation of a design over the plane
// (checked pose by pose against planar::robot_stiffness with the dense solver, a path that shares
// nothing with the batch evaluation but the leg model), the links' mass by hand, the eight
// working modes, and the optimum as a design file in its own working mode.
#include <gtest/gtest.h>

#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <limits>
#include <set>

#include "located_errors.hpp"
#include "msa/constants.hpp"
#include "msa/errors.hpp"
#include "msa/io/design_yaml.hpp"
#include "msa/io/planar_design_yaml.hpp"
#include "msa/planar/stiffness.hpp"
#include "msa/study/study.hpp"
#include "msa/study/study_yaml.hpp"
#include "support/examples.hpp"

namespace msa::study::planar_study_test {
namespace {
using msa::test::kExamples;
using msa::test::with;

// A small study of the machining robot over a 5 x 5 grid of the plane at phi = 10 deg.
const char* const kPlanar = R"(design: planar-3rrr.yaml
workspace: {grid: "y:-0.1:0.1:5,x:-0.1:0.1:5", at: [0, 0, 10]}
mode: "+++"
variables:
  proximal.length: [300 mm, 500 mm]
  distal.section.width: [20 mm, 60 mm]
objectives:
  - {maximize: effective-trans-stiffness, over: min}
constraints:
  - {index: mass, max: 40 kg}
sweep: {method: grid, points: 3}
optimize: {evaluations: 300}
)";

Study planar_study(const std::string& text = kPlanar) {
  return parse_study(text, "study.yaml", kExamples);
}

planar::WorkingMode planar_mode(const WorkingMode& mode) {
  return {mode.at(0), mode.at(1), mode.at(2)};
}

// The effective translational stiffness at P by the dense MSA solver: 1 / the largest singular
// value of the translational block of C = K_C^-1 (the largest |dp| per unit pure force, M22);
// false when the pose is unreachable or closer to a singularity than `threshold`.
bool dense_effective_trans_stiffness(const planar::Design& d, const Vector3d& pose,
                                     const WorkingMode& mode, double threshold, double* value) {
  try {
    const Matrix6d K =
        planar::robot_stiffness(d, pose, planar_mode(mode), engine::Solver::dense, threshold).K;
    const Matrix3d C = K.inverse().topLeftCorner<3, 3>();
    *value = 1.0 / Eigen::JacobiSVD<Matrix3d>(C).singularValues()(0);
    return true;
  } catch (const planar::Unreachable&) {
    return false;
  } catch (const SingularConfiguration&) {
    return false;
  }
}

TEST(PlanarStudyFile, ReadsThePlanarExample) {
  const Study s = load_study(kExamples + "planar-study.yaml");
  EXPECT_EQ(s.robot().name, "planar-3rrr");
  EXPECT_EQ(s.bases.size(), 2u);  // actuation: base, middle
  EXPECT_EQ(std::get<planar::Design>(s.bases[1]).actuation[2], planar::Actuation::middle);
  EXPECT_FALSE(s.mode.has_value());  // any
  EXPECT_FALSE(s.at_tool_point);
  ASSERT_EQ(s.variables.size(), 4u);
  EXPECT_EQ(s.variables[0].key->key, "proximal.length");
  EXPECT_DOUBLE_EQ(s.variables[0].lower, 0.3);  // "300 mm", in the file's unit m
  EXPECT_EQ(s.variables[3].key->key, "distal.section.width");
  // 11 x 11 points of the plane, y the slow axis, phi off the grid at 15 deg (rad inside).
  ASSERT_EQ(s.workspace.poses.size(), 121u);
  EXPECT_EQ(s.workspace.poses.front(), Vector3d(-0.1, -0.1, 15 * kDegree));
  EXPECT_NEAR(s.workspace.poses[1](0), -0.08, 1e-16);  // x varies fastest
  EXPECT_EQ(s.workspace.poses[1](1), -0.1);
  EXPECT_EQ(s.workspace.at, Vector3d(0, 0, 15));  // as written: x, y in m, phi in deg
}

TEST(PlanarStudyFile, TheSelfContainedTextReadsBackToTheSameStudy) {
  const Study s = load_study(kExamples + "planar-study.yaml");
  const Study again = parse_study(study_to_yaml(s), "<inline>", "/nonexistent");
  EXPECT_EQ(again.robot().name, "planar-3rrr");
  EXPECT_EQ(again.workspace.poses, s.workspace.poses);
  ASSERT_EQ(again.bases.size(), s.bases.size());
  for (std::size_t c = 0; c < s.bases.size(); ++c) {
    EXPECT_EQ(again.robot().to_yaml(again.bases[c]), s.robot().to_yaml(s.bases[c]));
  }
}

TEST(PlanarEvaluation, AggregatesAgreeWithTheDenseSolverPoseByPose) {
  std::string text = kPlanar;
  text = with(text, "  - {maximize: effective-trans-stiffness, over: min}",
              "  - {maximize: effective-trans-stiffness, over: min}\n"
              "  - {maximize: effective-trans-stiffness, over: mean}\n"
              "  - {maximize: effective-trans-stiffness, over: max}\n"
              "  - {minimize: reachable}");
  // A threshold that removes some poses of the grid (both measures are 0.59..0.87 on it), so
  // that `reachable` is not trivially 1.
  text += "singularity_threshold: 0.65\n";
  const Study s = planar_study(text);
  const planar::Design& d = std::get<planar::Design>(s.bases.front());
  EvaluationBuffers buffers;
  const Evaluation e = evaluate_design(s, d, 2, buffers);
  std::vector<double> values;
  for (const robot::Pose& pose : s.workspace.poses) {
    double v = 0.0;
    if (dense_effective_trans_stiffness(d, pose, *s.mode, s.singularity_threshold, &v)) {
      values.push_back(v);
    }
  }
  ASSERT_FALSE(values.empty());
  ASSERT_LT(values.size(), s.workspace.poses.size());
  std::sort(values.begin(), values.end());
  double sum = 0.0;
  for (const double v : values) {
    sum += v;
  }
  // The fast chain solver and the dense one agree to ~1e-12 (tests/planar); 1e-9 leaves room
  // for the inverse and the eigen- and singular-value solves of two different 3x3 matrices.
  EXPECT_NEAR(e.objectives[0], values.front(), 1e-9 * values.front());
  EXPECT_NEAR(e.objectives[1], sum / static_cast<double>(values.size()), 1e-9 * values.back());
  EXPECT_NEAR(e.objectives[2], values.back(), 1e-9 * values.back());
  EXPECT_DOUBLE_EQ(e.objectives[3], static_cast<double>(values.size()) /
                                        static_cast<double>(s.workspace.poses.size()));
  EXPECT_DOUBLE_EQ(e.reachable, e.objectives[3]);
  // The worst pose is a pose of the workspace, where the minimum is.
  EXPECT_NE(std::find(s.workspace.poses.begin(), s.workspace.poses.end(), e.worst_pose),
            s.workspace.poses.end());
  double at_worst = 0.0;
  ASSERT_TRUE(dense_effective_trans_stiffness(d, e.worst_pose, *s.mode, s.singularity_threshold,
                                              &at_worst));
  EXPECT_NEAR(at_worst, values.front(), 1e-9 * values.front());
}

TEST(PlanarEvaluation, MassIsThreeTimesDensityTimesSectionAreaTimesLength) {
  const Study s = planar_study();
  EvaluationBuffers buffers;
  // The base design: 40 x 60 mm steel bars of 0.4 m, three legs of two links.
  const double by_hand = 3 * 7850.0 * (0.04 * 0.06) * (0.4 + 0.4);
  EXPECT_NEAR(evaluate_design(s, s.bases.front(), 1, buffers).constraints[0], by_hand, 1e-12);
  // The variables change the links they name: the proximal length, the distal width.
  const RobotDesign changed = make_design(s, 0, {0.35, 0.025});
  const planar::Design& d = std::get<planar::Design>(changed);
  EXPECT_EQ(d.proximal.length, 0.35);
  EXPECT_EQ(d.distal.length, 0.4);
  EXPECT_NEAR(d.distal.section.area, 0.025 * 0.06, 1e-18);
  // Width in the plane: the in-plane second moment is height width^3 / 12.
  EXPECT_NEAR(d.distal.section.inertia_normal, 0.06 * std::pow(0.025, 3) / 12, 1e-20);
  EXPECT_EQ(d.proximal.section.area,
            std::get<planar::Design>(s.bases.front()).proximal.section.area);
  const Evaluation e = evaluate_design(s, changed, 1, buffers);
  const double changed_by_hand = 3 * 7850.0 * (0.04 * 0.06 * 0.35 + 0.025 * 0.06 * 0.4);
  EXPECT_NEAR(e.constraints[0], changed_by_hand, 1e-12);
  EXPECT_NEAR(e.margins[0], 40 - changed_by_hand, 1e-12);
}

TEST(PlanarEvaluation, AnyModeIsTheBestOfTheEightModes) {
  const Study s = planar_study(with(kPlanar, "mode: \"+++\"", "mode: any"));
  EvaluationBuffers buffers;
  const Evaluation any = evaluate_design(s, s.bases.front(), 1, buffers);
  const std::vector<WorkingMode> modes = s.robot().working_modes(s.bases.front());
  ASSERT_EQ(modes.size(), 8u);
  EXPECT_EQ(std::set<WorkingMode>(modes.begin(), modes.end()).size(), 8u);
  int better_than_any = 0;
  int same_mode = 0;
  for (const WorkingMode& mode : modes) {
    const Evaluation e = evaluate_design(s, s.bases.front(), mode, 1, buffers);
    better_than_any += better(s, e, any) ? 1 : 0;
    if (e.mode == any.mode) {
      ++same_mode;
      EXPECT_EQ(e.objectives, any.objectives);
    }
  }
  EXPECT_EQ(better_than_any, 0);
  EXPECT_EQ(same_mode, 1);
}

// Every numeric key of the planar robot: what `set` writes, `get` and the design file give back.
TEST(PlanarStudyKeys, EveryKeyChangesItsFieldAndSurvivesTheDesignFile) {
  const StudyRobot* robot = find_study_robot("planar-3rrr");
  ASSERT_NE(robot, nullptr);
  const std::set<std::string> expected_settable{"base_radius",
                                                "platform_radius",
                                                "proximal.length",
                                                "proximal.section.width",
                                                "proximal.section.height",
                                                "proximal.section.shear_factor",
                                                "proximal.material.E",
                                                "proximal.material.nu",
                                                "proximal.material.density",
                                                "distal.length",
                                                "distal.section.width",
                                                "distal.section.height",
                                                "distal.section.shear_factor",
                                                "distal.material.E",
                                                "distal.material.nu",
                                                "distal.material.density",
                                                "actuator_stiffness",
                                                "passive_stiffness"};
  std::set<std::string> settable;
  for (const DesignKey& key : robot->keys) {
    RobotDesign design = planar::default_design();
    const double value = key.get(design);
    if (std::isnan(value)) {
      // Not a field of the rectangle: refused, naming the key.
      try {
        key.set(design, 1e-3);
        ADD_FAILURE() << key.key << " accepted on a rectangle";
      } catch (const InvalidInput& error) {
        EXPECT_NE(std::string(error.what()).find(key.key), std::string::npos) << error.what();
      }
      continue;
    }
    // 10 % more (passive joints are free by default: 100 N m/rad), within every range.
    const double changed = value > 0 ? 1.1 * value : 100.0;
    key.set(design, changed);
    EXPECT_DOUBLE_EQ(key.get(design), changed) << key.key;
    robot->check(design);
    const RobotDesign back = io::parse_planar_design(robot->to_yaml(design), "best.yaml");
    EXPECT_DOUBLE_EQ(key.get(back), changed) << key.key;
    settable.insert(key.key);
  }
  EXPECT_EQ(settable, expected_settable);
  // The spherical robot's keys are not the planar robot's.
  EXPECT_EQ(find_design_key(*robot, "angles.alpha1"), nullptr);
  EXPECT_EQ(find_design_key(*robot, "proximal.section.radial"), nullptr);
}

TEST(PlanarStudyFile, ErrorsAreOneLocatedLine) {
  const std::vector<test_support::TextEdit> cases{
      {"proximal.length: [300 mm, 500 mm]", "angles.alpha1: [30, 90]",
       "study.yaml:5:3: key 'variables.angles.alpha1': expected a numeric design key of a "
       "planar-3rrr design (base_radius, platform_radius, proximal.length,"},
      {"proximal.length: [300 mm, 500 mm]", "proximal.section.radial: [6 mm, 20 mm]",
       "proximal.section.width"},
      {"{index: mass, max: 40 kg}", "{index: clearance, over: min, min: 1 mm}",
       "the clearance of links is a measure of the spherical robot only"},
      {"mode: \"+++\"", "mode: \"+++\"\npoint: tool", "key 'point'"},
      {"workspace: {grid: \"y:-0.1:0.1:5,x:-0.1:0.1:5\", at: [0, 0, 10]}",
       "workspace: {preset: wrist}", "key 'workspace.preset'"},
      {"workspace: {grid: \"y:-0.1:0.1:5,x:-0.1:0.1:5\", at: [0, 0, 10]}",
       "workspace: {grid: \"z:-10:10:3\"}", "key 'workspace.grid'"},
      {"mode: \"+++\"", "mode: \"+++\"\nchoices: {robot: [planar-3rrr]}", "key 'choices.robot'"},
      {"mode: \"+++\"", "choices: {mode: [\"+++\", \"---\"]}",
       "study.yaml:3:11: key 'choices.mode': the working mode is the study's key 'mode'"},
      {"mode: \"+++\"", "mode: \"++\"", "study.yaml:3:7: key 'mode'"},
      {"at: [0, 0, 10]", "at: [1e308 m, 0, 0]",
       "study.yaml:2:53: key 'workspace.at': expected a value within +-1e5 m, got '1e308 m'"},
      {"proximal.length: [300 mm, 500 mm]", "proximal.length: [300 mm, 2000 m]",
       "study.yaml:5:20: key 'variables.proximal.length': the bound 2000 makes an invalid design"},
  };
  test_support::expect_located_errors(kPlanar, cases, planar_study, "study.yaml:");
}

// The optimum of `mode: any` is written in its own working mode, so that the design file alone
// gives the optimum's stiffness: at its worst pose, planar::robot_stiffness of best.yaml's design
// in best.yaml's mode is the optimum's objective.
TEST(PlanarOptimize, TheOptimumIsADesignFileInItsWorkingMode) {
  const Study s = planar_study(with(kPlanar, "mode: \"+++\"", "mode: any"));
  const OptimizeResult result = optimize(s, 2);
  ASSERT_TRUE(result.feasible);
  const planar::Design best =
      io::parse_planar_design(s.robot().to_yaml(result.best_design), "best.yaml");
  const WorkingMode mode{best.working_mode[0], best.working_mode[1], best.working_mode[2]};
  EXPECT_EQ(mode, result.best.evaluation.mode);
  double at_worst = 0.0;
  ASSERT_TRUE(dense_effective_trans_stiffness(best, result.best.evaluation.worst_pose, mode,
                                              s.singularity_threshold, &at_worst));
  EXPECT_NEAR(at_worst, result.best.evaluation.objectives[0],
              1e-9 * result.best.evaluation.objectives[0]);
  EXPECT_LE(result.best.evaluation.constraints[0], 40.0);
  // Not worse than the base design in its best mode (the optimiser starts from nothing better).
  EvaluationBuffers buffers;
  const Evaluation base = evaluate_design(s, s.bases.front(), 1, buffers);
  EXPECT_FALSE(better(s, base, result.best.evaluation));
}

}  // namespace
}  // namespace msa::study::planar_study_test
