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

// Splits a CSV line into its fields' raw text: commas end a field except inside double quotes
// ("" is an escaped quote). False for an unterminated quote.
bool split_fields(const std::string& line, std::vector<std::pair<std::size_t, std::size_t>>& out) {
  out.clear();
  std::size_t start = 0;
  bool quoted = false;
  for (std::size_t k = 0; k <= line.size(); ++k) {
    if (k == line.size() || (line[k] == ',' && !quoted)) {
      if (quoted) {
        return false;
      }
      out.emplace_back(start, k);
      start = k + 1;
    } else if (line[k] == '"') {
      quoted = !quoted;
    }
  }
  return true;
}

std::string trimmed(const std::string& text) {
  std::size_t a = 0, b = text.size();
  while (a < b && is_blank(text[a])) {
    ++a;
  }
  while (b > a && is_blank(text[b - 1])) {
    --b;
  }
  return text.substr(a, b - a);
}

bool parse_angle(const char* p, const char* end, double& value) {
  while (p != end && is_blank(*p)) {
    ++p;
  }
  while (end != p && is_blank(end[-1])) {
    --end;
  }
  if (p != end && *p == '+') {
    ++p;
    if (p != end && (*p == '-' || *p == '+')) {
      return false;
    }
  }
  const auto [parsed, error] = std::from_chars(p, end, value);
  return error == std::errc() && parsed == end && std::isfinite(value) &&
         std::abs(value) <= kMaxAngleDegrees;
}

// "three finite numbers ", "one finite number ": a row's count of values in messages.
std::string numbers_text(int count, const char* adjective) {
  return std::string(robot::count_word(count)) + " " + adjective +
         (count == 1 ? "number " : "numbers ");
}

std::string names_of(const robot::PoseCoordinates& columns) {
  return columns.joined(",");
}

}  // namespace

bool parse_three_angles(const char* p, const char* end, Vector3d& degrees) {
  return parse_numbers(p, end, 3, degrees.data());
}

bool parse_numbers(const char* p, const char* end, int count, double* values) {
  for (int k = 0; k < count; ++k) {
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
    if (k + 1 < count) {
      if (next == end || *next != ',') {
        return false;
      }
      p = next + 1;
    } else if (next != end) {
      return false;
    }
    values[k] = value;
  }
  return true;
}

const robot::PoseCoordinates& euler_pose_columns() {
  static const robot::PoseCoordinates columns{{"z", "y", "x"},           {"deg", "deg", "deg"},
                                              "Euler angles in degrees", "in degrees",
                                              "angles in deg",           3};
  return columns;
}

std::string PoseCsvReader::expected() const {
  return names_of(pose_columns_) + " (" + pose_columns_.meaning + ")";
}

std::string PoseCsvReader::values() const {
  return names_of(pose_columns_) + " " + pose_columns_.in_units;
}

PoseCsvReader::PoseCsvReader(std::istream& in, std::string source,
                             const robot::PoseCoordinates& columns)
    : in_(in), pose_columns_(columns), source_(std::move(source)) {
  const int count = pose_columns_.count;
  const std::string names = names_of(pose_columns_);
  std::string line;
  if (!next_line(line)) {
    line_number_ = 1;
    fail("the file is empty; expected the header '" + names + "' (" + pose_columns_.meaning + ")");
  }
  if (line.compare(0, 3, "\xEF\xBB\xBF") == 0) {
    line.erase(0, 3);  // a UTF-8 byte-order mark, as spreadsheet programs write
  }
  std::vector<std::pair<std::size_t, std::size_t>> fields;
  const bool split = split_fields(line, fields);
  int found[robot::kMaxPoseCoordinates] = {-1, -1, -1, -1, -1, -1};
  for (std::size_t k = 0; split && k < fields.size(); ++k) {
    const std::string name =
        trimmed(line.substr(fields[k].first, fields[k].second - fields[k].first));
    std::string lower = name;
    std::transform(lower.begin(), lower.end(), lower.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    const int axis = pose_columns_.find(lower);
    if (axis >= 0 && found[axis] < 0) {
      found[axis] = static_cast<int>(k);
    } else if (axis >= 0 || name.empty()) {
      fail(std::string(name.empty() ? "an empty column name" : "the column '" + name + "' twice") +
           " in the header; expected " + expected() + " and other named columns");
    } else {
      extra_columns_.push_back(name);
    }
  }
  if (!split || std::any_of(found, found + count, [](int slot) { return slot < 0; })) {
    fail("expected the header '" + names + "' (" + pose_columns_.meaning +
         ", other columns passed through), got " + sys::quoted(line));
  }
  columns_ = fields.size();
  for (int axis = 0; axis < count; ++axis) {
    slot_[axis] = found[axis];
  }
}

bool PoseCsvReader::parse_row(const std::string& line, robot::Pose& pose, std::string* extra) {
  const int count = pose_columns_.count;
  pose.resize(count);
  // The fast path: the pose's columns alone, in order.
  if (extra_columns_.empty() && std::is_sorted(slot_, slot_ + count)) {
    return parse_numbers(line.data(), line.data() + line.size(), count, pose.data());
  }
  thread_local std::vector<std::pair<std::size_t, std::size_t>> fields;
  if (!split_fields(line, fields) || fields.size() != columns_) {
    fail("expected " + std::to_string(columns_) + " fields as in the header, got " +
         (fields.empty() ? std::string("an unterminated quote") : std::to_string(fields.size())) +
         " in " + sys::quoted(line));
  }
  for (int axis = 0; axis < count; ++axis) {
    const auto [a, b] = fields[static_cast<std::size_t>(slot_[axis])];
    if (!parse_angle(line.data() + a, line.data() + b, pose(axis))) {
      return false;
    }
  }
  extra->clear();
  for (std::size_t k = 0; k < fields.size(); ++k) {
    if (std::find(slot_, slot_ + count, static_cast<int>(k)) == slot_ + count) {
      if (!extra->empty()) {
        *extra += ',';
      }
      extra->append(line, fields[k].first, fields[k].second - fields[k].first);
    }
  }
  return true;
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
      fail("line longer than " + std::to_string(kMaxPoseLineBytes) + " bytes; expected " +
           values());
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

std::size_t PoseCsvReader::read(std::size_t count, std::vector<robot::Pose>& degrees,
                                std::vector<std::string>* extras) {
  if (!extra_columns_.empty() && extras == nullptr) {
    line_number_ = 1;
    fail("unexpected column '" + extra_columns_.front() + "' in the header; expected " +
         names_of(pose_columns_));
  }
  std::size_t read = 0;
  std::string extra;
  std::string line;
  while (read < count && next_line(line)) {
    if (line.size() > kMaxPoseLineBytes) {
      fail("line longer than " + std::to_string(kMaxPoseLineBytes) + " bytes; expected " +
           values());
    }
    if (compact(line).empty()) {
      fail("blank line; expected " + numbers_text(pose_columns_.count, "") + values() +
           " (one row per pose)");
    }
    robot::Pose pose;
    if (!parse_row(line, pose, &extra)) {
      fail("expected " + numbers_text(pose_columns_.count, "finite ") + values() +
           " (each within +-" + std::to_string(static_cast<long>(kMaxAngleDegrees)) + "), got " +
           sys::quoted(line));
    }
    degrees.push_back(pose);
    if (!extra_columns_.empty()) {
      extras->push_back(extra);
    }
    ++read;
    ++rows_;
  }
  if (read == 0 && rows_ == 0) {
    fail("no poses after the header; expected rows " + values());
  }
  return read;
}

}  // namespace msa::io
