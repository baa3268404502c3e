#include "msa/sys/directory_lock.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>

#include "msa/errors.hpp"
#include "msa/sys/text.hpp"

namespace msa::sys {

namespace {

// The process holding a flock on the inode, from /proc/locks ("1: FLOCK ADVISORY WRITE PID
// MAJ:MIN:INODE 0 EOF"); 0 when it cannot be told (another kernel, a lock on another machine).
long lock_holder(const struct stat& info) {
  std::ifstream locks("/proc/locks");
  std::string line;
  while (std::getline(locks, line)) {
    std::istringstream fields(line);
    std::string number, kind, advisory, access, device;
    long pid = 0;
    if (!(fields >> number >> kind >> advisory >> access >> pid >> device) || kind != "FLOCK") {
      continue;
    }
    const std::size_t last = device.rfind(':');
    if (last != std::string::npos &&
        device.substr(last + 1) == std::to_string(static_cast<unsigned long>(info.st_ino))) {
      return pid;
    }
  }
  return 0;
}

}  // namespace

DirectoryLock::DirectoryLock(const std::string& directory, const std::string& flag) {
  fd_ = ::open(directory.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd_ < 0) {
    const int error = errno;
    throw EnvironmentFailure(flag + ": cannot open the directory " + quoted(directory) + " (" +
                             std::strerror(error) + ")");
  }
  if (::flock(fd_, LOCK_EX | LOCK_NB) == 0) {
    return;
  }
  const int error = errno;
  struct stat info {};
  const long holder = ::fstat(fd_, &info) == 0 ? lock_holder(info) : 0;
  ::close(fd_);
  fd_ = -1;
  if (error != EWOULDBLOCK) {
    throw EnvironmentFailure(flag + ": cannot lock the directory " + quoted(directory) + " (" +
                             std::strerror(error) + ")");
  }
  throw EnvironmentFailure(
      flag + ": the directory " + quoted(directory) + " is being written by another run" +
      (holder > 0 ? " (process " + std::to_string(holder) + ")" : std::string()) +
      "; wait for it to finish or choose another directory");
}

DirectoryLock::~DirectoryLock() {
  if (fd_ >= 0) {
    ::close(fd_);  // releases the lock
  }
}

}  // namespace msa::sys
