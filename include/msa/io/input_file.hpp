#pragma once
/// @file
/// Errors in input files (design files, pose CSVs, study files): one line that starts with
/// FILE:LINE[:COLUMN]: and says what was expected; the command line prints it as it is, exit 2.
/// And bounded reading: no input is read past a size limit (/dev/zero as a design file ends in an
/// error, not in exhausted memory).

#include <cstddef>
#include <stdexcept>
#include <string>

namespace msa::io {

class InputFileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// An invalid design, mechanism or study file: "FILE:LINE:COLUMN: key 'a.b': expected ..., got
/// ..." (every reader's, hence here, below the robot families; io/design_yaml.hpp includes it).
class DesignFileError : public InputFileError {
 public:
  using InputFileError::InputFileError;
};

/// Design and study files are small: more than this is refused.
constexpr std::size_t kMaxTextFileBytes = std::size_t{1} << 20;

/// Whether read_text_file takes a FIFO: a stream can be read only once, so only a caller that
/// reads the file once and keeps its text (the command line's design file) allows it.
enum class Streams { refused, allowed };

/// The whole file (at most `max_bytes`; InputFileError beyond, or when it cannot be opened or
/// read, naming `what`, e.g. "the design file"). A socket is always refused, a FIFO unless
/// `streams` allows it (it then blocks in open() until a writer comes, as `<(...)` has).
std::string read_text_file(const std::string& path, const std::string& what,
                           std::size_t max_bytes = kMaxTextFileBytes,
                           Streams streams = Streams::refused);

/// What `path` names (symlinks followed) when it exists and is not a regular file: "a
/// directory", "a FIFO", "a character device", "a block device" or "a socket"; empty for a
/// regular file or a name that does not exist (opening it then says why). Inputs read to their
/// end and outputs that must be rewound (.npy) or that name files (a PREFIX) check it, since a
/// FIFO without a writer blocks the reader forever and a device cannot be taken back.
std::string special_file_kind(const std::string& path);

}  // namespace msa::io
