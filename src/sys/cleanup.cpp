#include "msa/sys/cleanup.hpp"

#include <dirent.h>
#include <fcntl.h>
#include <pthread.h>
#include <signal.h>
#include <time.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <mutex>

#include "msa/errors.hpp"

namespace msa::sys {

namespace {

constexpr int kSlots = 64;
constexpr std::size_t kPathBytes = 4096;

struct TemporarySlot {
  std::atomic<bool> used{false};
  char path[kPathBytes];
};
struct ChildSlot {
  std::atomic<pid_t> pid{0};
};

TemporarySlot temporaries[kSlots];
ChildSlot children[kSlots];
std::mutex claim_mutex;  // claiming a slot; the handler only reads the atomics

// A registered directory (fea's staging directory, where ccx names its own files): its entries,
// then itself; async-signal-safe calls only (open, getdents64, unlinkat, rmdir, nanosleep). A
// child killed a moment ago may still finish creating a file: the directory is read again.
void remove_directory(const char* path) {
  for (int attempt = 0; attempt < 100; ++attempt) {
    const int fd = ::open(path, O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
    if (fd < 0) {
      return;
    }
    alignas(struct dirent64) char buffer[8192];
    for (ssize_t got; (got = ::getdents64(fd, buffer, sizeof(buffer))) > 0;) {
      for (ssize_t at = 0; at < got;) {
        const auto* entry = reinterpret_cast<const struct dirent64*>(buffer + at);
        at += entry->d_reclen;
        const char* name = entry->d_name;
        if (std::strcmp(name, ".") != 0 && std::strcmp(name, "..") != 0) {
          ::unlinkat(fd, name, 0);
        }
      }
    }
    ::close(fd);
    if (::rmdir(path) == 0 || errno != ENOTEMPTY) {
      return;
    }
    const struct timespec pause { 0, 1000000 };
    ::nanosleep(&pause, nullptr);
  }
}

extern "C" void on_signal(int signal_number) {
  for (ChildSlot& child : children) {
    const pid_t pid = child.pid.load();
    if (pid > 0) {
      ::kill(pid, SIGKILL);
    }
  }
  for (TemporarySlot& slot : temporaries) {
    // unlink refuses a directory (EISDIR on Linux, EPERM in POSIX).
    if (slot.used.load() && ::unlink(slot.path) != 0 && (errno == EISDIR || errno == EPERM)) {
      remove_directory(slot.path);
    }
  }
  ::signal(signal_number, SIG_DFL);
  ::raise(signal_number);
}

}  // namespace

namespace {
constexpr int kHandled[] = {SIGINT, SIGTERM, SIGHUP, SIGPIPE, SIGQUIT};
struct sigaction original[sizeof(kHandled) / sizeof(kHandled[0])];
bool installed[sizeof(kHandled) / sizeof(kHandled[0])] = {};

sigset_t handled_set() {
  sigset_t set;
  sigemptyset(&set);
  for (int signal_number : kHandled) {
    sigaddset(&set, signal_number);
  }
  return set;
}
}  // namespace

void install_cleanup_on_signals() {
  struct sigaction action {};
  action.sa_handler = on_signal;
  action.sa_mask = handled_set();
  for (std::size_t k = 0; k < sizeof(kHandled) / sizeof(kHandled[0]); ++k) {
    ::sigaction(kHandled[k], nullptr, &original[k]);
    // A signal ignored by whoever started us (nohup, a background job) stays ignored.
    if (original[k].sa_handler != SIG_IGN) {
      ::sigaction(kHandled[k], &action, nullptr);
      installed[k] = true;
    }
  }
  // Past a file-size limit (ulimit -f) write() then fails with EFBIG, reported as exit 4, instead
  // of the process dying with its temporary file in place.
  ::signal(SIGXFSZ, SIG_IGN);
}

void restore_signal_dispositions() {
  for (std::size_t k = 0; k < sizeof(kHandled) / sizeof(kHandled[0]); ++k) {
    if (installed[k]) {
      ::sigaction(kHandled[k], &original[k], nullptr);
    }
  }
  ::signal(SIGXFSZ, SIG_DFL);
}

BlockedSignals::BlockedSignals() {
  const sigset_t set = handled_set();
  ::pthread_sigmask(SIG_BLOCK, &set, &previous_);
}

void BlockedSignals::release() const {
  if (!released_) {
    released_ = true;
    ::pthread_sigmask(SIG_SETMASK, &previous_, nullptr);
  }
}

BlockedSignals::~BlockedSignals() {
  release();
}

void unblock_signals_in_child() {
  const sigset_t set = handled_set();
  ::pthread_sigmask(SIG_UNBLOCK, &set, nullptr);
}

int register_temporary(const std::string& path) {
  if (path.size() + 1 > kPathBytes) {
    throw EnvironmentFailure("the output path is too long (" + std::to_string(path.size()) +
                             " bytes)");
  }
  const std::lock_guard<std::mutex> lock(claim_mutex);
  for (int k = 0; k < kSlots; ++k) {
    if (!temporaries[k].used.load()) {
      std::memcpy(temporaries[k].path, path.c_str(), path.size() + 1);
      temporaries[k].used.store(true);
      return k;
    }
  }
  throw EnvironmentFailure("too many temporary files open at once");
}

void unregister_temporary(int slot) {
  if (slot >= 0 && slot < kSlots) {
    temporaries[slot].used.store(false);
  }
}

int register_child(pid_t pid) {
  const std::lock_guard<std::mutex> lock(claim_mutex);
  for (int k = 0; k < kSlots; ++k) {
    if (children[k].pid.load() == 0) {
      children[k].pid.store(pid);
      return k;
    }
  }
  return -1;  // the child still dies with its parent (PR_SET_PDEATHSIG)
}

void unregister_child(int slot) {
  if (slot >= 0 && slot < kSlots) {
    children[slot].pid.store(0);
  }
}

}  // namespace msa::sys
