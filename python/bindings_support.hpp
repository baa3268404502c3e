#pragma once
// The checks and conversions every binding shares (bindings.cpp, planar_bindings.cpp): numbers
// from Python are checked as the command line checks them (ValueError), matrices leave as numpy
// arrays.

#include <pybind11/numpy.h>

#include <array>
#include <cmath>
#include <cstddef>

#include "msa/errors.hpp"
#include "msa/types.hpp"

namespace msa::python {

namespace py = pybind11;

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

inline Vector6d wrench_of(const std::array<double, 6>& w) {
  require_finite_within("wrench", w.data(), 6, 1e9,
                        "six finite numbers Fx, Fy, Fz (N), Mx, My, Mz (N m), each within +-1e9");
  return Eigen::Map<const Vector6d>(w.data());
}

inline double threshold_of(double threshold) {
  if (!(threshold >= 0.0 && threshold <= 1.0)) {
    throw InvalidInput("singularity_threshold", "a number in [0, 1]", format_value(threshold));
  }
  return threshold;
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
