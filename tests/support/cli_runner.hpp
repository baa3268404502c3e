#pragma once
// Runs the msa-stiffness binary for end-to-end tests: stdout, stderr and the exit status.

#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "msa/types.hpp"

namespace msa::test {

/// The program under test (the build tree's bin/msa-stiffness).
inline const std::string kCli = MSA_CLI_PATH;

struct RunResult {
  int status = -1;  ///< the exit status, or -1 when the program did not exit normally
  std::string out;
  std::string err;
};

/// Quotes text for the shell.
std::string quoted(const std::string& text);
/// The whole content of a file ("" when missing).
std::string read_text(const std::filesystem::path& path);
std::vector<std::string> lines_of(const std::string& text);
/// The comma-separated cells of a CSV line (no quoting; a trailing comma gives an empty cell).
std::vector<std::string> csv_cells(const std::string& line);

/// Runs `program arguments` (arguments already quoted where needed) with no standard input,
/// capturing both streams in files under `scratch`.
RunResult run_program(const std::string& program, const std::string& arguments,
                      const std::filesystem::path& scratch);

/// A failed run: `status`, nothing on stdout, exactly one line on stderr, which is returned.
std::string expect_one_line_error(const RunResult& r, int status);

/// A run's exit status (-1 when it did not exit normally), wall time and peak resident memory.
struct Measured {
  int status = -1;
  double seconds = 0.0;
  double peak_mib = 0.0;
};

/// Runs the program with `arguments` (no shell), its output to /dev/null, and measures it: the
/// peak memory from wait4 (the child's own, with the children it waited for, e.g. a picture's
/// Python), so other tests' children do not enter it. `environment`: NAME=VALUE entries added.
Measured run_measured(const std::vector<std::string>& arguments,
                      const std::vector<std::string>& environment = {});

/// Whether the program under test is the sanitized build (make sanitize sets MSA_SANITIZED=1):
/// about ten times slower, with other memory figures.
bool sanitized();

/// A fresh scratch directory named after the running test.
std::filesystem::path scratch_directory();

/// A 6x6 matrix from the JSON rows of a command's output.
Matrix6d matrix6_of(const nlohmann::json& rows);

/// The fixture of the end-to-end command tests: a fresh scratch directory per test, the program
/// (msa-stiffness) run with arguments, or with --json (then exit 0, nothing on stderr, the JSON).
class CommandTest : public ::testing::Test {
 protected:
  void SetUp() override;
  void TearDown() override;
  RunResult run(const std::string& arguments) const;
  nlohmann::json run_json(const std::string& arguments) const;
  /// A failed run: `status`, one line on stderr (returned).
  std::string error(const std::string& arguments, int status) const;
  std::filesystem::path dir_;
};

}  // namespace msa::test
