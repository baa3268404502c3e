// The design studies' reliability (docs/reliability.md; issue 26's audit): budgets that are the
// total, bounded workspaces, studies that name each key once, seeds in range, inputs that cannot
// block, and output directories written as one transaction by one run at a time.
#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>

#include "support/cli_runner.hpp"
#include "support/examples.hpp"

namespace msa {
namespace {

using msa::test::kCli;
using msa::test::kExamples;

std::filesystem::path write_study_file(const std::filesystem::path& path, const std::string& text) {
  std::ofstream(path) << text;
  return path;
}

// A study cheap to evaluate (a 3 x 3 patch of the wrist's range) with `objectives` and `extra`.
std::string patch_study(const std::string& objectives, const std::string& extra = "") {
  return "design: " + kExamples + "wrist-rehab.yaml\n" +
         "workspace: {grid: \"y:-20:20:3,x:-20:20:3\"}\n"
         "variables:\n"
         "  angles.alpha1: [40, 80]\n"
         "  proximal.section.radial: [6 mm, 20 mm]\n"
         "objectives:\n" +
         objectives + extra;
}

const std::string kOneObjective = "  - {maximize: effective-rot-stiffness, over: min}\n";
const std::string kTwoObjectives = kOneObjective + "  - {minimize: mass}\n";

std::size_t csv_data_rows(const std::filesystem::path& csv) {
  return test::lines_of(test::read_text(csv)).size() - 1;  // less the header
}

// Every file of a directory and its content.
std::map<std::string, std::string> directory_contents(const std::filesystem::path& dir) {
  std::map<std::string, std::string> files;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    files[entry.path().filename().string()] =
        entry.is_regular_file() ? test::read_text(entry.path()) : std::string("<directory>");
  }
  return files;
}

class StudyReliability : public test::CommandTest {
 protected:
  std::string optimize(const std::filesystem::path& study, const std::string& flags = "") const {
    return "optimize " + study.string() + " --out " + (dir_ / "out").string() + " --quiet " + flags;
  }
};

// Several objectives with a budget below the population (the audit: 4e9 NSGA-II generations from
// an unsigned underflow, never ending): the population shrinks, the budget holds.
TEST_F(StudyReliability, SeveralObjectivesKeepABudgetBelowThePopulation) {
  const auto study = write_study_file(dir_ / "s.yaml",
                                      patch_study(kTwoObjectives, "optimize: {population: 48}\n"));
  const auto start = std::chrono::steady_clock::now();
  const test::RunResult r = run(optimize(study, "--evaluations 10 --json"));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(60));
  const nlohmann::json report = nlohmann::json::parse(test::read_text(dir_ / "out/report.json"));
  EXPECT_LE(report["evaluations"].get<std::size_t>(), 10u);
  EXPECT_EQ(csv_data_rows(dir_ / "out/evaluations.csv"), report["evaluations"].get<std::size_t>());
  EXPECT_EQ(report["population"], 8);  // the largest multiple of 4 that 80 % of 10 evaluates
}

// One objective: the budget is the total over the combinations and modes (the audit: 938
// evaluations for a budget of 10), and a budget too small for one design each is refused.
TEST_F(StudyReliability, OneObjectiveBudgetIsTheTotal) {
  const std::string choices = "mode: any\nchoices:\n  actuation: [base, middle]\n";
  const auto study = write_study_file(dir_ / "s.yaml", patch_study(kOneObjective, choices));
  const std::string line = error(optimize(study, "--evaluations 10"), 2);
  EXPECT_NE(line.find("--evaluations: expected an evaluation budget in [16, 100000]"),
            std::string::npos)
      << line;
  for (const int budget : {16, 37}) {
    ASSERT_EQ(run(optimize(study, "--evaluations " + std::to_string(budget))).status, 0);
    const nlohmann::json report = nlohmann::json::parse(test::read_text(dir_ / "out/report.json"));
    EXPECT_LE(report["evaluations"].get<int>(), budget);
    EXPECT_GE(report["evaluations"].get<int>(), 16);  // one design at least per subproblem
    EXPECT_EQ(csv_data_rows(dir_ / "out/evaluations.csv"),
              report["evaluations"].get<std::size_t>());
  }
  // The study file's own budget, named by its key.
  const auto small = write_study_file(
      dir_ / "t.yaml", patch_study(kOneObjective, choices + "optimize: {evaluations: 12}\n"));
  const std::string key_line = error(optimize(small), 2);
  EXPECT_NE(key_line.find("key 'optimize.evaluations': expected"), std::string::npos) << key_line;
}

TEST_F(StudyReliability, SeedsAndBudgetsOutOfRangeAreRefused) {
  const auto study = write_study_file(dir_ / "s.yaml", patch_study(kOneObjective));
  for (const char* seed : {"-1", "99999999999999999999", "4294967296", "1.5", "0x10", ""}) {
    const std::string line = error(optimize(study, std::string("--seed '") + seed + "'"), 2);
    EXPECT_NE(line.find("--seed: expected an integer in [0, 4294967295]"), std::string::npos)
        << line;
  }
  for (const char* budget : {"-1", "2.5", "9", "100001", "18446744073709551616"}) {
    const std::string line = error(optimize(study, std::string("--evaluations ") + budget), 2);
    EXPECT_NE(line.find("--evaluations: expected an integer in [10, 100000]"), std::string::npos)
        << line;
  }
  const auto file_seed = write_study_file(
      dir_ / "t.yaml", patch_study(kOneObjective, "optimize: {seed: 4294967296}\n"));
  const std::string line = error(optimize(file_seed), 2);
  EXPECT_NE(line.find("key 'optimize.seed'"), std::string::npos) << line;
}

// A key of variables or choices twice (or one inside the other): designs.csv would have two
// columns of one name, and rows labelled with values the evaluated design does not have.
TEST_F(StudyReliability, VariablesAndChoicesNameEachKeyOnce) {
  const std::string base =
      "design: " + kExamples + "wrist-rehab.yaml\nworkspace: {preset: wrist}\n";
  const std::vector<std::pair<std::string, std::string>> cases{
      {"variables:\n  angles.alpha1: [40, 80]\n  angles.alpha1: [50, 60]\n",
       "s.yaml:5:3: key 'variables.angles.alpha1': duplicated key"},
      {"choices:\n  actuation: [base]\n  actuation: [middle]\n",
       "s.yaml:5:3: key 'choices.actuation': duplicated key"},
      {"choices:\n  proximal.material: [pla]\n  proximal.material.E: [1 GPa]\n",
       "s.yaml:5:3: key 'choices.proximal.material.E': overlaps the key 'proximal.material'"},
  };
  for (const auto& [text, expected] : cases) {
    const auto study = write_study_file(dir_ / "s.yaml", base + text);
    const std::string line =
        error("sweep " + study.string() + " --out " + (dir_ / "o").string(), 2);
    EXPECT_NE(line.find(expected), std::string::npos) << line;
  }
}

// One cap for every workspace evaluated as a whole (the audit: a 4000 x 4000 study grid, 8 GB).
TEST_F(StudyReliability, StudyGridsAreCappedAsWorkspaces) {
  const std::string text = "design: " + kExamples +
                           "wrist-rehab.yaml\nworkspace: {grid: \"y:-20:20:4000,x:-20:20:251\"}\n"
                           "variables:\n  angles.alpha1: [40, 80]\n";
  const auto study = write_study_file(dir_ / "s.yaml", text);
  const std::string line = error("sweep " + study.string() + " --out " + (dir_ / "o").string(), 2);
  EXPECT_NE(line.find("s.yaml:2:19: key 'workspace.grid': expected at most 1000000 poses, got "
                      "1004000 cells"),
            std::string::npos)
      << line;
  // compare's workspace: the same cap.
  const std::string compare_line =
      error("compare " + kExamples + "wrist-rehab.yaml --workspace y:-20:20:4000,x:-20:20:251", 2);
  EXPECT_NE(compare_line.find("--workspace: expected at most 1000000 poses, got 1004000 cells"),
            std::string::npos)
      << compare_line;
}

// A FIFO as the study's design would block the reader forever.
TEST_F(StudyReliability, ADesignThatIsAFifoIsRefused) {
  const auto fifo = dir_ / "design.yaml";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const auto study =
      write_study_file(dir_ / "s.yaml", "design: design.yaml\nworkspace: {preset: wrist}\n");
  const std::string line = error("sweep " + study.string() + " --out " + (dir_ / "o").string(), 2);
  EXPECT_NE(line.find("s.yaml:1:9: key 'design': "), std::string::npos) << line;
  EXPECT_NE(line.find("(it is a FIFO; expected a regular file)"), std::string::npos) << line;
}

// A run that fails after the search (here the optimum's map cannot be written) leaves the
// previous run's directory exactly as it was: all new files or none.
TEST_F(StudyReliability, AFailedRunLeavesThePreviousRunsFiles) {
  const auto study = write_study_file(dir_ / "s.yaml",
                                      patch_study(kOneObjective, "optimize: {evaluations: 20}\n"));
  ASSERT_EQ(run(optimize(study)).status, 0);
  std::filesystem::remove(dir_ / "out/best-map.csv");
  std::filesystem::create_directory(dir_ / "out/best-map.csv");
  const auto before = directory_contents(dir_ / "out");
  const auto other = write_study_file(dir_ / "t.yaml",
                                      patch_study(kOneObjective, "optimize: {evaluations: 30}\n"));
  error(optimize(other), 2);
  EXPECT_EQ(directory_contents(dir_ / "out"), before);
}

// An infeasible run (exit 3) writes its report and removes the previous run's optimum: no
// best.yaml or best-map.* is left beside a report that says there is none.
TEST_F(StudyReliability, AnInfeasibleRunLeavesNoEarlierOptimum) {
  const auto study = write_study_file(dir_ / "s.yaml",
                                      patch_study(kTwoObjectives, "optimize: {evaluations: 20}\n"));
  ASSERT_EQ(run(optimize(study)).status, 0);
  for (const char* file : {"best.yaml", "best-map.csv", "best-map.png", "pareto.csv"}) {
    ASSERT_TRUE(std::filesystem::exists(dir_ / "out" / file)) << file;
  }
  const auto infeasible = write_study_file(
      dir_ / "t.yaml", patch_study(kOneObjective,
                                   "constraints:\n  - {index: mass, max: 0.001 kg}\n"
                                   "optimize: {evaluations: 20}\n"));
  error(optimize(infeasible), 3);
  const auto files = directory_contents(dir_ / "out");
  std::vector<std::string> names;
  for (const auto& [name, content] : files) {
    names.push_back(name);
  }
  EXPECT_EQ(names, (std::vector<std::string>{"convergence.png", "evaluations.csv", "report.json"}));
}

// Two runs into one directory: the second stops at once (exit 4), naming the first's process.
TEST_F(StudyReliability, OneRunAtATimeWritesADirectory) {
  const auto study = write_study_file(dir_ / "s.yaml",
                                      patch_study(kOneObjective, "optimize: {evaluations: 20}\n"));
  std::filesystem::create_directory(dir_ / "out");
  const int fd = ::open((dir_ / "out").c_str(), O_RDONLY | O_DIRECTORY);
  ASSERT_GE(fd, 0);
  ASSERT_EQ(::flock(fd, LOCK_EX | LOCK_NB), 0);  // as a first run holds it
  for (const std::string& command :
       {optimize(study), "sweep " + study.string() + " --out " + (dir_ / "out").string()}) {
    const std::string line = error(command, 4);
    EXPECT_NE(
        line.find("is being written by another run (process " + std::to_string(::getpid()) + ")"),
        std::string::npos)
        << line;
  }
  EXPECT_TRUE(std::filesystem::is_empty(dir_ / "out"));
  ::close(fd);
  EXPECT_EQ(run(optimize(study)).status, 0);
}

// What the earlier run left that cannot be replaced or removed in one rename (a link among the
// map's files, a directory where a stale file would be removed) is refused before any file
// changes; one of the run's inputs is never removed as stale.
TEST_F(StudyReliability, WhatCannotBeReplacedTogetherIsRefusedFirst) {
  const auto study = write_study_file(dir_ / "s.yaml",
                                      patch_study(kOneObjective, "optimize: {evaluations: 20}\n"));
  ASSERT_EQ(run(optimize(study)).status, 0);
  std::filesystem::create_directory(dir_ / "elsewhere");
  std::filesystem::rename(dir_ / "out/best-map.csv", dir_ / "elsewhere/map.csv");
  std::filesystem::create_symlink(dir_ / "elsewhere/map.csv", dir_ / "out/best-map.csv");
  std::filesystem::create_directory(dir_ / "out/pareto.csv");
  auto before = directory_contents(dir_ / "out");
  std::string line = error(optimize(study), 2);
  EXPECT_NE(line.find("not a symbolic link"), std::string::npos) << line;
  EXPECT_EQ(directory_contents(dir_ / "out"), before);
  std::filesystem::remove(dir_ / "out/best-map.csv");
  before = directory_contents(dir_ / "out");
  line = error(optimize(study), 2);
  EXPECT_NE(line.find("--out: expected no directory named"), std::string::npos) << line;
  EXPECT_EQ(directory_contents(dir_ / "out"), before);
  // The study file as DIR/best.yaml: an infeasible run keeps it.
  std::filesystem::remove(dir_ / "out/pareto.csv");
  const auto inside = write_study_file(dir_ / "out/best.yaml",
                                       patch_study(kOneObjective,
                                                   "constraints:\n  - {index: mass, max: 0.001 "
                                                   "kg}\noptimize: {evaluations: 20}\n"));
  error(optimize(inside), 3);
  EXPECT_TRUE(std::filesystem::exists(inside));
}

// The optimum's map records the files it stands for, not the temporaries it read and wrote.
TEST_F(StudyReliability, TheOptimumsMapNamesTheFinalFiles) {
  const auto study = write_study_file(dir_ / "s.yaml",
                                      patch_study(kOneObjective, "optimize: {evaluations: 20}\n"));
  ASSERT_EQ(run(optimize(study)).status, 0);
  const nlohmann::json map = nlohmann::json::parse(test::read_text(dir_ / "out/best-map.json"));
  EXPECT_EQ(map["design_file"], (dir_ / "out").string() + "/best.yaml");
  const std::string command_line = map["command_line"];
  EXPECT_NE(command_line.find("--out " + (dir_ / "out").string() + "/best-map"), std::string::npos)
      << command_line;
  EXPECT_EQ(command_line.find(".tmp-"), std::string::npos) << command_line;
}

// A directory on a file system mounted below /dev (the tmpfs /dev/shm) is a place for files.
TEST_F(StudyReliability, OutputsMayGoToDevShm) {
  if (!std::filesystem::is_directory("/dev/shm")) {
    GTEST_SKIP() << "no /dev/shm";
  }
  const auto study = write_study_file(dir_ / "s.yaml",
                                      patch_study(kOneObjective, "optimize: {evaluations: 20}\n"));
  const std::filesystem::path shm = "/dev/shm/msa-test-" + std::to_string(::getpid());
  const test::RunResult r =
      run("optimize " + study.string() + " --out " + shm.string() + " --quiet");
  const bool written = std::filesystem::exists(shm / "best-map.png");
  std::filesystem::remove_all(shm);
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(written);
}

}  // namespace
}  // namespace msa
