// libFuzzer harness: the argument parser (CLI11 with the project's checks) and the value parsers
// every subcommand uses, on argument vectors made of the input split at NUL bytes. Documented
// outcomes only: exit status 0 (help, version, a valid command line) or 2 (bad arguments) from
// parsing, which runs no subcommand, and the documented exceptions from the value parsers.
#include <cstdint>
#include <cstdlib>
#include <iostream>
#include <streambuf>
#include <string>
#include <vector>

#include "cli_common.hpp"
#include "commands.hpp"
#include "msa/errors.hpp"
#include "msa/io/poses_csv.hpp"
#include "msa/spm/design.hpp"
#include "msa/spm/map.hpp"

namespace {

// Parsing prints help and messages (std::cout, std::cerr): into a sink, so that the fuzzer's own
// report (on the stderr file descriptor) stays readable.
struct Silence {
  Silence() {
    std::cout.rdbuf(&sink);
    std::cerr.rdbuf(&sink);
  }
  struct Sink : std::streambuf {
    int_type overflow(int_type c) override { return traits_type::not_eof(c); }
    std::streamsize xsputn(const char*, std::streamsize count) override { return count; }
  } sink;
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static Silence silence;
  std::vector<std::string> arguments{"msa-stiffness"};
  std::string current;
  for (std::size_t k = 0; k < size; ++k) {
    if (data[k] == 0) {
      arguments.push_back(current);
      current.clear();
    } else {
      current += static_cast<char>(data[k]);
    }
  }
  arguments.push_back(current);
  std::vector<char*> argv;
  for (std::string& argument : arguments) {
    argv.push_back(argument.data());
  }
  argv.push_back(nullptr);
  const int status =
      msa::cli::run_command_line(static_cast<int>(arguments.size()), argv.data(), false);
  if (status != 0 && status != 2) {
    std::abort();
  }
  for (const std::string& argument : arguments) {
    try {
      msa::cli::parse_number_list(argument, 3, "--orientation", "three angles", 1e5);
    } catch (const msa::cli::UsageError&) {
    }
    try {
      msa::cli::parse_mode(argument, msa::spm::Design{});  // three legs, no file mode
    } catch (const msa::cli::UsageError&) {
    }
    try {
      msa::cli::parse_wrench(argument);
    } catch (const msa::cli::UsageError&) {
    }
    try {
      msa::spm::parse_grid(argument);
    } catch (const msa::InvalidInput&) {
    }
    msa::Vector3d pose;
    msa::io::parse_three_angles(argument.data(), argument.data() + argument.size(), pose);
  }
  return 0;
}
