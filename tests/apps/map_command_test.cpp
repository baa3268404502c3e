// End-to-end tests of `msa-stiffness map`: the three files, their contents, masking, bad input.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "support/cli_runner.hpp"
#include "support/examples.hpp"

namespace msa {
namespace {

using msa::test::kExamples;

TEST(MapCommand, WritesCsvJsonAndPng) {
  const auto dir = test::scratch_directory();
  const std::string prefix = (dir / "wrist").string();
  const test::RunResult r =
      test::run_program(MSA_CLI_PATH,
                        "map " + test::quoted(kExamples + "wrist-rehab.yaml") +
                            " --grid y:-60:60:25,x:-20:30:11 --index min-rot-stiffness,deflection "
                            "--wrench 0,0,-10,0,0,0 --out " +
                            test::quoted(prefix),
                        dir);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out, "");
  const std::vector<std::string> lines = test::lines_of(test::read_text(prefix + ".csv"));
  ASSERT_EQ(lines.size(), 1u + 25u * 11u);
  EXPECT_EQ(lines[0], "z (deg),y (deg),x (deg),status,min-rot-stiffness (N m/rad),deflection (m)");
  // The first cell is Y = -60, beyond the wrist-rehab's reach (|Y| < 50): masked, empty numbers.
  EXPECT_EQ(lines[1], "0,-60,-20,unreachable,,");
  int ok = 0;
  for (const std::string& line : lines) {
    ok += line.find(",ok,") != std::string::npos ? 1 : 0;
  }
  EXPECT_GT(ok, 100);
  const nlohmann::json meta = nlohmann::json::parse(test::read_text(prefix + ".json"));
  EXPECT_EQ(meta["design"], "wrist-rehab");
  EXPECT_EQ(meta["cells"], 275);
  EXPECT_EQ(meta["ok_cells"], ok);
  EXPECT_EQ(meta["grid"][0]["axis"], "y");
  EXPECT_EQ(meta["units"]["min-rot-stiffness"], "N m/rad");
  EXPECT_TRUE(meta.contains("command_line") && meta.contains("version"));
  // A PNG file: its signature and a plausible size.
  const std::string png = test::read_text(prefix + ".png");
  ASSERT_GT(png.size(), 10000u);
  EXPECT_EQ(png.substr(1, 3), "PNG");
  EXPECT_FALSE(std::filesystem::exists(prefix + ".plot.log"));  // nothing else left behind
}

TEST(MapCommand, BadInput) {
  const auto dir = test::scratch_directory();
  const std::string design = test::quoted(kExamples + "wrist-rehab.yaml");
  const std::string out = " --out " + test::quoted((dir / "m").string());
  const struct {
    std::string arguments, flag;
  } cases[] = {
      {" --grid q:0:1:3 --index min-rot-stiffness", "--grid"},
      {" --grid y:0:1:3,y:0:1:3 --index min-rot-stiffness", "--grid"},
      {" --grid y:0:1:0 --index min-rot-stiffness", "--grid"},
      {" --grid wrist --index stiffest", "--index"},
      {" --grid wrist --index deflection", "--wrench"},
      {" --grid wrist --index min-rot-stiffness --at 1,2", "--at"},
  };
  for (const auto& c : cases) {
    const std::string line = test::expect_one_line_error(
        test::run_program(MSA_CLI_PATH, "map " + design + c.arguments + out, dir), 2);
    EXPECT_NE(line.find(c.flag), std::string::npos) << c.arguments << "\n" << line;
    EXPECT_FALSE(std::filesystem::exists(dir / "m.csv"));
  }
}

TEST(DrawCommand, WritesAPictureAndRefusesBadPoses) {
  const auto dir = test::scratch_directory();
  const std::string out = (dir / "robot.png").string();
  const std::string design = test::quoted(kExamples + "wrist-rehab.yaml");
  const test::RunResult r = test::run_program(
      MSA_CLI_PATH, "draw " + design + " --orientation 0,20,10 --out " + test::quoted(out), dir);
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string png = test::read_text(out);
  ASSERT_GT(png.size(), 20000u);
  EXPECT_EQ(png.substr(1, 3), "PNG");
  const std::string bad = (dir / "bad.png").string();
  test::expect_one_line_error(
      test::run_program(MSA_CLI_PATH,
                        "draw " + design + " --orientation 0,80,0 --out " + test::quoted(bad), dir),
      3);
  EXPECT_FALSE(std::filesystem::exists(bad));
}

}  // namespace
}  // namespace msa
