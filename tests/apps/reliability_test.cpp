// End-to-end regression tests of the reliability audit (issue 9): every reproducer it listed,
// run as a user runs the program. The classes behind them have systematic guards elsewhere
// (tests/apps/cli_property_test.cpp, fuzz/, make sanitize; docs/reliability.md).
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <fstream>
#include <regex>
#include <sstream>
#include <thread>

#include <nlohmann/json.hpp>

#include "support/cli_runner.hpp"
#include "support/examples.hpp"

namespace msa {
namespace {

using msa::test::kCli;
using msa::test::kExamples;

class Reliability : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = test::scratch_directory(); }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  // Runs in the scratch directory, so that relative output names land there.
  test::RunResult run(const std::string& arguments) const { return run_with("", arguments); }
  test::RunResult run_with(const std::string& environment, const std::string& arguments) const {
    return test::run_program(
        "/usr/bin/env",
        "-C " + test::quoted(dir_.string()) + " " + environment + " " + kCli + " " + arguments,
        dir_);
  }
  std::string write(const std::string& name, const std::string& text) const {
    const std::filesystem::path path = dir_ / name;
    std::ofstream(path, std::ios::binary) << text;
    return path.string();
  }
  // examples/wrist-rehab.yaml with one text replaced.
  std::string design_with(const std::string& from, const std::string& to,
                          const std::string& name = "s.yaml") const {
    std::string text = test::read_text(kExamples + "wrist-rehab.yaml");
    const std::size_t at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    text.replace(at, from.size(), to);
    return write(name, text);
  }
  // Files in the scratch directory other than those given (the run left nothing else).
  std::vector<std::string> leftovers(const std::vector<std::string>& expected) const {
    std::vector<std::string> extra;
    for (const auto& entry : std::filesystem::directory_iterator(dir_)) {
      const std::string name = entry.path().filename().string();
      if (name.rfind("stdout", 0) == 0 || name.rfind("stderr", 0) == 0) {
        continue;  // the runner's captures
      }
      if (std::find(expected.begin(), expected.end(), name) == expected.end()) {
        extra.push_back(name);
      }
    }
    return extra;
  }
  std::string poses(int count) const {
    std::string text = "z,y,x\n";
    for (int k = 0; k < count; ++k) {
      text += std::to_string(k % 40 - 20) + "," + std::to_string(k % 30 - 15) + ",5\n";
    }
    return write("p.csv", text);
  }
  std::filesystem::path dir_;
};

std::string design_message_pattern(const std::string& key) {
  return "^.*s\\.yaml:[0-9]+:[0-9]+: key '" + key + "': .*";
}

// 1. An exception in a worker thread (a link compliance that is not positive definite) must not
//    abort; the offending design value is refused at its line, before any output is opened.
TEST_F(Reliability, HugeSectionIsALocatedErrorNotACrash) {
  const std::string design = design_with("radial: 10 mm", "radial: 1.0e100");
  const std::string p = poses(5);
  for (const char* solver : {"dense", "fast"}) {
    const test::RunResult r =
        run("batch " + design + " --poses " + p + " --out k.csv --solver " + solver);
    const std::string line = test::expect_one_line_error(r, 2);
    EXPECT_TRUE(
        std::regex_match(line, std::regex(design_message_pattern("proximal.section.radial"))))
        << line;
    EXPECT_TRUE(leftovers({"s.yaml", "p.csv"}).empty());
  }
}

// 2. Outputs are never clobbered: a symlink stays a link, a device stays a device, an input is
//    never overwritten, and a failed run leaves the previous file.
TEST_F(Reliability, OutputsAreReplacedSafely) {
  const std::string p = poses(3);
  const std::string design = kExamples + "wrist-rehab.yaml";
  // A symlinked output: the target is replaced, the link stays a link.
  write("target.csv", "old\n");
  std::filesystem::create_symlink("target.csv", dir_ / "link.csv");
  test::RunResult r = run("batch " + design + " --poses " + p + " --out link.csv");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(std::filesystem::is_symlink(dir_ / "link.csv"));
  EXPECT_EQ(test::lines_of(test::read_text(dir_ / "target.csv")).size(), 4u);
  // A device is written in place, never replaced.
  r = run("batch " + design + " --poses " + p + " --out /dev/null");
  ASSERT_EQ(r.status, 0) << r.err;
  struct stat info {};
  ASSERT_EQ(::stat("/dev/null", &info), 0);
  EXPECT_TRUE(S_ISCHR(info.st_mode));
  // /dev/full: the environment's failure, with its reason; the device is untouched.
  r = run("batch " + design + " --poses " + p + " --out /dev/full");
  EXPECT_NE(test::expect_one_line_error(r, 4).find("No space left on device"), std::string::npos);
  ASSERT_EQ(::stat("/dev/full", &info), 0);
  EXPECT_TRUE(S_ISCHR(info.st_mode));
  // Standard output, by name and as "-".
  r = run("batch " + design + " --poses " + p + " --out -");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(test::lines_of(r.out).size(), 4u);
  // The output may not be an input.
  const std::string before = test::read_text(p);
  r = run("batch " + design + " --poses " + p + " --out " + p);
  EXPECT_NE(test::expect_one_line_error(r, 2).find("--poses"), std::string::npos);
  EXPECT_EQ(test::read_text(p), before);
  r = run("batch " + design + " --poses " + p + " --out " + design);
  test::expect_one_line_error(r, 2);
  // A directory is refused.
  std::filesystem::create_directory(dir_ / "adir");
  r = run("batch " + design + " --poses " + p + " --out adir");
  test::expect_one_line_error(r, 2);
  // A failing run (bad row) leaves the previous output as it was, and no temporary file.
  write("good.csv", "previous\n");
  const std::string bad = write("bad.csv", "z,y,x\n0,0,0\n1,2\n");
  r = run("batch " + design + " --poses " + bad + " --out good.csv");
  test::expect_one_line_error(r, 2);
  EXPECT_EQ(test::read_text(dir_ / "good.csv"), "previous\n");
  EXPECT_TRUE(
      leftovers({"p.csv", "target.csv", "link.csv", "adir", "good.csv", "bad.csv"}).empty());
}

// The same guards for draw and map (map: all three files, or none).
TEST_F(Reliability, MapAndDrawDoNotClobber) {
  const std::string design = kExamples + "wrist-rehab.yaml";
  write("target.png", "old");
  std::filesystem::create_symlink("target.png", dir_ / "link.png");
  test::RunResult r = run("draw " + design + " --orientation 0,10,5 --out link.png");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(std::filesystem::is_symlink(dir_ / "link.png"));
  EXPECT_EQ(test::read_text(dir_ / "target.png").substr(1, 3), "PNG");
  r = run("draw " + design + " --orientation 0,10,5 --out " + design);
  test::expect_one_line_error(r, 2);
  // A good map, then a map whose plotting fails: the first map's three files stay.
  r = run("map " + design + " --grid y:-20:20:5 --index min-rot-stiffness --out m");
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string csv = test::read_text(dir_ / "m.csv");
  r = run_with("MSA_STIFFNESS_PYTHON=/bin/false",
               "map " + design + " --grid y:-30:30:7 --index min-rot-stiffness --out m");
  EXPECT_NE(r.status, 0);
  EXPECT_EQ(test::lines_of(r.err).size(), 1u) << r.err;
  EXPECT_EQ(test::read_text(dir_ / "m.csv"), csv);
  EXPECT_TRUE(std::filesystem::exists(dir_ / "m.json"));
  EXPECT_TRUE(std::filesystem::exists(dir_ / "m.png"));
  EXPECT_TRUE(leftovers({"target.png", "link.png", "m.csv", "m.json", "m.png"}).empty());
}

// 3. No shell: a directory name with quotes and a command runs nothing.
TEST_F(Reliability, FeaRunsCcxWithoutAShell) {
  const std::string nasty = "x'; touch INJECTED; exit 1; '";
  const test::RunResult r =
      run_with("PATH=/nonexistent", "fea " + kExamples + "wrist-rehab.yaml --orientation 0,0,0 " +
                                        "--out " + test::quoted(nasty));
  EXPECT_NE(test::expect_one_line_error(r, 4).find("ccx"), std::string::npos);
  EXPECT_FALSE(std::filesystem::exists(dir_ / "INJECTED"));
  EXPECT_FALSE(std::filesystem::exists("INJECTED"));
}

// 4. Never a non-finite number, never an ignored input.
TEST_F(Reliability, NoSilentNonsense) {
  const std::string design = kExamples + "wrist-rehab.yaml";
  const std::string p = poses(2);
  const std::string tiny = design_with("radial: 10 mm", "radial: 1.0e-100");
  EXPECT_TRUE(
      std::regex_match(test::expect_one_line_error(run("link " + tiny + " --link proximal"), 2),
                       std::regex(design_message_pattern("proximal.section.radial"))));
  test::expect_one_line_error(
      run("deflection " + design + " --orientation 0,0,0 --wrench 1e308,1e308,1e308,0,0,0"), 2);
  test::expect_one_line_error(run("batch " + design + " --poses " + p +
                                  " --out k.csv --fields deflection --wrench 1e308,0,0,0,0,0"),
                              2);
  test::expect_one_line_error(
      run("stiffness " + design + " --orientation 0,0,0 --singularity-threshold nan"), 2);
  test::expect_one_line_error(
      run("batch " + design + " --poses " + p + " --out k.csv --singularity-threshold nan"), 2);
  test::expect_one_line_error(run("stiffness " + design + " --orientation 1e300,0,0"), 2);
  test::expect_one_line_error(run("fk " + design + " --theta 1e300,0,0"), 2);
  const std::string far = write("far.csv", "z,y,x\n1e300,0,0\n");
  test::expect_one_line_error(run("batch " + design + " --poses " + far + " --out k.csv"), 2);
  test::expect_one_line_error(
      run("batch " + design + " --poses " + p + " --out k.csv --wrench 1,2,3"), 2);
  test::expect_one_line_error(
      run("map " + design + " --grid y:-10:10:3 --index min-rot-stiffness " +
          "--wrench nope --out m"),
      2);
  const std::string header_only = write("h.csv", "z,y,x\n");
  EXPECT_NE(test::expect_one_line_error(
                run("batch " + design + " --poses " + header_only + " --out k.csv"), 2)
                .find("no poses"),
            std::string::npos);
  const std::string empty = write("e.csv", "");
  test::expect_one_line_error(run("batch " + design + " --poses " + empty + " --out k.csv"), 2);
  const std::string blank = write("b.csv", "z,y,x\n0,0,0\n\n1,1,1\n");
  EXPECT_NE(
      test::expect_one_line_error(run("batch " + design + " --poses " + blank + " --out k.csv"), 2)
          .find(":3:"),
      std::string::npos);
  EXPECT_TRUE(leftovers({"s.yaml", "p.csv", "far.csv", "h.csv", "e.csv", "b.csv"}).empty());
}

// 5. One verdict per pose, whatever the solver and the fields.
TEST_F(Reliability, MiddleActuatedHomeIsSingularEverywhere) {
  const std::string design = kExamples + "middle-actuated.yaml";
  const std::string p = write("p.csv", "z,y,x\n0,0,0\n");
  for (const char* solver : {"dense", "fast", "vjm"}) {
    test::expect_one_line_error(
        run("stiffness " + design + " --orientation 0,0,0 --solver " + std::string(solver)), 3);
  }
  for (const char* solver : {"dense", "fast"}) {
    for (const char* fields : {"theta,K", "min-rot-stiffness", "serial-singularity", "theta"}) {
      const test::RunResult r = run("batch " + design + " --poses " + p + " --out - --solver " +
                                    solver + " --fields " + fields);
      ASSERT_EQ(r.status, 0) << r.err;
      EXPECT_EQ(test::lines_of(r.out).at(1).substr(0, 15), "0,0,0,singular,") << solver << fields;
    }
  }
}

// 6. Magnitudes are validated at their line; suspicious values warn and the command runs.
TEST_F(Reliability, DesignMagnitudesAreValidatedAtTheirLine) {
  const struct {
    const char* from;
    const char* to;
    const char* key;
  } cases[] = {
      {"E: 2 GPa", "E: 1.0e-300", "proximal.material.E"},
      {"E: 2 GPa", "E: 1.0e300", "proximal.material.E"},
      {"radius: 150 mm", "radius: 1.0e100", "proximal.radius"},
      {"normal: 10 mm", "normal: 1.0e-100", "proximal.section.normal"},
      {"stiffness: 50 N m/rad", "stiffness: 1.0e300", "actuator.stiffness"},
      {"radial: 10 mm", "radial: 0.4", "proximal.section"},
  };
  for (const auto& c : cases) {
    const std::string design = design_with(c.from, c.to);
    for (const char* solver : {"fast", "dense"}) {
      const std::string line = test::expect_one_line_error(
          run("stiffness " + design + " --orientation 0,0,0 --solver " + solver), 2);
      EXPECT_TRUE(std::regex_match(line, std::regex(design_message_pattern(c.key)))) << line;
    }
  }
  const struct {
    const char* from;
    const char* to;
    const char* key;
  } warnings[] = {
      {"radius: 150 mm", "radius: 120", "proximal.radius"},
      {"E: 2 GPa", "E: 70", "proximal.material.E"},
      {"radial: 10 mm", "radial: 0.05", "proximal.section"},
  };
  for (const auto& w : warnings) {
    const std::string design = design_with(w.from, w.to);
    const test::RunResult r = run("stiffness " + design + " --orientation 0,0,0 --json");
    EXPECT_TRUE(r.status == 0 || r.status == 3) << r.err;
    const std::vector<std::string> lines = test::lines_of(r.err);
    ASSERT_GE(lines.size(), 1u);
    EXPECT_TRUE(std::regex_match(lines[0], std::regex("^.*s\\.yaml:[0-9]+:[0-9]+: warning: key '" +
                                                      std::string(w.key) + "': .*")))
        << lines[0];
  }
  const std::string two = design_with("legs: 3", "legs: 2");
  const test::RunResult r = run("stiffness " + two + " --orientation 0,0,0");
  EXPECT_EQ(r.status, 3);
  EXPECT_NE(r.err.find("warning: key 'legs'"), std::string::npos) << r.err;
}

// 7. Interrupted: no temporary file is left, and a killed fea takes its ccx with it.
TEST_F(Reliability, SignalsLeaveNoTemporaryFiles) {
  const std::string p = poses(200000);
  for (const int signal_number : {SIGINT, SIGTERM, SIGHUP}) {
    // Started directly (a shell would start a background job with SIGINT ignored).
    const pid_t child = ::fork();
    if (child == 0) {
      if (::chdir(dir_.c_str()) != 0) {
        ::_exit(126);
      }
      const std::string design = kExamples + "wrist-rehab.yaml";
      ::execl(kCli.c_str(), kCli.c_str(), "batch", design.c_str(), "--poses", p.c_str(), "--solver",
              "dense", "--threads", "1", "--quiet", "--out", "k.csv", static_cast<char*>(nullptr));
      ::_exit(127);
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(800));
    ::kill(child, signal_number);
    int status = 0;
    ::waitpid(child, &status, 0);
    EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == signal_number) << status;
    EXPECT_EQ(leftovers({"p.csv"}), std::vector<std::string>{});
  }
  // A ccx that never ends: killing fea kills it.
  std::filesystem::create_directory(dir_ / "bin");
  write("bin/ccx", "#!/bin/sh\necho $$ > " + (dir_ / "ccx.pid").string() + "\nexec sleep 60\n");
  std::filesystem::permissions(dir_ / "bin/ccx", std::filesystem::perms::owner_all);
  const test::RunResult r = test::run_program(
      "/bin/sh",
      "-c " + test::quoted("cd " + test::quoted(dir_.string()) + " && PATH=" +
                           (dir_ / "bin").string() + ":/usr/bin:/bin " + kCli + " fea " +
                           kExamples + "wrist-rehab.yaml --orientation 0,0,0 --out f & pid=$!; " +
                           "sleep 2; kill -TERM $pid; wait $pid; echo status $?"),
      dir_);
  EXPECT_NE(r.out.find("status 143"), std::string::npos) << r.out << r.err;
  const std::string pid_text = test::read_text(dir_ / "ccx.pid");
  ASSERT_FALSE(pid_text.empty());
  const pid_t ccx = std::stoi(pid_text);
  bool gone = false;
  for (int wait = 0; wait < 50 && !gone; ++wait) {
    gone = ::kill(ccx, 0) != 0;
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  EXPECT_TRUE(gone) << "ccx (pid " << ccx << ") outlived fea";
}

// A directory where a file is expected is the user's mistake (exit 2, located in a study file),
// not a failing disk (the fuzzer found `design: !` reading the examples folder as exit 4).
TEST_F(Reliability, ADirectoryForAFileIsBadInput) {
  EXPECT_NE(test::expect_one_line_error(run("stiffness " + kExamples + " --orientation 0,0,0"), 2)
                .find("it is a directory"),
            std::string::npos);
  const std::string study = write("study.yaml", "design: ''\nmode: any\n");
  const std::string line = test::expect_one_line_error(run("sweep " + study + " --out s"), 2);
  EXPECT_NE(line.find("study.yaml:1:"), std::string::npos) << line;
  EXPECT_NE(line.find("it is a directory"), std::string::npos) << line;
}

// 9. The environment's failures are exit 4 with the reason.
TEST_F(Reliability, EnvironmentFailuresAreExitFour) {
  const std::string design = kExamples + "wrist-rehab.yaml";
  write("afile", "x");
  EXPECT_NE(
      test::expect_one_line_error(run("fea " + design + " --orientation 0,0,0 --out afile/sub"), 4)
          .find("Not a directory"),
      std::string::npos);
  EXPECT_NE(test::expect_one_line_error(
                run("draw " + design + " --orientation 0,0,0 --out nodir/x.png"), 4)
                .find("No such file or directory"),
            std::string::npos);
  test::expect_one_line_error(run_with("MSA_STIFFNESS_PYTHON=/nonexistent/python3",
                                       "draw " + design + " --orientation 0,0,0 --out x.png"),
                              4);
  EXPECT_TRUE(leftovers({"afile"}).empty());
}

// 10. Bounded reads, and memory that does not grow with the number of poses.
TEST_F(Reliability, BoundedReadsAndStreamingMemory) {
  const std::string line =
      test::expect_one_line_error(run("stiffness /dev/zero --orientation 0,0,0"), 2);
  EXPECT_NE(line.find("larger than"), std::string::npos) << line;
  const auto peak_kib = [&](int count) {
    const std::string p = poses(count);
    const pid_t child = ::fork();
    if (child == 0) {
      const std::string out = (dir_ / "k.csv").string();
      const std::string design = kExamples + "wrist-rehab.yaml";
      ::execl(kCli.c_str(), kCli.c_str(), "batch", design.c_str(), "--poses", p.c_str(), "--out",
              out.c_str(), "--fields", "min-rot-stiffness", "--quiet", static_cast<char*>(nullptr));
      ::_exit(127);
    }
    int status = 0;
    struct rusage usage {};
    ::wait4(child, &status, 0, &usage);
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
    return usage.ru_maxrss;
  };
  if (std::getenv("MSA_SANITIZED") != nullptr) {
    // Under ASan the peak RSS measures its quarantine, not the program: one streamed batch
    // checks the memory accesses; the memory bound is the ordinary build's check.
    peak_kib(20000);
    return;
  }
  const long small = peak_kib(100000);
  const long large = peak_kib(1000000);
  RecordProperty("peak_rss_kib_1e5_poses", static_cast<int>(small));
  RecordProperty("peak_rss_kib_1e6_poses", static_cast<int>(large));
  // Streaming: ten times the poses may not cost ten times the memory (holding every pose would
  // add 52 MB at 1e6); 16 MiB of slack for the allocator's arenas.
  EXPECT_LT(large, small + 16 * 1024) << small << " KiB vs " << large << " KiB";
}

// 11. Echoed input is cut and escaped; a BOM is accepted; write failures give a reason.
TEST_F(Reliability, MessagesAreBoundedAndEscaped) {
  const std::string design = kExamples + "wrist-rehab.yaml";
  const std::string huge =
      write("huge.csv", "z,y,x\n" + std::string(3000, '1') + std::string("\x1b[31m,\0,0\n", 10));
  test::RunResult r = run("batch " + design + " --poses " + huge + " --out k.csv");
  std::string line = test::expect_one_line_error(r, 2);
  EXPECT_LT(line.size(), 400u);
  EXPECT_EQ(line.find('\x1b'), std::string::npos);
  const std::string long_line = write("long.csv", "z,y,x\n" + std::string(20 << 20, '7') + "\n");
  line = test::expect_one_line_error(
      run("batch " + design + " --poses " + long_line + " --out k.csv"), 2);
  EXPECT_LT(line.size(), 400u);
  line = test::expect_one_line_error(
      run("stiffness " + design + " --orientation " + test::quoted("\x1b]0;x\x07,0,0")), 2);
  EXPECT_EQ(line.find('\x1b'), std::string::npos);
  EXPECT_EQ(line.find('\x07'), std::string::npos);
  const std::string bom = write("bom.csv", "\xEF\xBB\xBFZ, Y, X\r\n0,0,0\r\n");
  r = run("batch " + design + " --poses " + bom + " --out -");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(test::lines_of(r.out).size(), 2u);
  std::filesystem::create_directory(dir_ / "ro");
  std::filesystem::permissions(
      dir_ / "ro", std::filesystem::perms::owner_read | std::filesystem::perms::owner_exec);
  r = run("batch " + design + " --poses " + bom + " --out ro/k.csv");
  if (::geteuid() != 0) {  // root writes anywhere
    EXPECT_NE(test::expect_one_line_error(r, 4).find("Permission denied"), std::string::npos);
  }
}

// 15. Text from input files reaches JSON, CSV and pictures only when it is valid UTF-8.
TEST_F(Reliability, InvalidUtf8NameIsALocatedError) {
  const std::string raw = design_with("name: ", "name: \xFF\xFE bad # ", "v.yaml");
  const std::string control = design_with("name: ", "name: \"a\\x1b[2Jb\" # ", "w.yaml");
  for (const std::string& file : {raw, control}) {
    const test::RunResult r = run("stiffness " + file + " --orientation 0,0,0 --json");
    const std::string line = test::expect_one_line_error(r, 2);
    EXPECT_NE(line.find("key 'name'"), std::string::npos) << line;
    EXPECT_EQ(line.find('\xFF'), std::string::npos);
  }
  // A design file without a name, at a path that is not UTF-8: the JSON still prints.
  std::string text = test::read_text(kExamples + "wrist-rehab.yaml");
  text.erase(text.find("name:"), text.find('\n', text.find("name:")) - text.find("name:") + 1);
  const std::string odd = write("d\xFF.yaml", text);
  const test::RunResult r = run("stiffness " + test::quoted(odd) + " --orientation 0,0,0 --json");
  EXPECT_EQ(r.status, 0) << r.err;
  const nlohmann::json document = nlohmann::json::parse(r.out, nullptr, false);
  EXPECT_FALSE(document.is_discarded());
}

// 16. An option without its value is named.
TEST_F(Reliability, MissingOptionValuesAreNamed) {
  const std::string design = kExamples + "wrist-rehab.yaml";
  EXPECT_NE(test::expect_one_line_error(
                run("stiffness " + design + " --orientation 0,0,0 --mode= --solver fast"), 2)
                .find("--mode"),
            std::string::npos);
  EXPECT_NE(test::expect_one_line_error(run("stiffness " + design + " --orientation --mode +-+"), 2)
                .find("--orientation: expected a value"),
            std::string::npos);
  EXPECT_NE(test::expect_one_line_error(run("stiffness " + design + " --orientation"), 2)
                .find("--orientation"),
            std::string::npos);
}

}  // namespace
}  // namespace msa

namespace msa {
namespace {

// Found in review: blanks inside a number, "+-", a picture to a device, standard output full.
TEST_F(Reliability, ReviewFindingsStayFixed) {
  const std::string design = kExamples + "wrist-rehab.yaml";
  for (const char* row : {"10 5,0,0", "+-5,0,0", "1,,2", "1,2,3,"}) {
    const std::string p = write("r.csv", "z,y,x\n" + std::string(row) + "\n");
    EXPECT_NE(test::expect_one_line_error(run("batch " + design + " --poses " + p + " --out -"), 2)
                  .find("r.csv:2:"),
              std::string::npos)
        << row;
  }
  const std::string spaced = write("s.csv", "z , y , x\n 10 , 5 ,0 \n");
  const test::RunResult ok = run("batch " + design + " --poses " + spaced + " --out -");
  ASSERT_EQ(ok.status, 0) << ok.err;
  EXPECT_EQ(test::lines_of(ok.out).at(1).substr(0, 9), "10,5,0,ok");
  test::expect_one_line_error(run("draw " + design + " --orientation 0,0,0 --out /dev/null"), 2);
  const test::RunResult full = test::run_program(
      "/bin/sh",
      "-c " +
          test::quoted(kCli + " stiffness " + design + " --orientation 0,0,0 --json > /dev/full"),
      dir_);
  EXPECT_EQ(full.status, 4) << full.err;
  EXPECT_NE(full.err.find("standard output"), std::string::npos) << full.err;
}

}  // namespace
}  // namespace msa
