#pragma once
/// @file
/// The outputs of one command, written so that they appear together or not at all
/// (docs/reliability.md):
/// - a regular file (or a name that does not exist yet) is written to a fresh temporary file in
///   the same directory (created exclusively, never through a symlink, registered for removal on
///   signals) and renamed over the target only when every output of the command is complete;
///   the previous file stays until then, and stays if anything fails;
/// - a symlink is followed: its target is replaced the same way and the link stays a link;
/// - a device, FIFO or socket (/dev/stdout, /dev/null, a pipe) is written in place, as a stream;
/// - a directory, or a file that is also one of the command's inputs, is refused (exit 2).
/// Write errors (a full disk, a read-only directory) raise EnvironmentFailure with strerror.

#include <sys/types.h>

#include <memory>
#include <ostream>
#include <string>
#include <vector>

namespace msa::sys {

class OutputFiles {
 public:
  OutputFiles();
  ~OutputFiles();  ///< removes every temporary file not committed
  OutputFiles(const OutputFiles&) = delete;
  OutputFiles& operator=(const OutputFiles&) = delete;

  /// A file the command reads: no output may be the same file (UsageError naming both flags).
  void add_input(const std::string& path, const std::string& flag);

  /// Opens an output; `flag` names it in messages ("--out"). The stream stays valid until
  /// commit() or destruction. Refuses (UsageError) a directory, an input, or a path given twice.
  std::ostream& open(const std::string& path, const std::string& flag);

  /// Reserves an output that another program writes: returns the path it must write to (a
  /// temporary file in the target's directory, or the device itself). Committed like open().
  std::string reserve(const std::string& path, const std::string& flag);

  /// Reserves outputs PREFIX + each extension that another command writes as a group, named by
  /// a prefix (`map --out PREFIX`): returns the temporary prefix it must write to (a hidden name
  /// beside PREFIX, the same for every extension). The other command may replace the reserved
  /// files (by renaming its own onto them); they are committed like reserve().
  std::string reserve_group(const std::string& prefix, const std::vector<std::string>& extensions,
                            const std::string& flag);

  /// A file an earlier run of the command may have left that this run does not write (an
  /// optimisation without a feasible design has no best.yaml): removed by commit(), after the
  /// new outputs are in place, so that the directory holds one run's files only.
  void remove_on_commit(const std::string& path, const std::string& flag);

  /// Flushes every stream and checks it (EnvironmentFailure on a write error), so that another
  /// program can read the outputs at written_path() before commit().
  void flush();

  /// Where the k-th output is being written (its temporary file, or the device itself).
  const std::string& written_path(std::size_t k) const;

  /// Flushes and checks every stream, syncs the temporary files to disk, then renames them onto
  /// their targets. Throws EnvironmentFailure (and removes the temporaries) on any failure.
  void commit();

  /// The path the user gave for the k-th output, in the order of open()/reserve().
  const std::string& target(std::size_t k) const;

  struct Output;

 private:
  Output& prepare(const std::string& path, const std::string& flag,
                  const std::string& temporary_name = "");
  std::vector<std::unique_ptr<Output>> outputs_;
  std::vector<std::pair<std::string, std::string>> stale_;  // path, flag
  struct Input {
    std::string path, flag;
    dev_t device;
    ino_t inode;
  };
  std::vector<Input> inputs_;
};

/// Creates a directory for outputs (and its parents); EnvironmentFailure with the reason
/// otherwise, naming `flag`.
void create_output_directory(const std::string& path, const std::string& flag);

}  // namespace msa::sys
