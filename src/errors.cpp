#include "msa/errors.hpp"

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
  std::ostringstream out;
  out.precision(17);
  out << value;
  return out.str();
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
