// `deflection --nonlinear` end to end (docs/commands.md, deflection): the program against the
// library's nonlinear solution, the linear limit, the tool point, mechanism files, and the flags
// refused where they do not apply.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "msa/constants.hpp"
#include "msa/engine/nonlinear.hpp"
#include "msa/errors.hpp"
#include "msa/io/design_yaml.hpp"
#include "msa/spm/robot_structure.hpp"
#include "msa/spm/stiffness.hpp"
#include "support/cli_runner.hpp"
#include "support/examples.hpp"

namespace msa {
namespace nonlinear_commands_test {
using msa::test::kExamples;

class NonlinearCommands : public test::CommandTest {};

Vector6d six_of(const nlohmann::json& values) {
  Vector6d v;
  for (int k = 0; k < 6; ++k) {
    v(k) = values.at(k).get<double>();
  }
  return v;
}

TEST_F(NonlinearCommands, DeflectionMatchesTheLibraryAndReportsTheLinearAnswer) {
  const std::string path = kExamples + "wrist-rehab.yaml";
  const spm::Design design = io::load_design(path);
  // 10 N sideways at the handle: tens of millimetres, where the two models part.
  const nlohmann::json out = run_json("deflection " + test::quoted(path) +
                                      " --orientation 0,0,0 --wrench 10,0,0,0,1.2,0 --nonlinear "
                                      "--steps 8 --link-segments 2");
  EXPECT_EQ(out.at("model"), "nonlinear");
  EXPECT_EQ(out.at("load_steps"), 8);
  EXPECT_EQ(out.at("link_segments"), 2);
  EXPECT_EQ(out.at("steps").size(), 8u);
  EXPECT_EQ(out.at("steps").back().at("load_factor").get<double>(), 1.0);
  ASSERT_TRUE(out.contains("tangent_stiffness"));
  const spm::RobotStiffness linear =
      spm::robot_stiffness(design, Matrix3d::Identity(), {1, 1, 1}, engine::Solver::dense);
  spm::RobotStructureOptions options;
  options.link_segments = 2;
  Vector6d W;
  W << 10, 0, 0, 0, 1.2, 0;
  engine::NonlinearOptions steps;
  steps.load_steps = 8;
  const engine::NonlinearSolution expected = engine::solve_nonlinear(
      spm::robot_structure(design, Matrix3d::Identity(), linear.theta, options), W, steps);
  // The same computation in the program and here; JSON prints 17 digits.
  EXPECT_LT((six_of(out.at("deflection")) - expected.output_deflection).norm(),
            1e-12 * expected.output_deflection.norm());
  const Vector6d linear_deflection = linear.K.ldlt().solve(W);
  EXPECT_LT((six_of(out.at("linear_deflection")) - linear_deflection).norm(),
            1e-10 * linear_deflection.norm());
  EXPECT_GT((expected.output_deflection - linear_deflection).norm(),
            0.05 * linear_deflection.norm());
  // The table names the model and how far the linear answer is.
  const test::RunResult table =
      run("deflection " + test::quoted(path) +
          " --orientation 0,0,0 --wrench 10,0,0,0,1.2,0 --nonlinear --link-segments 1");
  EXPECT_EQ(table.status, 0) << table.err;
  EXPECT_NE(table.out.find("large displacements"), std::string::npos) << table.out;
  EXPECT_NE(table.out.find("linear model:"), std::string::npos) << table.out;
}

TEST_F(NonlinearCommands, ASmallWrenchAtTheToolPointGivesTheLinearDeflection) {
  const std::string path = kExamples + "wrist-rehab.yaml";
  const std::string common =
      "deflection " + test::quoted(path) + " --orientation 10,-5,8 --point tool --wrench ";
  const nlohmann::json out = run_json(common + "0.001,0.002,-0.003,0,0,0 --nonlinear");
  const nlohmann::json linear = run_json(common + "0.001,0.002,-0.003,0,0,0");
  // Deflections of micrometres: the nonlinear part is 1e-6 of them.
  const Vector6d a = six_of(out.at("deflection"));
  const Vector6d b = six_of(linear.at("deflection"));
  EXPECT_LT((a - b).norm(), 1e-4 * b.norm());
  EXPECT_EQ(out.at("point"), "tool");
}

TEST_F(NonlinearCommands, MechanismFileAtSmallLoadIsLinear) {
  const std::string path = kExamples + "mechanisms/wrist-rehab-home.yaml";
  const nlohmann::json linear =
      run_json("deflection " + test::quoted(path) + " --wrench 0.001,0,0,0,0,0.0005");
  const nlohmann::json out =
      run_json("deflection " + test::quoted(path) + " --wrench 0.001,0,0,0,0,0.0005 --nonlinear");
  const Vector6d a = six_of(out.at("deflection"));
  const Vector6d b = six_of(linear.at("deflection"));
  EXPECT_LT((a - b).norm(), 1e-4 * b.norm());
  EXPECT_EQ(out.at("nodes").size(), linear.at("nodes").size());
  EXPECT_FALSE(out.contains("link_segments"));  // a mechanism file's elements are as given
}

// A pure force down the Delta's axis of symmetry turns its platform by 1e-17 rad in both models:
// the summary said they differ "in rotation by direction and size 100.0 %", a difference of
// rounding errors. Rotations the solution does not resolve (below 1e-9 rad) are named so.
TEST_F(NonlinearCommands, UnresolvedRotationsAreNotComparedAsPercentages) {
  const std::string path = kExamples + "parallel/delta.yaml";
  const test::RunResult result =
      run("deflection " + test::quoted(path) + " --wrench 0,0,-50,0,0,0 --nonlinear");
  ASSERT_EQ(result.status, 0) << result.err;
  EXPECT_NE(result.out.find("in rotation by nothing (neither turns by 1e-9 rad)"),
            std::string::npos)
      << result.out;
  EXPECT_EQ(result.out.find("100.0 %"), std::string::npos) << result.out;
  // A load that turns the platform is still compared (the spherical robot, 20 % apart).
  const test::RunResult turning = run("deflection " + test::quoted(kExamples + "wrist-rehab.yaml") +
                                      " --orientation 0,0,0 --wrench 0,0,-50,0,0,0 --nonlinear");
  ASSERT_EQ(turning.status, 0) << turning.err;
  EXPECT_NE(turning.out.find("in rotation by direction and size"), std::string::npos);
}

// A compliant mount of no length (docs/mechanism-file.md, `compliance`) under an arm: refused
// by --nonlinear before (no chord to follow), now a point spring (M41a). A small load is the
// linear answer; a large one turns the arm by tens of degrees, about the soft axis, as
// k phi = F a cos(phi) (the mount's other directions 1e6 times stiffer).
TEST_F(NonlinearCommands, AZeroLengthMountIsSolvedAndIsLinearAtSmallLoads) {
  const std::filesystem::path file = dir_ / "mount.yaml";
  std::ofstream(file) << "kind: mechanism\nname: arm on a mount\nnodes:\n  ground: [0, 0, 0]\n"
                         "  mount top: [0, 0, 0]\n  tip: [0.2, 0, 0]\nground: ground\n"
                         "output: tip\nelements:\n  - type: compliance\n    name: mount\n"
                         "    from: ground\n    to: mount top\n    matrix:\n"
                         "      - [1e-8, 0, 0, 0, 0, 0]\n      - [0, 1e-8, 0, 0, 0, 0]\n"
                         "      - [0, 0, 1e-8, 0, 0, 0]\n      - [0, 0, 0, 5e-8, 0, 0]\n"
                         "      - [0, 0, 0, 0, 5e-8, 0]\n      - [0, 0, 0, 0, 0, 0.05]\n"
                         "  - {type: rigid, from: mount top, to: tip}\n";
  const std::string common = "deflection " + test::quoted(file.string()) + " --wrench ";
  const nlohmann::json small = run_json(common + "0.001,0.002,0,0,0,0.0001 --nonlinear");
  const nlohmann::json linear = run_json(common + "0.001,0.002,0,0,0,0.0001");
  // Rotations of 1e-4 rad: the nonlinear part is 1e-4 of the deflection, 1e-3 leaves ten.
  const Vector6d a = six_of(small.at("deflection"));
  const Vector6d b = six_of(linear.at("deflection"));
  EXPECT_LT((a - b).norm(), 1e-3 * b.norm());
  // 20 N along y at 0.2 m on k = 20 N m/rad: phi = 0.2 cos(phi) by Newton, 0.196 rad.
  const nlohmann::json large = run_json(common + "0,20,0,0,0,0 --nonlinear");
  double phi = 0.2;
  for (int it = 0; it < 50; ++it) {
    phi -= (phi - 0.2 * std::cos(phi)) / (1.0 + 0.2 * std::sin(phi));
  }
  // The stiff directions' compliance (1e-8 m/N, 5e-8 rad/(N m)) shifts it by about 1e-6 rad.
  EXPECT_NEAR(large.at("deflection").at(5).get<double>(), phi, 1e-5);
}

TEST_F(NonlinearCommands, FlagsAreRefusedWhereTheyDoNotApply) {
  const std::string design = test::quoted(kExamples + "wrist-rehab.yaml");
  EXPECT_NE(error("deflection " + design + " --orientation 0,0,0 --wrench 1,0,0,0,0,0 --steps 5", 2)
                .find("--steps applies only with --nonlinear"),
            std::string::npos);
  EXPECT_NE(
      error("deflection " + design + " --orientation 0,0,0 --wrench 1,0,0,0,0,0 --link-segments 3",
            2)
          .find("--link-segments"),
      std::string::npos);
  EXPECT_NE(error("deflection " + design +
                      " --orientation 0,0,0 --wrench 1,0,0,0,0,0 --nonlinear --steps 0",
                  2)
                .find("--steps"),
            std::string::npos);
  EXPECT_NE(error("deflection " + design +
                      " --orientation 0,0,0 --wrench 1,0,0,0,0,0 --nonlinear --solver vjm",
                  2)
                .find("--solver vjm"),
            std::string::npos);
  const std::string mechanism = test::quoted(kExamples + "mechanisms/wrist-rehab-home.yaml");
  EXPECT_NE(
      error("deflection " + mechanism + " --wrench 1,0,0,0,0,0 --nonlinear --link-segments 2", 2)
          .find("--link-segments does not apply to a mechanism file"),
      std::string::npos);
  const std::string planar = test::quoted(kExamples + "planar-3rrr.yaml");
  EXPECT_NE(error("deflection " + planar + " --pose 0,0,0 --wrench 1,0,0,0,0,0 --nonlinear", 2)
                .find("--nonlinear"),
            std::string::npos);
}

TEST_F(NonlinearCommands, AWrenchTheRobotCannotCarryIsExitThreeNamingTheLoadFactor) {
  // 20 N sideways at the handle at home: the solution stops near three quarters of the load
  // (measured with 1 to 4 arcs per link: a snap-through near 15 N); the program says so rather
  // than print a state that does not carry the wrench.
  const std::string design = test::quoted(kExamples + "wrist-rehab.yaml");
  const std::string message =
      error("deflection " + design +
                " --orientation 0,0,0 --wrench 20,0,0,0,2.4,0 --nonlinear --link-segments 1",
            3);
  EXPECT_NE(message.find("does not carry the whole wrench"), std::string::npos) << message;
  EXPECT_NE(message.find("load factor"), std::string::npos) << message;
}

TEST_F(NonlinearCommands, StiffnessLoadedIsTheTangentOfTheDeflectedRobot) {
  const std::string path = test::quoted(kExamples + "wrist-rehab.yaml");
  const std::string pose = "stiffness " + path + " --orientation 0,0,0";
  const nlohmann::json unloaded = run_json(pose);
  // A tiny load: the loaded K is the unloaded K_C (to the nonlinear part, 1e-6 of it).
  const nlohmann::json tiny = run_json(pose + " --wrench 0.001,0,0,0,0,0 --loaded");
  const Matrix6d K = test::matrix6_of(unloaded.at("K"));
  EXPECT_LT((test::matrix6_of(tiny.at("loaded").at("K")) - K).norm(), 1e-4 * K.norm());
  EXPECT_EQ(tiny.at("K"), unloaded.at("K"));  // the unloaded keys are unchanged
  // 10 N sideways at the handle: the loaded robot is another stiffness.
  const nlohmann::json pushed = run_json(pose + " --wrench 10,0,0,0,1.2,0 --loaded");
  const nlohmann::json& loaded = pushed.at("loaded");
  EXPECT_GT((test::matrix6_of(loaded.at("K")) - K).norm(), 0.05 * K.norm());
  EXPECT_EQ(loaded.at("steps").size(), 10u);
  EXPECT_EQ(loaded.at("link_segments"), 4);
  EXPECT_FALSE(loaded.contains("tangent_stiffness"));  // it is "K"
  EXPECT_NE(error(pose + " --loaded", 2).find("--loaded needs --wrench"), std::string::npos);
  EXPECT_NE(error(pose + " --wrench 1,0,0,0,0,0", 2).find("only with --loaded"), std::string::npos);
  EXPECT_NE(error(pose + " --steps 3", 2).find("--steps applies only with --loaded"),
            std::string::npos);
}

// `map --index linear-error,loaded-deflection` (M49): each cell as `deflection --nonlinear` at
// that pose computes it (its deflection and linear_deflection, 1e-9: printed digits), and the
// index refused where it cannot be computed.
TEST_F(NonlinearCommands, MapLinearErrorIsTheDeflectionCommandsDifference) {
  const std::string design = test::quoted(kExamples + "wrist-rehab.yaml");
  const std::string prefix = (dir_ / "linear-error").string();
  const std::string out = test::quoted(prefix);
  // Under the sanitizers (MSA_SANITIZED: each Newton path of 4 arcs per link takes 20 s there)
  // only the refusals below; the batch path of the same indices is checked there by
  // RobotNonlinear.LargeDisplacementIndicesThroughTheBatch.
  if (std::getenv("MSA_SANITIZED") == nullptr) {
    const test::RunResult map = run(
        "map " + design + " --grid z:-20:20:2" +
        " --index linear-error,loaded-deflection --wrench 3,0,0,0,0,0 --point tool --out " + out);
    ASSERT_EQ(map.status, 0) << map.err;
    const std::vector<std::string> lines = test::lines_of(test::read_text(prefix + ".csv"));
    ASSERT_EQ(lines.size(), 3u);  // the header and two cells
    EXPECT_EQ(lines[0], "z (deg),y (deg),x (deg),status,linear-error (-),loaded-deflection (m)");
    for (std::size_t r = 1; r < lines.size(); ++r) {
      const std::vector<std::string> cells = test::csv_cells(lines[r]);
      ASSERT_EQ(cells[3], "ok");
      const nlohmann::json j = run_json("deflection " + design + " --orientation " + cells[0] +
                                        ",0,0 --wrench 3,0,0,0,0,0 --point tool --nonlinear");
      Vector6d d = six_of(j.at("deflection")), lin = six_of(j.at("linear_deflection"));
      EXPECT_NEAR(std::stod(cells[5]), d.head<3>().norm(), 1e-9);
      const double radius = 0.15;  // the design's distal radius
      d.tail<3>() *= radius;
      lin.tail<3>() *= radius;
      EXPECT_NEAR(std::stod(cells[4]), (lin - d).norm() / d.norm(), 1e-9);
    }
  }
  EXPECT_NE(error("map " + design + " --grid z:-20:20:2 --index linear-error --out " + out, 2)
                .find("needs --wrench"),
            std::string::npos);
  EXPECT_NE(error("map " + design +
                      " --grid z:-20:20:2 --index linear-error --wrench 0,0,0,0,0,0 --out " + out,
                  2)
                .find("nonzero"),
            std::string::npos);
  const std::string planar = test::quoted(kExamples + "planar-3rrr.yaml");
  EXPECT_NE(
      error("map " + planar +
                " --grid x:-0.01:0.01:2 --index linear-error --wrench 1,0,0,0,0,0 --out " + out,
            2)
          .find("large-displacement"),
      std::string::npos);
}

// The status limit-point and the load limits (docs/model.md, M49-M51) through map, batch and
// compare: 20 N down at the default design's handle buckles its structure at 20 deg of
// extension (limit-point, not singular) and not at home (ok); critical-load is given at both,
// and deflection --nonlinear (ten load steps: another path) carries 1 % below it and stops 1 %
// above it (exit 3). The three commands agree on the values, statuses and counts.
TEST_F(NonlinearCommands, LimitPointPosesAndTheLoadLimitsThroughMapBatchAndCompare) {
  const std::string design = test::quoted(kExamples + "wrist-rehab.yaml");
  const std::string prefix = (dir_ / "push").string();
  const std::string load = " --wrench 0,0,-20,0,0,0 --point tool";
  EXPECT_NE(error("map " + design + " --grid y:-20:0:2 --index linear-valid-load" + load +
                      " --linear-tolerance 0 --out " + test::quoted(prefix),
                  2)
                .find("--linear-tolerance"),
            std::string::npos);
  if (test::sanitized()) {
    return;  // each Newton path of 4 arcs per link takes seconds there (see above)
  }
  const test::RunResult map =
      run("map " + design + " --grid y:-20:0:2 --index critical-load,linear-valid-load" + load +
          " --out " + test::quoted(prefix));
  ASSERT_EQ(map.status, 0) << map.err;
  const std::vector<std::string> lines = test::lines_of(test::read_text(prefix + ".csv"));
  ASSERT_EQ(lines.size(), 3u);
  // critical-load always comes with its flag (a lower bound at the cap must not pass for a
  // strength): written beside it though not asked.
  EXPECT_EQ(lines[0],
            "z (deg),y (deg),x (deg),status,critical-load (N),critical-load-bounded (-),"
            "linear-valid-load (N)");
  const std::vector<std::string> past = test::csv_cells(lines[1]), home = test::csv_cells(lines[2]);
  ASSERT_EQ(past[3], "limit-point");
  ASSERT_EQ(home[3], "ok");
  const nlohmann::json meta = nlohmann::json::parse(test::read_text(prefix + ".json"));
  EXPECT_EQ(meta.at("status_counts").at("limit-point"), 1);
  EXPECT_EQ(meta.at("status_counts").at("ok"), 1);
  EXPECT_EQ(meta.at("status_counts").at("singular"), 0);
  EXPECT_EQ(meta.at("load_limits").at("cap"), 100.0);
  EXPECT_EQ(home[5], "0");  // both limits located below the cap
  EXPECT_EQ(past[5], "0");
  ASSERT_LT(std::stod(home[6]), std::stod(home[4]));
  ASSERT_LT(std::stod(past[6]), std::stod(past[4]));
  const auto push = [&](double factor) {
    return " --orientation 0,-20,0 --wrench 0,0," + format_value(-factor * std::stod(past[4])) +
           ",0,0,0 --point tool --nonlinear";
  };
  EXPECT_EQ(run("deflection " + design + push(0.99)).status, 0);
  EXPECT_EQ(run("deflection " + design + push(1.01)).status, 3);
  // batch: the same values (one code path, two outputs), loaded-deflection empty where the
  // load is not carried, the counts in the summary.
  const std::string poses = (dir_ / "poses.csv").string();
  std::ofstream(poses) << "z,y,x\n0,-20,0\n0,0,0\n";
  const nlohmann::json summary =
      run_json("batch " + design + " --poses " + test::quoted(poses) + load +
               " --fields critical-load,loaded-deflection --quiet --out " +
               test::quoted((dir_ / "k.csv").string()));
  EXPECT_EQ(summary.at("limit-point"), 1);
  EXPECT_EQ(summary.at("ok"), 1);
  const std::vector<std::string> rows = test::lines_of(test::read_text((dir_ / "k.csv").string()));
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[1], "0,-20,0,limit-point," + past[4] + ",0,");
  EXPECT_EQ(test::csv_cells(rows[2])[4], home[4]);
  // compare: half the workspace does not carry the load; the weakest critical load is the
  // limit-point pose's, not left out with it.
  const nlohmann::json rows_json = run_json(
      "compare " + design + " --workspace y:-20:0:2 --index critical-load" + load + " --json");
  const nlohmann::json& row = rows_json.at("rows").at(0);
  EXPECT_EQ(row.at("reachable"), 0.5);
  EXPECT_EQ(row.at("limit_point"), 0.5);
  EXPECT_EQ(format_value(row.at("critical-load").at("min").get<double>()), past[4]);
}

// A study's load limits (docs/design-studies.md): critical-load over min is taken over the
// limit-point poses too (the weakest ones), so a sweep's value for the base design is the least
// critical load of map's CSV over the same grid (limit-point and ok cells), and the key
// linear_tolerance is checked with its file:line:column.
TEST_F(NonlinearCommands, AStudysCriticalLoadIsTheMapsWeakestPose) {
  const std::filesystem::path study = dir_ / "push.yaml";
  const auto write_study = [&](const std::string& tolerance) {
    std::ofstream(study) << "design: " << kExamples << "wrist-rehab.yaml\n"
                         << "workspace: {grid: \"y:-40:0:2,x:0:0:1\"}\n"
                         << "mode: \"+++\"\npoint: tool\nwrench: [0, 0, -20, 0, 0, 0]\n"
                         << "linear_tolerance: " << tolerance << "\n"
                         << "variables: {proximal.section.radial: [10 mm, 12 mm]}\n"
                         << "objectives:\n  - {maximize: critical-load, over: min}\n"
                         << "sweep: {method: grid, points: 2}\n";
  };
  write_study("2");
  const std::string line = error(
      "sweep " + test::quoted(study.string()) + " --out " + test::quoted((dir_ / "s").string()), 2);
  EXPECT_NE(line.find("push.yaml:6:19:"), std::string::npos) << line;
  EXPECT_NE(line.find("linear_tolerance"), std::string::npos) << line;
  if (test::sanitized()) {
    return;  // Newton paths of 4 arcs per link take seconds there
  }
  write_study("0.05");
  const test::RunResult sweep = run("sweep " + test::quoted(study.string()) + " --out " +
                                    test::quoted((dir_ / "s").string()));
  ASSERT_EQ(sweep.status, 0) << sweep.err;
  const std::vector<std::string> designs =
      test::lines_of(test::read_text((dir_ / "s" / "designs.csv").string()));
  ASSERT_GE(designs.size(), 2u);
  const std::vector<std::string> header = test::csv_cells(designs[0]);
  const std::size_t column =
      std::find(header.begin(), header.end(), "critical-load:min") - header.begin();
  ASSERT_LT(column, header.size());
  const std::string prefix = (dir_ / "m").string();
  const test::RunResult map = run("map " + test::quoted(kExamples + "wrist-rehab.yaml") +
                                  " --grid y:-40:0:2 --index critical-load --wrench 0,0,-20,0,0,0"
                                  " --point tool --quiet --out " +
                                  test::quoted(prefix));
  ASSERT_EQ(map.status, 0) << map.err;
  double least = 1e300;
  std::size_t limit_points = 0;
  for (const std::string& row : test::lines_of(test::read_text(prefix + ".csv"))) {
    const std::vector<std::string> cells = test::csv_cells(row);
    if (cells[3] == "ok" || cells[3] == "limit-point") {
      least = std::min(least, std::stod(cells[4]));
      limit_points += cells[3] == "limit-point" ? 1 : 0;
    }
  }
  ASSERT_GT(limit_points, 0u);  // y = -40 or 0: the weakest must be one that buckles
  EXPECT_EQ(std::stod(test::csv_cells(designs[1])[column]), least);
}

// `fea --nonlinear`'s flags, refused before any ccx run.
TEST_F(NonlinearCommands, FeaNonlinearFlagsAreRefusedWhereTheyDoNotApply) {
  const std::string design = test::quoted(kExamples + "wrist-rehab.yaml");
  const std::string out = " --out " + test::quoted((dir_ / "fea").string());
  EXPECT_NE(error("fea " + design + " --orientation 0,0,0 --point tool" + out, 2).find("--point"),
            std::string::npos);
  EXPECT_NE(error("fea " + design + " --orientation 0,0,0 --nonlinear" + out, 2).find("--wrench"),
            std::string::npos);
  EXPECT_NE(
      error("fea " + design + " --orientation 0,0,0 --nonlinear --wrench 1,0,0,0,0.1,0" + out, 2)
          .find("no moment"),
      std::string::npos);
  EXPECT_NE(
      error("fea " + design +
                " --orientation 0,0,0 --nonlinear --wrench 1,0,0,0,0,0 --load-factors 0.5,0.2" +
                out,
            2)
          .find("--load-factors"),
      std::string::npos);
  EXPECT_NE(error("fea " + design + " --orientation 0,0,0 --load-factors 0.5" + out, 2)
                .find("--load-factors applies only with --nonlinear"),
            std::string::npos);
  // Factors CalculiX cannot tell apart (it prints 7 digits) or below its smallest increment.
  for (const char* factors : {"1e-9,1", "0.5,0.50001"}) {
    EXPECT_NE(error("fea " + design + " --orientation 0,0,0 --nonlinear --wrench 1,0,0,0,0,0 " +
                        "--load-factors " + factors + out,
                    2)
                  .find("--load-factors"),
              std::string::npos)
        << factors;
  }
  const std::string planar = test::quoted(kExamples + "planar-3rrr.yaml");
  EXPECT_NE(error("fea " + planar + " --pose 0,0,0 --nonlinear --wrench 1,0,0,0,0,0" + out, 2)
                .find("--nonlinear"),
            std::string::npos);
  EXPECT_NE(error("fea " + planar + " --pose 0,0,0 --point tool" + out, 2).find("--point"),
            std::string::npos);
}

}  // namespace nonlinear_commands_test
}  // namespace msa
