// End to end: stiffness, deflection and link on mechanism files, and the mechanism command that
// writes a robot at one pose as one (docs/mechanism-file.md).
#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>

#include "msa/constants.hpp"
#include "msa/io/mechanism_yaml.hpp"
#include "msa/spm/stiffness.hpp"
#include "support/cli_runner.hpp"
#include "support/examples.hpp"

namespace msa {
namespace {

using msa::test::kExamples;

class MechanismCommands : public test::CommandTest {};

// The committed example is what the command writes (it cannot go stale), and its stiffness is
// the robot's K_C (JSON keeps 17 digits; the models agree to 1e-10, M33).
TEST_F(MechanismCommands, RobotAtHomeAsAMechanismFile) {
  const std::string out = (dir_ / "home.yaml").string();
  const test::RunResult written = run("mechanism " + test::quoted(kExamples + "wrist-rehab.yaml") +
                                      " --orientation 0,0,0 --out " + test::quoted(out));
  ASSERT_EQ(written.status, 0) << written.err;
  EXPECT_EQ(test::read_text(out), test::read_text(kExamples + "mechanisms/wrist-rehab-home.yaml"));
  const nlohmann::json mechanism = run_json("stiffness " + test::quoted(out));
  const nlohmann::json robot = run_json(
      "stiffness " + test::quoted(kExamples + "wrist-rehab.yaml") + " --orientation 0,0,0");
  const Matrix6d K = test::matrix6_of(mechanism.at("K"));
  const Matrix6d K_robot = test::matrix6_of(robot.at("K"));
  EXPECT_LT((K - K_robot).norm(), 1e-10 * K_robot.norm());
  EXPECT_EQ(mechanism.at("outputs"), nlohmann::json::array({"O"}));
  EXPECT_EQ(mechanism.at("rank").get<int>(), 6);
}

// --point tool: the output is a node at the design's tool point, rigid to the platform, and the
// file's stiffness is the robot's K at the tool point (the models agree to 1e-10, M33; the
// transport, M3, is exact), for the rigid and the elastic platform at a tilted pose.
TEST_F(MechanismCommands, ToolPointAsTheOutput) {
  for (const char* name : {"wrist-rehab.yaml", "wrist-rehab-elastic-platform.yaml"}) {
    const std::string design = test::quoted(kExamples + name);
    const std::string out = (dir_ / (std::string("tool-") + name)).string();
    const test::RunResult written = run(
        "mechanism " + design + " --orientation 20,-15,10 --point tool --out " + test::quoted(out));
    ASSERT_EQ(written.status, 0) << written.err;
    const nlohmann::json mechanism = run_json("stiffness " + test::quoted(out));
    EXPECT_EQ(mechanism.at("outputs"), nlohmann::json::array({"tool"})) << name;
    const nlohmann::json robot = run_json("stiffness " + design + " --orientation 20,-15,10");
    const Matrix6d K = test::matrix6_of(mechanism.at("K"));
    const Matrix6d K_tool = test::matrix6_of(robot.at("K_tool"));
    EXPECT_LT((K - K_tool).norm(), 1e-10 * K_tool.norm()) << name;
    // ... and not K at O: the tool point is 80 mm off it.
    EXPECT_GT((K - test::matrix6_of(robot.at("K"))).norm(), 1e-3 * K_tool.norm()) << name;
  }
  // The planar robot has no tool point.
  EXPECT_NE(error("mechanism " + test::quoted(kExamples + "planar-3rrr.yaml") +
                      " --pose 0,0,0 --point tool",
                  2)
                .find("no tool point"),
            std::string::npos);
}

// deflection: the output's deflection solves K dt = W (the file's wrench), and every node and
// element is reported; the grounded nodes do not move.
TEST_F(MechanismCommands, DeflectionOfTheDelta) {
  const std::string delta = test::quoted(kExamples + "mechanisms/delta.yaml");
  const io::Mechanism mechanism = io::load_mechanism(kExamples + "mechanisms/delta.yaml");
  const Matrix6d K = test::matrix6_of(run_json("stiffness " + delta).at("K"));
  const nlohmann::json out = run_json("deflection " + delta);
  Vector6d wrench, deflection;
  for (int k = 0; k < 6; ++k) {
    wrench(k) = out.at("wrench").at(k).get<double>();
    deflection(k) = out.at("deflection").at(k).get<double>();
  }
  EXPECT_EQ(wrench, *mechanism.wrench);
  EXPECT_LT((K * deflection - wrench).norm(), 1e-9 * wrench.norm());
  EXPECT_EQ(out.at("nodes").size(), static_cast<std::size_t>(mechanism.structure.node_count()));
  EXPECT_EQ(out.at("element_wrenches").size(),
            static_cast<std::size_t>(mechanism.structure.element_count()));
  for (const char* grounded : {"base 1", "base 2", "base 3"}) {
    for (int k = 0; k < 6; ++k) {
      EXPECT_EQ(out.at("nodes").at(grounded).at(k).get<double>(), 0.0);
    }
  }
  // --wrench overrides the file's.
  const nlohmann::json pushed = run_json("deflection " + delta + " --wrench 0,0,-100,0,0,0");
  EXPECT_NEAR(pushed.at("deflection").at(2).get<double>(),
              Vector6d(K.llt().solve(Vector6d(Vector6d::Unit(2) * -100.0)))(2), 1e-15);
}

TEST_F(MechanismCommands, LinkListsAndShowsElements) {
  const std::string delta = test::quoted(kExamples + "mechanisms/delta.yaml");
  const test::RunResult list = run("link " + delta);
  ASSERT_EQ(list.status, 0) << list.err;
  EXPECT_NE(list.out.find("rod 1a: straight beam, 0.5 m"), std::string::npos) << list.out;
  const nlohmann::json rod = run_json("link " + delta + " --link 'rod 1a'");
  // A tube's axial compliance L/(EA) in the beam's frame: 0.5 m, E 120 GPa, 10 x 1 mm tube (the
  // frame is rotated to global axes and back: rounding, 1e-12 relative).
  const double area = kPi / 4.0 * (0.01 * 0.01 - 0.008 * 0.008);
  const double axial = 0.5 / (120e9 * area);
  EXPECT_NEAR(rod.at("compliance").at(0).at(0).get<double>(), axial, 1e-12 * axial);
  const std::string error =
      test::expect_one_line_error(run("link " + delta + " --link 'motor 1'"), 2);
  EXPECT_NE(error.find("without a compliance"), std::string::npos) << error;
}

// A singular K names the output's free motion as a screw (M32), in the text, the JSON and the
// deflection's exit-3 message: a beam hinged at g about z turns about the hinge's axis, a beam on
// a slider along x translates. Independent check: the named twist, carried to the output
// (dp = dphi x (b - point) + pitch dphi), is in the null space of the printed K.
TEST_F(MechanismCommands, SingularStiffnessNamesTheFreeMotion) {
  const auto file = [&](const std::string& name, const std::string& joint) {
    const std::string path = (dir_ / name).string();
    std::ofstream(path) << "kind: mechanism\nnodes:\n  g: [0.1, 0.2, 0]\n  a: [0.1, 0.2, 0]\n"
                           "  b: [0.4, 0.2, 0]\nground: g\noutput: b\nelements:\n"
                           "  - {type: joint, from: g, to: a, "
                        << joint
                        << "}\n  - {type: beam, from: a, to: b, section: {shape: circle, diameter: "
                           "10 mm}, material: {E: 200 GPa, nu: 0.3}}\n";
    return test::quoted(path);
  };
  const std::string hinge = file("hinge.yaml", "joint: revolute, axis: [0, 0, 2]");
  const nlohmann::json json = run_json("stiffness --json " + hinge);
  EXPECT_EQ(json.at("rank").get<int>(), 5);
  ASSERT_EQ(json.at("free_motions").size(), 1u);
  const nlohmann::json& screw = json.at("free_motions").at(0);
  EXPECT_EQ(screw.at("motion"), "rotation");
  const Vector3d axis(screw.at("axis").at(0).get<double>(), screw.at("axis").at(1).get<double>(),
                      screw.at("axis").at(2).get<double>());
  const Vector3d point(screw.at("point").at(0).get<double>(), screw.at("point").at(1).get<double>(),
                       screw.at("point").at(2).get<double>());
  // The axis is z (either sense) through the hinge; 1e-9: rounding of a 6x6 SVD of a K whose
  // entries span 1e2..5e7 N/m, N m/rad after unit-diagonal scaling.
  EXPECT_NEAR(std::abs(axis.z()), 1.0, 1e-9);
  EXPECT_LT((point - Vector3d(0.1, 0.2, 0.0)).norm(), 1e-9);
  EXPECT_NEAR(screw.at("pitch").get<double>(), 0.0, 1e-9);
  Vector6d twist;
  twist << axis.cross(Vector3d(0.4, 0.2, 0.0) - point), axis;
  const Matrix6d K = test::matrix6_of(json.at("K"));
  // K twist is rounding beside K's size times the twist's (|twist| ~ 1): 1e-9 relative.
  EXPECT_LT((K * twist).norm(), 1e-9 * K.norm() * twist.norm());
  const test::RunResult text = run("stiffness " + hinge);
  ASSERT_EQ(text.status, 0) << text.err;
  EXPECT_NE(text.out.find("K is singular at 'b': rank 5, the output's free motion: a rotation "
                          "about the axis (0, 0, "),
            std::string::npos)
      << text.out;
  EXPECT_NE(text.out.find(") through (0.1, 0.2, 0) m\n"), std::string::npos) << text.out;
  EXPECT_NE(test::expect_one_line_error(run("deflection " + hinge + " --wrench 0,1,0,0,0,0"), 3)
                .find("rank 5): a rotation about the axis (0, 0, "),
            std::string::npos);
  const std::string slider = file("slider.yaml", "joint: prismatic, axis: [3, 0, 0]");
  const nlohmann::json sliding = run_json("stiffness --json " + slider).at("free_motions").at(0);
  EXPECT_EQ(sliding.at("motion"), "translation");
  EXPECT_NEAR(std::abs(sliding.at("axis").at(0).get<double>()), 1.0, 1e-9);
  EXPECT_FALSE(sliding.contains("point"));
  // A definite K has no free motions.
  EXPECT_FALSE(run_json("stiffness --json " + test::quoted(kExamples + "mechanisms/delta.yaml"))
                   .contains("free_motions"));
}

// A mechanism that buckles before the wrench: exit 3 naming the critical load, and no pointer to
// the robots' --curve or critical-load index (refused for mechanism files). A steel column of 10
// mm diameter, 0.3 m long in 6 beams, fixed at n0 and pushed along its axis at n6: Euler's
// fixed-free load pi^2 E I / (4 L^2) = 2.69 kN, so 5 kN is not carried. 2 %: the 6 co-rotational
// beams' discretisation error (measured 0.5 %; one beam gives 3 E I / L^2, 22 % high), the
// path's bisection locates the limit to 1e-3 of the load (M46).
TEST_F(MechanismCommands, AnUncarriedWrenchPointsToNothingAMechanismLacks) {
  const std::string column = (dir_ / "column.yaml").string();
  {
    std::ofstream file(column);
    file << "kind: mechanism\nground: n0\noutput: n6\nnodes:\n";
    for (int k = 0; k <= 6; ++k) {
      file << "  n" << k << ": [" << 0.05 * k << ", 0, 0]\n";
    }
    file << "elements:\n";
    for (int k = 0; k < 6; ++k) {
      file << "  - {type: beam, from: n" << k << ", to: n" << k + 1
           << ", section: {shape: circle, diameter: 10 mm}, material: {E: 200 GPa, nu: 0.3}}\n";
    }
  }
  const std::string message =
      error("deflection " + test::quoted(column) + " --wrench -5000,0,0,0,0,0 --nonlinear", 3);
  const std::string critical = "a critical load of ";
  const std::size_t at = message.find(critical);
  ASSERT_NE(at, std::string::npos) << message;
  const double euler = kPi * kPi * 200e9 * (kPi * std::pow(0.01, 4) / 64.0) / (4.0 * 0.3 * 0.3);
  EXPECT_NEAR(std::stod(message.substr(at + critical.size())), euler, 0.02 * euler) << message;
  EXPECT_EQ(message.find("--curve"), std::string::npos) << message;
  EXPECT_EQ(message.find("critical-load"), std::string::npos) << message;
}

TEST_F(MechanismCommands, BadUsesExit2WithOneLine) {
  const std::string delta = test::quoted(kExamples + "mechanisms/delta.yaml");
  EXPECT_NE(test::expect_one_line_error(run("stiffness " + delta + " --orientation 0,0,0"), 2)
                .find("--orientation does not apply to a mechanism file"),
            std::string::npos);
  const std::string bad = (dir_ / "bad.yaml").string();
  std::ofstream(bad) << "kind: mechanism\nnodes:\n  a: [0, 0, 0]\nground: a\noutput: b\n"
                        "elements:\n  - {type: rigid, from: a, to: a}\n";
  const std::string message = test::expect_one_line_error(run("stiffness " + bad), 2);
  EXPECT_NE(message.find("bad.yaml:7:"), std::string::npos) << message;
  std::ofstream(bad) << "kind: mechanismus\n";
  EXPECT_NE(test::expect_one_line_error(run("deflection " + test::quoted(bad)), 2)
                .find("key 'kind': expected mechanism"),
            std::string::npos);
  // A robot design still needs its orientation.
  EXPECT_NE(test::expect_one_line_error(
                run("stiffness " + test::quoted(kExamples + "wrist-rehab.yaml")), 2)
                .find("--orientation is required"),
            std::string::npos);
}

// The audit's reproducers: a file whose values a double cannot carry (a wrench of 1e308, a
// compliance of 1e300 or 1e-320) or that names a material twice is exit 2 with one located line
// and nothing on stdout (deflection, stiffness, with --json too, and link read the whole file);
// the same file in range is read.
TEST_F(MechanismCommands, OutOfRangeValuesAndDuplicateNamesExit2) {
  int files = 0;
  const auto mount = [&](const std::string& diagonal, const std::string& wrench) {
    std::string text =
        "kind: mechanism\nnodes:\n  g: [0, 0, 0]\n  b: [0, 0, 0]\nground: g\noutput: b\n"
        "wrench: " +
        wrench + "\nelements:\n  - type: compliance\n    from: g\n    to: b\n    matrix:\n";
    for (int r = 0; r < 6; ++r) {
      text += "      - [";
      for (int c = 0; c < 6; ++c) {
        text += (c > 0 ? ", " : "") + (r == c ? diagonal : std::string("0"));
      }
      text += "]\n";
    }
    const std::string path = (dir_ / ("mount-" + std::to_string(++files) + ".yaml")).string();
    std::ofstream(path) << text;
    return test::quoted(path);
  };
  const std::string good = mount("1e-3", "[1, 0, 0, 0, 0, 0]");
  EXPECT_NEAR(run_json("deflection " + good).at("deflection").at(0).get<double>(), 1e-3, 1e-15);
  const std::string huge_wrench = mount("1e-3", "[1e308, 0, 0, 0, 0, 0]");
  for (const char* command : {"deflection ", "stiffness --json ", "link "}) {
    EXPECT_NE(test::expect_one_line_error(run(command + huge_wrench), 2)
                  .find(":7:10: key 'wrench[1]': expected a number within +-1e9 (N), got 1e308"),
              std::string::npos)
        << command;
  }
  for (const auto& [entry, command] :
       {std::pair<const char*, const char*>{"1e300", "deflection "}, {"1e-320", "stiffness "}}) {
    EXPECT_NE(test::expect_one_line_error(run(command + mount(entry, "[1, 0, 0, 0, 0, 0]")), 2)
                  .find(std::string(":13:10: key 'elements[1].matrix[1][1]': expected a number "
                                    "within [1e-15, 1e12] (SI), got ") +
                        entry),
              std::string::npos)
        << command << entry;
  }
  const std::string twice = (dir_ / "twice.yaml").string();
  std::ofstream(twice) << "kind: mechanism\nmaterials:\n  steel: {E: 200 GPa, nu: 0.3}\n"
                          "  steel: {E: 2 GPa, nu: 0.3}\n"
                          "nodes:\n  g: [0, 0, 0]\n  b: [0.3, 0, 0]\nground: g\noutput: b\n"
                          "elements:\n  - {type: beam, from: g, to: b, section: {shape: circle, "
                          "diameter: 10 mm}, material: steel}\n";
  EXPECT_NE(test::expect_one_line_error(run("stiffness " + test::quoted(twice)), 2)
                .find("twice.yaml:4:3: key 'materials.steel': duplicated key"),
            std::string::npos);
}

// A design whose name has 200 bytes (the most a design file takes; ASCII, 2-byte and 4-byte
// characters) is written at one pose as a mechanism file that stiffness reads back: the name is
// cut at a character so that " at one pose" fits in the same limit. Both robots.
TEST_F(MechanismCommands, LongDesignNamesGiveReadableMechanismFiles) {
  struct Case {
    const char* design;
    const char* pose;
    std::string character;  // repeated to 200 bytes
  };
  for (const Case& c : {Case{"wrist-rehab.yaml", "--orientation 0,0,0", "n"},
                        Case{"wrist-rehab.yaml", "--orientation 0,0,0", "\xc3\xa9"},
                        Case{"planar-3rrr.yaml", "--pose 0,0,0", "\xf0\x9f\xa6\xbe"}}) {
    std::string name;
    while (name.size() < 200) {
      name += c.character;
    }
    ASSERT_EQ(name.size(), 200u);
    std::string text = test::read_text(kExamples + c.design);
    const std::size_t line = text.find("\nname: ") + 1;
    text.replace(line, text.find('\n', line) - line, "name: \"" + name + "\"");
    const std::string design = (dir_ / "long-name.yaml").string();
    std::ofstream(design) << text;
    // (The design takes the name: the design reader's limit is 200 bytes too.)
    const std::string out = (dir_ / "long-name-mechanism.yaml").string();
    const test::RunResult written =
        run("mechanism " + test::quoted(design) + " " + c.pose + " --out " + test::quoted(out));
    ASSERT_EQ(written.status, 0) << written.err;
    const std::string read_name = run_json("stiffness " + test::quoted(out)).at("name");
    EXPECT_LE(read_name.size(), 200u) << c.design;
    EXPECT_EQ(read_name.substr(read_name.size() - 15), "... at one pose");
    EXPECT_EQ(name.rfind(read_name.substr(0, read_name.size() - 15), 0), 0u) << read_name;
  }
}

}  // namespace
}  // namespace msa
