#pragma once
/// @file
/// Quantities with units in design and study files (docs/design-file.md, "Units"): a bare number
/// keeps its key's SI meaning (degrees for angles); "150 mm", "2 GPa", "50 N m/rad", "1.2 rad"
/// are converted to SI here, at the input boundary, by a small table per kind of quantity.
///
/// Why a table and not a units library: Debian's UDUNITS-2 parses any unit, but treats the
/// radian as dimensionless, so it would accept "stiffness: 50 N m" or "alpha1: 3 m/m"; the
/// table accepts exactly the units that make sense for a key and lists them in the message.

#include <string>
#include <vector>

namespace msa::io {

enum class QuantityKind {
  length,               ///< m
  area,                 ///< m^2
  second_moment,        ///< m^4
  modulus,              ///< Pa
  density,              ///< kg/m^3
  torsional_stiffness,  ///< N m/rad
  angle,                ///< rad inside; a bare number is in degrees
  force,                ///< N
  mass,                 ///< kg
  dimensionless,        ///< no unit accepted
};

/// The SI unit of a kind ("m", "N m/rad"; "deg" for angles, the bare number's meaning).
const char* bare_unit(QuantityKind kind);

/// The accepted unit names of a kind, for messages: "m, cm, mm, um, µm, in".
std::string unit_names(QuantityKind kind);

/// The factor to SI of `unit` for `kind` (blanks, '*' and the middle dot between factors do not
/// matter: "N m/rad" = "N*m/rad" = "Nm/rad"), or 0 when the kind has no such unit.
double unit_factor(QuantityKind kind, const std::string& unit);

/// Splits "NUMBER UNIT" (the blank is optional): the number and the trimmed unit. Returns false
/// unless the text starts with a finite number in the C locale.
bool split_quantity(const std::string& text, double& number, std::string& unit);

/// A value for echoing to a user: at most `digits` significant digits, no trailing zeros, and 0
/// for rounding noise (|value| below 1e-12 of `scale`, when a scale is given).
std::string engineering(double value, int digits = 6, double scale = 0.0);

}  // namespace msa::io
