#include "msa/io/input_file.hpp"

#include <cerrno>
#include <cstring>
#include <fstream>

#include "msa/sys/text.hpp"

namespace msa::io {

std::string read_text_file(const std::string& path, const std::string& what,
                           std::size_t max_bytes) {
  std::ifstream file(path, std::ios::binary);
  if (!file) {
    throw InputFileError(sys::escaped(path, 200) + ": cannot open " + what + " (" +
                         std::strerror(errno) + ")");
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
    throw InputFileError(sys::escaped(path, 200) + ": cannot read " + what + " (" +
                         std::strerror(errno) + ")");
  }
  return content;
}

}  // namespace msa::io
