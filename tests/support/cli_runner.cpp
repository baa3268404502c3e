#include "support/cli_runner.hpp"

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <sstream>

namespace msa::test {

std::string quoted(const std::string& text) {
  std::string result = "'";
  for (char c : text) {
    if (c == '\'') {
      result += "'\\''";
    } else {
      result += c;
    }
  }
  return result + "'";
}

std::string read_text(const std::filesystem::path& path) {
  std::ifstream file(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(file), std::istreambuf_iterator<char>());
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream stream(text);
  std::string line;
  while (std::getline(stream, line)) {
    lines.push_back(line);
  }
  return lines;
}

std::vector<std::string> csv_cells(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream stream(line);
  std::string cell;
  while (std::getline(stream, cell, ',')) {
    cells.push_back(cell);
  }
  if (!line.empty() && line.back() == ',') {
    cells.push_back("");
  }
  return cells;
}

RunResult run_program(const std::string& program, const std::string& arguments,
                      const std::filesystem::path& scratch) {
  const std::filesystem::path out = scratch / "stdout.txt";
  const std::filesystem::path err = scratch / "stderr.txt";
  const std::string command = quoted(program) + " " + arguments + " >" + quoted(out.string()) +
                              " 2>" + quoted(err.string()) + " </dev/null";
  const int raw = std::system(command.c_str());
  RunResult result;
  result.status = raw != -1 && WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  result.out = read_text(out);
  result.err = read_text(err);
  return result;
}

std::string expect_one_line_error(const RunResult& r, int status) {
  EXPECT_EQ(r.status, status) << "stderr: " << r.err;
  EXPECT_EQ(r.out, "") << "stdout must stay empty on error";
  const std::vector<std::string> lines = lines_of(r.err);
  EXPECT_EQ(lines.size(), 1u) << "stderr: " << r.err;
  EXPECT_TRUE(!r.err.empty() && r.err.back() == '\n') << "stderr: " << r.err;
  return lines.empty() ? std::string() : lines.front();
}

std::filesystem::path scratch_directory() {
  const ::testing::TestInfo* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("msa_test_" + std::to_string(::getpid()) + "_" +
                                                info->test_suite_name() + "_" + info->name());
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

Matrix6d matrix6_of(const nlohmann::json& rows) {
  Matrix6d M;
  for (int r = 0; r < 6; ++r) {
    for (int c = 0; c < 6; ++c) {
      M(r, c) = rows.at(r).at(c).get<double>();
    }
  }
  return M;
}

Measured run_measured(const std::vector<std::string>& arguments,
                      const std::vector<std::string>& environment) {
  std::vector<std::string> copies{kCli};
  copies.insert(copies.end(), arguments.begin(), arguments.end());
  std::vector<char*> argv;
  for (std::string& a : copies) {
    argv.push_back(a.data());
  }
  argv.push_back(nullptr);
  std::fflush(nullptr);  // or the child's freopen would write the parent's buffers again
  const auto start = std::chrono::steady_clock::now();
  const pid_t pid = fork();
  if (pid == 0) {
    if (std::freopen("/dev/null", "w", stdout) == nullptr ||
        std::freopen("/dev/null", "w", stderr) == nullptr) {
      _exit(127);
    }
    for (const std::string& entry : environment) {
      ::putenv(const_cast<char*>(entry.c_str()));  // the child's own copy of the strings
    }
    execv(argv[0], argv.data());
    _exit(127);
  }
  Measured m;
  int status = 0;
  rusage usage{};
  if (pid < 0 || wait4(pid, &status, 0, &usage) != pid) {
    return m;
  }
  m.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  m.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  m.peak_mib = static_cast<double>(usage.ru_maxrss) / 1024.0;  // KiB on Linux
  return m;
}

bool sanitized() {
  const char* value = std::getenv("MSA_SANITIZED");
  return value != nullptr && std::string(value) == "1";
}

void CommandTest::SetUp() {
  dir_ = scratch_directory();
}

void CommandTest::TearDown() {
  std::filesystem::remove_all(dir_);
}

RunResult CommandTest::run(const std::string& arguments) const {
  return run_program(MSA_CLI_PATH, arguments, dir_);
}

nlohmann::json CommandTest::run_json(const std::string& arguments) const {
  const RunResult r = run(arguments + " --json");
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.err, "");
  return nlohmann::json::parse(r.out);
}

std::string CommandTest::error(const std::string& arguments, int status) const {
  return expect_one_line_error(run(arguments), status);
}

}  // namespace msa::test
