#pragma once
/// @file
/// Streaming reader of pose files: CSV with a header naming the robot's pose coordinates, 1 to 6
/// (robot::PoseCoordinates: z,y,x, intrinsic Z-Y-X Euler angles in degrees, for the spherical
/// robot; x,y,phi in m, m and degrees for the planar one; case, spaces and a UTF-8 byte-order mark
/// are accepted) and one pose per row; other columns (an id, a time stamp), in any order around
/// them, are kept as written and passed through (a field in double quotes may hold commas, "" a
/// quote). Rows are read in chunks, so memory stays bounded whatever the file's size. Every
/// malformed row, a blank line, a line longer than kMaxPoseLineBytes, a value beyond
/// kMaxAngleDegrees or a file without poses raises InputFileError "FILE:LINE: ...".

#include <cstddef>
#include <istream>
#include <string>
#include <vector>

#include "msa/io/input_file.hpp"
#include "msa/robot/pose_grid.hpp"
#include "msa/types.hpp"

namespace msa::io {

constexpr std::size_t kMaxPoseLineBytes = 4096;
/// Angles beyond +-1e5 deg (278 turns) are refused: far past any meaningful input, and their
/// sines would keep fewer than 13 significant digits.
constexpr double kMaxAngleDegrees = 1e5;

/// z,y,x (deg): "Euler angles in degrees", the spherical robot's pose coordinates (the default).
const robot::PoseCoordinates& euler_pose_columns();

class PoseCsvReader {
 public:
  /// Reads and checks the header. `source` names the input in messages.
  PoseCsvReader(std::istream& in, std::string source,
                const robot::PoseCoordinates& columns = euler_pose_columns());

  /// Appends up to `count` poses (the coordinates in the order of the coordinates' names, as
  /// written) to `degrees`, and, when the
  /// header has other columns, each row's other fields as written, joined by commas, to
  /// `extras`; returns how many were read, 0 at the end of the input (InputFileError if the file
  /// held no pose at all, or if it has other columns and `extras` is null).
  std::size_t read(std::size_t count, std::vector<robot::Pose>& degrees,
                   std::vector<std::string>* extras = nullptr);

  /// The header's columns other than the pose's, in order, as written (trimmed).
  const std::vector<std::string>& extra_columns() const { return extra_columns_; }

  /// Rows read so far.
  std::size_t rows() const { return rows_; }

 private:
  bool next_line(std::string& line);
  [[noreturn]] void fail(const std::string& what) const;

  bool parse_row(const std::string& line, robot::Pose& pose, std::string* extra);

  // "z,y,x (Euler angles in degrees)": the pose columns in the header's messages.
  std::string expected() const;
  // "z,y,x in degrees": the pose columns in a row's messages.
  std::string values() const;

  std::istream& in_;
  robot::PoseCoordinates pose_columns_;
  std::vector<std::string> extra_columns_;
  std::size_t columns_ = 3;
  int slot_[robot::kMaxPoseCoordinates] = {0, 1, 2, 3, 4, 5};  ///< each pose coordinate's column
  std::string source_;
  std::size_t line_number_ = 0;
  std::size_t rows_ = 0;
  std::string buffer_;
  std::size_t position_ = 0;
  bool end_ = false;
};

/// Parses one angle list "a,b,c" of exactly three finite numbers within kMaxAngleDegrees; returns
/// false otherwise (no exception: the callers name the flag or the row).
bool parse_three_angles(const char* begin, const char* end, Vector3d& degrees);
/// The same for a list of exactly `count` numbers (1 to 6) into values[0 .. count).
bool parse_numbers(const char* begin, const char* end, int count, double* values);

}  // namespace msa::io
