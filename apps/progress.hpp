#pragma once
/// @file
/// Progress of long runs on standard error (sweep, optimize, map; docs/commands.md, "Progress"):
/// on a terminal one line rewritten in place with the count, the elapsed time and an estimate of
/// the time left; with --progress when standard error is not a terminal (a log), one line about
/// every 10 s and a last one; nothing with --quiet.

#include <chrono>
#include <cstddef>
#include <functional>
#include <string>

namespace msa::cli {

enum class ProgressMode { off, terminal, log };

/// off with `quiet`; terminal when standard error is one; log when `forced` (--progress); else off.
ProgressMode progress_mode(bool quiet, bool forced);

/// Seconds between two lines of a log.
constexpr double kProgressLogInterval = 10.0;

/// Prints "WHAT: DONE / TOTAL UNIT (P %), ELAPSED, about T left". update() is called from one
/// thread (the callbacks of the libraries call it from the calling thread).
class ProgressPrinter {
 public:
  ProgressPrinter(ProgressMode mode, std::string what, std::size_t total, std::string unit);
  ~ProgressPrinter();
  ProgressPrinter(const ProgressPrinter&) = delete;
  ProgressPrinter& operator=(const ProgressPrinter&) = delete;

  void update(std::size_t done);
  /// A callback giving update(offset + done); empty when off (the libraries then skip progress).
  std::function<void(std::size_t)> callback(std::size_t offset = 0);
  /// Clears a terminal's line, or writes a log's last line with `done` (once).
  void finish(std::size_t done);

 private:
  std::string line(std::size_t done) const;
  ProgressMode mode_;
  std::string what_, unit_;
  std::size_t total_, done_ = 0;
  bool finished_ = false;
  std::chrono::steady_clock::time_point start_, last_;
};

/// A count with thousands separators: "390,625".
std::string with_thousands(std::size_t count);
/// A duration as a person reads it: "12 s", "40 min", "3.2 h", "2.5 days".
std::string about_duration(double seconds);

}  // namespace msa::cli
