// Design studies of `robot: parallel` designs (docs/parallel-robot.md, "A design study"): the
// Delta's keys get and set (a set re-reads the design: checked against the file edited as text,
// a path that shares only the reader), its links' mass by hand, a tiny sweep end to end through
// the program (each design's weakest pose re-checked by `stiffness` on the file edited as text),
// and the optimum's best.yaml reading back to the optimum's structure.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "msa/constants.hpp"
#include "msa/errors.hpp"
#include "msa/io/parallel_design_yaml.hpp"
#include "msa/study/study.hpp"
#include "msa/study/study_yaml.hpp"
#include "support/cli_runner.hpp"
#include "support/examples.hpp"

namespace msa::study::parallel_study_test {
namespace {

using msa::test::kExamples;
using msa::test::with;

const std::string kDeltaPath = kExamples + "parallel/delta.yaml";

std::string delta_text() {
  std::ifstream file(kDeltaPath);
  std::ostringstream text;
  text << file.rdbuf();
  return text.str();
}

const StudyRobot& parallel_robot() {
  const StudyRobot* robot = find_study_robot(io::kParallelRobotName);
  EXPECT_NE(robot, nullptr);
  return *robot;
}

RobotDesign read_delta(const std::string& text) {
  return parallel_robot().read(YAML::Load(text), kDeltaPath, nullptr);
}

Matrix6d reference_stiffness(const parallel::Design& design) {
  engine::StructureData data;
  return engine::output_stiffness(design.reference, data);
}

const parallel::Design& design_of(const RobotDesign& d) {
  return *std::get<ParallelStudyDesign>(d).design;
}

TEST(ParallelStudyKeys, TheDeltasKeysAreItsFilesValues) {
  const RobotDesign delta = read_delta(delta_text());
  std::vector<std::string> names;
  for (const DesignKey& key : keys_of(parallel_robot(), delta)) {
    names.push_back(key.key);
  }
  const std::vector<std::string> expected = {
      "parameters.base_radius",   "parameters.platform_radius",
      "parameters.arm",           "parameters.tilt",
      "parameters.rod",           "parameters.width",
      "parameters.elbow_y",       "parameters.elbow_z",
      "parameters.height",        "sections.arm.outer_diameter",
      "sections.arm.wall",        "sections.rod.outer_diameter",
      "sections.rod.wall",        "materials.aluminium.E",
      "materials.aluminium.nu",   "materials.aluminium.density",
      "materials.carbon.E",       "materials.carbon.nu",
      "materials.carbon.density", "legs[1].chain[1].stiffness"};
  EXPECT_EQ(names, expected);
  const DesignKey* tilt = find_design_key(parallel_robot(), "parameters.tilt", &delta);
  ASSERT_NE(tilt, nullptr);
  EXPECT_EQ(tilt->kind, io::QuantityKind::angle);
  EXPECT_EQ(tilt->get(delta), 30.0 * kDegree);
  EXPECT_EQ(find_design_key(parallel_robot(), "parameters.arm", &delta)->kind,
            io::QuantityKind::length);
  EXPECT_EQ(find_design_key(parallel_robot(), "legs[1].chain[1].stiffness", &delta)->get(delta),
            2e4);
  EXPECT_EQ(find_design_key(parallel_robot(), "parameters.arn", &delta), nullptr);
  const robot::PoseCoordinates& pose = pose_coordinates(parallel_robot(), delta);
  EXPECT_EQ(pose.joined(), "x,y,z");
}

// Set then get is the value, exactly (a value is written back with 17 digits in SI), and the
// design is the file with that value written in by hand.
TEST(ParallelStudyKeys, SetThenGetIsTheValueAndTheDesignIsTheEditedFile) {
  const std::string text = delta_text();
  const RobotDesign base = read_delta(text);
  for (const DesignKey& key : keys_of(parallel_robot(), base)) {
    RobotDesign design = base;
    const double value = key.get(base) * 1.0625;  // 17/16: valid for every key of the Delta
    key.set(design, value);
    EXPECT_EQ(key.get(design), value) << key.key;
  }
  const std::vector<std::pair<std::string, std::pair<double, std::pair<std::string, std::string>>>>
      edits = {
          {"parameters.arm", {0.3, {"arm: 0.25 m", "arm: 0.3 m"}}},
          {"parameters.tilt", {40.0 * kDegree, {"tilt: 30 deg", "tilt: 40 deg"}}},
          {"sections.arm.outer_diameter",
           {0.035, {"outer_diameter: 30 mm, wall: 2 mm", "outer_diameter: 35 mm, wall: 2 mm"}}},
          {"materials.carbon.E", {150e9, {"E: 120 GPa", "E: 150 GPa"}}},
          {"legs[1].chain[1].stiffness", {3e4, {"stiffness: 2e4 N m/rad", "stiffness: 3e4"}}}};
  for (const auto& [key, edit] : edits) {
    RobotDesign design = base;
    find_design_key(parallel_robot(), key, &base)->set(design, edit.first);
    const parallel::Design edited =
        io::parse_parallel_design(with(text, edit.second.first, edit.second.second), "edited");
    // The same doubles reach the same builders: to the last bit, but for the angle (40 deg from
    // the file's degrees, 0.69813170079773179 rad written by the study: one ulp apart at most).
    const Matrix6d K = reference_stiffness(design_of(design));
    EXPECT_LT((K - reference_stiffness(edited)).norm(), 1e-14 * K.norm()) << key;
  }
  // An invalid value names its key: a rod too short to reach the platform.
  RobotDesign design = base;
  try {
    find_design_key(parallel_robot(), "parameters.rod", &base)->set(design, 0.3);
    ADD_FAILURE() << "a 0.3 m rod was accepted";
  } catch (const InvalidInput& error) {
    EXPECT_EQ(error.quantity(), "parameters.rod");
    EXPECT_NE(std::string(error.what()).find("sqrt of a negative number"), std::string::npos)
        << error.what();
  }
}

// Proximal: the three aluminium arm tubes; distal: the six carbon rods (density x area x length
// by hand, the rods' length the parameter `rod`).
TEST(ParallelStudyKeys, MassIsDensityTimesAreaTimesLengthOfArmsAndRods) {
  const RobotDesign delta = read_delta(delta_text());
  const double arm_area = kPi / 4 * (0.030 * 0.030 - 0.026 * 0.026);
  const double rod_area = kPi / 4 * (0.010 * 0.010 - 0.008 * 0.008);
  const double arms = 3 * 2700 * arm_area * 0.25;
  const double rods = 6 * 1550 * rod_area * 0.5;
  EXPECT_NEAR(parallel_robot().link_mass(delta, true), arms, 1e-12 * arms);
  EXPECT_NEAR(parallel_robot().link_mass(delta, false), rods, 1e-12 * rods);
}

// A study of the Delta over three poses of the cylinder (its axis and two points of its rim).
std::string tiny_study(const std::string& optimize = "") {
  return "design: " + kDeltaPath +
         "\n"
         "workspace:\n"
         "  poses: [[0, 0, -0.6], [0.15, 0, -0.6], [-0.075, 0.129904, -0.6]]\n"
         "variables:\n"
         "  parameters.arm: [200 mm, 300 mm]\n"
         "  parameters.rod: [500 mm, 600 mm]\n"
         "objectives:\n"
         "  - {maximize: effective-trans-stiffness, over: min}\n"
         "constraints:\n"
         "  - {index: mass, max: 0.6 kg}\n"
         "sweep: {method: grid, points: 2}\n" +
         optimize;
}

// The effective translational stiffness `stiffness` prints at a pose (4 significant digits).
double printed_stiffness(const std::filesystem::path& design, const std::string& pose) {
  const test::RunResult r = test::run_program(
      test::kCli, "stiffness " + design.string() + " --pose " + pose, design.parent_path());
  EXPECT_EQ(r.status, 0) << r.err;
  const std::string label = "effective translational stiffness";
  const std::size_t at = r.out.find(label);
  EXPECT_NE(at, std::string::npos) << r.out;
  return std::stod(r.out.substr(at + label.size()));
}

TEST(ParallelStudyCommands, ATinySweepOfTheDeltaEndToEnd) {
  const auto dir = test::scratch_directory();
  std::ofstream(dir / "s.yaml") << tiny_study();
  const test::RunResult r = test::run_program(
      test::kCli, "sweep " + (dir / "s.yaml").string() + " --out " + (dir / "out").string(), dir);
  ASSERT_EQ(r.status, 0) << r.err;
  const auto lines = test::lines_of(test::read_text(dir / "out" / "designs.csv"));
  ASSERT_EQ(lines.size(), 5u);
  const std::vector<std::string> header = test::csv_cells(lines[0]);
  const auto column = [&](const char* name) {
    const auto at = std::find(header.begin(), header.end(), name);
    EXPECT_NE(at, header.end()) << name;
    return static_cast<std::size_t>(at - header.begin());
  };
  const std::string text = delta_text();
  for (std::size_t k = 1; k < lines.size(); ++k) {
    const auto cells = test::csv_cells(lines[k]);
    EXPECT_EQ(cells[column("mode")], "+++");
    EXPECT_EQ(cells[column("feasible")], "1") << lines[k];
    // The weakest pose's stiffness, by `stiffness` on the file with the design's arm and rod
    // written in as text: to the 4 digits it prints (5e-4 relative).
    const std::string arm = cells[column("parameters.arm")];
    const std::string rod = cells[column("parameters.rod")];
    const auto edited = dir / ("d" + std::to_string(k) + ".yaml");
    std::ofstream(edited) << with(with(text, "arm: 0.25 m", "arm: " + arm + " m"), "rod: 0.5 m",
                                  "rod: " + rod + " m");
    const std::string pose =
        cells[column("worst_x")] + "," + cells[column("worst_y")] + "," + cells[column("worst_z")];
    const double value = std::stod(cells[column("effective-trans-stiffness:min")]);
    EXPECT_NEAR(printed_stiffness(edited, pose), value, 5e-4 * value) << lines[k];
  }
  EXPECT_TRUE(std::filesystem::exists(dir / "out" / "sweep.json"));
  EXPECT_GT(std::filesystem::file_size(dir / "out" / "sweep.png"), 1000u);
}

// best.yaml (StudyRobot::to_yaml of the optimum) is a parallel design file whose structure is
// the optimum's: the values are written with 17 digits, so to the last bit.
TEST(ParallelOptimize, BestYamlReadsBackToTheOptimumsStructure) {
  const Study s =
      parse_study(tiny_study("optimize: {seed: 1, evaluations: 20}\n"), "study.yaml", kExamples);
  const OptimizeResult result = optimize(s, 2);
  ASSERT_TRUE(result.feasible);
  const std::string best = s.robot().to_yaml(result.best_design);
  const parallel::Design read = io::parse_parallel_design(best, "best.yaml");
  EXPECT_EQ(reference_stiffness(read), reference_stiffness(design_of(result.best_design)));
  // Its parameters are the optimum's variables; the expressions of the others are kept.
  const YAML::Node root = YAML::Load(best);
  EXPECT_EQ(root["parameters"]["elbow_y"].Scalar(), "base_radius + arm * cos(tilt)");
  const double arm = std::stod(root["parameters"]["arm"].Scalar());
  EXPECT_EQ(arm, result.best.x.at(0));
  EXPECT_EQ(
      root["parameters"]["arm"].Scalar().substr(root["parameters"]["arm"].Scalar().size() - 2),
      " m");
}

}  // namespace
}  // namespace msa::study::parallel_study_test
