// End-to-end tests of the msa-stiffness binary (../shared/docs/interface.md): output on stdout,
// exactly one line on stderr on error, exit status 0 / 2 / 3.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "msa/constants.hpp"
#include "msa/elements/curved_beam.hpp"
#include "msa/io/design_yaml.hpp"
#include "msa/spm/design.hpp"
#include "msa/spm/kinematics.hpp"
#include "support/cli_runner.hpp"

namespace {
using msa::kPi;
using msa::test::kCli;
const std::string kAgileEye = std::string(MSA_SOURCE_DIR) + "/examples/agile-eye.yaml";

using msa::test::expect_one_line_error;
using msa::test::lines_of;
using msa::test::quoted;
using msa::test::RunResult;

std::string read_file(const std::filesystem::path& path) {
  return msa::test::read_text(path);
}

bool starts_with(const std::string& text, const std::string& prefix) {
  return text.compare(0, prefix.size(), prefix) == 0;
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

class CliTest : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = msa::test::scratch_directory(); }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  // Runs msa-stiffness with `arguments` (already quoted where needed) through the shell.
  RunResult run(const std::string& arguments) const {
    return msa::test::run_program(kCli, arguments, dir_);
  }

  // Writes `text` to a file of the test's directory and returns its path.
  std::string write(const std::string& name, const std::string& text) const {
    const std::filesystem::path path = dir_ / name;
    std::ofstream(path, std::ios::binary) << text;
    return path.string();
  }

  std::filesystem::path dir_;
};

std::string agile_eye_text() {
  return read_file(kAgileEye);
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) {
    text.replace(at, from.size(), to);
  }
  return text;
}

msa::Vector3d vector_of(const nlohmann::json& value) {
  EXPECT_TRUE(value.is_array() && value.size() == 3) << value.dump();
  return msa::Vector3d(value.at(0).get<double>(), value.at(1).get<double>(),
                       value.at(2).get<double>());
}

void expect_vector_near(const msa::Vector3d& actual, const msa::Vector3d& expected,
                        double tolerance) {
  EXPECT_LT((actual - expected).norm(), tolerance)
      << "actual " << actual.transpose() << "\nexpected " << expected.transpose();
}

// Checks the JSON of `link --link NAME --json` against the library for the same design:
// the compliance entry by entry (1e-12 relative), and the frame: orthonormal, right-handed, e2
// the outward radial at the tip, e1 the tangent pointing back along the arc toward `clamped`.
void check_link_json(const nlohmann::json& doc, const msa::Matrix6d& expected,
                     const msa::Vector3d& tip_direction, const msa::Vector3d& clamped_direction,
                     double radius) {
  ASSERT_TRUE(doc.contains("compliance"));
  const nlohmann::json& C = doc["compliance"];
  ASSERT_TRUE(C.is_array());
  ASSERT_EQ(C.size(), 6u);
  for (int r = 0; r < 6; ++r) {
    ASSERT_TRUE(C[r].is_array());
    ASSERT_EQ(C[r].size(), 6u);
    for (int c = 0; c < 6; ++c) {
      const double value = C[r][c].get<double>();
      EXPECT_NEAR(value, expected(r, c), 1e-12 * std::abs(expected(r, c)))
          << "entry (" << r << ", " << c << ")";
    }
  }
  // The compliance is not trivially zero: its diagonal is positive.
  for (int i = 0; i < 6; ++i) {
    EXPECT_GT(C[i][i].get<double>(), 0.0);
  }

  ASSERT_TRUE(doc.contains("frame"));
  const msa::Vector3d e1 = vector_of(doc["frame"]["e1"]);
  const msa::Vector3d e2 = vector_of(doc["frame"]["e2"]);
  const msa::Vector3d e3 = vector_of(doc["frame"]["e3"]);
  EXPECT_NEAR(e1.norm(), 1.0, 1e-12);
  EXPECT_NEAR(e2.norm(), 1.0, 1e-12);
  EXPECT_NEAR(e3.norm(), 1.0, 1e-12);
  EXPECT_NEAR(e1.dot(e2), 0.0, 1e-12);
  EXPECT_NEAR(e1.dot(e3), 0.0, 1e-12);
  EXPECT_NEAR(e2.dot(e3), 0.0, 1e-12);
  expect_vector_near(e1.cross(e2), e3, 1e-12);  // right-handed
  expect_vector_near(e2, tip_direction.normalized(), 1e-12);
  const msa::Vector3d toward_clamped =
      (clamped_direction - clamped_direction.dot(tip_direction) * tip_direction).normalized();
  expect_vector_near(e1, toward_clamped, 1e-12);
  ASSERT_TRUE(doc.contains("tip_point"));
  expect_vector_near(vector_of(doc["tip_point"]), radius * tip_direction, 1e-14);
}

// ------------------------------------------------------------------------------------------------

TEST_F(CliTest, LinkProximalJson) {
  const RunResult r = run("link " + quoted(kAgileEye) + " --link proximal --json");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.err, "");
  nlohmann::json doc;
  ASSERT_NO_THROW(doc = nlohmann::json::parse(r.out)) << r.out;
  EXPECT_EQ(doc.value("link", ""), "proximal");
  EXPECT_EQ(doc.value("design", ""), "agile-eye-like");

  const msa::spm::Design design = msa::io::load_design(kAgileEye);
  const msa::Matrix6d expected = msa::curved_beam_tip_compliance(msa::spm::proximal_beam(design));
  // Leg 1 at home in mode '+': theta_1 = -90 deg (the check value of spm-convention.md).
  const std::optional<double> theta =
      msa::spm::leg_inverse_kinematics(design, 0, msa::Matrix3d::Identity(), +1);
  ASSERT_TRUE(theta.has_value());
  EXPECT_NEAR(*theta, -kPi / 2.0, 1e-9);
  const msa::Vector3d w1 = msa::spm::intermediate_axis(design, 0, *theta);
  const msa::Vector3d u1 = msa::spm::leg_axes(design, 0).u;
  // u_1 = [sin beta1, 0, -cos beta1] (spm-convention.md), written out independently.
  expect_vector_near(u1, msa::Vector3d(std::sin(design.beta1), 0.0, -std::cos(design.beta1)),
                     1e-15);
  check_link_json(doc, expected, w1, u1, design.proximal.radius);
  // alpha1 = 90 deg: the tangent at w_1 toward u_1 is u_1 itself.
  expect_vector_near(vector_of(doc["frame"]["e1"]), u1, 1e-12);
}

TEST_F(CliTest, LinkDistalJson) {
  const RunResult r = run("link " + quoted(kAgileEye) + " --link distal --json");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.err, "");
  nlohmann::json doc;
  ASSERT_NO_THROW(doc = nlohmann::json::parse(r.out)) << r.out;
  EXPECT_EQ(doc.value("link", ""), "distal");

  const msa::spm::Design design = msa::io::load_design(kAgileEye);
  const msa::Matrix6d expected = msa::curved_beam_tip_compliance(msa::spm::distal_beam(design));
  const std::optional<double> theta =
      msa::spm::leg_inverse_kinematics(design, 0, msa::Matrix3d::Identity(), +1);
  ASSERT_TRUE(theta.has_value());
  const msa::Vector3d w1 = msa::spm::intermediate_axis(design, 0, *theta);
  // v_1 at home = v_1^P = [sin beta2, 0, cos beta2].
  const msa::Vector3d v1(std::sin(design.beta2), 0.0, std::cos(design.beta2));
  EXPECT_NEAR(w1.dot(v1), std::cos(design.alpha2), 1e-12);  // the leg closes
  check_link_json(doc, expected, v1, w1, design.distal.radius);
}

TEST_F(CliTest, LinkOfAnotherDesignFollowsTheFile) {
  // A design with different links: the JSON must follow the file, not the example.
  std::string text = replaced(agile_eye_text(), "alpha1: 90", "alpha1: 70");
  text = replaced(text, "  radius: 0.12", "  radius: 0.15");
  text = replaced(text, "beam_theory: timoshenko", "beam_theory: euler-bernoulli");
  const std::string path = write("other.yaml", text);
  const RunResult r = run("link " + quoted(path) + " --link proximal --json");
  ASSERT_EQ(r.status, 0) << r.err;
  nlohmann::json doc;
  ASSERT_NO_THROW(doc = nlohmann::json::parse(r.out)) << r.out;
  const msa::spm::Design design = msa::io::load_design(path);
  ASSERT_NEAR(design.alpha1, 70.0 * kPi / 180.0, 1e-15);
  ASSERT_EQ(design.proximal.radius, 0.15);
  const msa::Matrix6d expected = msa::curved_beam_tip_compliance(msa::spm::proximal_beam(design));
  const std::optional<double> theta =
      msa::spm::leg_inverse_kinematics(design, 0, msa::Matrix3d::Identity(), +1);
  ASSERT_TRUE(theta.has_value());
  const msa::Vector3d w1 = msa::spm::intermediate_axis(design, 0, *theta);
  const msa::Vector3d u1 = msa::spm::leg_axes(design, 0).u;
  EXPECT_NEAR(u1.dot(w1), std::cos(design.alpha1), 1e-12);
  check_link_json(doc, expected, w1, u1, 0.15);
  EXPECT_EQ(doc.value("beam_theory", ""), "euler-bernoulli");
}

TEST_F(CliTest, LinkTable) {
  const RunResult r = run("link " + quoted(kAgileEye) + " --link proximal");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.err, "");
  EXPECT_TRUE(contains(r.out, "Tip frame")) << r.out;
  EXPECT_TRUE(contains(r.out, "e1")) << r.out;
  EXPECT_TRUE(contains(r.out, "e2")) << r.out;
  EXPECT_TRUE(contains(r.out, "e3")) << r.out;
  EXPECT_TRUE(contains(r.out, "agile-eye-like")) << r.out;
  EXPECT_TRUE(contains(r.out, "proximal")) << r.out;
  EXPECT_TRUE(contains(r.out, "m/N")) << r.out;  // units
  // Not JSON.
  EXPECT_FALSE(nlohmann::json::accept(r.out));

  const RunResult distal = run("link " + quoted(kAgileEye) + " --link distal");
  ASSERT_EQ(distal.status, 0) << distal.err;
  EXPECT_TRUE(contains(distal.out, "distal")) << distal.out;
  EXPECT_TRUE(contains(distal.out, "Tip frame")) << distal.out;
  EXPECT_NE(distal.out, r.out);
}

TEST_F(CliTest, BadLinkValue) {
  const std::string line =
      expect_one_line_error(run("link " + quoted(kAgileEye) + " --link foo"), 2);
  EXPECT_TRUE(contains(line, "--link")) << line;
  EXPECT_TRUE(contains(line, "foo")) << line;
  EXPECT_TRUE(contains(line, "proximal")) << line;  // what was expected
}

TEST_F(CliTest, MissingLinkFlag) {
  const std::string line = expect_one_line_error(run("link " + quoted(kAgileEye)), 2);
  EXPECT_TRUE(contains(line, "--link")) << line;
  const std::string json = expect_one_line_error(run("link " + quoted(kAgileEye) + " --json"), 2);
  EXPECT_TRUE(contains(json, "--link")) << json;
}

TEST_F(CliTest, MissingDesign) {
  const std::string line = expect_one_line_error(run("link --link proximal"), 2);
  EXPECT_TRUE(contains(line, "DESIGN")) << line;
}

TEST_F(CliTest, UnknownFlag) {
  // A misspelt flag must be named, also when it leaves a required flag missing.
  const std::string line =
      expect_one_line_error(run("link " + quoted(kAgileEye) + " --lnk proximal"), 2);
  EXPECT_TRUE(contains(line, "--lnk")) << line;
  const std::string extra =
      expect_one_line_error(run("link " + quoted(kAgileEye) + " --link proximal --lnk x"), 2);
  EXPECT_TRUE(contains(extra, "--lnk")) << extra;
  const std::string json =
      expect_one_line_error(run("link " + quoted(kAgileEye) + " --link proximal --jsn"), 2);
  EXPECT_TRUE(contains(json, "--jsn")) << json;
}

TEST_F(CliTest, NoSubcommand) {
  const std::string line = expect_one_line_error(run(""), 2);
  EXPECT_TRUE(contains(line, "subcommand")) << line;
}

TEST_F(CliTest, UnknownSubcommand) {
  const std::string line = expect_one_line_error(run("frobnicate " + quoted(kAgileEye)), 2);
  EXPECT_TRUE(contains(line, "frobnicate")) << line;
  const std::string misspelt =
      expect_one_line_error(run("lnk " + quoted(kAgileEye) + " --link proximal"), 2);
  EXPECT_TRUE(contains(misspelt, "lnk")) << misspelt;
}

TEST_F(CliTest, DesignWithUnknownKey) {
  const std::string text = replaced(agile_eye_text(), "angles:", "angels:");
  const std::string path = write("unknown-key.yaml", text);
  for (const char* json : {"", " --json"}) {
    SCOPED_TRACE(json);
    const std::string line =
        expect_one_line_error(run("link " + quoted(path) + " --link proximal" + json), 2);
    // The line of 'angels:' in the example (after its 4 comment and name/legs lines).
    const std::size_t at = text.find("angels:");
    const auto line_number = std::count(text.begin(), text.begin() + at, '\n') + 1;
    const std::string prefix = path + ":" + std::to_string(line_number) + ":1: key 'angels': ";
    EXPECT_TRUE(starts_with(line, prefix)) << line << "\nexpected prefix: " << prefix;
    EXPECT_TRUE(contains(line, "did you mean 'angles'?")) << line;
  }
}

TEST_F(CliTest, DesignWithBadValue) {
  const std::string text = replaced(agile_eye_text(), "  radius: 0.12   ", "  radius: -0.12  ");
  const std::string path = write("bad-value.yaml", text);
  const std::string line = expect_one_line_error(run("link " + quoted(path) + " --link distal"), 2);
  const std::size_t at = text.find("-0.12");
  const auto line_number = std::count(text.begin(), text.begin() + at, '\n') + 1;
  const std::size_t column = at - text.rfind('\n', at);
  const std::string prefix = path + ":" + std::to_string(line_number) + ":" +
                             std::to_string(column) + ": key 'proximal.radius': ";
  EXPECT_TRUE(starts_with(line, prefix)) << line << "\nexpected prefix: " << prefix;
  EXPECT_TRUE(contains(line, "expected a value in [0.0001, 1000] m")) << line;

  const std::string bad_nu =
      write("bad-nu.yaml", replaced(agile_eye_text(), "nu: 0.33}", "nu: 0.6}"));
  const std::string nu_line =
      expect_one_line_error(run("link " + quoted(bad_nu) + " --link proximal --json"), 2);
  EXPECT_TRUE(starts_with(nu_line, bad_nu + ":")) << nu_line;
  EXPECT_TRUE(contains(nu_line, "key 'proximal.material.nu'")) << nu_line;
  // The value as written in the file, not the 17 digits of the nearest double.
  EXPECT_TRUE(contains(nu_line, "got 0.6")) << nu_line;
  EXPECT_FALSE(contains(nu_line, "0.5999")) << nu_line;
}

TEST_F(CliTest, MalformedAndEmptyDesign) {
  const std::string malformed =
      write("malformed.yaml", replaced(agile_eye_text(), "nu: 0.33}", "nu: 0.33"));
  const std::string line =
      expect_one_line_error(run("link " + quoted(malformed) + " --link proximal"), 2);
  EXPECT_TRUE(starts_with(line, malformed + ":")) << line;
  const std::string empty = write("empty.yaml", "");
  const std::string empty_line =
      expect_one_line_error(run("link " + quoted(empty) + " --link proximal"), 2);
  EXPECT_TRUE(contains(empty_line, empty)) << empty_line;
  EXPECT_TRUE(contains(empty_line, "empty")) << empty_line;
}

TEST_F(CliTest, MissingDesignFile) {
  const std::string path = (dir_ / "no-such-design.yaml").string();
  const std::string line =
      expect_one_line_error(run("link " + quoted(path) + " --link proximal"), 2);
  EXPECT_TRUE(contains(line, path)) << line;
  const std::string json =
      expect_one_line_error(run("link " + quoted(path) + " --link proximal --json"), 2);
  EXPECT_TRUE(contains(json, path)) << json;
}

TEST_F(CliTest, Help) {
  const RunResult r = run("--help");
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(contains(r.out, "SI units")) << r.out;
  EXPECT_TRUE(contains(r.out, "degrees")) << r.out;
  EXPECT_TRUE(contains(r.out, "link")) << r.out;
  const RunResult link = run("link --help");
  EXPECT_EQ(link.status, 0) << link.err;
  EXPECT_TRUE(contains(link.out, "--link")) << link.out;
  EXPECT_TRUE(contains(link.out, "m/N")) << link.out;
}

TEST_F(CliTest, LegThatCannotReachHomeExitsWithThree) {
  // alpha1 = alpha2 = 10 deg cannot span the 60 deg between u_1 and v_1 (beta1 = beta2 = 60 deg).
  std::string text = agile_eye_text();
  text = replaced(text, "alpha1: 90", "alpha1: 10");
  text = replaced(text, "alpha2: 90", "alpha2: 10");
  text = replaced(text, "beta1: 54.7356103", "beta1: 60");
  text = replaced(text, "beta2: 54.7356103", "beta2: 60");
  const std::string path = write("unreachable.yaml", text);
  const msa::spm::Design design = msa::io::load_design(path);
  ASSERT_FALSE(msa::spm::leg_inverse_kinematics(design, 0, msa::Matrix3d::Identity(), +1));
  ASSERT_FALSE(msa::spm::leg_inverse_kinematics(design, 0, msa::Matrix3d::Identity(), -1));
  for (const char* link : {"proximal", "distal"}) {
    SCOPED_TRACE(link);
    const std::string line =
        expect_one_line_error(run("link " + quoted(path) + " --link " + link + " --json"), 3);
    EXPECT_TRUE(contains(line, "leg 1")) << line;
    EXPECT_TRUE(contains(line, "reach")) << line;
  }
}

}  // namespace
