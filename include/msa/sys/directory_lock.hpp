#pragma once
/// @file
/// One writer per output directory (docs/reliability.md, "Output directories"): `sweep` and
/// `optimize` hold an exclusive advisory lock (flock) on their `--out` directory while they
/// write it, so that two runs into one directory cannot leave the files of one beside those of
/// the other. The lock is the directory's own (no lock file is left behind) and ends with the
/// process, also when it is killed.

#include <string>

namespace msa::sys {

class DirectoryLock {
 public:
  /// Locks `directory` (which must exist). A directory another process holds is
  /// EnvironmentFailure naming `flag`, the directory and, where the system says it, that
  /// process's id: the second run stops at once rather than wait for an unbounded time.
  DirectoryLock(const std::string& directory, const std::string& flag);
  ~DirectoryLock();
  DirectoryLock(const DirectoryLock&) = delete;
  DirectoryLock& operator=(const DirectoryLock&) = delete;

 private:
  int fd_ = -1;
};

}  // namespace msa::sys
