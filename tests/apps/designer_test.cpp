// End-to-end tests of what a designer uses: the tool point (stiffness, deflection, batch, map),
// the effective stiffnesses as the headline, units in design files, batch columns passed
// through and headers with units, map cuts, and the defaults shared by the subcommands.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "support/cli_runner.hpp"

namespace msa {
namespace {

using msa::test::kCli;
const std::string kWrist = std::string(MSA_SOURCE_DIR) + "/examples/wrist-rehab.yaml";
const std::string kAgileEye = std::string(MSA_SOURCE_DIR) + "/examples/agile-eye.yaml";

class Designer : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = test::scratch_directory(); }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  test::RunResult run(const std::string& arguments) const {
    return test::run_program(kCli, arguments, dir_);
  }
  nlohmann::json json_of(const std::string& arguments) const {
    const test::RunResult r = run(arguments + " --json");
    EXPECT_EQ(r.status, 0) << arguments << "\n" << r.err;
    return r.status == 0 ? nlohmann::json::parse(r.out) : nlohmann::json();
  }
  std::string write(const std::string& name, const std::string& text) const {
    const std::filesystem::path path = dir_ / name;
    std::ofstream(path) << text;
    return path.string();
  }
  // The default design has its handle 80 mm along the platform's z axis (tool.point).
  std::string wrist_with_tool() const { return kWrist; }
  std::filesystem::path dir_;
};

Eigen::Matrix<double, 6, 6> matrix_of(const nlohmann::json& rows) {
  Eigen::Matrix<double, 6, 6> M;
  for (int r = 0; r < 6; ++r) {
    for (int c = 0; c < 6; ++c) {
      M(r, c) = rows[r][c].get<double>();
    }
  }
  return M;
}

// K_tool against the deflection command with the wrench at the tool point: K_tool^-1 W must be
// the reported deflection (two code paths: the transported matrix, and deflection's own
// transport). And with the tool at O, K_tool is K. Tolerance 1e-10 relative: one 6x6 solve.
TEST_F(Designer, StiffnessAtTheToolPointMatchesDeflectionThere) {
  const std::string tool = test::quoted(wrist_with_tool());
  const nlohmann::json s = json_of("stiffness " + tool + " --orientation 10,20,5");
  ASSERT_TRUE(s.contains("K_tool"));
  EXPECT_EQ(s["tool_point"], nlohmann::json::parse("[0, 0, 0.08]"));
  const nlohmann::json d = json_of(
      "deflection " + tool + " --orientation 10,20,5 --point tool --wrench 3,-2,1,0.1,0.2,-0.3");
  EXPECT_EQ(d["point"], "tool");
  Eigen::Matrix<double, 6, 1> w;
  w << 3, -2, 1, 0.1, 0.2, -0.3;
  const Eigen::Matrix<double, 6, 1> expected = matrix_of(s["K_tool"]).ldlt().solve(w);
  for (int k = 0; k < 6; ++k) {
    EXPECT_NEAR(d["deflection"][k].get<double>(), expected(k), 1e-10 * expected.norm()) << k;
  }
  // The indices at the tool point are those of K_tool; the rotation under a pure moment is the
  // same anywhere, and the force felt at a point 80 mm away is softer.
  EXPECT_NEAR(s["indices_tool"]["effective-rot-stiffness"].get<double>(),
              s["indices"]["effective-rot-stiffness"].get<double>(),
              1e-9 * s["indices"]["effective-rot-stiffness"].get<double>());
  EXPECT_LT(s["indices_tool"]["effective-trans-stiffness"].get<double>(),
            s["indices"]["effective-trans-stiffness"].get<double>());
  const nlohmann::json plain =
      json_of("stiffness " + test::quoted(kAgileEye) + " --orientation 10,20,5");  // no tool
  EXPECT_EQ(plain["K_tool"], plain["K"]);
  EXPECT_EQ(plain["solver"], "fast");  // the default everywhere
}

// The headline numbers of the default design at home (issue 10's user measured them with
// worst-moment-deflection and worst-force-deflection): 5.75 N m/rad and 919 N/m felt, against
// the block eigenvalues 16.1 N m/rad and 1770 N/m.
TEST_F(Designer, TheTableHeadlinesTheEffectiveStiffnesses) {
  const test::RunResult r = run("stiffness " + test::quoted(kWrist) + " --orientation 0,0,0");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("effective rotational stiffness         5.749 N m/rad"), std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("effective translational stiffness      918.7 N/m"), std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("(translations blocked)"), std::string::npos);
  EXPECT_LT(r.out.find("effective rotational"), r.out.find("K_C at O"));
  const nlohmann::json s = json_of("stiffness " + test::quoted(kWrist) + " --orientation 0,0,0");
  const double effective = s["indices"]["effective-rot-stiffness"].get<double>();
  EXPECT_NEAR(effective, 1.0 / s["worst_moment_deflection"].get<double>(), 1e-12 * effective);
  EXPECT_NEAR(s["indices"]["min-rot-stiffness"].get<double>(), 16.1076, 1e-3);
}

// A design written with units is the same design: identical K to the last digit printed.
TEST_F(Designer, UnitsInTheDesignFileGiveTheSameStiffness) {
  std::string text = test::read_text(kWrist);
  const auto replace = [&](const std::string& from, const std::string& to) {
    const std::size_t at = text.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    text.replace(at, from.size(), to);
  };
  replace("alpha1: 50", "alpha1: 0.8726646259971648 rad");
  replace("radius: 150 mm", "radius: 0.15");
  replace("stiffness: 50 N m/rad", "stiffness: 0.8726646259971648 N m/deg");
  const std::string with_units = write("units.yaml", text);
  const nlohmann::json a = json_of("stiffness " + test::quoted(kWrist) + " --orientation 0,10,5");
  const nlohmann::json b =
      json_of("stiffness " + test::quoted(with_units) + " --orientation 0,10,5");
  const Eigen::Matrix<double, 6, 6> Ka = matrix_of(a["K"]), Kb = matrix_of(b["K"]);
  EXPECT_LT((Ka - Kb).cwiseAbs().maxCoeff(), 1e-12 * Ka.cwiseAbs().maxCoeff());
  std::string bad_text = test::read_text(kWrist);
  bad_text.replace(bad_text.find("point: [0, 0, 80 mm]"), 20, "point: [0, 0, 8 furlong]");
  const std::string bad = write("bad.yaml", bad_text);
  const std::string message = test::expect_one_line_error(
      run("stiffness " + test::quoted(bad) + " --orientation 0,0,0"), 2);
  EXPECT_NE(message.find("tool.point[3]': unknown unit 'furlong'"), std::string::npos) << message;
}

// Other columns pass through, in input order, after the fields; z, y, x may be anywhere in
// any case; a quoted field keeps its comma; a row with the wrong number of fields is an error
// at its line; --header-units gives map-style names.
TEST_F(Designer, BatchPassesOtherColumnsThrough) {
  const std::string poses =
      write("poses.csv", "id,Z,Y,X,note\n7,0,0,0,\"a,b\"\n8,0,10,5,x\n9,0,80,0,y\n");
  const test::RunResult r =
      run("batch " + test::quoted(kWrist) + " --poses " + test::quoted(poses) +
          " --out - --fields effective-rot-stiffness --quiet");
  ASSERT_EQ(r.status, 0) << r.err;
  const std::vector<std::string> lines = test::lines_of(r.out);
  ASSERT_EQ(lines.size(), 4u);
  EXPECT_EQ(lines[0], "z,y,x,status,effective-rot-stiffness,id,note");
  EXPECT_EQ(test::csv_cells(lines[1])[5], "7");
  EXPECT_EQ(lines[1].substr(lines[1].size() - 6), ",\"a,b\"");
  EXPECT_EQ(test::csv_cells(lines[3])[3], "unreachable");
  EXPECT_EQ(test::csv_cells(lines[3])[5], "9");
  const std::string bad = write("bad.csv", "id,z,y,x\n1,0,0,0\n2,0,0\n");
  const std::string message = test::expect_one_line_error(
      run("batch " + test::quoted(kWrist) + " --poses " + test::quoted(bad) + " --out " +
          test::quoted((dir_ / "out.csv").string())),
      2);
  EXPECT_NE(message.find("bad.csv:3: expected 4 fields as in the header, got 3"), std::string::npos)
      << message;
  EXPECT_FALSE(std::filesystem::exists(dir_ / "out.csv"));
  const test::RunResult units =
      run("batch " + test::quoted(kWrist) + " --poses " + test::quoted(poses) +
          " --out - --fields theta,K --header-units --quiet");
  ASSERT_EQ(units.status, 0) << units.err;
  const std::vector<std::string> header = test::csv_cells(test::lines_of(units.out)[0]);
  EXPECT_EQ(header[0], "z (deg)");
  EXPECT_EQ(header[4], "theta1 (deg)");
  EXPECT_EQ(header[7], "K11 (N/m)");
  EXPECT_EQ(header[7 + 3], "K14 (N/rad)");
  EXPECT_EQ(header[7 + 35], "K66 (N m/rad)");
}

// batch --point tool gives the tool point's indices: the same numbers as stiffness --json.
TEST_F(Designer, BatchAndMapAtTheToolPoint) {
  const std::string tool = test::quoted(wrist_with_tool());
  const std::string poses = write("poses.csv", "z,y,x\n10,20,5\n");
  const test::RunResult r = run("batch " + tool + " --poses " + test::quoted(poses) +
                                " --out - --point tool --fields effective-trans-stiffness --quiet");
  ASSERT_EQ(r.status, 0) << r.err;
  const double batch_value = std::stod(test::csv_cells(test::lines_of(r.out)[1])[4]);
  const nlohmann::json s = json_of("stiffness " + tool + " --orientation 10,20,5");
  const double expected = s["indices_tool"]["effective-trans-stiffness"].get<double>();
  EXPECT_NEAR(batch_value, expected, 1e-9 * expected);
  const nlohmann::json m =
      json_of("map " + tool +
              " --grid y:20:20:1 --at 10,0,5 --index effective-trans-stiffness "
              "--point tool --out " +
              test::quoted((dir_ / "tool-map").string()));
  const nlohmann::json meta = nlohmann::json::parse(test::read_text(dir_ / "tool-map.json"));
  EXPECT_EQ(meta["point"], "tool");
  const std::vector<std::string> row =
      test::csv_cells(test::lines_of(test::read_text(dir_ / "tool-map.csv"))[1]);
  EXPECT_NEAR(std::stod(row[4]), expected, 1e-9 * expected);
}

// --cut marks exactly the ok cells below the limit (counted from the same map without a cut).
TEST_F(Designer, MapCutMasksTheCellsBelowTheLimit) {
  const std::string design = test::quoted(kWrist);
  ASSERT_EQ(run("map " + design +
                " --grid y:-40:40:17,x:-20:30:11 --index effective-rot-stiffness "
                "--out " +
                test::quoted((dir_ / "plain").string()) + " --quiet")
                .status,
            0);
  std::size_t below = 0, ok = 0;
  const std::vector<std::string> plain = test::lines_of(test::read_text(dir_ / "plain.csv"));
  for (std::size_t k = 1; k < plain.size(); ++k) {
    const std::vector<std::string> c = test::csv_cells(plain[k]);
    if (c[3] == "ok") {
      ++ok;
      below += std::stod(c[4]) < 4.0 ? 1 : 0;
    }
  }
  ASSERT_GT(below, 0u);
  ASSERT_LT(below, ok);
  const nlohmann::json m =
      json_of("map " + design +
              " --grid y:-40:40:17,x:-20:30:11 --index "
              "effective-rot-stiffness --cut effective-rot-stiffness:4 "
              "--out " +
              test::quoted((dir_ / "cut").string()) + " --log --contours 3 --cmap plasma");
  EXPECT_EQ(m["ok_cells"].get<std::size_t>(), ok - below);
  const nlohmann::json meta = nlohmann::json::parse(test::read_text(dir_ / "cut.json"));
  EXPECT_EQ(meta["below_cut_cells"].get<std::size_t>(), below);
  EXPECT_EQ(meta["cut"]["index"], "effective-rot-stiffness");
  EXPECT_EQ(meta["plot"]["cmap"], "plasma");
  EXPECT_EQ(meta["plot"]["log"], true);
  std::size_t marked = 0;
  const std::vector<std::string> cut = test::lines_of(test::read_text(dir_ / "cut.csv"));
  for (std::size_t k = 1; k < cut.size(); ++k) {
    marked += test::csv_cells(cut[k])[3] == "below-cut" ? 1 : 0;
  }
  EXPECT_EQ(marked, below);
  for (const char* bad :
       {"--cut effective-rot-stiffness", "--cut nothing:4", "--cut min-rot-stiffness:x",
        "--vmin 5 --vmax 1", "--cmap jet", "--format gif", "--log --vmin -1"}) {
    test::expect_one_line_error(run("map " + design +
                                    " --grid y:0:10:3 --index min-rot-stiffness "
                                    "--out " +
                                    test::quoted((dir_ / "bad").string()) + " " + bad),
                                2);
  }
}

}  // namespace
}  // namespace msa
