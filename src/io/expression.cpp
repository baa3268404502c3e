// Arithmetic expressions of parallel design files' values (expression.hpp): a recursive-descent
// parser evaluating as it parses, with dimensions.
#include "expression.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstddef>
#include <utility>
#include <vector>

#include "msa/errors.hpp"
#include "yaml_reader.hpp"

namespace msa::io::detail {

namespace {

constexpr Dimension kNoDimension{};
constexpr Dimension kAngleDimension{0, 0, 0, 1};

const std::vector<std::pair<QuantityKind, Dimension>>& kind_dimensions() {
  static const std::vector<std::pair<QuantityKind, Dimension>> table = {
      {QuantityKind::length, {1, 0, 0, 0}},
      {QuantityKind::area, {2, 0, 0, 0}},
      {QuantityKind::second_moment, {4, 0, 0, 0}},
      {QuantityKind::modulus, {-1, 1, -2, 0}},
      {QuantityKind::density, {-3, 1, 0, 0}},
      {QuantityKind::torsional_stiffness, {2, 1, -2, -1}},
      {QuantityKind::angle, {0, 0, 0, 1}},
      {QuantityKind::force, {1, 1, -2, 0}},
      {QuantityKind::mass, {0, 1, 0, 0}}};
  return table;
}

const std::vector<std::string> kFunctions = {"sin",  "cos",  "tan",   "asin",
                                             "acos", "atan", "atan2", "sqrt"};

bool identifier_start(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_';
}
bool identifier_part(char c) {
  return identifier_start(c) || (c >= '0' && c <= '9');
}
// Characters a unit may hold ("N m/rad", "kg/m^3", "µm", "°").
bool unit_part(char c) {
  return identifier_part(c) || c == '/' || c == '^' || c == ' ' || c == '*' ||
         static_cast<unsigned char>(c) >= 0x80;
}

std::string number_text(double value) {
  return format_value(value);
}

class Parser {
 public:
  Parser(const std::string& text, const std::map<std::string, ExpressionValue>& parameters)
      : text_(text), parameters_(parameters) {}

  ExpressionValue parse() {
    const ExpressionValue result = sum();
    skip_blanks();
    if (at_ < text_.size()) {
      fail("unexpected '" + text_.substr(at_, 1) + "' at character " + std::to_string(at_ + 1));
    }
    if (!std::isfinite(result.value)) {
      fail("the result is not finite (" + number_text(result.value) + ")");
    }
    return result;
  }

 private:
  [[noreturn]] static void fail(const std::string& message) { throw ExpressionError(message); }

  void skip_blanks() {
    while (at_ < text_.size() && (text_[at_] == ' ' || text_[at_] == '\t')) {
      ++at_;
    }
  }
  bool accept(char c) {
    skip_blanks();
    if (at_ < text_.size() && text_[at_] == c) {
      ++at_;
      return true;
    }
    return false;
  }

  static void same_dimension(const ExpressionValue& a, const ExpressionValue& b, char op) {
    if (a.dimension != b.dimension) {
      fail(std::string("'") + op + "' of quantities of different units (" +
           dimension_text(a.dimension) + " and " + dimension_text(b.dimension) +
           "): give every number its unit");
    }
  }

  // sum = product (('+' | '-') product)*
  ExpressionValue sum() {
    ExpressionValue value = product();
    for (;;) {
      const bool plus = accept('+');
      if (!plus && !accept('-')) {
        return value;
      }
      const ExpressionValue right = product();
      same_dimension(value, right, plus ? '+' : '-');
      value.value = plus ? value.value + right.value : value.value - right.value;
    }
  }

  // product = unary (('*' | '/') unary)*
  ExpressionValue product() {
    ExpressionValue value = unary();
    for (;;) {
      const bool times = accept('*');
      if (!times && !accept('/')) {
        return value;
      }
      const ExpressionValue right = unary();
      if (!times && right.value == 0.0) {
        fail("division by zero");
      }
      value.value = times ? value.value * right.value : value.value / right.value;
      for (std::size_t k = 0; k < value.dimension.size(); ++k) {
        value.dimension[k] += times ? right.dimension[k] : -right.dimension[k];
      }
    }
  }

  // unary = ('-' | '+') unary | power: -2^2 is -4, as in mathematics.
  ExpressionValue unary() {
    if (accept('-')) {
      ExpressionValue value = unary();
      value.value = -value.value;
      return value;
    }
    if (accept('+')) {
      return unary();
    }
    return power();
  }

  // power = primary ('^' unary)?: right-associative (2^3^2 = 2^9).
  ExpressionValue power() {
    ExpressionValue base = primary();
    if (!accept('^')) {
      return base;
    }
    const ExpressionValue exponent = unary();
    if (exponent.dimension != kNoDimension) {
      fail("an exponent must be a bare number, got one in " + dimension_text(exponent.dimension));
    }
    if (base.dimension != kNoDimension) {
      if (exponent.value != std::round(exponent.value) || std::abs(exponent.value) > 12) {
        fail("a quantity with a unit (" + dimension_text(base.dimension) +
             ") raised to a power other than an integer up to 12: " + number_text(exponent.value));
      }
      for (int& e : base.dimension) {
        e *= static_cast<int>(exponent.value);
      }
    }
    base.value = std::pow(base.value, exponent.value);
    return base;
  }

  ExpressionValue primary() {
    skip_blanks();
    if (at_ >= text_.size()) {
      fail(text_.find_first_not_of(" \t") == std::string::npos ? "an empty expression"
                                                               : "the expression ends too early");
    }
    const char c = text_[at_];
    if (c == '(') {
      ++at_;
      const ExpressionValue value = sum();
      if (!accept(')')) {
        fail("expected ')' at character " + std::to_string(at_ + 1));
      }
      return value;
    }
    if ((c >= '0' && c <= '9') || c == '.') {
      return number();
    }
    if (identifier_start(c)) {
      return name();
    }
    fail("unexpected '" + text_.substr(at_, 1) + "' at character " + std::to_string(at_ + 1));
  }

  // A number and its optional unit: the longest unit of any kind's table that follows.
  ExpressionValue number() {
    ExpressionValue value;
    const char* begin = text_.data() + at_;
    const auto [stop, error] = std::from_chars(begin, text_.data() + text_.size(), value.value);
    if (error != std::errc()) {
      fail("a malformed number at character " + std::to_string(at_ + 1));
    }
    at_ = static_cast<std::size_t>(stop - text_.data());
    std::size_t unit_begin = at_;
    while (unit_begin < text_.size() && text_[unit_begin] == ' ') {
      ++unit_begin;
    }
    if (unit_begin >= text_.size() || !(identifier_start(text_[unit_begin]) ||
                                        static_cast<unsigned char>(text_[unit_begin]) >= 0x80)) {
      return value;
    }
    std::size_t unit_end = unit_begin;
    while (unit_end < text_.size() && unit_part(text_[unit_end])) {
      ++unit_end;
    }
    for (std::size_t end = unit_end; end > unit_begin; --end) {
      // A unit ends where a name would: not inside one ("2 mm" is not "2 m" then "m").
      if (end < text_.size() && identifier_part(text_[end]) && identifier_part(text_[end - 1])) {
        continue;
      }
      std::string unit = text_.substr(unit_begin, end - unit_begin);
      while (!unit.empty() && (unit.back() == ' ' || unit.back() == '*')) {
        unit.pop_back();
      }
      for (const auto& [kind, dimension] : kind_dimensions()) {
        const double factor = unit_factor(kind, unit);
        if (factor != 0.0) {
          value.value *= factor;
          value.dimension = dimension;
          at_ = unit_begin + unit.size();
          return value;
        }
      }
    }
    std::size_t word_end = unit_begin;
    while (word_end < text_.size() && identifier_part(text_[word_end])) {
      ++word_end;
    }
    fail("unknown unit '" + text_.substr(unit_begin, word_end - unit_begin) + "' after " +
         number_text(value.value) + " (or a missing operator)");
  }

  std::string close_parameter(const std::string& name) const {
    for (const auto& [candidate, value] : parameters_) {
      const std::size_t distance = edit_distance(name, candidate);
      if (distance <= 2 && distance < candidate.size()) {
        return " (did you mean '" + candidate + "'?)";
      }
    }
    return parameters_.empty() ? " (the file has no 'parameters')" : "";
  }

  // A parameter's value, or a function's call.
  ExpressionValue name() {
    const std::size_t begin = at_;
    while (at_ < text_.size() && identifier_part(text_[at_])) {
      ++at_;
    }
    const std::string word = text_.substr(begin, at_ - begin);
    if (std::find(kFunctions.begin(), kFunctions.end(), word) != kFunctions.end()) {
      return call(word);
    }
    const auto found = parameters_.find(word);
    if (found == parameters_.end()) {
      fail("unknown parameter '" + word + "'" + close_parameter(word));
    }
    return found->second;
  }

  ExpressionValue call(const std::string& function) {
    if (!accept('(')) {
      fail("expected '(' after " + function);
    }
    std::vector<ExpressionValue> arguments{sum()};
    while (accept(',')) {
      arguments.push_back(sum());
    }
    if (!accept(')')) {
      fail("expected ')' closing " + function + "( at character " + std::to_string(at_ + 1));
    }
    const std::size_t count = function == "atan2" ? 2 : 1;
    if (arguments.size() != count) {
      fail(function + " takes " + std::to_string(count) + " argument" + (count == 1 ? "" : "s") +
           ", got " + std::to_string(arguments.size()));
    }
    const ExpressionValue& x = arguments.front();
    if (function == "sqrt") {
      return square_root(x);
    }
    if (function == "atan2") {
      same_dimension(arguments[0], arguments[1], ',');
      return {std::atan2(arguments[0].value, arguments[1].value), kAngleDimension};
    }
    const bool direct = function == "sin" || function == "cos" || function == "tan";
    if (direct ? x.dimension != kNoDimension && x.dimension != kAngleDimension
               : x.dimension != kNoDimension) {
      fail(function + " of a quantity in " + dimension_text(x.dimension) + ": expected " +
           (direct ? "an angle or a bare number (rad)" : "a bare number"));
    }
    if (!direct && function != "atan" && !(std::abs(x.value) <= 1.0)) {
      fail(function + " of " + number_text(x.value) + ": expected a number in [-1, 1]");
    }
    if (direct) {
      const double value = function == "sin"   ? std::sin(x.value)
                           : function == "cos" ? std::cos(x.value)
                                               : std::tan(x.value);
      return {value, kNoDimension};
    }
    const double value = function == "asin"   ? std::asin(x.value)
                         : function == "acos" ? std::acos(x.value)
                                              : std::atan(x.value);
    return {value, kAngleDimension};
  }

  static ExpressionValue square_root(const ExpressionValue& x) {
    if (x.value < 0.0) {
      fail("sqrt of a negative number (" + number_text(x.value) + ")");
    }
    ExpressionValue result{std::sqrt(x.value), {}};
    for (std::size_t k = 0; k < x.dimension.size(); ++k) {
      if (x.dimension[k] % 2 != 0) {
        fail("sqrt of a quantity in " + dimension_text(x.dimension) + " (no unit of its root)");
      }
      result.dimension[k] = x.dimension[k] / 2;
    }
    return result;
  }

  const std::string& text_;
  const std::map<std::string, ExpressionValue>& parameters_;
  std::size_t at_ = 0;
};

}  // namespace

ExpressionValue evaluate_expression(const std::string& text,
                                    const std::map<std::string, ExpressionValue>& parameters) {
  return Parser(text, parameters).parse();
}

std::optional<QuantityKind> kind_of(const Dimension& dimension) {
  if (dimension == kNoDimension) {
    return QuantityKind::dimensionless;
  }
  for (const auto& [kind, candidate] : kind_dimensions()) {
    if (candidate == dimension) {
      return kind;
    }
  }
  return std::nullopt;
}

bool is_known_unit(const std::string& unit) {
  return std::any_of(kind_dimensions().begin(), kind_dimensions().end(),
                     [&](const auto& entry) { return unit_factor(entry.first, unit) != 0.0; });
}

std::string dimension_text(const Dimension& dimension) {
  static const char* const names[] = {"m", "kg", "s", "rad"};
  std::string text;
  for (std::size_t k = 0; k < dimension.size(); ++k) {
    if (dimension[k] != 0) {
      text += (text.empty() ? "" : " ") + std::string(names[k]) +
              (dimension[k] == 1 ? "" : "^" + std::to_string(dimension[k]));
    }
  }
  return text.empty() ? "-" : text;
}

bool is_parameter_name(const std::string& name) {
  return !name.empty() && identifier_start(name[0]) &&
         std::all_of(name.begin(), name.end(), identifier_part) &&
         std::find(kFunctions.begin(), kFunctions.end(), name) == kFunctions.end();
}

}  // namespace msa::io::detail
