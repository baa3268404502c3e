#include "msa/io/input_file.hpp"

#include <sys/stat.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "msa/errors.hpp"
#include "msa/sys/text.hpp"

namespace msa::io {

std::string read_text_file(const std::string& path, const std::string& what, std::size_t max_bytes,
                           Streams streams) {
  // A directory opens on Linux and fails only when read, which would look like a failing disk
  // (exit 4): it is the user's path that is wrong (exit 2, and located when a file names it).
  const std::string kind = special_file_kind(path);
  if (kind == "a directory") {
    throw InputFileError(sys::escaped(path, 200) + ": cannot open " + what +
                         " (it is a directory; expected a file)");
  }
  // A FIFO (a pipe, <(...)) blocks in open() until a writer comes, and can be read only once: a
  // file read more than once (a study's design: by the study reader, then by each run) would
  // hang at the second open, so it is refused unless the caller reads it once. A character
  // device is bounded by max_bytes (/dev/zero).
  if ((kind == "a FIFO" && streams == Streams::refused) || kind == "a socket") {
    throw InputFileError(sys::escaped(path, 200) + ": cannot open " + what + " (it is " + kind +
                         "; expected a regular file)");
  }
  std::ifstream file(path, std::ios::binary);
  if (!file) {
    const int error = errno;
    throw InputFileError(sys::escaped(path, 200) + ": cannot open " + what + " (" +
                         std::strerror(error) + ")");
  }
  std::string content;
  char buffer[65536];
  while (file) {
    file.read(buffer, sizeof(buffer));
    content.append(buffer, static_cast<std::size_t>(file.gcount()));
    if (content.size() > max_bytes) {
      throw InputFileError(sys::escaped(path, 200) + ": " + what + " is larger than " +
                           std::to_string(max_bytes >> 20) + " MiB (expected a text file)");
    }
  }
  if (file.bad()) {
    const int error = errno;  // a read error: the disk, not the input
    throw EnvironmentFailure(sys::escaped(path, 200) + ": cannot read " + what + " (" +
                             std::strerror(error) + ")");
  }
  return content;
}

std::string special_file_kind(const std::string& path) {
  struct stat info {};
  if (::stat(path.c_str(), &info) != 0 || S_ISREG(info.st_mode)) {
    return "";
  }
  if (S_ISDIR(info.st_mode)) {
    return "a directory";
  }
  if (S_ISFIFO(info.st_mode)) {
    return "a FIFO";
  }
  if (S_ISCHR(info.st_mode)) {
    return "a character device";
  }
  if (S_ISBLK(info.st_mode)) {
    return "a block device";
  }
  return S_ISSOCK(info.st_mode) ? "a socket" : "not a regular file";
}

}  // namespace msa::io
