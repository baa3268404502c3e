#include "msa/io/poses_csv.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>

#include "msa/sys/text.hpp"

namespace msa::io {

namespace {

bool is_blank(char c) {
  return c == ' ' || c == '\t';
}

// The line without spaces and tabs (they are allowed around every value).
std::string compact(const std::string& line) {
  std::string out;
  out.reserve(line.size());
  for (char c : line) {
    if (!is_blank(c)) {
      out += c;
    }
  }
  return out;
}

}  // namespace

bool parse_three_angles(const char* p, const char* end, Vector3d& degrees) {
  for (int k = 0; k < 3; ++k) {
    // Blanks around a value are allowed, never inside one ("10 5" is not 105).
    while (p != end && is_blank(*p)) {
      ++p;
    }
    double value = 0.0;
    // from_chars accepts no leading '+'; a user may write one (but not "+-5").
    if (p != end && *p == '+') {
      ++p;
      if (p != end && (*p == '-' || *p == '+')) {
        return false;
      }
    }
    const auto [parsed, error] = std::from_chars(p, end, value);
    if (error != std::errc() || !std::isfinite(value) || std::abs(value) > kMaxAngleDegrees) {
      return false;
    }
    const char* next = parsed;
    while (next != end && is_blank(*next)) {
      ++next;
    }
    if (k < 2) {
      if (next == end || *next != ',') {
        return false;
      }
      p = next + 1;
    } else if (next != end) {
      return false;
    }
    degrees(k) = value;
  }
  return true;
}

PoseCsvReader::PoseCsvReader(std::istream& in, std::string source)
    : in_(in), source_(std::move(source)) {
  std::string line;
  if (!next_line(line)) {
    line_number_ = 1;
    fail("the file is empty; expected the header 'z,y,x' (Euler angles in degrees)");
  }
  if (line.compare(0, 3, "\xEF\xBB\xBF") == 0) {
    line.erase(0, 3);  // a UTF-8 byte-order mark, as spreadsheet programs write
  }
  std::string header = compact(line);
  std::transform(header.begin(), header.end(), header.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (header != "z,y,x") {
    fail("expected the header 'z,y,x' (Euler angles in degrees), got " + sys::quoted(line));
  }
}

void PoseCsvReader::fail(const std::string& what) const {
  throw InputFileError(sys::escaped(source_, 200) + ":" + std::to_string(line_number_) + ": " +
                       what);
}

bool PoseCsvReader::next_line(std::string& line) {
  line.clear();
  for (;;) {
    if (position_ >= buffer_.size()) {
      if (end_) {
        return false;
      }
      buffer_.resize(1 << 16);
      in_.read(buffer_.data(), static_cast<std::streamsize>(buffer_.size()));
      buffer_.resize(static_cast<std::size_t>(in_.gcount()));
      position_ = 0;
      if (in_.bad()) {
        ++line_number_;
        fail("cannot read the input");
      }
      if (buffer_.empty()) {
        end_ = true;
        if (line.empty()) {
          return false;
        }
        break;  // a last line without a newline
      }
    }
    const char* begin = buffer_.data() + position_;
    const char* stop = buffer_.data() + buffer_.size();
    const char* newline = std::find(begin, stop, '\n');
    line.append(begin, newline);
    position_ += static_cast<std::size_t>(newline - begin);
    // (+1: the carriage return of a CRLF line, removed below, does not count.)
    if (line.size() > kMaxPoseLineBytes + 1) {
      ++line_number_;
      fail("line longer than " + std::to_string(kMaxPoseLineBytes) +
           " bytes; expected z,y,x in degrees");
    }
    if (newline != stop) {
      ++position_;
      break;
    }
  }
  ++line_number_;
  if (!line.empty() && line.back() == '\r') {
    line.pop_back();
  }
  return true;
}

std::size_t PoseCsvReader::read(std::size_t count, std::vector<Vector3d>& degrees) {
  std::size_t read = 0;
  std::string line;
  while (read < count && next_line(line)) {
    if (line.size() > kMaxPoseLineBytes) {
      fail("line longer than " + std::to_string(kMaxPoseLineBytes) +
           " bytes; expected z,y,x in degrees");
    }
    if (compact(line).empty()) {
      fail("blank line; expected three numbers z,y,x in degrees (one row per pose)");
    }
    Vector3d pose;
    if (!parse_three_angles(line.data(), line.data() + line.size(), pose)) {
      fail("expected three finite numbers z,y,x in degrees (each within +-" +
           std::to_string(static_cast<long>(kMaxAngleDegrees)) + "), got " + sys::quoted(line));
    }
    degrees.push_back(pose);
    ++read;
    ++rows_;
  }
  if (read == 0 && rows_ == 0) {
    fail("no poses after the header; expected rows z,y,x in degrees");
  }
  return read;
}

}  // namespace msa::io
