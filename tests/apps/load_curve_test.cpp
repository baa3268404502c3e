// The loaded robot at one pose (docs/commands.md, deflection): `--curve` (the load-deflection
// path) against separate runs at its loads, the message of a wrench the robot cannot carry
// against the library's bisection, `--wrench-frame platform` against the base-frame wrench
// rotated by hand, and the named differences of the linear model.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <regex>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "msa/constants.hpp"
#include "msa/engine/nonlinear.hpp"
#include "msa/io/design_yaml.hpp"
#include "msa/spm/kinematics.hpp"
#include "msa/spm/robot_structure.hpp"
#include "msa/spm/stiffness.hpp"
#include "msa/study/study.hpp"
#include "msa/study/study_yaml.hpp"
#include "support/cli_runner.hpp"
#include "support/examples.hpp"

namespace msa {
namespace load_curve_test {
using msa::test::kExamples;

class LoadCurve : public test::CommandTest {};

Vector6d six_of(const nlohmann::json& values) {
  Vector6d v;
  for (int k = 0; k < 6; ++k) {
    v(k) = values.at(k).get<double>();
  }
  return v;
}

std::string wrench_text(const Vector6d& w) {
  std::string text;
  for (int k = 0; k < 6; ++k) {
    char buffer[40];
    std::snprintf(buffer, sizeof buffer, "%s%.17g", k ? "," : "", w(k));
    text += buffer;
  }
  return text;
}

// The CSV's rows as numbers, by column name (the header's names without their units).
struct Curve {
  std::vector<std::string> names;
  std::vector<std::vector<double>> rows;
  double at(std::size_t row, const std::string& name) const {
    for (std::size_t k = 0; k < names.size(); ++k) {
      if (names[k] == name) {
        return rows.at(row).at(k);
      }
    }
    ADD_FAILURE() << "no column " << name;
    return 0.0;
  }
  Vector6d deflection(std::size_t row, const std::string& model = "") const {
    Vector6d d;
    d << at(row, model + "dp_x"), at(row, model + "dp_y"), at(row, model + "dp_z"),
        at(row, model + "dphi_x"), at(row, model + "dphi_y"), at(row, model + "dphi_z");
    return d;
  }
};

Curve read_curve(const std::filesystem::path& path) {
  const std::vector<std::string> lines = test::lines_of(test::read_text(path));
  Curve curve;
  EXPECT_FALSE(lines.empty());
  for (const std::string& cell : test::csv_cells(lines.at(0))) {
    curve.names.push_back(cell.substr(0, cell.find(" (")));
  }
  for (std::size_t k = 1; k < lines.size(); ++k) {
    std::vector<double> row;
    for (const std::string& cell : test::csv_cells(lines[k])) {
      row.push_back(std::stod(cell));
    }
    EXPECT_EQ(row.size(), curve.names.size());
    curve.rows.push_back(row);
  }
  return curve;
}

// 20 N sideways at the handle, carried: every row of the path is the equilibrium a separate
// `deflection --nonlinear` reaches under that multiple of the wrench (another path to it: steps
// of a tenth of that load), and the linear columns are the linear model's deflection scaled.
TEST_F(LoadCurve, RowsAreTheDeflectionsOfSeparateRunsAtTheirLoads) {
  const std::string design = test::quoted(kExamples + "wrist-rehab.yaml");
  const std::string pose = "deflection " + design + " --orientation 10,-5,0 --point tool ";
  const Vector6d W = (Vector6d() << 20, 0, 0, 0, 0, 0).finished();
  const std::string file = (dir_ / "curve.csv").string();
  const nlohmann::json whole = run_json(pose + "--nonlinear --steps 8 --curve " +
                                        test::quoted(file) + " --wrench " + wrench_text(W));
  EXPECT_EQ(whole.at("curve"), file);
  const Curve curve = read_curve(dir_ / "curve.csv");
  ASSERT_EQ(curve.rows.size(), 9u);  // the unloaded state and 8 steps (nothing halved)
  EXPECT_EQ(curve.names.front(), "load_factor");
  EXPECT_EQ(curve.names.back(), "limit_point");
  EXPECT_EQ(curve.at(0, "load_factor"), 0.0);
  EXPECT_EQ(curve.deflection(0), Vector6d::Zero());
  for (std::size_t k = 1; k < curve.rows.size(); ++k) {
    EXPECT_GT(curve.at(k, "load_factor"), curve.at(k - 1, "load_factor"));
    EXPECT_EQ(curve.at(k, "limit_point"), 0.0);
    EXPECT_DOUBLE_EQ(curve.at(k, "force"), 20.0 * curve.at(k, "load_factor"));
    EXPECT_DOUBLE_EQ(curve.at(k, "dp"), curve.deflection(k).head<3>().norm());
  }
  const std::size_t last = curve.rows.size() - 1;
  EXPECT_EQ(curve.at(last, "load_factor"), 1.0);
  // The same numbers as the command's own result (17 digits both).
  EXPECT_LT((curve.deflection(last) - six_of(whole.at("deflection"))).norm(), 1e-15);
  const Vector6d linear = six_of(whole.at("linear_deflection"));
  for (const std::size_t k : {std::size_t{2}, std::size_t{5}}) {
    const double factor = curve.at(k, "load_factor");
    EXPECT_LT((curve.deflection(k, "linear_") - factor * linear).norm(), 1e-15 * linear.norm());
    const nlohmann::json alone = run_json(pose + "--nonlinear --wrench " + wrench_text(factor * W));
    // Both converged to 1e-10 of the load on the same stable branch: the equilibria agree to
    // that order times the compliance, far below 1e-7 of the deflection.
    const Vector6d d = six_of(alone.at("deflection"));
    EXPECT_LT((curve.deflection(k) - d).norm(), 1e-7 * d.norm()) << "load factor " << factor;
  }
}

// 50 N m about z at home: a limit point near a quarter of it. Exit 3, nothing on stdout; the
// message names the critical load (N m) and the last stable state as the library's bisection
// finds them; the curve still written, its last row the limit.
TEST_F(LoadCurve, AWrenchPastTheLimitNamesTheCriticalLoadAndWritesThePath) {
  const std::string path = kExamples + "wrist-rehab.yaml";
  const spm::Design design = io::load_design(path);
  const Vector6d W = (Vector6d() << 0, 0, 0, 0, 0, 50).finished();
  const spm::RobotStiffness linear =
      spm::robot_stiffness(design, Matrix3d::Identity(), {1, 1, 1}, engine::Solver::fast);
  engine::NonlinearOptions steps;
  steps.load_steps = 10;
  spm::RobotStructureOptions structure;
  structure.link_segments = 4;  // the command's default
  const engine::NonlinearSolution expected = engine::solve_nonlinear(
      spm::robot_structure(design, Matrix3d::Identity(), linear.theta, structure), W, steps);
  ASSERT_EQ(expected.status, engine::NonlinearStatus::limit_point);
  const std::string command = "deflection " + test::quoted(path) +
                              " --orientation 0,0,0 --nonlinear --steps 10 --wrench 0,0,0,0,0,50";
  const std::string message = error(command, 3);
  // Four significant digits in the message.
  const auto digits4 = [](double x) {
    char buffer[40];
    std::snprintf(buffer, sizeof buffer, "%.4g", x);
    return std::string(buffer);
  };
  const double critical = *expected.critical_load_factor;
  EXPECT_NE(message.find("a critical load of " + digits4(50.0 * critical) + " N m"),
            std::string::npos)
      << message;
  EXPECT_NE(message.find("moves the point by " +
                         digits4(1e3 * expected.output_deflection.head<3>().norm()) + " mm"),
            std::string::npos)
      << message;
  EXPECT_NE(message.find("turns the platform by " +
                         digits4(expected.output_deflection.tail<3>().norm() / kDegree) + " deg"),
            std::string::npos)
      << message;
  EXPECT_NE(message.find("--curve"), std::string::npos) << message;
  EXPECT_NE(message.find("critical-load"), std::string::npos) << message;
  EXPECT_EQ(message.find("the state reported"), std::string::npos) << message;

  const std::string file = (dir_ / "limit.csv").string();
  const test::RunResult with_curve = run(command + " --curve " + test::quoted(file));
  EXPECT_EQ(with_curve.status, 3);
  EXPECT_EQ(with_curve.out, "");
  EXPECT_NE(with_curve.err.find("the path up to there is in " + file), std::string::npos);
  const Curve curve = read_curve(dir_ / "limit.csv");
  ASSERT_GE(curve.rows.size(), 3u);
  const std::size_t last = curve.rows.size() - 1;
  for (std::size_t k = 0; k < last; ++k) {
    EXPECT_EQ(curve.at(k, "limit_point"), 0.0);
    EXPECT_LT(curve.at(k, "load_factor"), curve.at(k + 1, "load_factor"));
  }
  EXPECT_EQ(curve.at(last, "limit_point"), 1.0);
  // The last stable equilibrium of the bisection, within its tolerance (1e-6) of the limit.
  EXPECT_EQ(curve.at(last, "load_factor"), expected.load_factor);
  EXPECT_NEAR(curve.at(last, "load_factor"), critical, 1e-6);
  EXPECT_LT((curve.deflection(last) - expected.output_deflection).norm(),
            1e-12 * expected.output_deflection.norm());
}

TEST_F(LoadCurve, ThePictureIsAPngAndBadCurvesAreRefused) {
  const std::string design = test::quoted(kExamples + "wrist-rehab.yaml");
  const std::string pose = "deflection " + design + " --orientation 0,0,0 --wrench 2,0,0,0,0,0 ";
  EXPECT_EQ(
      run(pose + "--nonlinear --steps 4 --curve " + test::quoted((dir_ / "c.png").string())).status,
      0);
  const std::string png = test::read_text(dir_ / "c.png");
  ASSERT_GT(png.size(), 1000u);
  EXPECT_EQ(png.substr(1, 3), "PNG");
  EXPECT_NE(error(pose + "--curve c.csv", 2).find("--curve applies only with --nonlinear"),
            std::string::npos);
  EXPECT_NE(error(pose + "--nonlinear --curve c.txt", 2).find("--curve: expected FILE.csv"),
            std::string::npos);
  EXPECT_NE(error(pose + "--wrench-frame hand", 2).find("--wrench-frame"), std::string::npos);
}

// --wrench-frame platform at a turned pose: the same deflection as the base-frame wrench
// (Q F; Q M) computed here, linear and large-displacement, at the tool point.
TEST_F(LoadCurve, APlatformFrameWrenchIsTheBaseFrameWrenchRotated) {
  const std::string design = test::quoted(kExamples + "wrist-rehab.yaml");
  const Matrix3d Q = spm::orientation_from_zyx(30 * kDegree, -20 * kDegree, 10 * kDegree);
  const Vector3d F(3, -1, 2), M(0.1, 0.2, -0.05);
  Vector6d platform, base;
  platform << F, M;
  base << Q * F, Q * M;
  const std::string pose = "deflection " + design + " --orientation 30,-20,10 --point tool ";
  for (const std::string nonlinear : {"", "--nonlinear --steps 4 "}) {
    const nlohmann::json p =
        run_json(pose + nonlinear + "--wrench-frame platform --wrench " + wrench_text(platform));
    const nlohmann::json b = run_json(pose + nonlinear + "--wrench " + wrench_text(base));
    EXPECT_EQ(p.at("wrench_frame"), "platform");
    EXPECT_EQ(b.at("wrench_frame"), "base");
    EXPECT_LT((six_of(p.at("wrench")) - platform).norm(), 1e-15);
    EXPECT_LT((six_of(p.at("wrench_base")) - base).norm(), 1e-14);
    // The same solve of a wrench equal to rounding (1e-16 of the load): 1e-12 of the answer.
    const Vector6d dp = six_of(p.at("deflection")), db = six_of(b.at("deflection"));
    EXPECT_LT((dp - db).norm(), 1e-12 * db.norm()) << nonlinear;
    // Not the same as the unrotated wrench in base axes (the test would pass vacuously).
    const nlohmann::json unrotated =
        run_json(pose + nonlinear + "--wrench " + wrench_text(platform));
    EXPECT_GT((six_of(unrotated.at("deflection")) - db).norm(), 0.1 * db.norm());
  }
}

// "direction and size" is |d_lin - d| / |d|, "size" ||d_lin| - |d|| / |d|, computed here from
// the JSON's two deflections; the table prints both, named.
TEST_F(LoadCurve, TheLinearModelsDifferenceIsNamedBothWays) {
  const std::string command = "deflection " + test::quoted(kExamples + "wrist-rehab.yaml") +
                              " --orientation 0,0,0 --wrench 10,0,0,0,0,0 --point tool --nonlinear";
  const nlohmann::json out = run_json(command);
  const Vector6d d = six_of(out.at("deflection")), lin = six_of(out.at("linear_deflection"));
  const nlohmann::json& difference = out.at("linear_difference");
  const double vector = (lin.head<3>() - d.head<3>()).norm() / d.head<3>().norm();
  const double size = std::abs(lin.head<3>().norm() - d.head<3>().norm()) / d.head<3>().norm();
  EXPECT_DOUBLE_EQ(difference.at("translation").get<double>(), vector);
  EXPECT_DOUBLE_EQ(difference.at("translation_direction_and_size").get<double>(), vector);
  EXPECT_DOUBLE_EQ(difference.at("translation_size").get<double>(), size);
  const double rotation_size =
      std::abs(lin.tail<3>().norm() - d.tail<3>().norm()) / d.tail<3>().norm();
  EXPECT_DOUBLE_EQ(difference.at("rotation_size").get<double>(), rotation_size);
  EXPECT_GT(vector, 2.0 * size);  // the case the two names tell apart
  const test::RunResult table = run(command);
  char expected[120];
  std::snprintf(expected, sizeof expected,
                "in translation by direction and size %.1f %%, size %.1f %%", 100 * vector,
                100 * size);
  EXPECT_NE(table.out.find(expected), std::string::npos) << table.out;
}

// map --wrench-frame platform: each cell's deflection is the deflection command's at that pose
// (the batch's fill_pose_indices against the command's own solve), the JSON and the picture's
// title say the frame.
TEST_F(LoadCurve, AMapOfAPlatformFrameWrenchIsTheDeflectionCommandsAtEachPose) {
  const std::string design = test::quoted(kExamples + "wrist-rehab.yaml");
  const std::string prefix = (dir_ / "m").string();
  const std::string wrench = "3,-1,2,0.1,0.2,-0.05";
  ASSERT_EQ(run("map " + design + " --grid y:-20:20:3 --at 30,0,10 --index deflection --point " +
                "tool --wrench-frame platform --wrench " + wrench + " --quiet --out " +
                test::quoted(prefix))
                .status,
            0);
  const nlohmann::json meta = nlohmann::json::parse(test::read_text(prefix + ".json"));
  EXPECT_EQ(meta.at("wrench_frame"), "platform");
  const std::vector<std::string> lines = test::lines_of(test::read_text(prefix + ".csv"));
  ASSERT_EQ(lines.size(), 4u);
  for (int k = 0; k < 3; ++k) {
    const std::vector<std::string> row = test::csv_cells(lines[k + 1]);
    const nlohmann::json one =
        run_json("deflection " + design + " --orientation 30," + std::to_string(-20 + 20 * k) +
                 ",10 --point tool " + "--wrench-frame platform --wrench " + wrench);
    const double expected = six_of(one.at("deflection")).head<3>().norm();
    // One LDL^T solve against another of the same K at the same point: rounding, 1e-12.
    EXPECT_NEAR(std::stod(row.back()), expected, 1e-12 * expected) << lines[k + 1];
  }
}

// The study key wrench_frame: a platform-frame wrench at the workspace's one pose is the
// base-frame wrench (Q F; Q M) there (the study's evaluation against the same study in base
// axes, the rotation computed here); a bad value is a located error naming the key.
TEST(LoadCurveStudy, AStudysPlatformFrameWrenchIsTheBaseFrameWrenchRotated) {
  const Matrix3d Q = spm::orientation_from_zyx(20 * kDegree, -15 * kDegree, 10 * kDegree);
  const Vector3d F(3, -1, 2), M(0.1, 0.2, -0.05);
  const auto study_text = [](const Vector3d& f, const Vector3d& m, const std::string& frame) {
    return "design: wrist-rehab.yaml\nworkspace: {poses: [[20, -15, 10]]}\nmode: \"+++\"\n"
           "point: tool\nwrench: [" +
           wrench_text((Vector6d() << f, m).finished()) + "]\n" + frame +
           "variables:\n  angles.alpha1: [80, 100]\nobjectives:\n"
           "  - {minimize: deflection, over: max}\n";
  };
  const study::Study platform =
      study::parse_study(study_text(F, M, "wrench_frame: platform\n"), "study.yaml", kExamples);
  const study::Study base =
      study::parse_study(study_text(Q * F, Q * M, ""), "study.yaml", kExamples);
  EXPECT_EQ(platform.wrench_frame, robot::WrenchFrame::platform);
  EXPECT_EQ(base.wrench_frame, robot::WrenchFrame::base);
  study::EvaluationBuffers buffers;
  const double p =
      study::evaluate_design(platform, platform.bases.front(), 1, buffers).objectives[0];
  const double b = study::evaluate_design(base, base.bases.front(), 1, buffers).objectives[0];
  // One LDL^T solve of wrenches equal to rounding: 1e-12.
  EXPECT_NEAR(p, b, 1e-12 * b);
  try {
    study::parse_study(study_text(F, M, "wrench_frame: hand\n"), "study.yaml", kExamples);
    ADD_FAILURE() << "wrench_frame: hand accepted";
  } catch (const std::exception& error) {
    EXPECT_NE(std::string(error.what()).find("study.yaml:6:15: key 'wrench_frame'"),
              std::string::npos)
        << error.what();
    EXPECT_NE(std::string(error.what()).find("wrench_frame"), std::string::npos) << error.what();
  }
}

}  // namespace load_curve_test
}  // namespace msa
