#include "msa/io/input_file.hpp"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "msa/errors.hpp"
#include "msa/sys/text.hpp"

namespace msa::io {

std::string read_text_file(const std::string& path, const std::string& what,
                           std::size_t max_bytes) {
  // A directory opens on Linux and fails only when read, which would look like a failing disk
  // (exit 4): it is the user's path that is wrong (exit 2, and located when a file names it).
  std::error_code ignored;
  if (std::filesystem::is_directory(path, ignored)) {
    throw InputFileError(sys::escaped(path, 200) + ": cannot open " + what +
                         " (it is a directory; expected a file)");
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

}  // namespace msa::io
