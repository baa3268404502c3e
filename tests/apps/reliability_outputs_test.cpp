// End-to-end regression tests of the audit of issue 26 on output streams, prefixes and fea
// (docs/reliability.md): fea's output directory as one transaction, .npy output to streams and
// its write errors, non-finite values of floating-point flags (the table-driven guard of every
// FLOAT flag of every subcommand), output prefixes that are devices, FIFOs or directories, and
// input files that are FIFOs.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <string>
#include <vector>

#include "support/cli_runner.hpp"
#include "support/examples.hpp"

namespace msa {
namespace {

using msa::test::kCli;
using msa::test::kExamples;

class ReliabilityOutputs : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = test::scratch_directory(); }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  // A shell command line run in the scratch directory (its stdout and stderr captured).
  test::RunResult shell(const std::string& script) const {
    // "cd DIR || exit; ...": with "&&" a trailing "&" would put both in a background subshell.
    return test::run_program(
        "/bin/sh",
        "-c " + test::quoted("cd " + test::quoted(dir_.string()) + " || exit 1; " + script), dir_);
  }
  // The program with `arguments`, in the scratch directory, after `environment` (VAR=value ...).
  test::RunResult run(const std::string& arguments, const std::string& environment = "") const {
    return test::run_program("/usr/bin/env",
                             "-C " + test::quoted(dir_.string()) + " " + environment + " " +
                                 test::quoted(kCli) + " " + arguments,
                             dir_);
  }
  std::string write(const std::string& name, const std::string& text) const {
    const std::filesystem::path path = dir_ / name;
    std::filesystem::create_directories(path.parent_path());
    std::ofstream(path, std::ios::binary) << text;
    return path.string();
  }
  void fifo(const std::string& name) const {
    ASSERT_EQ(::mkfifo((dir_ / name).c_str(), 0600), 0) << std::strerror(errno);
  }
  // A fake ccx first in PATH, running `body` (sh) in its working directory.
  std::string fake_ccx(const std::string& body) const {
    write("bin/ccx", "#!/bin/sh\n" + body + "\n");
    std::filesystem::permissions(dir_ / "bin/ccx", std::filesystem::perms::owner_all);
    return "PATH=" + (dir_ / "bin").string() + ":/usr/bin:/bin";
  }
  // Every file of a directory (name -> content), directories marked "<dir>".
  std::map<std::string, std::string> contents(const std::filesystem::path& directory) const {
    std::map<std::string, std::string> files;
    for (const auto& entry : std::filesystem::directory_iterator(directory)) {
      // Only regular files are read: opening a FIFO would block.
      files[entry.path().filename().string()] = entry.is_directory() ? "<dir>"
                                                : entry.is_regular_file()
                                                    ? test::read_text(entry.path())
                                                    : "<special>";
    }
    return files;
  }
  // The files of a previous fea run in DIR (what a failed run must leave byte for byte).
  std::map<std::string, std::string> previous_run(const std::string& directory,
                                                  const std::string& job) const {
    for (const char* extension : {".inp", ".dat", ".frd", ".log", ".sta", ".cvg"}) {
      write(directory + "/" + job + extension, "previous run " + job + extension + "\n");
    }
    write(directory + "/spooles.out", "previous spooles\n");
    return contents(dir_ / directory);
  }
  std::string poses(int count) const {
    std::string text = "z,y,x\n";
    for (int k = 0; k < count; ++k) {
      text += std::to_string(k % 40 - 20) + "," + std::to_string(k % 30 - 15) + ",5\n";
    }
    return write("p.csv", text);
  }
  std::filesystem::path dir_;
  const std::string wrist_ = kExamples + "wrist-rehab.yaml";
  const std::string fea_linear_ = "fea " + kExamples +
                                  "wrist-rehab.yaml --orientation 0,0,0 --elements-along 8 "
                                  "--elements-across 1 --out f";
  const std::string fea_nonlinear_ = fea_linear_ + " --nonlinear --wrench 2,0,0,0,0,0";
};

// 10. ccx missing (exit 4): the previous run's deck and results stay byte for byte, nothing is
//     left beside them, and a directory the run would have created is not created.
TEST_F(ReliabilityOutputs, FeaLeavesThePreviousRunWhenCcxIsMissing) {
  const auto linear = previous_run("f", "spm");
  const std::string line = test::expect_one_line_error(run(fea_linear_, "PATH=/nonexistent"), 4);
  EXPECT_NE(line.find("cannot run 'ccx'"), std::string::npos) << line;
  EXPECT_EQ(contents(dir_ / "f"), linear);
  const auto nonlinear = previous_run("f", "spm-nonlinear");
  test::expect_one_line_error(run(fea_nonlinear_, "PATH=/nonexistent"), 4);
  EXPECT_EQ(contents(dir_ / "f"), nonlinear);
  test::expect_one_line_error(
      run("fea " + wrist_ + " --orientation 0,0,0 --out new/sub", "PATH=/nonexistent"), 4);
  EXPECT_FALSE(std::filesystem::exists(dir_ / "new"));
}

// 10. ccx failing (its partial files written in its working directory): exit 4, or 3 when
//     CalculiX's own *ERROR says it stopped short of the load; the previous run stays.
TEST_F(ReliabilityOutputs, FeaLeavesThePreviousRunWhenCcxFails) {
  const auto linear = previous_run("f", "spm");
  std::string path = fake_ccx(
      "echo partial > spm.dat; echo half > spm.frd; echo 'ccx: broken'; "
      "exit 1");
  std::string line = test::expect_one_line_error(run(fea_linear_, path), 4);
  EXPECT_NE(line.find("ccx failed (exit status 1): ccx: broken"), std::string::npos) << line;
  EXPECT_EQ(contents(dir_ / "f"), linear);
  // Succeeding without results.
  path = fake_ccx("echo done; exit 0");
  line = test::expect_one_line_error(run(fea_linear_, path), 4);
  EXPECT_NE(line.find("ccx failed (no results)"), std::string::npos) << line;
  EXPECT_EQ(contents(dir_ / "f"), linear);
  // Large deflections: CalculiX's verdict is exit 3, and the run is not kept either.
  const auto nonlinear = previous_run("f", "spm-nonlinear");
  path = fake_ccx("echo partial > spm-nonlinear.dat; echo ' *ERROR: too many cutbacks'; exit 1");
  line = test::expect_one_line_error(run(fea_nonlinear_, path), 3);
  EXPECT_NE(line.find("too many cutbacks"), std::string::npos) << line;
  EXPECT_EQ(contents(dir_ / "f"), nonlinear);
}

// 10. Interrupted while ccx runs: ccx is killed and its staging directory (with the files it
//     wrote) removed; the previous run stays.
TEST_F(ReliabilityOutputs, FeaInterruptedLeavesThePreviousRun) {
  const auto linear = previous_run("f", "spm");
  const std::string path = fake_ccx("echo partial > spm.dat; echo $$ > " +
                                    test::quoted((dir_ / "ccx.pid").string()) + "; exec sleep 60");
  const test::RunResult r = shell(path + " " + test::quoted(kCli) + " " + fea_linear_ +
                                  " & pid=$!; while [ ! -s ccx.pid ]; do sleep 0.02; done; "
                                  "kill -TERM $pid; wait $pid; echo status $?");
  EXPECT_NE(r.out.find("status 143"), std::string::npos) << r.out << r.err;
  EXPECT_EQ(contents(dir_ / "f"), linear);
}

// 10. A successful run replaces every file of the previous one (and reports the final paths).
TEST_F(ReliabilityOutputs, FeaReplacesThePreviousRunWhenItSucceeds) {
  if (!std::filesystem::exists("/usr/bin/ccx")) {
    GTEST_SKIP() << "ccx is not installed (Debian's calculix-ccx, make deps)";
  }
  const auto old = previous_run("f", "spm");
  const test::RunResult r = run(fea_linear_ + " --json");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("\"deck\": \"f/spm.inp\""), std::string::npos) << r.out;
  const auto now = contents(dir_ / "f");
  for (const auto& [name, content] : old) {
    ASSERT_EQ(now.count(name), 1u) << name;
    EXPECT_NE(now.at(name), content) << name << " was not replaced";
  }
  for (const auto& [name, content] : now) {
    EXPECT_NE(content, "<dir>") << name << ": a staging directory was left";
  }
}

// 11. .npy output to a stream (a FIFO, a link to /dev/stdout on a pipe, /dev/full) is refused
//     before anything is written (exit 2): its header's row count is written last.
TEST_F(ReliabilityOutputs, BatchRefusesANpyStream) {
  const std::string p = poses(3);
  fifo("f.npy");
  // A reader, so that a regression writes (and is seen) instead of blocking in open().
  const int reader = ::open((dir_ / "f.npy").c_str(), O_RDONLY | O_NONBLOCK);
  ASSERT_GE(reader, 0);
  std::string line = test::expect_one_line_error(
      run("batch " + wrist_ + " --poses " + p + " --out f.npy", "/usr/bin/timeout 20"), 2);
  EXPECT_TRUE(std::regex_search(line, std::regex("--out: expected a regular file .* not a FIFO")))
      << line;
  char byte = 0;
  EXPECT_LE(::read(reader, &byte, 1), 0) << "the FIFO received data";
  ::close(reader);
  // Through a pipe: a link named .npy to /dev/stdout.
  std::filesystem::create_symlink("/dev/stdout", dir_ / "out.npy");
  test::RunResult r = shell("{ " + test::quoted(kCli) + " batch " + wrist_ + " --poses " + p +
                            " --out out.npy; echo $? > status.txt; } | cat > piped.bin");
  EXPECT_EQ(test::read_text(dir_ / "status.txt"), "2\n") << r.err;
  EXPECT_EQ(test::read_text(dir_ / "piped.bin"), "");
  EXPECT_EQ(test::lines_of(r.err).size(), 1u) << r.err;
  EXPECT_NE(r.err.find("--out:"), std::string::npos) << r.err;
  std::filesystem::create_symlink("/dev/full", dir_ / "full.npy");
  line =
      test::expect_one_line_error(run("batch " + wrist_ + " --poses " + p + " --out full.npy"), 2);
  EXPECT_NE(line.find("not a character device"), std::string::npos) << line;
  // CSV still streams to the same places.
  r = shell("{ " + test::quoted(kCli) + " batch " + wrist_ + " --poses " + p +
            " --out /dev/stdout --quiet; echo $? > status.txt; } | cat > piped.csv");
  EXPECT_EQ(test::read_text(dir_ / "status.txt"), "0\n") << r.err;
  EXPECT_EQ(test::lines_of(test::read_text(dir_ / "piped.csv")).size(), 4u);
}

// 19. A write error of .npy output (a file-size limit: the full disk of a regular file) is exit
//     4 with its reason, not a failed seek; the previous file stays.
TEST_F(ReliabilityOutputs, BatchNpyWriteErrorGivesItsReason) {
  const std::string p = poses(2000);
  write("k.npy", "previous\n");
  // ulimit -f counts 512-byte blocks in sh; SIGXFSZ is ignored by the program (a write error).
  const test::RunResult r = shell("ulimit -f 8 && " + test::quoted(kCli) + " batch " + wrist_ +
                                  " --poses " + p + " --out k.npy --quiet");
  const std::string line = test::expect_one_line_error(r, 4);
  EXPECT_NE(line.find(std::string("cannot write 'k.npy' (") + std::strerror(EFBIG) + ")"),
            std::string::npos)
      << line;
  EXPECT_EQ(test::read_text(dir_ / "k.npy"), "previous\n");
  for (const auto& entry : std::filesystem::directory_iterator(dir_)) {
    EXPECT_EQ(entry.path().filename().string().find(".tmp-"), std::string::npos) << entry.path();
  }
}

// 15. Floating-point flags: NaN and the infinities are bad input naming the flag (exit 2),
//     never an internal error (compare --quantile nan was exit 70). One line per flag: the
//     command (run in the scratch directory, which holds p.csv), the flag, the value's form ("{}"
//     replaced by nan, inf, -inf). Every FLOAT flag of every subcommand's --help must be here
//     (EveryFloatFlagIsInTheTable).
struct FlagCase {
  std::string command, flag, value;
};

const std::string kFlagDesign = kExamples + "wrist-rehab.yaml";
const std::string kFlagMapCommand =
    "map " + kFlagDesign + " --grid y:-10:10:3 --index effective-rot-stiffness --out m";
const std::string kFlagCompareCommand = "compare " + kFlagDesign + " --workspace y:-10:10:3";
const std::string kFlagDrawCommand = "draw " + kFlagDesign + " --orientation 0,0,0 --out d.png";

const std::vector<FlagCase> kNumericFlags{
    {"stiffness " + kFlagDesign + " --orientation 0,0,0", "--singularity-threshold", "{}"},
    {"deflection " + kFlagDesign + " --orientation 0,0,0 --wrench 1,0,0,0,0,0",
     "--singularity-threshold", "{}"},
    {"ik " + kFlagDesign + " --orientation 0,0,0", "--singularity-threshold", "{}"},
    {"mechanism " + kFlagDesign + " --orientation 0,0,0", "--singularity-threshold", "{}"},
    {"batch " + kFlagDesign + " --poses p.csv --out k.csv", "--singularity-threshold", "{}"},
    {kFlagMapCommand, "--singularity-threshold", "{}"},
    {kFlagMapCommand, "--vmin", "{}"},
    {kFlagMapCommand, "--vmax", "{}"},
    {kFlagDrawCommand, "--singularity-threshold", "{}"},
    {kFlagDrawCommand, "--force-scale", "{}"},
    {kFlagDrawCommand, "--moment-scale", "{}"},
    {"fea " + kFlagDesign + " --orientation 0,0,0 --out f", "--singularity-threshold", "{}"},
    {kFlagCompareCommand, "--quantile", "{}"},
    {kFlagCompareCommand, "--singularity-threshold", "{}"},
    {"batch " + kFlagDesign + " --poses p.csv --out k.csv", "--linear-tolerance", "{}"},
    {kFlagMapCommand, "--linear-tolerance", "{}"},
    {kFlagCompareCommand, "--linear-tolerance", "{}"},
    // Flags taking lists of numbers (TEXT in --help), parsed by parse_number_list.
    {"stiffness " + kFlagDesign, "--orientation", "0,{},0"},
    {"deflection " + kFlagDesign + " --orientation 0,0,0", "--wrench", "1,0,{},0,0,0"},
    {"fk " + kFlagDesign, "--theta", "0,{},0"},
    {kFlagMapCommand, "--at", "0,0,{}"},
    {kFlagMapCommand, "--cut", "effective-rot-stiffness:{}"},
    {kFlagCompareCommand, "--at", "{},0,0"},
    {"fea " + kFlagDesign + " --orientation 0,0,0 --out f --nonlinear --wrench 1,0,0,0,0,0",
     "--load-factors", "0.5,{}"},
    {"stiffness " + kExamples + "planar-3rrr.yaml", "--pose", "0,{},0"},
};

class NonFiniteFlag : public ReliabilityOutputs, public ::testing::WithParamInterface<FlagCase> {};

TEST_P(NonFiniteFlag, IsBadInputNamingTheFlag) {
  poses(2);
  const FlagCase& c = GetParam();
  for (const std::string value : {"nan", "inf", "-inf"}) {
    std::string text = c.value;
    text.replace(text.find("{}"), 2, value);
    const std::string arguments = c.command + " " + c.flag + "=" + text;
    const std::string line = test::expect_one_line_error(run(arguments), 2);
    EXPECT_NE(line.find(c.flag), std::string::npos) << arguments << "\n" << line;
  }
}

INSTANTIATE_TEST_SUITE_P(EveryNumericFlag, NonFiniteFlag, ::testing::ValuesIn(kNumericFlags),
                         [](const ::testing::TestParamInfo<FlagCase>& param_info) {
                           std::string name = param_info.param.command.substr(
                                                  0, param_info.param.command.find(' ')) +
                                              param_info.param.flag;
                           std::replace(name.begin(), name.end(), '-', '_');
                           return name + "_" + std::to_string(param_info.index);
                         });

// The guard of the class: a FLOAT flag that a subcommand's --help lists and the table lacks.
TEST_F(ReliabilityOutputs, EveryFloatFlagIsInTheTable) {
  std::set<std::pair<std::string, std::string>> covered;
  for (const FlagCase& c : kNumericFlags) {
    covered.emplace(c.command.substr(0, c.command.find(' ')), c.flag);
  }
  const test::RunResult top = run("--help");
  ASSERT_EQ(top.status, 0);
  const std::regex subcommand_line("^  ([a-z]+) ");
  const std::regex float_flag("^ +(--[a-z-]+)(, [^ ]+)? FLOAT");
  std::size_t subcommands = 0, flags = 0;
  for (const std::string& line : test::lines_of(top.out)) {
    std::smatch command;
    if (!std::regex_search(line, command, subcommand_line)) {
      continue;
    }
    ++subcommands;
    const test::RunResult help = run(command[1].str() + " --help");
    for (const std::string& option : test::lines_of(help.out)) {
      std::smatch flag;
      if (std::regex_search(option, flag, float_flag)) {
        ++flags;
        EXPECT_EQ(covered.count({command[1].str(), flag[1].str()}), 1u)
            << command[1] << " " << flag[1] << " is a FLOAT flag without a line in the table";
      }
    }
  }
  EXPECT_GE(subcommands, 13u) << top.out;
  EXPECT_GE(flags, 14u);  // the regular expressions still read CLI11's help
}

// 21. An output PREFIX that is a device, a FIFO or a directory is refused (exit 2) by map and
//     compare, before anything is written (compare --out /dev/stdout made /dev/stdout.csv).
TEST_F(ReliabilityOutputs, OutputPrefixMustNameFiles) {
  fifo("fifo");
  std::filesystem::create_directory(dir_ / "folder");
  std::filesystem::create_symlink("/dev/null", dir_ / "null");
  const std::vector<std::string> commands{
      "map " + wrist_ + " --grid y:-10:10:3 --index effective-rot-stiffness --out ",
      "compare " + wrist_ + " --workspace y:-10:10:3 --out "};
  const auto before = contents(dir_);
  for (const std::string& command : commands) {
    for (const auto& [prefix, kind] :
         std::vector<std::pair<std::string, std::string>>{{"fifo", "a FIFO"},
                                                          {"folder", "a directory"},
                                                          {"folder/", "a directory"},
                                                          {"null", "a character device"},
                                                          {"/dev/stdout", "a "}}) {
      const std::string line =
          test::expect_one_line_error(run(command + prefix, "/usr/bin/timeout 20"), 2);
      EXPECT_NE(line.find("--out: expected a prefix of file names"), std::string::npos) << line;
      EXPECT_NE(line.find("not " + kind), std::string::npos) << line;
    }
  }
  EXPECT_EQ(contents(dir_ / "folder").size(), 0u);
  for (const char* extension : {".csv", ".json", ".png"}) {
    const std::string stray = std::string("/dev/stdout") + extension;
    EXPECT_FALSE(std::filesystem::exists(stray)) << stray;
    std::filesystem::remove(stray);  // a regression's, not to be left in /dev
  }
  auto after = contents(dir_);
  after.erase("stdout.txt");
  after.erase("stderr.txt");
  EXPECT_EQ(after.size(), before.size());
}

// 6. compare --workspace FIFO.csv blocked forever: a workspace file must be a regular file.
//    batch --poses and design files stay streams (documented): a FIFO with a writer works.
TEST_F(ReliabilityOutputs, WorkspaceFileMustBeRegularButPosesMayStream) {
  fifo("w.csv");
  const std::string line = test::expect_one_line_error(
      run("compare " + wrist_ + " --workspace w.csv", "/usr/bin/timeout 20"), 2);
  EXPECT_NE(line.find("--workspace: expected a regular poses file (.csv), not a FIFO, got "),
            std::string::npos)
      << line;
  std::filesystem::create_directory(dir_ / "d.csv");
  EXPECT_NE(test::expect_one_line_error(run("compare " + wrist_ + " --workspace d.csv"), 2)
                .find("not a directory"),
            std::string::npos);
  // draw's script reads the design file again: a FIFO would block it at the second open, so it
  // is refused (the other commands read it once: DesignFileIsReadOnce).
  fifo("design.yaml");
  EXPECT_NE(test::expect_one_line_error(
                run("draw design.yaml --orientation 0,0,0 --out d.png", "/usr/bin/timeout 20"), 2)
                .find("design.yaml: cannot open the design file (it is a FIFO; expected a "
                      "regular file)"),
            std::string::npos);
  fifo("p.csv");
  const test::RunResult r =
      shell("printf 'z,y,x\\n0,0,0\\n0,10,5\\n' > p.csv & /usr/bin/timeout 20 " +
            test::quoted(kCli) + " batch " + test::quoted(wrist_) +
            " --poses p.csv --out - --quiet --fields effective-rot-stiffness");
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(test::lines_of(r.out).size(), 3u) << r.out;
}

// Issue 28: a command reads its design file once (apps/cli_common.hpp, DesignFile), then
// dispatches on its `kind:` and `robot:` and hands the text to the family's reader. Proof: the
// design file is a FIFO that a writer fills once; a second open would block (no writer comes
// again) until the timeout kills the run (status 124, not 0). Before, a stiffness call opened the
// file five times (is_mechanism_file twice, robot_family twice, the reader).
TEST_F(ReliabilityOutputs, DesignFileIsReadOnce) {
  const std::string planar = kExamples + "planar-3rrr.yaml";
  const std::string delta = kExamples + "parallel/delta.yaml";
  const std::string mechanism = kExamples + "mechanisms/delta.yaml";
  const std::vector<std::pair<std::string, std::string>> runs = {
      {wrist_, "stiffness design.yaml --orientation 0,10,5 --json"},
      {wrist_, "stiffness design.yaml --orientation 0,10,5 --loaded --wrench 1,0,0,0,0,0 --json"},
      {wrist_, "deflection design.yaml --orientation 0,10,5 --wrench 1,0,0,0,0,0 --json"},
      {wrist_, "ik design.yaml --orientation 0,10,5 --json"},
      {wrist_, "fk design.yaml --theta -98.5,-81.2,-89 --json"},
      {wrist_, "link design.yaml --link proximal --json"},
      {wrist_, "mechanism design.yaml --orientation 0,10,5 --out m.yaml"},
      {wrist_, "compare design.yaml --workspace y:-10:10:2 --json"},
      {planar, "stiffness design.yaml --pose 0,0,0 --json"},
      {planar, "deflection design.yaml --pose 0,0,0 --wrench 1,0,0,0,0,0 --json"},
      {delta, "stiffness design.yaml --json"},
      {delta, "deflection design.yaml --wrench 1,0,0,0,0,0 --json"},
      {mechanism, "stiffness design.yaml --json"},
      {mechanism, "deflection design.yaml --wrench 1,0,0,0,0,0 --json"},
      {mechanism, "link design.yaml --json"},
  };
  fifo("design.yaml");
  for (const auto& [file, arguments] : runs) {
    // The writer is bounded too: a run that fails before reading leaves no blocked process.
    const test::RunResult r = shell("/usr/bin/timeout 20 cat " + test::quoted(file) +
                                    " > design.yaml & /usr/bin/timeout 20 " + test::quoted(kCli) +
                                    " " + arguments + " > out.txt; s=$?; wait; exit $s");
    EXPECT_EQ(r.status, 0) << arguments << " on " << file << ": " << r.err;
  }
  // batch's poses from a FIFO as well: two streams, each read once.
  fifo("p.csv");
  const test::RunResult r =
      shell("/usr/bin/timeout 20 cat " + test::quoted(wrist_) +
            " > design.yaml & printf 'z,y,x\\n0,0,0\\n0,10,5\\n' > p.csv & /usr/bin/timeout 20 " +
            test::quoted(kCli) +
            " batch design.yaml --poses p.csv --out - --quiet --fields effective-rot-stiffness");
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(test::lines_of(r.out).size(), 3u) << r.out;
}

}  // namespace
}  // namespace msa
