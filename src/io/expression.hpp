#pragma once
/// @file
/// Internal: the arithmetic expressions of `robot: parallel` files' values (docs/parallel-robot.md,
/// "Parameters"): numbers with an optional unit ("0.25 m", "30 deg"), parameter names, + - * / ^,
/// parentheses, unary minus and sin cos tan asin acos atan atan2 sqrt. Values are SI inside
/// (angles in rad), each with its dimension (exponents of m, kg, s, rad), so that "arm + 5 deg"
/// is refused and a parameter's kind of quantity is known. One recursive-descent parser, no
/// dependency.

#include <array>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>

#include "msa/io/quantity.hpp"

namespace msa::io::detail {

/// Exponents of m, kg, s and rad (N m/rad is {2, 1, -2, -1}).
using Dimension = std::array<int, 4>;

struct ExpressionValue {
  double value = 0.0;  ///< SI (rad for angles)
  Dimension dimension{};
};

/// A bad expression: a one-line message without location (the caller adds the file's and key's).
class ExpressionError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Evaluates `text` with the named values `parameters`; throws ExpressionError ("unknown parameter
/// 'arn' (did you mean 'arm'?)", "division by zero", a non-finite result, ...).
ExpressionValue evaluate_expression(const std::string& text,
                                    const std::map<std::string, ExpressionValue>& parameters);

/// The kind of quantity with this dimension (length for {1, 0, 0, 0}), nullopt when none has it;
/// dimensionless for {0, 0, 0, 0}.
std::optional<QuantityKind> kind_of(const Dimension& dimension);

/// Whether `unit` is a unit of some kind of quantity ("mm", "N m/rad"; quantity.hpp's tables).
bool is_known_unit(const std::string& unit);

/// "m", "rad", "kg m^-1 s^-2", "-" (dimensionless): for messages.
std::string dimension_text(const Dimension& dimension);

/// Whether `name` may name a parameter: a letter or '_', then letters, digits or '_', and no
/// function's name.
bool is_parameter_name(const std::string& name);

}  // namespace msa::io::detail
