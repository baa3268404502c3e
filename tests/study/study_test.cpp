// Design studies (docs/design-studies.md): the study file, the evaluation of a design over a
// workspace (checked against the dense MSA solver pose by pose and hand formulas), sweeps and
// the optimisers (against a brute-force grid; determinism).
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <set>

#include "located_errors.hpp"
#include "msa/constants.hpp"
#include "msa/errors.hpp"
#include "msa/io/design_yaml.hpp"
#include "msa/spm/batch.hpp"
#include "msa/spm/clearance.hpp"
#include "msa/spm/stiffness.hpp"
#include "msa/study/report.hpp"
#include "msa/study/study.hpp"
#include "msa/study/study_yaml.hpp"
#include "support/examples.hpp"

namespace msa::study {
namespace {
using msa::test::kExamples;
using msa::test::with;

Study study_from(const std::string& text) {
  return parse_study(text, "study.yaml", kExamples);
}

// A small study of the default design over a coarse grid.
const char* const kSmall = R"(design: wrist-rehab.yaml
workspace: {grid: "y:-30:30:5,x:-20:20:3"}
mode: "+++"
variables:
  angles.alpha1: [40, 80]
  proximal.section.radial: [6 mm, 20 mm]
objectives:
  - {maximize: effective-rot-stiffness, over: min}
constraints:
  - {index: mass, max: 0.16 kg}
sweep: {method: grid, points: 5}
optimize: {evaluations: 400}
)";

TEST(StudyFile, ReadsTheWristExample) {
  const Study s = load_study(kExamples + "wrist-study.yaml");
  EXPECT_EQ(s.variables.size(), 6u);
  EXPECT_EQ(s.bases.size(), 2u);  // actuation: base, middle
  EXPECT_EQ(std::get<spm::Design>(s.bases[1]).actuation[0], spm::Actuation::middle);
  EXPECT_FALSE(s.mode.has_value());  // any
  EXPECT_EQ(s.objectives.size(), 2u);
  EXPECT_TRUE(s.at_tool_point);
  EXPECT_FALSE(s.workspace.poses.empty());
  EXPECT_EQ(s.variables[4].key->key, "proximal.section.radial");
  EXPECT_DOUBLE_EQ(s.variables[4].lower, 0.006);  // "6 mm"
  EXPECT_EQ(s.variables[0].lower, 30.0);          // deg, as written
}

// Worst poses are written as the workspace gave them (issue 27, item 15): 15 deg, not
// 14.999999999999998, the one-ulp residue of 15 * kDegree / kDegree; lengths pass unchanged.
TEST(StudyFile, WorstPosesAreWrittenAsTheWorkspaceGaveThem) {
  const Study s = study_from(kSmall);
  const robot::PoseCoordinates& coordinates = *s.robot().coordinates;
  const Vector3d si(15 * kDegree, -70 * kDegree, 61 * kDegree);
  ASSERT_NE(si(0) / kDegree, 15.0);  // the residue this guards against
  const Vector3d written = pose_as_written(coordinates, si);
  EXPECT_EQ(written, Vector3d(15.0, -70.0, 61.0));
  EXPECT_EQ(pose_as_written(coordinates, Vector3d(0.1234567 * kDegree, 0, 0))(0), 0.1234567);
  // Every grid value of the wrist preset round-trips (one degree apart, -70 .. 80).
  for (int k = -70; k <= 80; ++k) {
    EXPECT_EQ(pose_as_written(coordinates, Vector3d(0, k * kDegree, 0))(1), k) << k;
  }
  EXPECT_NEAR(pose_in_si(coordinates, written)(0), si(0), 1e-15);
}

TEST(StudyFile, ErrorsAreOneLocatedLine) {
  const std::vector<test_support::TextEdit> cases{
      {"mode: \"+++\"", "mode: \"++\"", "study.yaml:3:7: key 'mode'"},
      {"mode: \"+++\"", "modes: any", "study.yaml:3:1: key 'modes': unknown key (did you mean"},
      {"over: min}", "over: q200}", "key 'objectives[1].over': expected min, mean, max or qNN"},
      {"effective-rot-stiffness", "stiffest", "key 'objectives[1].maximize': expected one of"},
      {"angles.alpha1: [40, 80]", "angles.alpha3: [40, 80]",
       "study.yaml:5:3: key 'variables.angles.alpha3': expected a numeric design key"},
      {"angles.alpha1: [40, 80]", "angles.alpha1: [80, 40]", "expected lower < upper"},
      {"angles.alpha1: [40, 80]", "angles.alpha1: [40, 200]", "the bound 200 makes an invalid"},
      {"proximal.section.radial", "proximal.section.diameter", "has no such dimension"},
      {"{index: mass, max: 0.16 kg}", "{index: mass, over: min, max: 0.16 kg}",
       "'mass' is a property of the design"},
      {"{index: mass, max: 0.16 kg}", "{index: clearance, min: 0}",
       "key 'constraints[1].over': missing required key"},
      {"{index: mass, max: 0.16 kg}", "{index: deflection, over: max, max: 1 mm}",
       "key 'wrench': the index 'deflection' needs a load"},
      {"{index: mass, max: 0.16 kg}", "{index: mass, max: 0.16 N}", "unknown unit 'N'"},
      {"optimize: {evaluations: 400}", "optimize: {population: 30}", "a multiple of 4"},
      {"sweep: {method: grid, points: 5}", "sweep: {method: grid, samples: 5}",
       "a Latin hypercube's key"},
      {"design: wrist-rehab.yaml", "design: missing.yaml", "key 'design'"},
      {"workspace: {grid: \"y:-30:30:5,x:-20:20:3\"}", "workspace: {grid: \"q:1:2:3\"}",
       "key 'workspace.grid': expected AXIS:FROM:TO:COUNT"},
      {"workspace: {grid: \"y:-30:30:5,x:-20:20:3\"}", "workspace: {preset: wrists}",
       "key 'workspace.preset': expected one of flexion-extension"},
      {"mode: \"+++\"", "mode: \"+++\"\nchoices: {actuation: [base, sideways]}",
       "key 'choices': the design with actuation: sideways is invalid"},
  };
  test_support::expect_located_errors(kSmall, cases, study_from);
}

// parse_study reads the file section by section (src/study/study_yaml.cpp, one reader each);
// every section's messages are those of the one function it replaced, located at the value,
// the sweep's and optimize's integers through the one reader they now share.
TEST(StudyFile, EachSectionsReaderKeepsItsMessages) {
  const std::string mode = "mode: \"+++\"";
  const std::vector<test_support::TextEdit> cases{
      {"points: 5}", "points: 0}",
       "study.yaml:11:31: key 'sweep.points': expected an integer in "
       "[1, 1000]"},
      {"sweep: {method: grid, points: 5}", "sweep: {method: lhs, samples: 2.5}",
       "study.yaml:11:31: key 'sweep.samples': expected an integer in [1, "},
      {"{evaluations: 400}", "{evaluations: 400, seed: -1}",
       "study.yaml:12:36: key 'optimize.seed': expected an integer in [0, "},
      {"{evaluations: 400}", "{evaluations: 5}",
       "study.yaml:12:25: key 'optimize.evaluations': expected an integer in [10, "},
      {"{evaluations: 400}", "{population: 4}",
       "study.yaml:12:24: key 'optimize.population': expected an integer in [8, 10000]"},
      {mode, mode + "\nwrench: [1, 2]",
       "study.yaml:4:9: key 'wrench': expected [Fx, Fy, Fz, Mx, My, Mz] (N, N m)"},
      {mode, mode + "\nwrench_frame: top",
       "study.yaml:4:15: key 'wrench_frame': expected base or platform (the axes of wrench), got "
       "'top'"},
      {mode, mode + "\npoint: middle",
       "study.yaml:4:8: key 'point': expected centre or tool, got "
       "'middle'"},
      {mode, mode + "\nsingularity_threshold: 2",
       "study.yaml:4:24: key 'singularity_threshold': expected a value in [0, 1]"},
      {mode, mode + "\nlinear_tolerance: 0",
       "study.yaml:4:19: key 'linear_tolerance': expected a fraction in [1e-6, 1]"},
      {mode, "mode: any\nchoices: {robot: [planar-3rrr]}",
       "study.yaml:4:11: key 'choices.robot': the robot is the base design's"},
      {mode, "mode: any\nchoices: {angles.alpha1: []}",
       "study.yaml:4:26: key 'choices.angles.alpha1': expected a non-empty list of alternatives"},
      {"{index: mass, max: 0.16 kg}", "{index: mass}",
       "study.yaml:10:5: key 'constraints[1]': expected min, max or both"},
      {"{maximize: effective-rot-stiffness, over: min}",
       "{maximize: effective-rot-stiffness, minimize: mass, over: min}",
       "study.yaml:8:5: key 'objectives[1]': expected exactly one of maximize, minimize"},
  };
  test_support::expect_located_errors(kSmall, cases, study_from);
}

TEST(StudyFile, SelfContainedTextReadsBackToTheSameStudy) {
  const Study s = load_study(kExamples + "wrist-study.yaml");
  const Study again = parse_study(study_to_yaml(s), "<inline>", "/nonexistent");
  ASSERT_EQ(again.workspace.poses.size(), s.workspace.poses.size());
  for (std::size_t k = 0; k < s.workspace.poses.size(); ++k) {
    EXPECT_EQ(again.workspace.poses[k], s.workspace.poses[k]);
  }
  ASSERT_EQ(again.bases.size(), s.bases.size());
  for (std::size_t c = 0; c < s.bases.size(); ++c) {
    EXPECT_EQ(again.robot().to_yaml(again.bases[c]), s.robot().to_yaml(s.bases[c]));
  }
  for (std::size_t i = 0; i < s.variables.size(); ++i) {
    EXPECT_EQ(again.variables[i].lower, s.variables[i].lower);
    EXPECT_EQ(again.variables[i].upper, s.variables[i].upper);
  }
  // Poses given inline (as the text carries a poses file) read back bit for bit too.
  const Study poses = study_from(with(kSmall, "workspace: {grid: \"y:-30:30:5,x:-20:20:3\"}",
                                      "workspace: {poses: [[1.5, -20.25, 3], [0, 0.1, 0]]}"));
  const Study poses_again = parse_study(study_to_yaml(poses), "<inline>", "/nonexistent");
  EXPECT_EQ(poses_again.workspace.poses, poses.workspace.poses);
}

// Per pose, the effective rotational stiffness from the dense MSA solver (a different code path
// from the batch kernel: the 84-unknown system per leg) and an eigen-solve of the compliance.
double dense_effective_rot_stiffness(const spm::Design& d, const Vector3d& zyx,
                                     const spm::WorkingMode& mode, bool* ok) {
  const Matrix3d Q = spm::orientation_from_zyx(zyx(0), zyx(1), zyx(2));
  try {
    const Matrix6d K = spm::robot_stiffness(d, Q, mode, engine::Solver::dense).K;
    const Matrix6d C = K.inverse();
    *ok = true;
    return 1.0 / Eigen::SelfAdjointEigenSolver<Matrix3d>(C.bottomRightCorner<3, 3>())
                     .eigenvalues()
                     .maxCoeff();
  } catch (const std::exception&) {
    *ok = false;
    return 0.0;
  }
}

TEST(Evaluation, AggregatesAgreeWithTheDenseSolverPoseByPose) {
  std::string text = kSmall;
  text = with(text, "  - {maximize: effective-rot-stiffness, over: min}",
              "  - {maximize: effective-rot-stiffness, over: min}\n"
              "  - {maximize: effective-rot-stiffness, over: mean}\n"
              "  - {maximize: effective-rot-stiffness, over: max}\n"
              "  - {maximize: effective-rot-stiffness, over: q25}\n"
              "  - {minimize: reachable}");
  const Study s = study_from(text);
  const spm::Design& d = std::get<spm::Design>(s.bases.front());
  EvaluationBuffers buffers;
  const Evaluation e = evaluate_design(s, d, 1, buffers);
  std::vector<double> values;
  for (const robot::Pose& zyx : s.workspace.poses) {
    bool ok = false;
    const double v = dense_effective_rot_stiffness(d, zyx, *s.mode, &ok);
    if (ok) {
      values.push_back(v);
    }
  }
  ASSERT_FALSE(values.empty());
  std::sort(values.begin(), values.end());
  double sum = 0.0;
  for (const double v : values) {
    sum += v;
  }
  // numpy's linear quantile: position q (n - 1) between order statistics.
  const double position = 0.25 * static_cast<double>(values.size() - 1);
  const std::size_t below = static_cast<std::size_t>(position);
  const double q25 =
      values[below] + (position - static_cast<double>(below)) * (values[below + 1] - values[below]);
  // The fast kernel and the dense solver agree to ~1e-12 (batch tests); 1e-9 leaves room for
  // the eigen-solve of the inverse.
  EXPECT_NEAR(e.objectives[0], values.front(), 1e-9 * values.front());
  EXPECT_NEAR(e.objectives[1], sum / static_cast<double>(values.size()), 1e-9 * values.back());
  EXPECT_NEAR(e.objectives[2], values.back(), 1e-9 * values.back());
  EXPECT_NEAR(e.objectives[3], q25, 1e-9 * values.back());
  EXPECT_DOUBLE_EQ(e.objectives[4], static_cast<double>(values.size()) /
                                        static_cast<double>(s.workspace.poses.size()));
  EXPECT_DOUBLE_EQ(e.reachable, e.objectives[4]);
  // The worst pose is where the minimum is.
  bool ok = false;
  EXPECT_NEAR(dense_effective_rot_stiffness(d, e.worst_pose, *s.mode, &ok), values.front(),
              1e-9 * values.front());
}

// A workspace larger than one chunk (robot::kWorkspaceChunk) is reduced chunk after chunk: the
// same minimum, mean, quantile and worst pose as the reduction of one evaluation of every pose.
TEST(Evaluation, ChunkedWorkspaceEqualsOneBatchOfEveryPose) {
  const Study s = study_from(
      "design: wrist-rehab.yaml\nworkspace: {grid: \"y:-30:30:300,x:-20:20:230\"}\n"
      "objectives:\n  - {maximize: effective-rot-stiffness, over: min}\n"
      "  - {maximize: effective-rot-stiffness, over: mean}\n"
      "  - {maximize: effective-rot-stiffness, over: q10}\n");
  ASSERT_GT(s.workspace.poses.size(), robot::kWorkspaceChunk);
  const spm::Design& d = std::get<spm::Design>(s.bases.front());
  EvaluationBuffers buffers;
  const Evaluation e = evaluate_design(s, d, 2, buffers);
  // The independent path: every pose in one call of the batch kernel, reduced here.
  const robot::PoseIndex& index = *robot::find_pose_index("effective-rot-stiffness");
  robot::BatchRequest request;  // as evaluate_design asks
  request.theta = true;
  request.singularity_threshold = s.singularity_threshold;
  robot::request_index(request, index);
  std::vector<robot::PoseResult> results;
  spm::evaluate_batch(spm::make_batch_plan(d), robot::three_coordinates(s.workspace.poses), *s.mode,
                      request, 1, results);
  std::vector<double> values;
  double sum = 0.0;
  std::size_t worst = 0;
  for (std::size_t k = 0; k < results.size(); ++k) {
    if (results[k].status == robot::PoseStatus::ok) {
      const double v = index.value(results[k]);
      if (values.empty() || v < index.value(results[worst])) {
        worst = k;
      }
      values.push_back(v);
      sum += v;
    }
  }
  ASSERT_GT(values.size(), robot::kWorkspaceChunk);
  std::sort(values.begin(), values.end());
  const double position = 0.1 * static_cast<double>(values.size() - 1);
  const std::size_t below = static_cast<std::size_t>(position);
  const double q10 =
      values[below] + (position - static_cast<double>(below)) * (values[below + 1] - values[below]);
  // The same kernel on the same poses, summed in the same order: equal to the last bit.
  EXPECT_EQ(e.objectives[0], values.front());
  EXPECT_EQ(e.objectives[1], sum / static_cast<double>(values.size()));
  EXPECT_EQ(e.objectives[2], q10);
  EXPECT_EQ(e.worst_pose, s.workspace.poses[worst]);
}

TEST(Evaluation, MassIsDensityTimesSectionAreaTimesArcLength) {
  const Study s = study_from(std::string(kSmall) + "");
  const spm::Design& d =
      std::get<spm::Design>(s.bases.front());  // 10 x 10 mm, R 150 mm, 50 and 90 deg, 1240 kg/m^3
  EvaluationBuffers buffers;
  const Evaluation e = evaluate_design(s, d, 1, buffers);
  const double by_hand = 3 * 1240.0 * 1e-4 * 0.15 * (50 + 90) * kDegree;
  EXPECT_NEAR(e.constraints[0], by_hand, 1e-15);
  EXPECT_NEAR(e.margins[0], 0.16 - by_hand, 1e-15);
  EXPECT_EQ(e.feasible, by_hand <= 0.16);
}

TEST(Evaluation, AnyModeIsTheBestOfEveryMode) {
  std::string text = kSmall;
  text = with(text, "mode: \"+++\"", "mode: any");
  const Study s = study_from(text);
  EvaluationBuffers buffers;
  const Evaluation any = evaluate_design(s, s.bases.front(), 1, buffers);
  int better_than_any = 0;
  for (const spm::WorkingMode& mode : all_working_modes(3)) {
    const Evaluation e = evaluate_design(s, s.bases.front(), mode, 1, buffers);
    better_than_any += better(s, e, any) ? 1 : 0;
    if (e.mode == any.mode) {
      EXPECT_EQ(e.objectives, any.objectives);
    }
  }
  EXPECT_EQ(better_than_any, 0);
  EXPECT_EQ(all_working_modes(3).size(), 8u);
}

TEST(Evaluation, ClearanceIsTheWorkspaceMinimumOfTheLinkClearance) {
  std::string text = kSmall;
  text = with(text, "{index: mass, max: 0.16 kg}", "{index: clearance, over: min, min: 1 mm}");
  // Motors apart (beta1 40 deg) and distal links outside the proximal ones: a real clearance.
  text = with(text, "design: wrist-rehab.yaml", "design: non-symmetric.yaml");
  const Study s = study_from(text);
  const spm::Design& d = std::get<spm::Design>(s.bases.front());
  EvaluationBuffers buffers;
  const Evaluation e = evaluate_design(s, d, 1, buffers);
  double smallest = std::numeric_limits<double>::infinity();
  for (const robot::Pose& zyx : s.workspace.poses) {
    const Matrix3d Q = spm::orientation_from_zyx(zyx(0), zyx(1), zyx(2));
    const spm::InverseKinematics ik = spm::inverse_kinematics(d, Q, *s.mode);
    if (!ik.all_reachable()) {
      continue;
    }
    const robot::SingularityMeasures m = spm::singularity_measures(d, Q, ik.theta);
    if (m.serial < 1e-6 || m.parallel < 1e-6) {
      continue;
    }
    smallest = std::min(smallest, spm::link_clearance(d, Q, ik.theta).distance);
  }
  ASSERT_TRUE(std::isfinite(smallest));
  EXPECT_DOUBLE_EQ(e.constraints[0], smallest);
  EXPECT_EQ(e.feasible, smallest >= 1e-3);
}

TEST(Sweep, GridIsTheFullFactorialWithTheCombinationSlowest) {
  std::string text = kSmall;
  text = with(text, "mode: \"+++\"", "mode: \"+++\"\nchoices: {actuation: [base, middle]}");
  const Study s = study_from(text);
  ASSERT_EQ(sweep_size(s), 2u * 5u * 5u);
  std::set<std::pair<double, double>> points;
  for (std::size_t k = 0; k < 25; ++k) {
    const DesignRecord r = sweep_design(s, k);
    EXPECT_EQ(r.combination, 0u);
    points.insert({r.x[0], r.x[1]});
  }
  EXPECT_EQ(points.size(), 25u);
  EXPECT_EQ(points.begin()->first, 40.0);
  EXPECT_EQ(points.rbegin()->first, 80.0);
  EXPECT_EQ(sweep_design(s, 25).combination, 1u);
  EXPECT_DOUBLE_EQ(sweep_design(s, 1).x[1] - sweep_design(s, 0).x[1], (0.020 - 0.006) / 4);
  EXPECT_EQ(sweep_design(s, 1).x[0], sweep_design(s, 0).x[0]);  // the last variable fastest
}

TEST(Sweep, LatinHypercubeHasOneSampleInEachStratum) {
  std::string text = kSmall;
  text =
      with(text, "sweep: {method: grid, points: 5}", "sweep: {method: lhs, samples: 37, seed: 9}");
  const Study s = study_from(text);
  const std::vector<DesignRecord> records = sweep(s, 0, sweep_size(s), 2);
  ASSERT_EQ(records.size(), 37u);
  for (std::size_t i = 0; i < 2; ++i) {
    std::vector<int> count(37, 0);
    for (const DesignRecord& r : records) {
      const Variable& v = s.variables[i];
      const double t = (r.x[i] - v.lower) / (v.upper - v.lower);
      ASSERT_GE(t, 0.0);
      ASSERT_LT(t, 1.0);
      ++count[static_cast<std::size_t>(t * 37)];
    }
    EXPECT_EQ(*std::min_element(count.begin(), count.end()), 1) << i;
    EXPECT_EQ(*std::max_element(count.begin(), count.end()), 1) << i;
  }
  // Another seed, other designs; the same seed, the same.
  const Study other = study_from(with(text, "seed: 9", "seed: 10"));
  EXPECT_NE(sweep_design(other, 0).x, records[0].x);
  EXPECT_EQ(sweep_design(s, 5).x, records[5].x);
}

TEST(Sweep, ResultsDoNotDependOnTheThreadCountOrTheChunks) {
  std::string text = kSmall;
  text = with(text, "mode: \"+++\"", "mode: any");
  const Study s = study_from(text);
  const std::vector<DesignRecord> one = sweep(s, 0, sweep_size(s), 1);
  const std::vector<DesignRecord> two = sweep(s, 0, sweep_size(s), 2);
  std::vector<DesignRecord> chunks = sweep(s, 0, 7, 2);
  const std::vector<DesignRecord> rest = sweep(s, 7, sweep_size(s), 1);
  chunks.insert(chunks.end(), rest.begin(), rest.end());
  ASSERT_EQ(one.size(), 25u);
  for (std::size_t k = 0; k < one.size(); ++k) {
    EXPECT_EQ(record_cells(s, one[k]), record_cells(s, two[k])) << k;
    EXPECT_EQ(record_cells(s, one[k]), record_cells(s, chunks[k])) << k;
  }
  EXPECT_EQ(record_columns(s).size(), record_cells(s, one[0]).size());
}

TEST(Sweep, InvalidCombinationsOfValuesAreRecordedNotThrown) {
  // Each bound is valid with the base's other values, but a depth of 0.25 m on a 0.1 m radius is
  // not (radial depth below 2 R).
  std::string text = kSmall;
  text = with(text, "  angles.alpha1: [40, 80]\n", "  proximal.radius: [0.1, 0.2]\n");
  text =
      with(text, "proximal.section.radial: [6 mm, 20 mm]", "proximal.section.radial: [5 mm, 0.25]");
  const Study s = study_from(text);
  const std::vector<DesignRecord> records = sweep(s, 0, sweep_size(s), 2);
  std::size_t invalid = 0;
  for (const DesignRecord& r : records) {
    if (!r.evaluation.valid) {
      ++invalid;
      EXPECT_NE(r.evaluation.error.find("proximal.section: expected a radial depth below"),
                std::string::npos)
          << r.evaluation.error;
      EXPECT_FALSE(r.evaluation.feasible);
      const std::vector<std::string> cells = record_cells(s, r);
      EXPECT_EQ(cells.back(), r.evaluation.error);
    }
  }
  EXPECT_GT(invalid, 0u);
  EXPECT_LT(invalid, records.size());
}

// The brute-force optimum of kSmall: a fine grid of the two variables.
DesignRecord grid_optimum(const Study& s, int points, double* resolution) {
  Study fine = s;
  fine.sweep.points = points;
  const std::vector<DesignRecord> records = sweep(fine, 0, sweep_size(fine), 2);
  const DesignRecord* best = &records.front();
  for (const DesignRecord& r : records) {
    if (better(s, r.evaluation, best->evaluation)) {
      best = &r;
    }
  }
  // The grid's resolution in objective: the largest change between neighbouring feasible
  // grid points.
  *resolution = 0.0;
  for (std::size_t k = 0; k + 1 < records.size(); ++k) {
    for (const std::size_t next : {k + 1, k + static_cast<std::size_t>(points)}) {
      if (next < records.size() && records[k].evaluation.feasible &&
          records[next].evaluation.feasible) {
        *resolution = std::max(*resolution, std::abs(records[next].evaluation.objectives[0] -
                                                     records[k].evaluation.objectives[0]));
      }
    }
  }
  return *best;
}

TEST(Optimize, OneObjectiveIsNotWorseThanABruteForceGridAndWithinItsResolution) {
  const Study s = study_from(kSmall);
  double resolution = 0.0;
  const DesignRecord grid = grid_optimum(s, 41, &resolution);
  ASSERT_TRUE(grid.evaluation.feasible);
  const OptimizeResult result = optimize(s, 2);
  ASSERT_TRUE(result.feasible);
  EXPECT_LE(result.evaluations, s.optimize.evaluations);  // the budget is a hard limit
  EXPECT_EQ(result.evaluations, result.all.size());
  const double found = result.best.evaluation.objectives[0];
  const double brute = grid.evaluation.objectives[0];
  // Not worse than the grid (a relative 1e-12 for rounding), and not better by more than the
  // grid's own resolution: the continuous optimum lies between grid points.
  EXPECT_GE(found, brute * (1 - 1e-12));
  EXPECT_LE(found - brute, resolution);
  // The mass budget is the active constraint and holds.
  EXPECT_LE(result.best.evaluation.constraints[0], 0.16);
  EXPECT_GT(result.best.evaluation.constraints[0], 0.16 * 0.99);
  // The optimum is the best design evaluated, and its design is the record's.
  for (const DesignRecord& r : result.all) {
    EXPECT_FALSE(better(s, r.evaluation, result.best.evaluation));
  }
  EXPECT_DOUBLE_EQ(std::get<spm::Design>(result.best_design).alpha1, result.best.x[0] * kDegree);
}

TEST(Optimize, SameSeedSameResultWhateverTheThreads) {
  std::string text = kSmall;
  text = with(text, "  - {maximize: effective-rot-stiffness, over: min}",
              "  - {maximize: effective-rot-stiffness, over: min}\n  - {minimize: mass}");
  text = with(text, "optimize: {evaluations: 400}",
              "optimize: {evaluations: 400, population: 20, seed: 3}");
  const Study s = study_from(text);
  const OptimizeResult a = optimize(s, 1), b = optimize(s, 2);
  ASSERT_EQ(a.all.size(), b.all.size());
  for (std::size_t k = 0; k < a.all.size(); ++k) {
    ASSERT_EQ(record_cells(s, a.all[k]), record_cells(s, b.all[k])) << k;
  }
  ASSERT_FALSE(a.pareto.empty());
  EXPECT_EQ(a.pareto.size(), b.pareto.size());
  // The front: feasible, and no feasible evaluation dominates any member.
  for (const DesignRecord& member : a.pareto) {
    EXPECT_TRUE(member.evaluation.feasible);
    for (const DesignRecord& r : a.all) {
      if (!r.evaluation.feasible) {
        continue;
      }
      const bool dominates = r.evaluation.objectives[0] >= member.evaluation.objectives[0] &&
                             r.evaluation.objectives[1] <= member.evaluation.objectives[1] &&
                             (r.evaluation.objectives[0] > member.evaluation.objectives[0] ||
                              r.evaluation.objectives[1] < member.evaluation.objectives[1]);
      EXPECT_FALSE(dominates);
    }
  }
  // And complete (the front is kept as designs arrive): every feasible design that no other
  // dominates is on it, once per design.
  std::set<std::vector<std::string>> undominated;
  for (const DesignRecord& r : a.all) {
    bool dominated = !r.evaluation.feasible;
    for (const DesignRecord& other : a.all) {
      const auto& f = other.evaluation.objectives;
      const auto& g = r.evaluation.objectives;
      dominated = dominated || (other.evaluation.feasible && f[0] >= g[0] && f[1] <= g[1] &&
                                (f[0] > g[0] || f[1] < g[1]));
    }
    if (!dominated) {
      std::vector<std::string> key = record_cells(s, r);
      undominated.insert(key);
    }
  }
  std::set<std::vector<std::string>> front;
  for (const DesignRecord& member : a.pareto) {
    front.insert(record_cells(s, member));
  }
  EXPECT_EQ(front, undominated);
  EXPECT_LE(a.evaluations, 400u);
  // Another seed explores differently.
  Study other = s;
  other.optimize.seed = 4;
  const OptimizeResult c = optimize(other, 2);
  EXPECT_NE(record_cells(s, c.all.back()), record_cells(s, a.all.back()));
}

// The NSGA-II history's hypervolume (docs/design-studies.md, "Outputs"): never falls (the
// archive's front only improves; its size does fall and jump), and its last value is the final
// front's hypervolume computed here independently, by the 2-D rectangle sum over the front sorted
// along the first objective, with the normalisation and reference point report.json states.
TEST(Optimize, HypervolumeHistoryNeverFallsAndMatchesTheFinalFront) {
  std::string text = kSmall;
  text = with(text, "  - {maximize: effective-rot-stiffness, over: min}",
              "  - {maximize: effective-rot-stiffness, over: min}\n  - {minimize: mass}");
  text = with(text, "optimize: {evaluations: 400}",
              "optimize: {evaluations: 200, population: 20, seed: 3}");
  const Study s = study_from(text);
  const OptimizeResult result = optimize(s, 2);
  ASSERT_GE(result.history.size(), 3u);
  ASSERT_FALSE(result.pareto.empty());
  double previous = 0.0;
  for (const ConvergencePoint& point : result.history) {
    if (std::isnan(point.hypervolume)) {  // no feasible design yet
      EXPECT_TRUE(point.best_objectives.empty());
      continue;
    }
    EXPECT_GE(point.hypervolume, previous * (1 - 1e-12)) << point.evaluations;
    previous = point.hypervolume;
    ASSERT_EQ(point.best_objectives.size(), 2u);
  }
  // The final front, minimised: (-stiffness, mass), normalised by its own ideal and nadir.
  std::vector<std::pair<double, double>> g;
  for (const DesignRecord& r : result.pareto) {
    g.emplace_back(-r.evaluation.objectives[0], r.evaluation.objectives[1]);
  }
  std::sort(g.begin(), g.end());
  const double lo0 = g.front().first, hi0 = g.back().first;
  double lo1 = g.front().second, hi1 = lo1;
  for (const auto& [a, b] : g) {
    lo1 = std::min(lo1, b);
    hi1 = std::max(hi1, b);
  }
  ASSERT_GT(hi0, lo0);
  ASSERT_GT(hi1, lo1);
  const double r = kHypervolumeReference;
  double volume = 0.0;
  for (std::size_t k = 0; k < g.size(); ++k) {
    const double x = (g[k].first - lo0) / (hi0 - lo0);
    const double next = k + 1 < g.size() ? (g[k + 1].first - lo0) / (hi0 - lo0) : r;
    volume += (next - x) * (r - (g[k].second - lo1) / (hi1 - lo1));
  }
  const ConvergencePoint& last = result.history.back();
  // 1e-12: the two sums differ only by rounding of a few dozen products of numbers near 1.
  EXPECT_NEAR(last.hypervolume, volume, 1e-12);
  EXPECT_DOUBLE_EQ(last.best_objectives[0], -lo0);  // the stiffest design of the front
  EXPECT_DOUBLE_EQ(last.best_objectives[1], lo1);   // the lightest
  // report.json's form: [evaluations, front size, hypervolume, best of each objective].
  const nlohmann::json json = history_json(s, result);
  EXPECT_EQ(json.at("history_meaning"),
            "[evaluations, designs on the Pareto front, hypervolume, best "
            "effective-rot-stiffness:min, best mass]");
  EXPECT_EQ(json.at("history").back().size(), 5u);
  EXPECT_DOUBLE_EQ(json.at("history").back().at(2).get<double>(), last.hypervolume);
  EXPECT_DOUBLE_EQ(json.at("hypervolume_reference").at("ideal").at(0).get<double>(), -lo0);
  EXPECT_DOUBLE_EQ(json.at("hypervolume_reference").at("nadir").at(1).get<double>(), hi1);
}

}  // namespace
}  // namespace msa::study
