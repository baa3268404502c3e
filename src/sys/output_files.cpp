#include "msa/sys/output_files.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <random>
#include <streambuf>

#include "msa/errors.hpp"
#include "msa/sys/cleanup.hpp"
#include "msa/sys/text.hpp"

namespace msa::sys {

namespace {

std::string reason(int error_number) {
  return std::strerror(error_number);
}

}  // namespace

// Named (not anonymous): OutputFiles::Output holds one, and a type with internal linkage in a
// member of a class with external linkage is an error when files are compiled together.
namespace detail {

// A buffered stream onto a file descriptor that remembers the first write error (errno), so the
// message can say why ("No space left on device"), which std::ofstream cannot.
class DescriptorBuffer : public std::streambuf {
 public:
  explicit DescriptorBuffer(int fd) : fd_(fd), buffer_(1 << 16) {
    setp(buffer_.data(), buffer_.data() + buffer_.size());
  }
  int error() const { return error_; }
  bool flush_all() { return sync() == 0; }

 protected:
  int_type overflow(int_type c) override {
    if (!drain()) {
      return traits_type::eof();
    }
    if (!traits_type::eq_int_type(c, traits_type::eof())) {
      *pptr() = traits_type::to_char_type(c);
      pbump(1);
    }
    return traits_type::not_eof(c);
  }
  std::streamsize xsputn(const char* data, std::streamsize count) override {
    if (count > epptr() - pptr()) {
      if (!drain()) {
        return 0;
      }
      if (count >= static_cast<std::streamsize>(buffer_.size())) {
        return write_all(data, static_cast<std::size_t>(count)) ? count : 0;
      }
    }
    std::memcpy(pptr(), data, static_cast<std::size_t>(count));
    pbump(static_cast<int>(count));
    return count;
  }
  int sync() override { return drain() ? 0 : -1; }
  // Seeking (a header patched at the end, e.g. the row count of a .npy file): pending bytes go
  // out first; a stream that cannot seek (a pipe, a terminal) reports failure.
  pos_type seekoff(off_type offset, std::ios_base::seekdir direction,
                   std::ios_base::openmode) override {
    if (!drain()) {
      return pos_type(off_type(-1));
    }
    const int whence = direction == std::ios_base::beg   ? SEEK_SET
                       : direction == std::ios_base::cur ? SEEK_CUR
                                                         : SEEK_END;
    return pos_type(::lseek(fd_, offset, whence));
  }
  pos_type seekpos(pos_type position, std::ios_base::openmode which) override {
    return seekoff(off_type(position), std::ios_base::beg, which);
  }

 private:
  bool drain() {
    const std::size_t pending = static_cast<std::size_t>(pptr() - pbase());
    const bool ok = write_all(pbase(), pending);
    setp(buffer_.data(), buffer_.data() + buffer_.size());
    return ok;
  }
  bool write_all(const char* data, std::size_t count) {
    if (error_ != 0) {
      return false;
    }
    while (count > 0) {
      const ssize_t written = ::write(fd_, data, count);
      if (written < 0) {
        if (errno == EINTR) {
          continue;
        }
        error_ = errno;
        return false;
      }
      data += written;
      count -= static_cast<std::size_t>(written);
    }
    return true;
  }

  int fd_;
  std::vector<char> buffer_;
  int error_ = 0;
};
}  // namespace detail

namespace {

// The file a path finally names, following symlinks (also dangling ones) to their last link.
std::filesystem::path resolve_links(const std::filesystem::path& path, const std::string& flag) {
  std::filesystem::path current = path;
  for (int hops = 0; hops < 40; ++hops) {
    struct stat info {};
    if (::lstat(current.c_str(), &info) != 0 || !S_ISLNK(info.st_mode)) {
      return current;
    }
    std::error_code error;
    const std::filesystem::path target = std::filesystem::read_symlink(current, error);
    if (error) {
      throw EnvironmentFailure(flag + ": cannot read the symlink " + sys::quoted(current.string()) +
                               " (" + error.message() + ")");
    }
    current = target.is_absolute() ? target : current.parent_path() / target;
  }
  throw EnvironmentFailure(flag + ": cannot write " + sys::quoted(path.string()) +
                           " (too many levels of symbolic links)");
}

std::string random_suffix() {
  static thread_local std::mt19937_64 generator{std::random_device{}()};
  static const char* digits = "abcdefghijklmnopqrstuvwxyz0123456789";
  std::string suffix;
  for (int k = 0; k < 12; ++k) {
    suffix += digits[generator() % 36];
  }
  return suffix;
}

}  // namespace

struct OutputFiles::Output {
  std::string target;  // as the user gave it
  std::string flag;
  std::string final_path;  // the file that is replaced (links followed)
  std::string temporary;   // empty when written in place
  int fd = -1;
  int cleanup_slot = -1;
  std::unique_ptr<detail::DescriptorBuffer> buffer;
  std::unique_ptr<std::ostream> stream;
  bool external = false;  // written by another program (reserve)

  ~Output() {
    stream.reset();
    buffer.reset();
    if (fd >= 0) {
      ::close(fd);
    }
    if (!temporary.empty()) {
      ::unlink(temporary.c_str());
      unregister_temporary(cleanup_slot);
    }
  }
};

OutputFiles::OutputFiles() = default;
OutputFiles::~OutputFiles() = default;

void OutputFiles::add_input(const std::string& path, const std::string& flag) {
  struct stat info {};
  if (::stat(path.c_str(), &info) == 0) {
    inputs_.push_back({path, flag, info.st_dev, info.st_ino});
  }
}

OutputFiles::Output& OutputFiles::prepare(const std::string& path, const std::string& flag,
                                          const std::string& temporary_name) {
  if (path.empty()) {
    throw InvalidInput(flag, "a file name", "nothing");
  }
  auto output = std::make_unique<Output>();
  output->target = path;
  output->flag = flag;
  struct stat info {};
  const bool exists = ::stat(path.c_str(), &info) == 0;
  if (exists) {
    if (S_ISDIR(info.st_mode)) {
      throw InvalidInput(flag, "a file name, not a directory", sys::quoted(path));
    }
    for (const Input& input : inputs_) {
      if (input.device == info.st_dev && input.inode == info.st_ino) {
        throw InvalidInput(flag,
                           "an output other than the input " + input.flag + " " +
                               sys::quoted(input.path) + " (it would be overwritten)",
                           sys::quoted(path));
      }
    }
  }
  // Two outputs of one command may not name one file (also as 'a' and './a', or two links).
  {
    std::error_code ignored;
    const std::filesystem::path canonical =
        std::filesystem::weakly_canonical(resolve_links(path, flag), ignored);
    for (const auto& other : outputs_) {
      if (std::filesystem::weakly_canonical(other->final_path, ignored) == canonical) {
        throw InvalidInput(flag, "a different file from the other " + other->flag,
                           sys::quoted(path));
      }
    }
  }
  if (exists && !S_ISREG(info.st_mode)) {
    // A device, FIFO or socket: written in place, as a stream (it cannot be replaced).
    output->final_path = path;
    output->fd = ::open(path.c_str(), O_WRONLY | O_NOCTTY | O_CLOEXEC);
    if (output->fd < 0) {
      const int error = errno;
      throw EnvironmentFailure(flag + ": cannot write " + sys::quoted(path) + " (" + reason(error) +
                               ")");
    }
  } else {
    const std::filesystem::path final_path = resolve_links(path, flag);
    output->final_path = final_path.string();
    const std::filesystem::path directory =
        final_path.has_parent_path() ? final_path.parent_path() : std::filesystem::path(".");
    // A new file gets 0666 less the umask (applied by open); a replaced one keeps its mode.
    const BlockedSignals blocked;  // until the temporary is registered for removal
    // A given name is tried once (a group's names share their random part).
    for (int attempt = 0; attempt < (temporary_name.empty() ? 100 : 1) && output->fd < 0;
         ++attempt) {
      // The temporary keeps the target's extension: it tells other programs (matplotlib) the
      // format. ".png" alone is an extension too.
      const std::string name = final_path.filename().string();
      const std::size_t dot = name.rfind('.');
      // The stem is cut so that the temporary's name stays within NAME_MAX (255).
      const std::string stem =
          (dot == std::string::npos ? name : name.substr(0, dot)).substr(0, 180);
      const std::string extension = dot == std::string::npos ? "" : name.substr(dot);
      const std::filesystem::path temporary =
          temporary_name.empty() ? directory / ("." + stem + ".tmp-" + random_suffix() + extension)
                                 : std::filesystem::path(temporary_name);
      // O_EXCL | O_NOFOLLOW: never an existing file, never through a planted symlink.
      output->fd =
          ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0666);
      const int error = errno;
      if (output->fd >= 0) {
        output->temporary = temporary.string();
        output->cleanup_slot = register_temporary(output->temporary);
        if (exists && ::fchmod(output->fd, info.st_mode & 07777) != 0) {
          const int chmod_error = errno;
          throw EnvironmentFailure(flag + ": cannot write " + sys::quoted(path) + " (" +
                                   reason(chmod_error) + ")");
        }
      } else if (error != EEXIST) {
        throw EnvironmentFailure(flag + ": cannot write " + sys::quoted(path) + " (" +
                                 reason(error) + ")");
      }
    }
    if (output->fd < 0) {
      throw EnvironmentFailure(flag + ": cannot create a temporary file beside " +
                               sys::quoted(path));
    }
  }
  outputs_.push_back(std::move(output));
  return *outputs_.back();
}

std::ostream& OutputFiles::open(const std::string& path, const std::string& flag) {
  Output& output = prepare(path, flag);
  output.buffer = std::make_unique<detail::DescriptorBuffer>(output.fd);
  output.stream = std::make_unique<std::ostream>(output.buffer.get());
  return *output.stream;
}

std::string OutputFiles::reserve(const std::string& path, const std::string& flag) {
  struct stat info {};
  if (::stat(path.c_str(), &info) == 0 && !S_ISREG(info.st_mode) && !S_ISDIR(info.st_mode)) {
    // Another program writes this output, with its own standard streams: a device or a pipe
    // would be theirs, not ours.
    throw InvalidInput(flag, "a file (a picture is written by another program), not a device",
                       sys::quoted(path));
  }
  Output& output = prepare(path, flag);
  output.external = true;
  return output.temporary;
}

std::string OutputFiles::reserve_group(const std::string& prefix,
                                       const std::vector<std::string>& extensions,
                                       const std::string& flag) {
  const std::filesystem::path path(prefix);
  const std::filesystem::path directory =
      path.has_parent_path() ? path.parent_path() : std::filesystem::path(".");
  const std::string temporary =
      (directory / ("." + path.filename().string().substr(0, 180) + ".tmp-" + random_suffix()))
          .string();
  for (const std::string& extension : extensions) {
    const std::string target = prefix + extension;
    struct stat info {};
    if (::stat(target.c_str(), &info) == 0 && !S_ISREG(info.st_mode) && !S_ISDIR(info.st_mode)) {
      throw InvalidInput(flag, "a file (written by another command), not a device",
                         sys::quoted(target));
    }
    // The group's temporaries share one name beside `prefix`: a link would be replaced across
    // directories (or file systems), not in one rename beside its target.
    if (::lstat(target.c_str(), &info) == 0 && S_ISLNK(info.st_mode)) {
      throw InvalidInput(flag,
                         "a file, not a symbolic link (the files of a group are written "
                         "beside each other)",
                         sys::quoted(target));
    }
    prepare(target, flag, temporary + extension).external = true;
  }
  return temporary;
}

void OutputFiles::remove_on_commit(const std::string& path, const std::string& flag) {
  struct stat info {};
  if (::lstat(path.c_str(), &info) != 0) {
    return;  // nothing to remove
  }
  // Checked now, before anything is renamed: a removal that cannot succeed must not come after
  // the new files are in place. One of the command's inputs is never removed.
  if (S_ISDIR(info.st_mode)) {
    throw InvalidInput(flag,
                       "no directory named " + sys::quoted(path) +
                           " (this run removes an earlier run's file of that name)",
                       "a directory");
  }
  struct stat target {};
  if (::stat(path.c_str(), &target) == 0) {
    for (const Input& input : inputs_) {
      if (input.device == target.st_dev && input.inode == target.st_ino) {
        return;
      }
    }
  }
  stale_.emplace_back(path, flag);
}

const std::string& OutputFiles::target(std::size_t k) const {
  return outputs_.at(k)->target;
}

const std::string& OutputFiles::written_path(std::size_t k) const {
  const Output& output = *outputs_.at(k);
  return output.temporary.empty() ? output.final_path : output.temporary;
}

void OutputFiles::flush() {
  for (const auto& output : outputs_) {
    if (output->buffer) {
      output->stream->flush();
      if (!output->buffer->flush_all() || output->buffer->error() != 0) {
        throw EnvironmentFailure(
            output->flag + ": cannot write " + sys::quoted(output->target) + " (" +
            reason(output->buffer->error() != 0 ? output->buffer->error() : EIO) + ")");
      }
    }
  }
}

void OutputFiles::commit() {
  for (const auto& output : outputs_) {
    const auto fail = [&](int error_number) {
      throw EnvironmentFailure(output->flag + ": cannot write " + sys::quoted(output->target) +
                               " (" + reason(error_number) + ")");
    };
    if (output->buffer) {
      output->stream->flush();
      if (!output->buffer->flush_all() || output->buffer->error() != 0) {
        fail(output->buffer->error() != 0 ? output->buffer->error() : EIO);
      }
    }
    if (!output->temporary.empty()) {
      if (output->external) {
        // By its name: the other program may have renamed its own file onto the reserved one.
        const int fd = ::open(output->temporary.c_str(), O_RDONLY | O_NOFOLLOW | O_CLOEXEC);
        struct stat info {};
        const bool written = fd >= 0 && ::fstat(fd, &info) == 0 && info.st_size > 0;
        const int synced = written ? ::fsync(fd) : 0;
        const int error = errno;
        if (fd >= 0) {
          ::close(fd);
        }
        if (!written) {
          throw EnvironmentFailure(output->flag + ": the program that writes " +
                                   sys::quoted(output->target) + " wrote nothing");
        }
        if (synced != 0) {
          fail(error);
        }
      } else if (::fsync(output->fd) != 0) {
        const int error = errno;
        fail(error);
      }
    }
    const int closed = ::close(output->fd);
    output->fd = -1;
    const int error = errno;
    if (closed != 0 && error != EINTR) {
      fail(error);
    }
  }
  // Every output is complete: now they replace the previous ones, one rename each. (A rename in
  // the same directory fails only if the directory changed under us; then the outputs renamed
  // before it stay: the one case where "together" is best effort, docs/reliability.md.)
  for (const auto& output : outputs_) {
    if (output->temporary.empty()) {
      continue;
    }
    if (::rename(output->temporary.c_str(), output->final_path.c_str()) != 0) {
      const int error = errno;
      throw EnvironmentFailure(output->flag + ": cannot write " + sys::quoted(output->target) +
                               " (" + reason(error) + ")");
    }
    unregister_temporary(output->cleanup_slot);
    output->temporary.clear();
  }
  for (const auto& [path, flag] : stale_) {
    if (::unlink(path.c_str()) != 0 && errno != ENOENT) {
      const int error = errno;
      throw EnvironmentFailure(flag + ": cannot remove the earlier run's " + sys::quoted(path) +
                               " (" + reason(error) + ")");
    }
  }
}

void create_output_directory(const std::string& path, const std::string& flag) {
  std::error_code error;
  std::filesystem::create_directories(path, error);
  if (error) {
    throw EnvironmentFailure(flag + ": cannot create the directory " + sys::quoted(path) + " (" +
                             error.message() + ")");
  }
  if (!std::filesystem::is_directory(path)) {
    throw EnvironmentFailure(flag + ": cannot create the directory " + sys::quoted(path) +
                             " (a file of that name exists)");
  }
}

}  // namespace msa::sys
