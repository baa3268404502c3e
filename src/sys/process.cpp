#include "msa/sys/process.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <thread>

#include "msa/errors.hpp"
#include "msa/sys/cleanup.hpp"
#include "msa/sys/text.hpp"

extern char** environ;

namespace msa::sys {

namespace {

// The executable for `program`: as given when it has a '/', else the first executable in PATH.
std::string find_executable(const std::string& program) {
  // Absolute: the child changes to its working directory before execve.
  if (program.find('/') != std::string::npos) {
    return std::filesystem::absolute(program).string();
  }
  const char* path = std::getenv("PATH");
  std::string directories = path != nullptr ? path : "/usr/local/bin:/usr/bin:/bin";
  std::size_t start = 0;
  while (start <= directories.size()) {
    const std::size_t end = std::min(directories.find(':', start), directories.size());
    const std::string directory = directories.substr(start, end - start);
    const std::string candidate = (directory.empty() ? "." : directory) + "/" + program;
    struct stat info {};
    if (::stat(candidate.c_str(), &info) == 0 && S_ISREG(info.st_mode) &&
        ::access(candidate.c_str(), X_OK) == 0) {
      return std::filesystem::absolute(candidate).string();
    }
    start = end + 1;
  }
  return "";
}

}  // namespace

ProcessResult run_process(const ProcessRequest& request, const std::string& hint) {
  const std::string& program = request.arguments.at(0);
  const std::string executable = find_executable(program);
  const std::string advice = hint.empty() ? "" : "; " + hint;
  if (executable.empty()) {
    throw EnvironmentFailure("cannot run " + sys::quoted(program) + " (not found in PATH" + advice +
                             ")");
  }
  // Everything the child needs is prepared here: after fork() it may only call async-signal-safe
  // functions (this process has threads).
  std::vector<std::string> environment_text;
  for (char** entry = environ; *entry != nullptr; ++entry) {
    const std::string text = *entry;
    bool replaced = false;
    for (const auto& [name, value] : request.environment) {
      replaced = replaced || text.compare(0, name.size() + 1, name + "=") == 0;
    }
    if (!replaced) {
      environment_text.push_back(text);
    }
  }
  for (const auto& [name, value] : request.environment) {
    environment_text.push_back(name + "=" + value);
  }
  std::vector<char*> argv, envp;
  std::vector<std::string> arguments = request.arguments;
  for (std::string& argument : arguments) {
    argv.push_back(argument.data());
  }
  argv.push_back(nullptr);
  for (std::string& entry : environment_text) {
    envp.push_back(entry.data());
  }
  envp.push_back(nullptr);
  // Absolute: the child opens the log after changing to its working directory.
  const std::string log =
      request.log_path.empty() ? "/dev/null" : std::filesystem::absolute(request.log_path).string();

  int report[2];  // the child writes errno here if it cannot exec; closed on exec (O_CLOEXEC)
  if (::pipe2(report, O_CLOEXEC) != 0) {
    const int error = errno;
    throw EnvironmentFailure(std::string("cannot start a process (") + std::strerror(error) + ")");
  }
  const pid_t parent = ::getpid();
  const BlockedSignals blocked;  // until the child is registered: a signal then kills it too
  const pid_t pid = ::fork();
  if (pid < 0) {
    const int error = errno;
    ::close(report[0]);
    ::close(report[1]);
    throw EnvironmentFailure(std::string("cannot start a process (") + std::strerror(error) + ")");
  }
  if (pid == 0) {
    ::close(report[0]);
    unblock_signals_in_child();
    const auto die = [&](int error) {
      const ssize_t ignored = ::write(report[1], &error, sizeof(error));
      (void)ignored;
      ::_exit(127);
    };
    ::prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (::getppid() != parent) {
      ::_exit(127);  // the parent died before the line above
    }
    // The dispositions this process had before its cleanup handlers (an inherited SIG_IGN, as
    // under nohup, stays ignored in the child).
    restore_signal_dispositions();
    if (!request.working_directory.empty() && ::chdir(request.working_directory.c_str()) != 0) {
      die(errno);
    }
    const int out = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    const int in = ::open("/dev/null", O_RDONLY | O_CLOEXEC);
    if (out < 0 || in < 0 || ::dup2(in, 0) < 0 || ::dup2(out, 1) < 0 || ::dup2(out, 2) < 0) {
      die(errno);
    }
    ::execve(executable.c_str(), argv.data(), envp.data());
    die(errno);
  }
  ::close(report[1]);
  const int slot = register_child(pid);
  blocked.release();
  int exec_error = 0;
  ssize_t got = 0;
  do {
    got = ::read(report[0], &exec_error, sizeof(exec_error));
  } while (got < 0 && errno == EINTR);
  ::close(report[0]);
  int status = 0;
  if (got == static_cast<ssize_t>(sizeof(exec_error))) {
    ::waitpid(pid, &status, 0);
    unregister_child(slot);
    throw EnvironmentFailure("cannot run " + sys::quoted(program) + " (" +
                             std::strerror(exec_error) + advice + ")");
  }
  const auto deadline =
      std::chrono::steady_clock::now() + std::chrono::duration<double>(request.timeout_seconds);
  for (;;) {
    const pid_t done = ::waitpid(pid, &status, WNOHANG);
    if (done == pid) {
      break;
    }
    if (done < 0 && errno != EINTR) {
      const int error = errno;
      unregister_child(slot);
      throw EnvironmentFailure(std::string("lost the child process (") + std::strerror(error) +
                               ")");
    }
    if (std::chrono::steady_clock::now() > deadline) {
      ::kill(pid, SIGKILL);
      ::waitpid(pid, &status, 0);
      unregister_child(slot);
      throw EnvironmentFailure(sys::quoted(program) + " did not finish within " +
                               std::to_string(static_cast<long>(request.timeout_seconds)) +
                               " s (killed)");
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  unregister_child(slot);
  ProcessResult result;
  if (WIFEXITED(status)) {
    result.exit_status = WEXITSTATUS(status);
  } else if (WIFSIGNALED(status)) {
    result.signal_number = WTERMSIG(status);
  }
  return result;
}

std::string last_line_of(const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  if (!file) {
    return "";
  }
  file.seekg(0, std::ios::end);
  const std::streamoff size = file.tellg();
  if (size < 0) {
    return "";  // not a regular file
  }
  const std::streamoff start = size > 65536 ? size - 65536 : 0;
  file.seekg(start);
  std::string text(static_cast<std::size_t>(size - start), '\0');
  file.read(text.data(), static_cast<std::streamsize>(text.size()));
  while (!text.empty() && (text.back() == '\n' || text.back() == '\r' || text.back() == ' ')) {
    text.pop_back();
  }
  const std::size_t newline = text.rfind('\n');
  return escaped(newline == std::string::npos ? text : text.substr(newline + 1), 200);
}

std::string executable_directory() {
  std::error_code error;
  const std::filesystem::path program = std::filesystem::read_symlink("/proc/self/exe", error);
  return error ? std::string() : program.parent_path().string();
}

}  // namespace msa::sys
