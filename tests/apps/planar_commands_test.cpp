// End to end: the planar 3-RRR on the command line (docs/planar-3rrr.md, "The command line"):
// stiffness, deflection, ik, fk and mechanism on a `robot: planar-3rrr` design file, against the
// library; the robot dispatch's errors.
#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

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
  EXPECT_NE(error("map " + design +
                      " --grid 'Z:-10:10:3,Y:0:0:1,X:0:0:1' --index min-trans-stiffness --out " +
                      test::quoted((dir_ / "m").string()),
                  2)
                .find("map: not available for robot planar-3rrr yet"),
            std::string::npos);
  EXPECT_NE(error("link " + design + " --link proximal", 2)
                .find("not available for robot planar-3rrr yet"),
            std::string::npos);
  // An unknown robot: located, exit 2; `robot: spherical-3rrr` is the default, spelt out.
  const std::string unknown = (dir_ / "unknown.yaml").string();
  std::ofstream(unknown) << "name: x\nrobot: delta\n";
  const std::string message = error("stiffness " + test::quoted(unknown) + kPose, 2);
  EXPECT_NE(message.find("unknown.yaml:2:8: key 'robot': expected one of spherical-3rrr, "
                         "planar-3rrr, got 'delta'"),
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

}  // namespace
}  // namespace msa
