// End-to-end tests of the robot subcommands (stiffness, deflection, ik, fk) against the library,
// with bad flags, unreachable and singular poses (../shared/docs/interface.md).
#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "msa/constants.hpp"
#include "msa/io/design_yaml.hpp"
#include "msa/spm/stiffness.hpp"
#include "support/cli_runner.hpp"
#include "support/examples.hpp"

namespace msa {
namespace {
using msa::test::kExamples;

double relative(const Matrix6d& a, const Matrix6d& b) {
  return (a - b).cwiseAbs().maxCoeff() / b.cwiseAbs().maxCoeff();
}

class RobotCommands : public test::CommandTest {};

TEST_F(RobotCommands, StiffnessJsonMatchesTheLibrary) {
  for (const char* name : {"agile-eye.yaml", "wrist-rehab.yaml", "middle-actuated.yaml"}) {
    const std::string path = kExamples + name;
    const spm::Design design = io::load_design(path);
    const Matrix3d Q = spm::orientation_from_zyx(10 * kDegree, 5 * kDegree, -5 * kDegree);
    const spm::RobotStiffness expected =
        spm::robot_stiffness(design, Q, spm::default_mode(design), engine::Solver::dense);
    const nlohmann::json out =
        run_json("stiffness " + test::quoted(path) + " --orientation 10,5,-5 --solver dense");
    // JSON keeps 17 digits: the numbers are the library's to rounding.
    EXPECT_LT(relative(test::matrix6_of(out.at("K")), expected.K), 1e-15) << name;
    EXPECT_EQ(out.at("mode"), "+++");
    EXPECT_EQ(out.at("solver"), "dense");
    ASSERT_EQ(out.at("legs").size(), 3u);
    for (int i = 0; i < 3; ++i) {
      EXPECT_EQ(out.at("legs").at(i).at("rank"), 4);
      EXPECT_LT(relative(test::matrix6_of(out.at("legs").at(i).at("K")), expected.legs[i].K),
                1e-15);
      EXPECT_NEAR(out.at("theta_deg").at(i).get<double>(), expected.theta[i] / kDegree, 1e-12);
    }
    // fast is the default solver (the dense system is the documented check).
    const nlohmann::json fast =
        run_json("stiffness " + test::quoted(path) + " --orientation 10,5,-5");
    EXPECT_EQ(fast.at("solver"), "fast");
    EXPECT_LT(relative(test::matrix6_of(fast.at("K")), expected.K), 1e-10);
    const nlohmann::json vjm =
        run_json("stiffness " + test::quoted(path) + " --orientation 10,5,-5 --solver vjm");
    EXPECT_EQ(vjm.at("solver"), "vjm");
    EXPECT_LT(relative(test::matrix6_of(vjm.at("K")), expected.K), 1e-9);
  }
}

TEST_F(RobotCommands, StiffnessTableIsReadable) {
  const test::RunResult r =
      run("stiffness " + test::quoted(kExamples + "wrist-rehab.yaml") + " --orientation 0,0,0");
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("Translational block"), std::string::npos);
  EXPECT_NE(r.out.find("N m/rad"), std::string::npos);
  EXPECT_NE(r.out.find("effective rotational stiffness"), std::string::npos);
  EXPECT_NE(r.out.find("deg per N m"), std::string::npos);
  EXPECT_NE(r.out.find("theta = (-90, -90, -90) deg"), std::string::npos) << r.out;
}

TEST_F(RobotCommands, DeflectionIsTheInverseStiffnessTimesTheWrench) {
  const std::string path = kExamples + "agile-eye.yaml";
  const spm::Design design = io::load_design(path);
  const Matrix3d Q = spm::orientation_from_zyx(-20 * kDegree, 10 * kDegree, 15 * kDegree);
  const Matrix6d K = spm::robot_stiffness(design, Q, {1, 1, 1}, engine::Solver::dense).K;
  Vector6d wrench;
  wrench << 10, -5, 20, 0.5, -1, 2;
  const Vector6d expected = K.ldlt().solve(wrench);
  const nlohmann::json out = run_json("deflection " + test::quoted(path) +
                                      " --orientation -20,10,15 --wrench 10,-5,20,0.5,-1,2");
  for (int k = 0; k < 6; ++k) {
    EXPECT_NEAR(out.at("deflection").at(k).get<double>(), expected(k),
                1e-10 * expected.cwiseAbs().maxCoeff());
  }
}

TEST_F(RobotCommands, IkCheckValueAndFkRoundTrip) {
  const std::string path = kExamples + "agile-eye.yaml";
  const nlohmann::json home = run_json("ik " + test::quoted(path) + " --orientation 0,0,0");
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(home.at("theta_deg").at(i).get<double>(), -90.0, 1e-6);
  }
  // IK at a pose in mode +-+, then FK of those angles lists that pose with that mode.
  const std::string design = kExamples + "middle-actuated.yaml";
  const nlohmann::json ik =
      run_json("ik " + test::quoted(design) + " --orientation 12,-7,4 --mode +-+");
  EXPECT_EQ(ik.at("mode"), "+-+");
  std::string theta;
  for (int i = 0; i < 3; ++i) {
    std::ostringstream value;
    value.precision(17);
    value << ik.at("theta_deg").at(i).get<double>();
    theta += (i ? "," : "") + value.str();
  }
  const nlohmann::json fk = run_json("fk " + test::quoted(design) + " --theta " + theta);
  bool found = false;
  for (const nlohmann::json& s : fk.at("solutions")) {
    const auto& zyx = s.at("orientation_zyx_deg");
    if (std::abs(zyx.at(0).get<double>() - 12) < 1e-7 &&
        std::abs(zyx.at(1).get<double>() + 7) < 1e-7 &&
        std::abs(zyx.at(2).get<double>() - 4) < 1e-7) {
      found = true;
      EXPECT_EQ(s.at("mode"), "+-+");
    }
  }
  EXPECT_TRUE(found) << fk.dump();
}

TEST_F(RobotCommands, UnreachableAndSingularPosesExitWith3) {
  // Short arcs (30 + 30 deg) cannot follow an 80 deg tilt.
  std::string short_arcs = test::read_text(kExamples + "agile-eye.yaml");
  short_arcs.replace(short_arcs.find("alpha1: 90"), 10, "alpha1: 30");
  short_arcs.replace(short_arcs.find("alpha2: 90"), 10, "alpha2: 30");
  const std::filesystem::path short_path = dir_ / "short.yaml";
  std::ofstream(short_path) << short_arcs;
  for (const char* command : {"stiffness", "ik", "deflection"}) {
    const std::string extra = std::string(command) == "deflection" ? " --wrench 1,0,0,0,0,0" : "";
    const std::string line = test::expect_one_line_error(
        run(std::string(command) + " " + test::quoted(short_path.string()) +
            " --orientation 0,80,0" + extra),
        3);
    EXPECT_NE(line.find("out of reach"), std::string::npos) << line;
  }
  // alpha1 = alpha2 = beta2 = 90, beta1 = 0 is parallel-singular at home: no stiffness there,
  // but the inverse kinematics exists.
  std::string flat = test::read_text(kExamples + "wrist-rehab.yaml");
  flat.replace(flat.find("alpha1: 50"), 10, "alpha1: 90");
  const std::filesystem::path flat_path = dir_ / "flat.yaml";
  std::ofstream(flat_path) << flat;
  const std::string line = test::expect_one_line_error(
      run("stiffness " + test::quoted(flat_path.string()) + " --orientation 0,0,0"), 3);
  EXPECT_NE(line.find("parallel-singular"), std::string::npos) << line;
  EXPECT_EQ(run("ik " + test::quoted(flat_path.string()) + " --orientation 0,0,0").status, 0);
  // No assembly for these angles with the short arcs; with coaxial motors and all w_i equal
  // (theta_i = -eta_i), a continuum of orientations (self-motion).
  EXPECT_NE(test::expect_one_line_error(
                run("fk " + test::quoted(short_path.string()) + " --theta 0,0,0"), 3)
                .find("no assembly"),
            std::string::npos);
  EXPECT_NE(
      test::expect_one_line_error(
          run("fk " + test::quoted(kExamples + "wrist-rehab.yaml") + " --theta 0,120,-120"), 3)
          .find("self-motion"),
      std::string::npos);
}

TEST_F(RobotCommands, BadFlagsExitWith2NamingTheFlag) {
  const std::string design = test::quoted(kExamples + "agile-eye.yaml");
  const struct {
    std::string arguments;
    std::string flag;
  } cases[] = {
      {"stiffness " + design + " --orientation 1,2", "--orientation"},
      {"stiffness " + design + " --orientation 1,2,x", "--orientation"},
      {"stiffness " + design + " --orientation 0,0,nan", "--orientation"},
      {"stiffness " + design, "--orientation"},
      {"stiffness " + design + " --orientation 0,0,0 --mode ++", "--mode"},
      {"stiffness " + design + " --orientation 0,0,0 --mode +x+", "--mode"},
      {"stiffness " + design + " --orientation 0,0,0 --solver sparse", "--solver"},
      {"stiffness " + design + " --orientation 0,0,0 --singularity-threshold 2", "--singularity"},
      {"deflection " + design + " --orientation 0,0,0 --wrench 1,2,3,4,5", "--wrench"},
      {"deflection " + design + " --orientation 0,0,0", "--wrench"},
      {"fk " + design + " --theta 1,2", "--theta"},
      {"fk " + design, "--theta"},
      {"ik " + design + " --orientation 0,0,0 --frobnicate", "--frobnicate"},
  };
  for (const auto& c : cases) {
    const std::string line = test::expect_one_line_error(run(c.arguments), 2);
    EXPECT_NE(line.find(c.flag), std::string::npos) << c.arguments << "\n" << line;
  }
}

TEST_F(RobotCommands, EverySubcommandHasHelpWithUnits) {
  for (const char* command : {"stiffness", "deflection", "ik", "fk", "link"}) {
    const test::RunResult r = run(std::string(command) + " --help");
    EXPECT_EQ(r.status, 0) << command;
    EXPECT_TRUE(r.out.find("deg") != std::string::npos || r.out.find("N/m") != std::string::npos)
        << command << "\n"
        << r.out;
  }
}

// Issue 28: the option groups are declared once (apps/cli_common.hpp: add_mode_option,
// add_load_options, add_robot_pose_options), so every command's --mode, --wrench-frame and --pose
// help line is the same text, and every --wrench says its units and axes the same way.
TEST_F(RobotCommands, SharedOptionGroupsHaveOneHelpText) {
  std::map<std::string, std::string> helps;  // each command's --help, run once
  const auto help_line = [&](const std::string& command, const std::string& flag) {
    if (helps.count(command) == 0) {
      const test::RunResult r = run(command + " --help");
      EXPECT_EQ(r.status, 0) << command;
      helps[command] = r.out;
    }
    for (const std::string& line : test::lines_of(helps[command])) {
      if (line.rfind("  " + flag + " ", 0) == 0) {
        return line;
      }
    }
    ADD_FAILURE() << command << " has no " << flag;
    return std::string();
  };
  const std::vector<std::string> with_mode = {"stiffness", "deflection", "ik",      "mechanism",
                                              "batch",     "map",        "compare", "fea"};
  const std::string mode = help_line("stiffness", "--mode");
  EXPECT_NE(mode.find("default the design file's mode"), std::string::npos) << mode;
  for (const std::string& command : with_mode) {
    EXPECT_EQ(help_line(command, "--mode"), mode) << command;
  }
  const std::string pose = help_line("stiffness", "--pose");
  EXPECT_NE(pose.find("a parallel robot's coordinates"), std::string::npos) << pose;
  for (const char* command : {"deflection", "ik", "mechanism", "fea"}) {
    EXPECT_EQ(help_line(command, "--pose"), pose) << command;
  }
  const std::string frame = help_line("stiffness", "--wrench-frame");
  for (const char* command : {"stiffness", "deflection", "batch", "map", "compare", "fea"}) {
    EXPECT_EQ(help_line(command, "--wrench-frame"), frame) << command;
    const std::string wrench = help_line(command, "--wrench");
    EXPECT_NE(wrench.find("Fx,Fy,Fz,Mx,My,Mz (N, N m) "), std::string::npos) << wrench;
    EXPECT_NE(wrench.find(", in the axes of --wrench-frame"), std::string::npos) << wrench;
  }
}

}  // namespace
}  // namespace msa
