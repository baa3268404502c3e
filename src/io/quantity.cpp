#include "msa/io/quantity.hpp"
#include "msa/constants.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>

namespace msa::io {

namespace {
struct Unit {
  const char* name;  ///< as listed in messages
  double to_si;
};

const std::vector<Unit>& units_of(QuantityKind kind) {
  static const std::vector<Unit> length{{"m", 1.0},   {"cm", 1e-2}, {"mm", 1e-3},
                                        {"um", 1e-6}, {"µm", 1e-6}, {"in", 0.0254}};
  static const std::vector<Unit> area{{"m^2", 1.0}, {"cm^2", 1e-4}, {"mm^2", 1e-6}};
  static const std::vector<Unit> second_moment{{"m^4", 1.0}, {"cm^4", 1e-8}, {"mm^4", 1e-12}};
  static const std::vector<Unit> modulus{{"Pa", 1.0},  {"kPa", 1e3},   {"MPa", 1e6},
                                         {"GPa", 1e9}, {"N/m^2", 1.0}, {"N/mm^2", 1e6}};
  static const std::vector<Unit> density{{"kg/m^3", 1.0}, {"g/cm^3", 1e3}};
  static const std::vector<Unit> torsional{
      {"N m/rad", 1.0}, {"N mm/rad", 1e-3}, {"kN m/rad", 1e3}, {"N m/deg", 180.0 / kPi}};
  static const std::vector<Unit> angle{{"deg", kPi / 180.0}, {"°", kPi / 180.0}, {"rad", 1.0}};
  static const std::vector<Unit> force{{"N", 1.0}, {"kN", 1e3}};
  static const std::vector<Unit> mass{{"kg", 1.0}, {"g", 1e-3}};
  static const std::vector<Unit> none{};
  switch (kind) {
    case QuantityKind::length:
      return length;
    case QuantityKind::area:
      return area;
    case QuantityKind::second_moment:
      return second_moment;
    case QuantityKind::modulus:
      return modulus;
    case QuantityKind::density:
      return density;
    case QuantityKind::torsional_stiffness:
      return torsional;
    case QuantityKind::angle:
      return angle;
    case QuantityKind::force:
      return force;
    case QuantityKind::mass:
      return mass;
    case QuantityKind::dimensionless:
      break;
  }
  return none;
}

// The unit with blanks, '*' and the middle dot (U+00B7, U+22C5) removed: one spelling per unit.
std::string normalised(const std::string& unit) {
  std::string out;
  for (std::size_t k = 0; k < unit.size(); ++k) {
    const char c = unit[k];
    if (c == ' ' || c == '\t' || c == '*') {
      continue;
    }
    if (unit.compare(k, 2, "\xc2\xb7") == 0) {
      ++k;
      continue;
    }
    if (unit.compare(k, 3, "\xe2\x8b\x85") == 0) {
      k += 2;
      continue;
    }
    out += c;
  }
  return out;
}

}  // namespace

const char* bare_unit(QuantityKind kind) {
  switch (kind) {
    case QuantityKind::length:
      return "m";
    case QuantityKind::area:
      return "m^2";
    case QuantityKind::second_moment:
      return "m^4";
    case QuantityKind::modulus:
      return "Pa";
    case QuantityKind::density:
      return "kg/m^3";
    case QuantityKind::torsional_stiffness:
      return "N m/rad";
    case QuantityKind::angle:
      return "deg";
    case QuantityKind::force:
      return "N";
    case QuantityKind::mass:
      return "kg";
    case QuantityKind::dimensionless:
      break;
  }
  return "-";
}

std::string unit_names(QuantityKind kind) {
  std::string names;
  for (const Unit& unit : units_of(kind)) {
    names += (names.empty() ? "" : ", ") + std::string(unit.name);
  }
  return names.empty() ? "none (a bare number)" : names;
}

double unit_factor(QuantityKind kind, const std::string& unit) {
  const std::string key = normalised(unit);
  for (const Unit& candidate : units_of(kind)) {
    if (normalised(candidate.name) == key) {
      return candidate.to_si;
    }
  }
  return 0.0;
}

bool split_quantity(const std::string& text, double& number, std::string& unit) {
  const char* begin = text.data();
  const char* end = begin + text.size();
  while (begin < end && (*begin == ' ' || *begin == '\t')) {
    ++begin;
  }
  // from_chars refuses a leading '+', which YAML numbers may have.
  const bool plus = begin < end && *begin == '+';
  const auto [stop, error] = std::from_chars(begin + (plus ? 1 : 0), end, number);
  if (error != std::errc() || !std::isfinite(number) ||
      (plus && begin + 1 < end && begin[1] == '-')) {
    return false;
  }
  const char* first = stop;
  while (first < end && (*first == ' ' || *first == '\t')) {
    ++first;
  }
  const char* last = end;
  while (last > first && (last[-1] == ' ' || last[-1] == '\t')) {
    --last;
  }
  unit.assign(first, last);
  return true;
}

std::string engineering(double value, int digits, double scale) {
  if (!std::isfinite(value)) {
    return value != value ? "nan" : (value > 0 ? "inf" : "-inf");
  }
  if (value == 0.0 || (scale > 0.0 && std::abs(value) < 1e-12 * scale)) {
    return "0";
  }
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), "%.*g", digits, value);
  return buffer;
}

}  // namespace msa::io
