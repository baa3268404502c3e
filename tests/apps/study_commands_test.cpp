// sweep, optimize and compare from the command line (docs/design-studies.md): the files they
// write, the optimum re-checked by `map` on a finer grid and by `fea` (CalculiX), exit statuses.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "support/cli_runner.hpp"
#include "support/examples.hpp"

namespace msa {
namespace {

using msa::test::kCli;
using msa::test::kExamples;

// The default design over a coarse patch of the wrist's range, alpha1 and the proximal depth free.
std::string small_study(const std::string& constraints, const std::string& extra = "") {
  return "design: " + kExamples + "wrist-rehab.yaml\n" +
         "workspace: {grid: \"y:-30:30:5,x:-20:20:3\"}\n"
         "mode: \"+++\"\n"
         "point: tool\n"
         "variables:\n"
         "  angles.alpha1: [40, 80]\n"
         "  proximal.section.radial: [6 mm, 20 mm]\n"
         "objectives:\n"
         "  - {maximize: effective-rot-stiffness, over: min}\n"
         "constraints:\n" +
         constraints + "sweep: {method: grid, points: 4}\noptimize: {evaluations: 300}\n" + extra;
}

const std::string kConstraints =
    "  - {index: reachable, min: 1.0}\n"
    "  - {index: parallel-singularity, over: min, min: 0.2}\n"
    "  - {index: mass, max: 0.16 kg}\n";

std::filesystem::path write(const std::filesystem::path& path, const std::string& text) {
  std::ofstream(path) << text;
  return path;
}

bool is_png(const std::filesystem::path& path) {
  const std::string text = test::read_text(path);
  return text.size() > 1000 && text.compare(1, 3, "PNG") == 0;
}

TEST(SweepCommand, WritesTheDesignsTheirPictureAndTheBest) {
  const auto dir = test::scratch_directory();
  const auto study = write(dir / "s.yaml", small_study(kConstraints));
  const test::RunResult r = test::run_program(
      kCli, "sweep " + study.string() + " --out " + (dir / "out").string() + " --json --top 3",
      dir);
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["designs"], 16);
  ASSERT_FALSE(j["best"].empty());
  EXPECT_LE(j["best"].size(), 3u);
  const auto lines = test::lines_of(test::read_text(dir / "out" / "designs.csv"));
  ASSERT_EQ(lines.size(), 17u);
  const std::vector<std::string> header = test::csv_cells(lines[0]);
  for (const char* column :
       {"angles.alpha1", "proximal.section.radial", "mode", "effective-rot-stiffness:min",
        "reachable", "mass", "margin:parallel-singularity:min", "feasible", "worst_y"}) {
    EXPECT_NE(std::find(header.begin(), header.end(), column), header.end()) << column;
  }
  // The best listed first is the best row of the file.
  double best = 0.0;
  const auto column = [&](const char* name) {
    return static_cast<std::size_t>(std::find(header.begin(), header.end(), name) - header.begin());
  };
  for (std::size_t k = 1; k < lines.size(); ++k) {
    const auto cells = test::csv_cells(lines[k]);
    if (cells[column("feasible")] == "1") {
      best = std::max(best, std::stod(cells[column("effective-rot-stiffness:min")]));
    }
  }
  EXPECT_DOUBLE_EQ(j["best"][0]["objectives"][0]["value"].get<double>(), best);
  EXPECT_TRUE(is_png(dir / "out" / "sweep.png"));
  EXPECT_TRUE(std::filesystem::exists(dir / "out" / "sweep.json"));
}

TEST(OptimizeCommand, TheOptimumIsADesignFileWhoseConstraintsHoldOnAFinerGrid) {
  const auto dir = test::scratch_directory();
  const auto study = write(dir / "s.yaml", small_study(kConstraints));
  const test::RunResult r = test::run_program(
      kCli, "optimize " + study.string() + " --out " + (dir / "out").string() + " --seed 2", dir);
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json report = nlohmann::json::parse(test::read_text(dir / "out" / "report.json"));
  for (const char* key : {"variables", "choices", "mode", "objectives", "constraints", "feasible",
                          "evaluations", "seconds", "seed", "command_line", "version"}) {
    EXPECT_TRUE(report.contains(key)) << key;
  }
  EXPECT_EQ(report["seed"], 2);
  EXPECT_TRUE(report["feasible"].get<bool>());
  for (const auto& c : report["constraints"]) {
    EXPECT_TRUE(c["ok"].get<bool>()) << c.dump();
    EXPECT_GE(c["margin"].get<double>(), 0.0);
  }
  for (const char* file :
       {"best.yaml", "evaluations.csv", "convergence.png", "best-map.csv", "best-map.png"}) {
    EXPECT_TRUE(std::filesystem::exists(dir / "out" / file)) << file;
  }
  EXPECT_TRUE(is_png(dir / "out" / "convergence.png"));
  // Re-evaluated by `map` on a grid twice as fine: every cell reachable and not singular, the
  // smallest parallel-singularity measure above the limit.
  const std::string mode = report["mode"];
  const test::RunResult map = test::run_program(
      kCli,
      "map " + (dir / "out" / "best.yaml").string() + " --grid y:-30:30:9,x:-20:20:5 --mode " +
          mode + " --index parallel-singularity,effective-rot-stiffness --point tool --out " +
          (dir / "fine").string() + " --quiet",
      dir);
  ASSERT_EQ(map.status, 0) << map.err;
  const auto lines = test::lines_of(test::read_text(dir / "fine.csv"));
  ASSERT_EQ(lines.size(), 1u + 45u);
  double smallest = 1.0;
  for (std::size_t k = 1; k < lines.size(); ++k) {
    const auto cells = test::csv_cells(lines[k]);
    ASSERT_EQ(cells[3], "ok") << lines[k];
    smallest = std::min(smallest, std::stod(cells[4]));
  }
  EXPECT_GE(smallest, 0.2);
  // Every command accepts best.yaml.
  const test::RunResult stiffness = test::run_program(
      kCli,
      "stiffness " + (dir / "out" / "best.yaml").string() + " --orientation 0,10,5 --mode " + mode,
      dir);
  EXPECT_EQ(stiffness.status, 0) << stiffness.err;
}

TEST(OptimizeCommand, TheOptimumAtItsWeakestPoseAgreesWithCalculix) {
  const auto dir = test::scratch_directory();
  const auto study = write(dir / "s.yaml", small_study(kConstraints));
  const test::RunResult r =
      test::run_program(kCli,
                        "optimize " + study.string() + " --out " + (dir / "out").string() +
                            " --json --quiet --evaluations 150",
                        dir);
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json report = nlohmann::json::parse(test::read_text(dir / "out" / "report.json"));
  const auto& pose = report["worst_pose_zyx_deg"];
  ASSERT_EQ(pose.size(), 3u);
  const std::string orientation = std::to_string(pose[0].get<double>()) + "," +
                                  std::to_string(pose[1].get<double>()) + "," +
                                  std::to_string(pose[2].get<double>());
  const test::RunResult fea = test::run_program(
      kCli,
      "fea " + (dir / "out" / "best.yaml").string() + " --orientation " + orientation + " --mode " +
          report["mode"].get<std::string>() + " --json --out " + (dir / "fea").string(),
      dir);
  ASSERT_EQ(fea.status, 0) << fea.err;
  const nlohmann::json f = nlohmann::json::parse(fea.out);
  // docs/validation.md: the solid model is 1 to 5 % stiffer than the beam model at the default
  // mesh (rigid joint bodies, no warping at the link ends); the same bar here.
  for (const char* block : {"translational_eigenvalues", "rotational_eigenvalues"}) {
    for (const auto& d : f["difference"][block]) {
      EXPECT_LT(std::abs(d.get<double>()), 0.05) << block;
    }
  }
}

// Issue 27, item 7: best.yaml keeps the optimum's working mode (here the study's "---"), so that
// `stiffness best.yaml` without --mode gives the optimum's objective at its weakest pose (the CLI's
// one-pose solve against the study's batch kernel), and --mode still overrides it.
TEST(OptimizeCommand, BestYamlKeepsTheOptimumsWorkingMode) {
  const auto dir = test::scratch_directory();
  const auto study =
      write(dir / "s.yaml", "design: " + kExamples + "wrist-rehab.yaml\n" +
                                "workspace: {grid: \"y:-30:30:5,x:-20:20:3\"}\n"
                                "mode: \"---\"\n"
                                "variables:\n  angles.alpha1: [40, 80]\n"
                                "objectives:\n"
                                "  - {maximize: effective-rot-stiffness, over: min}\n"
                                "optimize: {evaluations: 30}\n");
  const test::RunResult r = test::run_program(
      kCli, "optimize " + study.string() + " --out " + (dir / "out").string() + " --quiet", dir);
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json report = nlohmann::json::parse(test::read_text(dir / "out" / "report.json"));
  ASSERT_EQ(report["mode"], "---");
  const std::string best = (dir / "out" / "best.yaml").string();
  EXPECT_NE(test::read_text(best).find("mode: \"---\""), std::string::npos);
  const auto& worst = report["worst_pose"];
  char pose[128];
  std::snprintf(pose, sizeof pose, " --orientation %.17g,%.17g,%.17g --json",
                worst[0].get<double>(), worst[1].get<double>(), worst[2].get<double>());
  const test::RunResult own = test::run_program(kCli, "stiffness " + best + pose, dir);
  ASSERT_EQ(own.status, 0) << own.err;
  const nlohmann::json k = nlohmann::json::parse(own.out);
  EXPECT_EQ(k["mode"], "---");
  const double objective = report["objectives"][0]["value"].get<double>();
  // The pose goes through 17 digits and deg -> rad; the fast solver and the batch kernel agree to
  // ~1e-12.
  EXPECT_NEAR(k["indices"]["effective-rot-stiffness"].get<double>(), objective, 1e-9 * objective);
  const test::RunResult other =
      test::run_program(kCli, "stiffness " + best + pose + " --mode +++", dir);
  ASSERT_EQ(other.status, 0) << other.err;
  EXPECT_EQ(nlohmann::json::parse(other.out)["mode"], "+++");
}

TEST(OptimizeCommand, NoFeasibleDesignExitsThreeNamingTheConstraint) {
  const auto dir = test::scratch_directory();
  const auto study = write(dir / "s.yaml", small_study("  - {index: mass, max: 0.01 kg}\n"));
  const test::RunResult r = test::run_program(
      kCli, "optimize " + study.string() + " --out " + (dir / "out").string() + " --quiet", dir);
  const std::string line = test::expect_one_line_error(r, 3);
  EXPECT_NE(line.find("misses constraint 'mass' 0.111"), std::string::npos)
      << line;  // 40 deg, 6 mm
  EXPECT_FALSE(std::filesystem::exists(dir / "out" / "best.yaml"));
  const nlohmann::json report = nlohmann::json::parse(test::read_text(dir / "out" / "report.json"));
  EXPECT_FALSE(report["feasible"].get<bool>());
  EXPECT_EQ(report["unmet_constraint"], "mass");
}

// Issue 27, item 9: the least violating design's every unmet constraint, with its value and its
// limit, in the message, report.json (`violations`) and evaluations.csv (`violated`, joined by
// ';'); checked against the margins the CSV writes (an independent column: value - limit).
TEST(OptimizeCommand, NoFeasibleDesignNamesEveryConstraintTheLeastViolatingMisses) {
  const auto dir = test::scratch_directory();
  const auto study =
      write(dir / "s.yaml", test::with(small_study("  - {index: mass, max: 0.01 kg}\n"
                                                   "  - {index: parallel-singularity, over: "
                                                   "min, min: 0.99}\n"
                                                   "  - {index: reachable, min: 0.5}\n",
                                                   ""),
                                       "evaluations: 300", "evaluations: 60"));
  const test::RunResult r = test::run_program(
      kCli, "optimize " + study.string() + " --out " + (dir / "out").string() + " --quiet", dir);
  const std::string line = test::expect_one_line_error(r, 3);
  EXPECT_NE(line.find("misses 2 constraints: 'mass' 0.11"), std::string::npos) << line;
  EXPECT_NE(line.find(" kg (max 0.01 kg), 'parallel-singularity:min' 0.8"), std::string::npos)
      << line;
  EXPECT_EQ(line.find("'reachable'"), std::string::npos) << line;  // met
  const nlohmann::json report = nlohmann::json::parse(test::read_text(dir / "out" / "report.json"));
  ASSERT_EQ(report["violations"].size(), 2u) << report["violations"].dump();
  for (const auto& v : report["violations"]) {
    // Each listed value is the design's value of that constraint and misses its limit.
    bool found = false;
    for (const auto& c : report["constraints"]) {
      if (c["name"] == v["constraint"]) {
        found = true;
        EXPECT_EQ(c["value"], v["value"]);
        EXPECT_FALSE(c["ok"].get<bool>());
        EXPECT_EQ(c[v["bound"].get<std::string>()], v["limit"]);
      }
    }
    EXPECT_TRUE(found) << v.dump();
  }
  EXPECT_FALSE(report.contains("violated"));  // only records carry the first one
  EXPECT_EQ(report["unmet_constraint"], "mass");
  const auto lines = test::lines_of(test::read_text(dir / "out" / "evaluations.csv"));
  const std::vector<std::string> header = test::csv_cells(lines.at(0));
  const auto at = [&](const std::string& name) {
    return static_cast<std::size_t>(std::find(header.begin(), header.end(), name) - header.begin());
  };
  for (std::size_t k = 1; k < lines.size(); ++k) {
    const std::vector<std::string> cells = test::csv_cells(lines[k]);
    if (!cells[at("error")].empty()) {
      continue;
    }
    std::string expected;
    for (const char* name : {"mass", "parallel-singularity:min", "reachable"}) {
      const std::string margin = cells[at(std::string("margin:") + name)];
      if (margin.empty() || std::stod(margin) < 0.0) {
        expected += (expected.empty() ? "" : ";") + std::string(name);
      }
    }
    EXPECT_EQ(cells[at("violated")], expected) << lines[k];
  }
}

// Issue 27, item 8: the base design's state beside the optimum, on stdout and in report.json's
// `baseline` (here 0.136 kg against a 0.12 kg limit; lighter designs are feasible).
TEST(OptimizeCommand, SaysWhetherTheBaseDesignIsFeasible) {
  const auto dir = test::scratch_directory();
  const auto study =
      write(dir / "s.yaml", test::with(small_study("  - {index: mass, max: 0.12 kg}\n"),
                                       "evaluations: 300", "evaluations: 40"));
  const test::RunResult r = test::run_program(
      kCli, "optimize " + study.string() + " --out " + (dir / "out").string() + " --quiet", dir);
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json report = nlohmann::json::parse(test::read_text(dir / "out" / "report.json"));
  const nlohmann::json& base = report["baseline"];
  EXPECT_FALSE(base["feasible"].get<bool>());
  EXPECT_EQ(base["violated"], "mass");
  ASSERT_EQ(base["violations"].size(), 1u);
  EXPECT_EQ(base["violations"][0]["limit"], 0.12);
  EXPECT_EQ(base["violations"][0]["value"], base["constraints"][0]["value"]);
  EXPECT_GT(base["violations"][0]["value"].get<double>(), 0.12);
  EXPECT_NE(r.out.find("the base design is infeasible: 'mass' 0.136"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find(" kg (max 0.12 kg)\n"), std::string::npos) << r.out;
  EXPECT_TRUE(report["violations"].empty());  // the optimum meets every constraint
  // A study the base design passes says so.
  const auto loose =
      write(dir / "loose.yaml", test::with(small_study("  - {index: mass, max: 0.2 kg}\n"),
                                           "evaluations: 300", "evaluations: 40"));
  const test::RunResult ok = test::run_program(
      kCli, "optimize " + loose.string() + " --out " + (dir / "loose").string() + " --quiet", dir);
  ASSERT_EQ(ok.status, 0) << ok.err;
  EXPECT_NE(ok.out.find("the base design is feasible\n"), std::string::npos) << ok.out;
}

// A budget too small to beat the base design (60 evaluations over two angles, a review's
// case): the run says so rather than pass best.yaml off as an improvement; the numbers it
// compares are the ones it prints (the optimum's value below the base design's).
TEST(OptimizeCommand, SaysWhenTheBaseDesignIsBetterThanTheBestFound) {
  const auto dir = test::scratch_directory();
  const auto study =
      write(dir / "s.yaml", "design: " + kExamples + "wrist-rehab.yaml\n" +
                                "workspace: {grid: \"y:-40:40:9,x:-20:30:6\"}\n"
                                "mode: any\npoint: tool\nsingularity_threshold: 0.05\n"
                                "variables:\n  angles.alpha1: [30, 90]\n"
                                "  angles.beta2: [60, 110]\n"
                                "constraints:\n  - {index: reachable, min: 0.95}\n"
                                "objectives:\n  - {maximize: effective-rot-stiffness, over: min}\n"
                                "optimize: {seed: 1, evaluations: 60}\n");
  const test::RunResult r = test::run_program(
      kCli, "optimize " + study.string() + " --out " + (dir / "out").string() + " --quiet", dir);
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json report = nlohmann::json::parse(test::read_text(dir / "out" / "report.json"));
  ASSERT_TRUE(report["baseline"]["feasible"].get<bool>());
  ASSERT_LT(report["objectives"][0]["value"].get<double>(),
            report["baseline"]["objectives"][0]["value"].get<double>());
  EXPECT_NE(r.out.find("the base design is better than the best found: best.yaml is not an "
                       "improvement; raise --evaluations (now 60)\n"),
            std::string::npos)
      << r.out;
}

// Issue 27, item 11: before a sweep or an optimisation, an estimate from a timed pilot (one
// design per thread, or the base design), a refusal naming --force above the limit (lowered here
// by MSA_ESTIMATE_LIMIT_SECONDS: no design takes a nanosecond), and --progress in a log.
TEST(StudyCommands, LongRunsAreEstimatedAndRefusedWithoutForce) {
  const auto dir = test::scratch_directory();
  const auto study = write(
      dir / "s.yaml", test::with(small_study(kConstraints), "evaluations: 300", "evaluations: 30"));
  // Pictures by a stand-in interpreter writing a PNG signature to its last argument (as in
  // cli_property_test.cpp): their own tests cover them; this keeps the six runs near a second.
  const std::filesystem::path stub = dir / "python-stub";
  std::ofstream(stub)
      << "#!/bin/sh\nfor a; do last=$a; done\nprintf '\\211PNG\\r\\n' > \"$last\"\n";
  std::filesystem::permissions(stub, std::filesystem::perms::owner_all);
  const std::string cli =
      "MSA_STIFFNESS_PYTHON=" + test::quoted(stub.string()) + " " + test::quoted(kCli);
  const std::string limited = "MSA_ESTIMATE_LIMIT_SECONDS=1e-9 " + cli;
  for (const char* command : {"sweep", "optimize"}) {
    SCOPED_TRACE(command);
    const std::string out = (dir / command).string();
    const std::string args = std::string(command) + " " + study.string() + " --out " + out;
    const test::RunResult refused =
        test::run_program("env", limited + " " + args + " --quiet", dir);
    const std::string line = test::expect_one_line_error(refused, 2);
    EXPECT_NE(line.find("--force: the " + std::string(command) + " of "), std::string::npos)
        << line;
    EXPECT_NE(line.find(" x 15 poses would take about "), std::string::npos) << line;  // 5 x 3
    EXPECT_FALSE(std::filesystem::exists(out));  // nothing started, the directory it made gone
    const test::RunResult forced =
        test::run_program("env", limited + " " + args + " --force --progress", dir);
    ASSERT_EQ(forced.status, 0) << forced.err;
    const std::string count = std::string(command) == "sweep" ? "16 designs" : "30 evaluations";
    EXPECT_NE(forced.err.find(std::string(command) + ": " + count + " x 15 poses: about "),
              std::string::npos)
        << forced.err;
    EXPECT_NE(forced.err.find(" threads\n"), std::string::npos) << forced.err;
    // --progress in a log (stderr is a file here): the last line says the count done.
    const std::string last = std::string(command) == "sweep" ? ": 16 / 16 designs (100.0 %)"
                                                             : ": 30 / 30 evaluations (100.0 %)";
    EXPECT_NE(forced.err.find(std::string(command) + last), std::string::npos) << forced.err;
    // Without --progress a log gets no progress line, and below the limit no --force is needed.
    const test::RunResult plain = test::run_program("env", cli + " " + args, dir);
    ASSERT_EQ(plain.status, 0) << plain.err;
    EXPECT_EQ(plain.err.find("(100.0 %)"), std::string::npos) << plain.err;
  }
  // map shares the printer: --progress in a log gives its last line.
  const test::RunResult map = test::run_program(
      "env",
      cli + " map " + kExamples + "wrist-rehab.yaml --grid y:-30:30:5,x:-20:20:3 --index " +
          "effective-rot-stiffness --out " + (dir / "map").string() + " --progress",
      dir);
  ASSERT_EQ(map.status, 0) << map.err;
  EXPECT_NE(map.err.find("map: 15 / 15 cells (100.0 %)"), std::string::npos) << map.err;
}

TEST(StudyCommands, BadStudiesAndOutputsAreRefused) {
  const auto dir = test::scratch_directory();
  const auto bad = write(dir / "bad.yaml", small_study(kConstraints, "colour: blue\n"));
  const std::string line = test::expect_one_line_error(
      test::run_program(kCli, "sweep " + bad.string() + " --out " + (dir / "out").string(), dir),
      2);
  EXPECT_NE(line.find("bad.yaml:16:1: key 'colour': unknown key"), std::string::npos) << line;
  const auto good = write(dir / "good.yaml", small_study(kConstraints));
  write(dir / "afile", "x");
  test::expect_one_line_error(
      test::run_program(
          kCli, "optimize " + good.string() + " --out " + (dir / "afile" / "sub").string(), dir),
      4);
  test::expect_one_line_error(
      test::run_program(
          kCli, "sweep " + good.string() + " --out " + (dir / "out").string() + " --threads 0",
          dir),
      2);
}

// The planar robot's study (examples/planar-study.yaml) end to end: sweep and optimize write their
// files with the planar coordinates (worst_x, worst_y, worst_phi; no Euler angles), and the
// optimum's best.yaml, in the optimum's own working mode, gives through `stiffness` the optimum's
// objective at its weakest pose (an independent path: the CLI's dense solve of one pose against
// the study's batch evaluation) and through `fea` (CalculiX) a K_C within the validation bar.
TEST(PlanarStudyCommands, SweepAndOptimizeTheMachiningRobot) {
  const auto dir = test::scratch_directory();
  // The example as it is; under the sanitizers (MSA_SANITIZED: each pose ~10 times slower) with
  // 8 samples instead of 40 and 100 evaluations instead of 400: the same code paths.
  const bool sanitized = std::getenv("MSA_SANITIZED") != nullptr;
  const int samples = sanitized ? 8 : 40;
  const std::string example = test::read_text(kExamples + "planar-study.yaml");
  const std::string study =
      test::quoted(write(dir / "planar-study.yaml",
                         test::with(test::with(example, "design: planar-3rrr.yaml",
                                               "design: " + kExamples + "planar-3rrr.yaml"),
                                    "samples: 40", "samples: " + std::to_string(samples)))
                       .string());
  const test::RunResult sweep = test::run_program(
      kCli, "sweep " + study + " --out " + (dir / "sweep").string() + " --json --quiet", dir);
  ASSERT_EQ(sweep.status, 0) << sweep.err;
  EXPECT_EQ(nlohmann::json::parse(sweep.out)["designs"], 2 * samples);  // x 2 actuations
  const auto lines = test::lines_of(test::read_text(dir / "sweep" / "designs.csv"));
  ASSERT_EQ(lines.size(), 1u + 2u * static_cast<unsigned>(samples));
  const std::vector<std::string> header = test::csv_cells(lines[0]);
  for (const char* column :
       {"proximal.length", "distal.section.width", "actuation", "mode",
        "effective-trans-stiffness:min", "mass", "worst_x", "worst_y", "worst_phi"}) {
    EXPECT_NE(std::find(header.begin(), header.end(), column), header.end()) << column;
  }
  EXPECT_EQ(std::find(header.begin(), header.end(), "worst_z"), header.end());
  EXPECT_TRUE(is_png(dir / "sweep" / "sweep.png"));
  const nlohmann::json meta = nlohmann::json::parse(test::read_text(dir / "sweep" / "sweep.json"));
  EXPECT_EQ(meta["robot"], "planar-3rrr");
  EXPECT_EQ(meta["output_point"], "the platform centre P");
  EXPECT_EQ(meta["workspace"]["coordinates"][2]["name"], "phi");
  EXPECT_EQ(meta["workspace"]["at"][2], 15.0);
  EXPECT_FALSE(meta["workspace"].contains("at_deg"));

  const test::RunResult optimize =
      test::run_program(kCli,
                        "optimize " + study + " --out " + (dir / "opt").string() +
                            " --evaluations " + (sanitized ? "100" : "400") + " --quiet",
                        dir);
  ASSERT_EQ(optimize.status, 0) << optimize.err;
  const nlohmann::json report = nlohmann::json::parse(test::read_text(dir / "opt" / "report.json"));
  EXPECT_EQ(report["robot"], "planar-3rrr");
  EXPECT_TRUE(report["feasible"].get<bool>());
  EXPECT_FALSE(report.contains("worst_pose_zyx_deg"));
  for (const char* file : {"best.yaml", "evaluations.csv", "pareto.csv", "convergence.png",
                           "pareto.png", "best-map.csv", "best-map.png"}) {
    EXPECT_TRUE(std::filesystem::exists(dir / "opt" / file)) << file;
  }
  EXPECT_TRUE(is_png(dir / "opt" / "pareto.png"));
  EXPECT_EQ(test::lines_of(test::read_text(dir / "opt" / "best-map.csv")).size(), 1u + 121u);
  const std::string best = test::quoted((dir / "opt" / "best.yaml").string());
  EXPECT_NE(test::read_text(dir / "opt" / "best.yaml")
                .find("mode: \"" + report["mode"].get<std::string>() + "\""),
            std::string::npos);
  const auto& worst = report["worst_pose"];  // x, y in m, phi in deg
  ASSERT_EQ(worst.size(), 3u);
  char pose[128];
  std::snprintf(pose, sizeof pose, " --pose %.17g,%.17g,%.17g", worst[0].get<double>(),
                worst[1].get<double>(), worst[2].get<double>());
  const test::RunResult stiffness =
      test::run_program(kCli, "stiffness " + best + pose + " --solver dense --json", dir);
  ASSERT_EQ(stiffness.status, 0) << stiffness.err;
  const nlohmann::json k = nlohmann::json::parse(stiffness.out);
  EXPECT_EQ(k["mode"], report["mode"]);  // the design file's mode, no --mode given
  const Matrix3d compliance = test::matrix6_of(k["K"]).inverse().topLeftCorner<3, 3>();
  const double felt = 1.0 / Eigen::SelfAdjointEigenSolver<Matrix3d>(compliance).eigenvalues()(2);
  const double objective = report["objectives"][0]["value"].get<double>();
  // The pose goes through 17 digits and deg -> rad; the fast and dense solvers agree to ~1e-12.
  EXPECT_NEAR(felt, objective, 1e-9 * objective);
  const test::RunResult fea = test::run_program(
      kCli, "fea " + best + pose + " --json --out " + (dir / "fea").string(), dir);
  ASSERT_EQ(fea.status, 0) << fea.err;
  // docs/validation.md: the planar solid model within 5 % of the beam model.
  const nlohmann::json comparison = nlohmann::json::parse(fea.out);
  for (const char* block : {"in_plane_eigenvalues", "out_of_plane_eigenvalues"}) {
    for (const auto& d : comparison.at("difference").at(block)) {
      EXPECT_LT(std::abs(d.get<double>()), 0.05) << block;
    }
  }
}

// Issue 27, item 10: the default design with middle actuation (coaxial motors: every u_i the
// same axis, so the rows u_i x v_i of A are dependent wherever the platform is) has no usable
// pose; compare says so and counts the reachable poses, which `map` of that design counts
// independently (its status column).
TEST(CompareCommand, SaysWhenEveryReachablePoseIsSingularForItsActuation) {
  const auto dir = test::scratch_directory();
  const std::string grid = "y:-30:30:5,x:-20:20:3";
  const auto middle =
      write(dir / "middle.yaml", test::with(test::read_text(kExamples + "wrist-rehab.yaml"),
                                            "actuation: base ", "actuation: middle "));
  const test::RunResult map = test::run_program(
      kCli,
      "map " + middle.string() + " --grid " + grid + " --index parallel-singularity --out " +
          (dir / "map").string() + " --format svg --quiet",
      dir);
  ASSERT_EQ(map.status, 0) << map.err;
  std::size_t reachable = 0;
  const auto lines = test::lines_of(test::read_text(dir / "map.csv"));
  for (std::size_t k = 1; k < lines.size(); ++k) {
    const std::string status = test::csv_cells(lines[k])[3];
    EXPECT_NE(status, "ok") << lines[k];
    reachable += status != "unreachable" ? 1 : 0;
  }
  ASSERT_GT(reachable, 0u);
  const test::RunResult r =
      test::run_program(kCli,
                        "compare " + kExamples + "wrist-rehab.yaml --workspace " + grid +
                            " --actuations --index effective-rot-stiffness",
                        dir);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("middle     0 %    no usable pose (" + std::to_string(reachable) +
                       " reachable, all singular)"),
            std::string::npos)
      << r.out;
  EXPECT_EQ(r.out.find("no pose reachable"), std::string::npos) << r.out;
}

TEST(CompareCommand, OneRowPerDesignModeAndActuation) {
  const auto dir = test::scratch_directory();
  const test::RunResult r =
      test::run_program(kCli,
                        "compare " + kExamples + "wrist-rehab.yaml " + kExamples +
                            "non-symmetric.yaml --workspace y:-30:30:7 --modes --actuations "
                            "--index effective-rot-stiffness,worst-force-deflection --json --out " +
                            (dir / "cmp").string(),
                        dir);
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["rows"].size(), 2u * 8u * 2u);
  for (const auto& row : j["rows"]) {
    for (const char* key : {"design", "mode", "actuation", "reachable"}) {
      EXPECT_TRUE(row.contains(key)) << key;
    }
    const auto& index = row["effective-rot-stiffness"];
    if (!index.is_null()) {
      EXPECT_LE(index["min"].get<double>(), index["mean"].get<double>());
      EXPECT_LE(index["mean"].get<double>(), index["max"].get<double>());
      EXPECT_EQ(index["worst_pose_zyx_deg"].size(), 3u);
    }
  }
  // The default design, all legs base-actuated, mode +++: the row agrees with `map`.
  const test::RunResult map =
      test::run_program(kCli,
                        "map " + kExamples +
                            "wrist-rehab.yaml --grid y:-30:30:7 --index effective-rot-stiffness "
                            "--out " +
                            (dir / "m").string() + " --quiet",
                        dir);
  ASSERT_EQ(map.status, 0) << map.err;
  double smallest = 1e300;
  const auto lines = test::lines_of(test::read_text(dir / "m.csv"));
  for (std::size_t k = 1; k < lines.size(); ++k) {
    const auto cells = test::csv_cells(lines[k]);
    if (cells[3] == "ok") {
      smallest = std::min(smallest, std::stod(cells[4]));
    }
  }
  const auto& first = j["rows"][0];
  EXPECT_EQ(first["mode"], "+++");
  EXPECT_EQ(first["actuation"], "base");
  EXPECT_DOUBLE_EQ(first["effective-rot-stiffness"]["min"].get<double>(), smallest);
  EXPECT_TRUE(is_png(dir / "cmp.png"));
  EXPECT_TRUE(std::filesystem::exists(dir / "cmp.csv"));
}

}  // namespace
}  // namespace msa
