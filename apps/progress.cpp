// The progress printer of long runs (apps/progress.hpp).
#include "progress.hpp"

#include <unistd.h>

#include <cmath>
#include <cstdio>

namespace msa::cli {

ProgressMode progress_mode(bool quiet, bool forced) {
  if (quiet) {
    return ProgressMode::off;
  }
  if (::isatty(STDERR_FILENO) == 1) {
    return ProgressMode::terminal;
  }
  return forced ? ProgressMode::log : ProgressMode::off;
}

std::string with_thousands(std::size_t count) {
  std::string digits = std::to_string(count);
  for (std::size_t at = digits.size(); at > 3; at -= 3) {
    digits.insert(at - 3, ",");
  }
  return digits;
}

std::string about_duration(double seconds) {
  char text[32];
  const auto shown = [&](double value, const char* unit) {
    // Two significant digits below 10, whole numbers above: "3.2 h", "40 min".
    std::snprintf(text, sizeof text, value < 9.95 ? "%.2g %s" : "%.0f %s", value, unit);
    return std::string(text);
  };
  if (!(seconds < 1e12)) {
    return "an unbounded time";
  }
  if (seconds < 90.0) {
    return shown(std::max(seconds, 0.0), "s");
  }
  if (seconds < 5400.0) {
    return shown(seconds / 60.0, "min");
  }
  if (seconds < 172800.0) {
    return shown(seconds / 3600.0, "h");
  }
  return shown(seconds / 86400.0, "days");
}

ProgressPrinter::ProgressPrinter(ProgressMode mode, std::string what, std::size_t total,
                                 std::string unit)
    : mode_(mode),
      what_(std::move(what)),
      unit_(std::move(unit)),
      total_(total),
      start_(std::chrono::steady_clock::now()),
      last_(start_) {}

ProgressPrinter::~ProgressPrinter() {
  if (mode_ == ProgressMode::terminal && !finished_) {
    std::fprintf(stderr, "\r\033[K");  // a run that stops early leaves no half line
  }
}

std::string ProgressPrinter::line(std::size_t done) const {
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  std::string text =
      what_ + ": " + with_thousands(done) + " / " + with_thousands(total_) + " " + unit_;
  if (total_ > 0) {
    char percent[32];
    std::snprintf(percent, sizeof percent, " (%.1f %%)",
                  100.0 * static_cast<double>(done) / static_cast<double>(total_));
    text += percent;
  }
  text += ", " + about_duration(elapsed);
  // The rate so far gives the time left (designs, evaluations and cells take similar times).
  if (done > 0 && done < total_) {
    const double left = elapsed / static_cast<double>(done) * static_cast<double>(total_ - done);
    text += ", about " + about_duration(left) + " left";
  }
  return text;
}

void ProgressPrinter::update(std::size_t done) {
  if (mode_ == ProgressMode::off || finished_) {
    return;
  }
  done_ = done;
  const auto now = std::chrono::steady_clock::now();
  if (mode_ == ProgressMode::terminal) {
    std::fprintf(stderr, "\r\033[K%s", line(done).c_str());
    std::fflush(stderr);
    return;
  }
  if (std::chrono::duration<double>(now - last_).count() >= kProgressLogInterval) {
    last_ = now;
    std::fprintf(stderr, "%s\n", line(done).c_str());
  }
}

std::function<void(std::size_t)> ProgressPrinter::callback(std::size_t offset) {
  if (mode_ == ProgressMode::off) {
    return {};
  }
  return [this, offset](std::size_t done) { update(offset + done); };
}

void ProgressPrinter::finish(std::size_t done) {
  if (finished_) {
    return;
  }
  finished_ = true;
  done_ = done;
  if (mode_ == ProgressMode::terminal) {
    std::fprintf(stderr, "\r\033[K");
  } else if (mode_ == ProgressMode::log) {
    std::fprintf(stderr, "%s\n", line(done_).c_str());
  }
}

}  // namespace msa::cli
