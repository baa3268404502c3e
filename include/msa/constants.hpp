#pragma once
/// @file
/// The numerical constants shared by every layer, defined once. Angles are radians inside;
/// kDegree converts at the input/output boundary only (docs/conventions.md, units).

#include <limits>

namespace msa {

/// pi to double precision (the value of M_PI, which the C++17 standard does not define).
inline constexpr double kPi = 3.14159265358979323846;

/// One degree in radians: degrees = radians / kDegree, radians = degrees * kDegree.
inline constexpr double kDegree = kPi / 180.0;

/// The quiet NaN that marks a value not computed (a masked map cell, a missing margin); never
/// reported as a result (docs/reliability.md).
inline constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

}  // namespace msa
