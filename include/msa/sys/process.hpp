#pragma once
/// @file
/// Running an external program (ccx, Debian's python3) without a shell: an argument vector, a
/// working directory, its output to a log file, a timeout, and the child killed when this process
/// ends (PR_SET_PDEATHSIG) or is interrupted (cleanup.hpp). No argument is ever parsed by a shell.

#include <string>
#include <utility>
#include <vector>

namespace msa::sys {

struct ProcessRequest {
  std::vector<std::string>
      arguments;  ///< program (looked up in PATH if it has no '/') and its arguments
  std::string working_directory;  ///< empty: the current one
  std::string log_path;           ///< stdout and stderr go here (empty: /dev/null)
  std::vector<std::pair<std::string, std::string>> environment;  ///< added or replaced variables
  double timeout_seconds = 3600.0;
};

struct ProcessResult {
  int exit_status = 0;    ///< the program's exit status (when it exited)
  int signal_number = 0;  ///< the signal that ended it, or 0
  bool succeeded() const { return signal_number == 0 && exit_status == 0; }
};

/// Runs the program and waits for it. Throws EnvironmentFailure when it cannot be started (not
/// found, not executable: the reason and `hint`, e.g. the Debian package to install) or when it
/// outlives the timeout (it is killed).
ProcessResult run_process(const ProcessRequest& request, const std::string& hint = "");

/// The last non-empty line of a text file (at most the last 64 KiB are read), escaped for a
/// message; empty when there is none.
std::string last_line_of(const std::string& path);

/// The folder of the running program (/proc/self/exe, symlinks resolved), so that an installed
/// program finds what was installed beside it (its Python package) wherever the prefix is; empty
/// when the system cannot tell.
std::string executable_directory();

}  // namespace msa::sys
