// End to end: the planar 3-RRR on the command line (docs/planar-3rrr.md, "The command line"):
// stiffness, deflection, ik, fk and mechanism on a `robot: planar-3rrr` design file, against the
// library; the robot dispatch's errors.
#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "msa/constants.hpp"
#include "msa/io/planar_design_yaml.hpp"
#include "msa/planar/stiffness.hpp"
#include "support/cli_runner.hpp"
#include "support/examples.hpp"

namespace msa {
namespace {
using msa::test::kExamples;
const std::string kPlanar = kExamples + "planar-3rrr.yaml";
const std::string kPose = " --pose 0.02,-0.01,5";

double relative(const Matrix6d& a, const Matrix6d& b) {
  return (a - b).cwiseAbs().maxCoeff() / b.cwiseAbs().maxCoeff();
}

class PlanarCommands : public test::CommandTest {};

const planar::Pose kLibraryPose(0.02, -0.01, 5 * kDegree);

// The JSON K is the library's K_C (fast and dense), with its blocks, ranks and measures.
TEST_F(PlanarCommands, StiffnessIsTheLibrarys) {
  const planar::Design design = io::load_planar_design(kPlanar);
  for (const char* solver : {"fast", "dense"}) {
    const nlohmann::json out =
        run_json("stiffness " + test::quoted(kPlanar) + kPose + " --mode +-+ --solver " + solver);
    const planar::RobotStiffness expected = planar::robot_stiffness(
        design, kLibraryPose, planar::WorkingMode{1, -1, 1},
        std::string(solver) == "fast" ? engine::Solver::fast : engine::Solver::dense);
    EXPECT_LT(relative(test::matrix6_of(out.at("K")), expected.K), 1e-14) << solver;
    EXPECT_EQ(out.at("robot"), "planar-3rrr");
    EXPECT_EQ(out.at("mode"), "+-+");
    EXPECT_NEAR(out.at("pose").at("phi_deg").get<double>(), 5.0, 1e-12);
    const Matrix3d in_plane = planar::in_plane_block(expected.K);
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) {
        EXPECT_EQ(out.at("K_in_plane").at(r).at(c).get<double>(), in_plane(r, c));
      }
    }
    EXPECT_EQ(out.at("K_out_of_plane").size(), 3u);
    ASSERT_EQ(out.at("legs").size(), 3u);
    EXPECT_EQ(out.at("legs").at(0).at("rank").get<int>(), expected.legs[0].rank);
    EXPECT_NEAR(out.at("singularity").at("serial").get<double>(), expected.measures.serial, 1e-15);
    EXPECT_NEAR(out.at("theta_deg").at(1).get<double>(),
                planar::wrap_angle(expected.actuated(1)) / kDegree, 1e-12);
  }
  const test::RunResult text = run("stiffness " + test::quoted(kPlanar) + kPose);
  EXPECT_EQ(text.status, 0) << text.err;
  EXPECT_NE(text.out.find("In-plane block"), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("effective translational stiffness"), std::string::npos);
}

// deflection solves K dt = W at P.
TEST_F(PlanarCommands, DeflectionSolvesK) {
  const std::string design = test::quoted(kPlanar);
  const Matrix6d K = test::matrix6_of(run_json("stiffness " + design + kPose).at("K"));
  const nlohmann::json out =
      run_json("deflection " + design + kPose + " --wrench 100,-50,20,1,2,3");
  Vector6d wrench, deflection;
  for (int k = 0; k < 6; ++k) {
    wrench(k) = out.at("wrench").at(k).get<double>();
    deflection(k) = out.at("deflection").at(k).get<double>();
  }
  EXPECT_LT((K * deflection - wrench).norm(), 1e-9 * wrench.norm());
  EXPECT_EQ(run("deflection " + design + kPose + " --wrench 1,0,0,0,0,0").status, 0);
}

// ik's actuated angles, through fk, give back the pose among the assembly modes, in its mode.
TEST_F(PlanarCommands, IkFkRoundTrip) {
  const std::string design = test::quoted(kPlanar);
  for (const char* mode : {"+++", "+-+", "--+"}) {
    const nlohmann::json ik = run_json("ik " + design + kPose + " --mode " + mode);
    EXPECT_EQ(ik.at("legs").size(), 3u);
    std::string theta;
    for (int k = 0; k < 3; ++k) {
      char buffer[64];
      std::snprintf(buffer, sizeof buffer, "%.17g", ik.at("theta_deg").at(k).get<double>());
      theta += (k ? "," : "") + std::string(buffer);
    }
    const nlohmann::json fk = run_json("fk " + design + " --theta " + theta);
    bool found = false;
    for (const nlohmann::json& s : fk.at("solutions")) {
      const nlohmann::json& pose = s.at("pose");
      if (std::abs(pose.at("x_m").get<double>() - 0.02) < 1e-9 &&
          std::abs(pose.at("y_m").get<double>() + 0.01) < 1e-9 &&
          std::abs(pose.at("phi_deg").get<double>() - 5.0) < 1e-7) {
        found = true;
        EXPECT_EQ(s.at("mode"), mode);
      }
    }
    EXPECT_TRUE(found) << mode << ": " << fk.dump();
  }
  const test::RunResult text = run("fk " + design + " --theta 90,210,330");
  EXPECT_TRUE(text.status == 0 || text.status == 3) << text.err;
}

// The robot at a pose as a mechanism file: its stiffness is K_C.
TEST_F(PlanarCommands, MechanismExportIsTheRobot) {
  const std::string out = (dir_ / "planar.yaml").string();
  const test::RunResult written =
      run("mechanism " + test::quoted(kPlanar) + kPose + " --mode +-+ --out " + test::quoted(out));
  ASSERT_EQ(written.status, 0) << written.err;
  const nlohmann::json mechanism = run_json("stiffness " + test::quoted(out));
  const nlohmann::json robot =
      run_json("stiffness " + test::quoted(kPlanar) + kPose + " --mode +-+");
  EXPECT_LT(relative(test::matrix6_of(mechanism.at("K")), test::matrix6_of(robot.at("K"))), 1e-10);
  EXPECT_EQ(mechanism.at("outputs"), nlohmann::json::array({"P"}));
  // Middle actuation and passive joint stiffness reach the file too.
  const std::string middle = (dir_ / "middle.yaml").string();
  std::string text = test::read_text(kPlanar);
  text.replace(text.find("actuation: base"), 15, "actuation: [base, middle, base]");
  std::ofstream(middle) << text << "passive_stiffness: 30 N m/rad\n";
  const std::string middle_out = (dir_ / "middle-mechanism.yaml").string();
  ASSERT_EQ(run("mechanism " + test::quoted(middle) + kPose + " --out " + middle_out).status, 0);
  EXPECT_LT(
      relative(test::matrix6_of(run_json("stiffness " + middle_out).at("K")),
               test::matrix6_of(run_json("stiffness " + test::quoted(middle) + kPose).at("K"))),
      1e-10);
}

// fea: the planar deck through ccx beside the library's K_C at P, its blocks within the
// validation bar (5 %; docs/validation.md measures +0.8 % in plane, +2.0..2.4 % out of plane).
TEST_F(PlanarCommands, FeaComparesCalculixWithMsa) {
  const std::string out_dir = test::quoted((dir_ / "fea").string());
  const nlohmann::json out = run_json("fea " + test::quoted(kPlanar) + kPose + " --out " + out_dir);
  const planar::RobotStiffness expected =
      planar::robot_stiffness(io::load_planar_design(kPlanar), kLibraryPose,
                              planar::WorkingMode{1, 1, 1}, engine::Solver::dense);
  EXPECT_LT(relative(test::matrix6_of(out.at("K_msa")), expected.K), 1e-14);
  EXPECT_EQ(out.at("robot"), "planar-3rrr");
  for (const char* block : {"in_plane_eigenvalues", "out_of_plane_eigenvalues"}) {
    for (const auto& difference : out.at("difference").at(block)) {
      EXPECT_LT(std::abs(difference.get<double>()), 0.05) << block;
    }
  }
  EXPECT_TRUE(std::filesystem::exists(out.at("deck").get<std::string>()));
  EXPECT_NE(out.at("deformed_shape").get<std::string>().find("planar.frd"), std::string::npos);
  EXPECT_NE(
      error("fea " + test::quoted(kPlanar) + " --orientation 0,0,0", 2).find("--pose X,Y,PHI"),
      std::string::npos);
  EXPECT_NE(error("fea " + test::quoted(kPlanar) + " --pose 5,0,0 --out " + out_dir, 3)
                .find("out of reach of leg(s) 1, 2, 3"),
            std::string::npos);
}

TEST_F(PlanarCommands, Errors) {
  const std::string design = test::quoted(kPlanar);
  EXPECT_NE(error("stiffness " + design + " --pose 0.1,0.2", 2).find("--pose"), std::string::npos);
  EXPECT_NE(error("stiffness " + design + " --pose a,b,c", 2).find("--pose"), std::string::npos);
  EXPECT_NE(error("stiffness " + design, 2).find("--pose is required"), std::string::npos);
  EXPECT_NE(error("stiffness " + design + " --pose 2,0,0", 3).find("out of reach"),
            std::string::npos);
  EXPECT_NE(error("ik " + design + " --pose 2,0,0", 3).find("out of reach"), std::string::npos);
  const std::string orientation = error("stiffness " + design + " --orientation 0,0,0", 2);
  EXPECT_NE(orientation.find("--orientation does not apply to a planar-3rrr design"),
            std::string::npos)
      << orientation;
  EXPECT_NE(orientation.find("--pose"), std::string::npos);
  EXPECT_NE(error("stiffness " + design + kPose + " --mode ++", 2).find("--mode"),
            std::string::npos);
  EXPECT_NE(error("stiffness " + design + kPose + " --solver vjm", 2).find("vjm"),
            std::string::npos);
  // A spherical design refuses --pose, naming --orientation.
  const std::string spherical = test::quoted(kExamples + "wrist-rehab.yaml");
  const std::string pose = error("stiffness " + spherical + " --pose 0,0,0", 2);
  EXPECT_NE(pose.find("--orientation"), std::string::npos) << pose;
  // The commands without a planar handler say so.
  EXPECT_NE(error("link " + design + " --link proximal", 2)
                .find("not available for robot planar-3rrr yet"),
            std::string::npos);
  // An unknown robot: located, exit 2; `robot: spherical-3rrr` is the default, spelt out.
  const std::string unknown = (dir_ / "unknown.yaml").string();
  std::ofstream(unknown) << "name: x\nrobot: delta\n";
  const std::string message = error("stiffness " + test::quoted(unknown) + kPose, 2);
  EXPECT_NE(message.find("unknown.yaml:2:8: key 'robot': expected one of spherical-3rrr, "
                         "planar-3rrr, parallel, got 'delta'"),
            std::string::npos)
      << message;
  const std::string explicit_spherical = (dir_ / "spherical.yaml").string();
  std::ofstream(explicit_spherical) << "robot: spherical-3rrr\n"
                                    << test::read_text(kExamples + "wrist-rehab.yaml");
  const nlohmann::json a =
      run_json("stiffness " + test::quoted(explicit_spherical) + " --orientation 10,0,0");
  const nlohmann::json b = run_json("stiffness " + spherical + " --orientation 10,0,0");
  EXPECT_EQ(a.at("K"), b.at("K"));
}

// The lines of a file and the fields of a CSV line (the tests' helpers, tests/support).
std::vector<std::string> file_lines(const std::string& path) {
  return test::lines_of(test::read_text(path));
}

// batch reads x,y,phi (m, m, deg) and writes, per row, what `stiffness --pose` gives at that
// pose, bit for bit (both print doubles that read back exactly); an unreachable row stays empty
// and the passed-through column follows.
TEST_F(PlanarCommands, BatchRowsAreTheStiffnessCommands) {
  const std::string design = test::quoted(kPlanar);
  const std::string poses = (dir_ / "poses.csv").string();
  std::ofstream(poses) << "id,x,y,phi\nA,0.02,-0.01,5\nB,0,0,0\nC,2,0,0\n";
  const std::string out = (dir_ / "out.csv").string();
  const test::RunResult r =
      run("batch " + design + " --poses " + test::quoted(poses) + " --out " + test::quoted(out) +
          " --mode +-+ --fields theta,K,effective-trans-stiffness --quiet");
  ASSERT_EQ(r.status, 0) << r.err;
  const std::vector<std::string> lines = file_lines(out);
  ASSERT_EQ(lines.size(), 4u);
  const std::vector<std::string> header = test::csv_cells(lines[0]);
  ASSERT_EQ(header.size(), 3u + 1u + 3u + 36u + 1u + 1u);
  EXPECT_EQ(header[0], "x");
  EXPECT_EQ(header[1], "y");
  EXPECT_EQ(header[2], "phi");
  EXPECT_EQ(header[3], "status");
  EXPECT_EQ(header[4], "theta1");
  EXPECT_EQ(header[7], "K11");
  EXPECT_EQ(header[43], "effective-trans-stiffness");
  EXPECT_EQ(header[44], "id");
  for (const auto& [row, pose] : {std::pair{1, std::string("0.02,-0.01,5")}, {2, "0,0,0"}}) {
    const std::vector<std::string> f = test::csv_cells(lines[static_cast<std::size_t>(row)]);
    ASSERT_EQ(f.size(), header.size());
    EXPECT_EQ(f[3], "ok");
    const nlohmann::json expected =
        run_json("stiffness " + design + " --pose " + pose + " --mode +-+");
    for (int k = 0; k < 36; ++k) {
      EXPECT_EQ(std::stod(f[7 + static_cast<std::size_t>(k)]),
                expected.at("K").at(k / 6).at(k % 6).get<double>())
          << "row " << row << " K" << k / 6 + 1 << k % 6 + 1;
    }
    for (int i = 0; i < 3; ++i) {
      EXPECT_NEAR(std::stod(f[4 + static_cast<std::size_t>(i)]),
                  expected.at("theta_deg").at(i).get<double>(), 1e-12);
    }
    // 1 / the largest eigenvalue of the compliance's force block (docs/model.md, M22).
    const Matrix6d K = test::matrix6_of(expected.at("K"));
    const Matrix3d C = K.inverse().topLeftCorner<3, 3>();
    const double worst = Eigen::SelfAdjointEigenSolver<Matrix3d>(C).eigenvalues()(2);
    EXPECT_NEAR(std::stod(f[43]), 1.0 / worst, 1e-10 / worst);
  }
  const std::vector<std::string> unreachable = test::csv_cells(lines[3]);
  EXPECT_EQ(unreachable[3], "unreachable");
  EXPECT_EQ(unreachable[4], "");
  EXPECT_EQ(unreachable.back(), "C");
  // --json's summary names the robot and the columns' units.
  const std::string summary_out = (dir_ / "s.csv").string();
  const nlohmann::json summary = run_json("batch " + design + " --poses " + test::quoted(poses) +
                                          " --out " + test::quoted(summary_out) + " --quiet");
  EXPECT_EQ(summary.at("robot"), "planar-3rrr");
  EXPECT_EQ(summary.at("units").at("x"), "m");
  EXPECT_EQ(summary.at("units").at("phi"), "deg");
  EXPECT_EQ(summary.at("unreachable"), 1);
}

TEST_F(PlanarCommands, BatchErrors) {
  const std::string design = test::quoted(kPlanar);
  const std::string euler = (dir_ / "euler.csv").string();
  std::ofstream(euler) << "z,y,x\n0,0,0\n";
  const std::string out = test::quoted((dir_ / "o.csv").string());
  const std::string header =
      error("batch " + design + " --poses " + test::quoted(euler) + " --out " + out, 2);
  EXPECT_NE(header.find("euler.csv:1: expected the header 'x,y,phi'"), std::string::npos) << header;
  const std::string poses = (dir_ / "p.csv").string();
  std::ofstream(poses) << "x,y,phi\n0,0,0\n0,abc,0\n";
  const std::string row =
      error("batch " + design + " --poses " + test::quoted(poses) + " --out " + out, 2);
  EXPECT_NE(row.find("p.csv:3: expected three finite numbers x,y,phi in m, m and degrees"),
            std::string::npos)
      << row;
  EXPECT_FALSE(std::filesystem::exists(dir_ / "o.csv"));
  std::ofstream(poses) << "x,y,phi\n0,0,0\n";
  EXPECT_NE(error("batch " + design + " --poses " + test::quoted(poses) + " --out " + out +
                      " --point tool",
                  2)
                .find("no tool point"),
            std::string::npos);
  EXPECT_NE(error("batch " + design + " --poses " + test::quoted(poses) + " --out " + out +
                      " --orientation 0,0,0",
                  2)
                .find("--orientation"),
            std::string::npos);
}

// map over the plane: the CSV's cells in row-major order with the index batch gives, the JSON's
// coordinates, grid values and units, the picture, the .npz's members.
TEST_F(PlanarCommands, MapOverTheWorkspace) {
  const std::string design = test::quoted(kPlanar);
  const std::string prefix = (dir_ / "m").string();
  const test::RunResult r = run("map " + design +
                                " --grid y:-0.05:0.05:5,x:-0.04:0.04:3 --at 0,0,5 --index "
                                "effective-trans-stiffness,conditioning --npz --quiet --out " +
                                test::quoted(prefix));
  ASSERT_EQ(r.status, 0) << r.err;
  const std::vector<std::string> lines = file_lines(prefix + ".csv");
  ASSERT_EQ(lines.size(), 1u + 15u);
  EXPECT_EQ(lines[0],
            "x (m),y (m),phi (deg),status,effective-trans-stiffness (N/m),conditioning (-)");
  // Cell 4 = (y index 1, x index 1): y = -0.025, x = 0, phi = 5.
  const std::vector<std::string> cell = test::csv_cells(lines[1 + 4]);
  EXPECT_EQ(cell[0], "0");
  EXPECT_EQ(cell[1], "-0.025");
  EXPECT_EQ(cell[2], "5");
  EXPECT_EQ(cell[3], "ok");
  const std::string poses = (dir_ / "cell.csv").string();
  std::ofstream(poses) << "x,y,phi\n0,-0.025,5\n";
  const std::string out = (dir_ / "cell-out.csv").string();
  ASSERT_EQ(run("batch " + design + " --poses " + test::quoted(poses) + " --out " +
                test::quoted(out) + " --fields effective-trans-stiffness,conditioning --quiet")
                .status,
            0);
  const std::vector<std::string> batch = test::csv_cells(file_lines(out)[1]);
  EXPECT_EQ(cell[4], batch[4]);
  EXPECT_EQ(cell[5], batch[5]);
  const nlohmann::json meta = nlohmann::json::parse(test::read_text(prefix + ".json"));
  EXPECT_EQ(meta.at("robot"), "planar-3rrr");
  EXPECT_EQ(meta.at("at"), nlohmann::json::parse("[0.0, 0.0, 5.0]"));
  EXPECT_FALSE(meta.contains("at_deg"));  // not all angles
  EXPECT_EQ(meta.at("coordinates").at(2).at("name"), "phi");
  EXPECT_EQ(meta.at("coordinates").at(0).at("unit"), "m");
  EXPECT_EQ(meta.at("grid").at(0).at("axis"), "y");
  EXPECT_EQ(meta.at("grid").at(0).at("unit"), "m");
  EXPECT_EQ(meta.at("grid").at(0).at("values").size(), 5u);
  EXPECT_EQ(meta.at("grid").at(1).at("values").at(2).get<double>(), 0.04);
  EXPECT_EQ(meta.at("output_point"), "the platform centre P");
  // A PNG of some size; the .npz holds the fixed coordinates as "at".
  const std::string png = test::read_text(prefix + ".png");
  ASSERT_GT(png.size(), 1000u);
  EXPECT_EQ(png.substr(1, 3), "PNG");
  const std::string npz = test::read_text(prefix + ".npz");
  EXPECT_NE(npz.find("at.npy"), std::string::npos);
  EXPECT_EQ(npz.find("at_deg.npy"), std::string::npos);
  EXPECT_NE(npz.find("y.npy"), std::string::npos);  // the grid axes by name
  EXPECT_NE(npz.find("x.npy"), std::string::npos);
  // The spherical robot's axes are refused, naming the planar ones.
  const std::string wrong =
      error("map " + design + " --grid z:-10:10:3 --index conditioning --out " +
                test::quoted(prefix + "2"),
            2);
  EXPECT_NE(wrong.find("AXIS x, y or phi"), std::string::npos) << wrong;
  // The wrist presets are the spherical robot's: the planar grid has none, and says so.
  const std::string preset = error(
      "map " + design + " --grid wrist --index conditioning --out " + test::quoted(prefix + "2"),
      2);
  EXPECT_NE(preset.find("--grid: expected AXIS:FROM:TO:COUNT"), std::string::npos) << preset;
  EXPECT_NE(preset.find("AXIS x, y or phi"), std::string::npos) << preset;
  EXPECT_EQ(preset.find("preset"), std::string::npos) << preset;
}

// compare: Popov and Klimchik (2018)'s table, every working mode and both actuation schemes, the
// same over a grid and over its poses in a file.
TEST_F(PlanarCommands, CompareModesAndActuations) {
  const std::string design = test::quoted(kPlanar);
  const nlohmann::json out = run_json("compare " + design +
                                      " --workspace x:-0.1:0.1:5,y:-0.1:0.1:5 --at 0,0,10 "
                                      "--modes --actuations --index effective-trans-stiffness");
  ASSERT_EQ(out.at("rows").size(), 16u);
  EXPECT_EQ(out.at("robot"), "planar-3rrr");
  EXPECT_EQ(out.at("poses"), 25);
  EXPECT_EQ(out.at("coordinates").at(2).at("name"), "phi");
  // The same 25 poses from a file give the same rows.
  std::ofstream poses_file((dir_ / "g.csv").string());
  poses_file << "x,y,phi\n";
  // The grid's values exactly as the grid computes them (from + (to - from) k / (count - 1)),
  // with every digit: the file's poses are the grid's cells, bit for bit.
  poses_file << std::setprecision(17);
  for (int i = 0; i < 5; ++i) {
    for (int j = 0; j < 5; ++j) {
      poses_file << -0.1 + 0.2 * i / 4 << "," << -0.1 + 0.2 * j / 4 << ",10\n";
    }
  }
  poses_file.close();
  const nlohmann::json from_file =
      run_json("compare " + design + " --workspace " + test::quoted((dir_ / "g.csv").string()) +
               " --modes --actuations --index effective-trans-stiffness");
  ASSERT_EQ(from_file.at("rows").size(), 16u);
  bool found = false;
  for (std::size_t k = 0; k < 16; ++k) {
    const nlohmann::json& a = out.at("rows").at(k);
    const nlohmann::json& b = from_file.at("rows").at(k);
    EXPECT_EQ(a.at("mode"), b.at("mode"));
    EXPECT_EQ(a.at("actuation"), b.at("actuation"));
    EXPECT_EQ(a.at("reachable"), b.at("reachable"));
    const nlohmann::json& ia = a.at("effective-trans-stiffness");
    const nlohmann::json& ib = b.at("effective-trans-stiffness");
    ASSERT_EQ(ia.is_null(), ib.is_null()) << k;
    if (!ia.is_null()) {
      EXPECT_EQ(ia.at("min"), ib.at("min")) << k;
      EXPECT_EQ(ia.at("mean"), ib.at("mean")) << k;
      EXPECT_EQ(ia.at("worst_pose"), ib.at("worst_pose")) << k;
      EXPECT_EQ(ia.at("worst_pose").size(), 3u);
      EXPECT_FALSE(ia.contains("worst_pose_zyx_deg"));
    }
    found = found || (a.at("mode") == "+-+" && a.at("actuation") == "middle");
  }
  EXPECT_TRUE(found);
  // Designs of two robots are refused.
  const std::string spherical = test::quoted(kExamples + "wrist-rehab.yaml");
  EXPECT_NE(error("compare " + design + " " + spherical + " --workspace x:0:0.01:2", 2)
                .find("expected designs of one robot"),
            std::string::npos);
}

}  // namespace
}  // namespace msa
