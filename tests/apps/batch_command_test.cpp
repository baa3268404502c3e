// End-to-end tests of `msa-stiffness batch`: rows against `stiffness --json`, statuses, fields,
// thread invariance of the output file, bad input.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "support/cli_runner.hpp"
#include "support/examples.hpp"

namespace msa {
namespace {

using msa::test::kCli;
using msa::test::kExamples;

class BatchCommand : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = test::scratch_directory(); }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  test::RunResult run(const std::string& arguments) const {
    return test::run_program(kCli, arguments, dir_);
  }
  std::string write(const std::string& name, const std::string& text) const {
    const std::filesystem::path path = dir_ / name;
    std::ofstream(path) << text;
    return path.string();
  }
  std::filesystem::path dir_;
};

TEST_F(BatchCommand, RowsMatchTheStiffnessCommand) {
  const std::string design = test::quoted(kExamples + "middle-actuated.yaml");
  // The third row is out of reach of leg 1 (checked with `ik`: a 90 deg tilt about y).
  const std::string poses = write("poses.csv", "z,y,x\n10,5,-5\n-20,12.5,3\n0,90,0\n7,-8,9\n");
  const std::string out = (dir_ / "out.csv").string();
  const test::RunResult r =
      run("batch " + design + " --poses " + test::quoted(poses) + " --out " + test::quoted(out));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out, "");
  EXPECT_NE(r.err.find("batch: 4 poses"), std::string::npos) << r.err;
  const std::vector<std::string> lines = test::lines_of(test::read_text(out));
  ASSERT_EQ(lines.size(), 5u);
  const std::vector<std::string> header = test::csv_cells(lines[0]);
  ASSERT_EQ(header.size(), 4u + 3u + 36u);
  EXPECT_EQ(header[4], "theta1");
  EXPECT_EQ(header[7], "K11");
  EXPECT_EQ(header[42], "K66");
  for (std::size_t row = 1; row < lines.size(); ++row) {
    const std::vector<std::string> cells = test::csv_cells(lines[row]);
    ASSERT_EQ(cells.size(), header.size()) << lines[row];
    const std::string orientation = cells[0] + "," + cells[1] + "," + cells[2];
    const test::RunResult single =
        run("stiffness " + design + " --orientation " + orientation + " --json");
    if (cells[3] != "ok") {
      EXPECT_EQ(cells[3], "unreachable");
      EXPECT_EQ(single.status, 3);
      EXPECT_EQ(cells[7], "");
      continue;
    }
    ASSERT_EQ(single.status, 0) << single.err;
    const nlohmann::json json = nlohmann::json::parse(single.out);
    double largest = 0.0;
    for (int k = 0; k < 36; ++k) {
      largest = std::max(largest, std::abs(json["K"][k / 6][k % 6].get<double>()));
    }
    for (int k = 0; k < 36; ++k) {
      // The batch kernel against the dense engine: the 1e-10 relative.
      EXPECT_NEAR(std::stod(cells[7 + k]), json["K"][k / 6][k % 6].get<double>(), 1e-10 * largest);
    }
    for (int i = 0; i < 3; ++i) {
      EXPECT_NEAR(std::stod(cells[4 + i]), json["theta_deg"][i].get<double>(), 1e-10);
    }
  }
  EXPECT_EQ(test::csv_cells(lines[3])[3], "unreachable");
}

TEST_F(BatchCommand, FieldsThreadsAndSolvers) {
  const std::string design = test::quoted(kExamples + "wrist-rehab.yaml");
  std::string text = "z,y,x\n";
  for (int k = 0; k < 300; ++k) {
    text += std::to_string(k % 40 - 20) + "," + std::to_string((k * 7) % 50 - 25) + "," +
            std::to_string((k * 13) % 30 - 15) + "\n";
  }
  const std::string poses = write("poses.csv", text);
  const std::string one = (dir_ / "one.csv").string(), two = (dir_ / "two.csv").string();
  const std::string fields =
      " --fields min-rot-stiffness,worst-force-deflection,parallel-singularity";
  ASSERT_EQ(run("batch " + design + " --poses " + poses + " --out " + one + " --threads 1" + fields)
                .status,
            0);
  ASSERT_EQ(run("batch " + design + " --poses " + poses + " --out " + two + " --threads 2" + fields)
                .status,
            0);
  const std::string a = test::read_text(one);
  EXPECT_EQ(a, test::read_text(two));  // bit-identical whatever the thread count
  const std::vector<std::string> lines = test::lines_of(a);
  ASSERT_EQ(lines.size(), 301u);
  EXPECT_EQ(lines[0], "z,y,x,status,min-rot-stiffness,worst-force-deflection,parallel-singularity");
  // dense and fast agree row by row.
  const std::string dense = (dir_ / "dense.csv").string();
  ASSERT_EQ(
      run("batch " + design + " --poses " + poses + " --out " + dense + " --solver dense" + fields)
          .status,
      0);
  const std::vector<std::string> dense_lines = test::lines_of(test::read_text(dense));
  ASSERT_EQ(dense_lines.size(), lines.size());
  int ok_rows = 0;
  for (std::size_t row = 1; row < lines.size(); ++row) {
    const auto x = test::csv_cells(lines[row]), y = test::csv_cells(dense_lines[row]);
    ASSERT_EQ(x[3], y[3]);
    ASSERT_EQ(x.size(), y.size());
    if (x[3] == "ok") {
      for (std::size_t column = 4; column < x.size(); ++column) {
        EXPECT_NEAR(std::stod(x[column]) / std::stod(y[column]), 1.0, 1e-9) << column;
      }
      ++ok_rows;
    }
  }
  EXPECT_GT(ok_rows, 0);
}

TEST_F(BatchCommand, BadInputIsReportedWithItsLocation) {
  const std::string design = test::quoted(kExamples + "wrist-rehab.yaml");
  const std::string out = (dir_ / "out.csv").string();
  const struct {
    std::string csv;
    std::string expected;
  } cases[] = {
      {"a,b,c\n1,2,3\n", ":1: expected the header 'z,y,x'"},
      {"z,y,x,z\n1,2,3,4\n", ":1: the column 'z' twice in the header"},
      {"z,y,x\n1,2,3\n1,2\n", ":3: expected three finite numbers"},
      {"z,y,x\n1,2,abc\n", ":2: expected three finite numbers"},
      {"z,y,x\n1,2,3,4\n", ":2: expected three finite numbers"},
      {"z,y,x\n1,nan,3\n", ":2: expected three finite numbers"},
  };
  for (const auto& c : cases) {
    const std::string poses = write("bad.csv", c.csv);
    const std::string line = test::expect_one_line_error(
        run("batch " + design + " --poses " + poses + " --out " + out), 2);
    EXPECT_NE(line.find(c.expected), std::string::npos) << line;
    EXPECT_FALSE(std::filesystem::exists(out)) << "no output file on error";
  }
  // Columns are found by name, in any order and case.
  const std::string swapped = write("swapped.csv", "X,y,Z\n1,2,3\n");
  const test::RunResult r = run("batch " + design + " --poses " + swapped +
                                " --out - --fields min-rot-stiffness --quiet");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(test::csv_cells(test::lines_of(r.out).at(1)).at(0), "3");
  EXPECT_EQ(test::csv_cells(test::lines_of(r.out).at(1)).at(2), "1");
  const std::string poses = write("ok.csv", "z,y,x\n0,0,0\n");
  EXPECT_NE(test::expect_one_line_error(
                run("batch " + design + " --poses " + poses + " --out " + out + " --fields Kx"), 2)
                .find("--fields"),
            std::string::npos);
  EXPECT_NE(test::expect_one_line_error(run("batch " + design + " --poses " + poses + " --out " +
                                            out + " --fields deflection"),
                                        2)
                .find("--wrench"),
            std::string::npos);
  EXPECT_NE(
      test::expect_one_line_error(run("batch " + design + " --poses missing.csv --out " + out), 2)
          .find("--poses"),
      std::string::npos);
  EXPECT_NE(test::expect_one_line_error(
                run("batch " + design + " --poses " + poses + " --out " + out + " --threads 0"), 2)
                .find("--threads"),
            std::string::npos);
}

}  // namespace
}  // namespace msa
