#include "msa/errors.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <sstream>

namespace msa {

InvalidInput::InvalidInput(std::string quantity, std::string expected, std::string got)
    : std::invalid_argument(quantity + ": expected " + expected + ", got " + got),
      quantity_(std::move(quantity)),
      expected_(std::move(expected)),
      got_(std::move(got)) {}

std::string format_value(double value) {
  // The shortest text that reads back as the same double: exact, and "0.6" rather than the 17
  // digits of 0.59999999999999998.
  char buffer[64];
  const auto [end, error] = std::to_chars(buffer, buffer + sizeof(buffer), value);
  return error == std::errc() ? std::string(buffer, end) : std::string("?");
}

void require_positive(const std::string& quantity, double value, const std::string& unit) {
  if (!std::isfinite(value) || value <= 0.0) {
    throw InvalidInput(quantity, "a finite value > 0" + (unit.empty() ? "" : " (" + unit + ")"),
                       format_value(value));
  }
}

void require_in_range(const std::string& quantity, double value, double low, double high,
                      const std::string& unit) {
  if (!std::isfinite(value) || !(value >= low && value <= high)) {
    char bounds[64];
    std::snprintf(bounds, sizeof(bounds), "[%g, %g]", low, high);
    throw InvalidInput(quantity,
                       std::string("a value in ") + bounds + (unit.empty() ? "" : " " + unit),
                       format_value(value));
  }
}

}  // namespace msa
