#pragma once
// The checks and conversions every binding shares (expose_*.cpp, <robot>_bindings.cpp,
// pose_batch.cpp): arguments arrive as Python objects and are converted here, so that a wrong one
// is a one-line TypeError (wrong type) or ValueError (a value out of range) naming the argument,
// what was expected and what was given, "NAME: expected WHAT, got VALUE" as on the command line;
// never pybind11's multi-line "incompatible function arguments" nor the RuntimeError of a failed
// cast. Numbers are checked as the command line checks them; matrices leave as numpy arrays.

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "msa/errors.hpp"
#include "msa/robot/pose_grid.hpp"
#include "msa/robot/pose_result.hpp"
#include "msa/sys/text.hpp"
#include "msa/types.hpp"

namespace msa::python {

namespace py = pybind11;

/// `value` as a message shows it: its repr, escaped and cut after 60 characters, and with
/// `with_type` its type, e.g. "'theta' (str)".
std::string given(py::handle value, bool with_type = true);

/// Throws TypeError "NAME: expected EXPECTED, got GIVEN (TYPE)".
[[noreturn]] void throw_type_error(const std::string& name, const std::string& expected,
                                   py::handle value);

/// A str (TypeError otherwise; ValueError if it is not encodable as UTF-8, a lone surrogate).
std::string text_arg(const char* name, py::handle value, const std::string& expected = "a string");

/// A file name: a str or os.PathLike, not empty and without NUL (which would cut the name the
/// operating system sees, and open another file).
std::string path_arg(const char* name, py::handle value);

/// True or False (numpy.bool_ too); not 0, 1, None or a string.
bool flag_arg(const char* name, py::handle value);

/// A real number (int, float, numpy scalars); not a bool nor a string, which Python would convert.
double number_arg(const char* name, py::handle value, const std::string& expected);

/// An integer (int, numpy integer; not a bool nor 2.5) in [low, high]: TypeError for another type,
/// ValueError out of the range, also for 2**64.
std::int64_t whole_arg(const char* name, py::handle value, std::int64_t low, std::int64_t high);

/// A sequence (list, tuple, 1-D array; not a str) of `count` real numbers, any count if 0.
std::vector<double> numbers_arg(const char* name, py::handle value, std::size_t count,
                                const std::string& expected);

/// A sequence of str; a str itself, a sequence of its characters to Python, is a TypeError.
std::vector<std::string> texts_arg(const char* name, py::handle value, const std::string& expected);

/// "threads": 0 (all cores) to 1024.
int threads_arg(py::handle value);

/// An instance of a bound class T (TypeError naming `expected` otherwise).
template <class T>
T& instance_arg(const char* name, py::handle value, const char* expected) {
  if (!py::isinstance<T>(value)) {
    throw_type_error(name, expected, value);
  }
  return value.cast<T&>();
}

/// Three numbers, e.g. an orientation or a pose, for the range checks below.
std::array<double, 3> three_numbers(const char* name, py::handle value,
                                    const std::string& expected);

// Every number that enters from Python is checked as the command line checks it (ValueError):
// finite, and angles within io::kMaxAngleDegrees, wrenches within 1e9 N (N m).
inline void require_finite_within(const char* quantity, const double* values, std::size_t count,
                                  double limit, const char* what) {
  for (std::size_t k = 0; k < count; ++k) {
    if (!std::isfinite(values[k]) || std::abs(values[k]) > limit) {
      throw InvalidInput(quantity, what, format_value(values[k]));
    }
  }
}

inline Vector6d wrench_of(py::handle value) {
  const char* const what = "six finite numbers Fx, Fy, Fz (N), Mx, My, Mz (N m), each within +-1e9";
  const std::vector<double> w = numbers_arg("wrench", value, 6, what);
  require_finite_within("wrench", w.data(), 6, 1e9, what);
  return Eigen::Map<const Vector6d>(w.data());
}

/// "wrench_frame": the axes the wrench is given in, "base" (fixed) or "platform" (turning with
/// the pose), as --wrench-frame.
inline robot::WrenchFrame wrench_frame_of(py::handle value) {
  const char* const what = "base or platform";
  const std::string name = text_arg("wrench_frame", value, what);
  if (const std::optional<robot::WrenchFrame> frame = robot::wrench_frame_named(name)) {
    return *frame;
  }
  throw InvalidInput("wrench_frame", what, sys::quoted(name));
}

inline double threshold_of(py::handle value) {
  const char* const what = "a number in [0, 1]";
  const double threshold = number_arg("singularity_threshold", value, what);
  if (!(threshold >= 0.0 && threshold <= 1.0)) {
    throw InvalidInput("singularity_threshold", what, format_value(threshold));
  }
  return threshold;
}

/// [(name, unit)] of a robot's pose coordinates, in the order of its poses' columns (what
/// `_core.pose_coordinates(design)` gives for each robot's design class).
inline py::list coordinates_list(const robot::PoseCoordinates& coordinates) {
  py::list out;
  for (int k = 0; k < coordinates.count; ++k) {
    const auto c = static_cast<std::size_t>(k);
    out.append(py::make_tuple(coordinates.names[c], coordinates.units[c]));
  }
  return out;
}

inline py::array_t<double> matrix(const Matrix6d& K) {
  py::array_t<double> out({6, 6});
  auto r = out.mutable_unchecked<2>();
  for (int i = 0; i < 6; ++i) {
    for (int j = 0; j < 6; ++j) {
      r(i, j) = K(i, j);
    }
  }
  return out;
}

}  // namespace msa::python
