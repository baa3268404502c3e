#pragma once
/// @file
/// Internal: a validating reader of one YAML document with locations, shared by the design-file
/// and study-file schemas. Every error is one line "FILE:LINE:COLUMN: key 'a.b': expected ...,
/// got ..." (DesignFileError).

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "msa/constants.hpp"
#include "msa/errors.hpp"
#include "msa/io/input_file.hpp"
#include "msa/io/quantity.hpp"
#include "msa/sys/text.hpp"

namespace msa::io::detail {
inline std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) {
    row[j] = j;
  }
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

// Reads one YAML document with locations; every error is one line with file:line:column and key.
class Reader {
 public:
  explicit Reader(std::string source) : source_(std::move(source)) {}

  // "FILE:LINE:COLUMN" (FILE alone when the mark is unknown).
  std::string location(const YAML::Mark& mark) const {
    std::ostringstream out;
    out << sys::escaped(source_, 200);
    if (!mark.is_null()) {
      out << ':' << mark.line + 1 << ':' << mark.column + 1;
    }
    return out.str();
  }

  [[noreturn]] void fail(const YAML::Mark& mark, const std::string& key,
                         const std::string& message) const {
    std::ostringstream out;
    out << location(mark) << ": ";
    if (!key.empty()) {
      out << "key '" << sys::escaped(key, 100) << "': ";
    }
    out << sys::escaped(message, 1000);  // one line whatever the YAML library says
    throw DesignFileError(out.str());
  }

  // Where `node` is in the file. yaml-cpp marks an empty (null) value at the token after it,
  // often on a later line; such a value is reported at its key instead.
  YAML::Mark where(const YAML::Node& node) const {
    if (node.IsNull()) {
      for (const auto& [value, key_mark] : empty_values_) {
        if (value.is(node)) {
          return key_mark;
        }
      }
    }
    return node.Mark();
  }

  // The mapping at `key`, after checking that its keys are among `allowed` (and unique).
  YAML::Node mapping(const YAML::Node& node, const std::string& key,
                     const std::vector<std::string>& allowed) const {
    if (!node.IsMap()) {
      fail(where(node), key,
           "expected a mapping of keys (" + join(allowed) + "), got " + describe(node));
    }
    std::set<std::string> seen;
    for (const auto& entry : node) {
      const std::string name = entry.first.Scalar();
      if (entry.second.IsNull()) {
        empty_values_.emplace_back(entry.second, entry.first.Mark());
      }
      const std::string path = key.empty() ? name : key + "." + name;
      if (!seen.insert(name).second) {
        fail(entry.first.Mark(), path, "duplicated key");
      }
      if (std::find(allowed.begin(), allowed.end(), name) == allowed.end()) {
        std::string hint;
        for (const std::string& candidate : allowed) {
          if (edit_distance(name, candidate) <= 2) {
            hint = " (did you mean '" + candidate + "'?)";
            break;
          }
        }
        fail(entry.first.Mark(), path, "unknown key" + hint + "; expected one of " + join(allowed));
      }
    }
    return node;
  }

  YAML::Node required(const YAML::Node& map, const std::string& parent,
                      const std::string& name) const {
    const YAML::Node child = map[name];
    if (!child) {
      fail(map.Mark(), join_key(parent, name), "missing required key");
    }
    return child;
  }

  double number(const YAML::Node& node, const std::string& key, const std::string& unit) const {
    if (!node.IsScalar()) {
      fail(where(node), key, "expected a number (" + unit + "), got " + describe(node));
    }
    double value = 0.0;
    if (!YAML::convert<double>::decode(node, value) || node.Tag() == "!" ||
        looks_boolean(node.Scalar())) {
      fail(node.Mark(), key, "expected a number (" + unit + "), got " + sys::quoted(node.Scalar()));
    }
    if (!std::isfinite(value)) {
      fail(node.Mark(), key,
           "expected a finite number (" + unit + "), got " + sys::quoted(node.Scalar()));
    }
    return value;
  }

  // A quantity: a bare YAML number in the key's SI unit (degrees for angles), or a string
  // "NUMBER UNIT" with a unit of the kind's table (quantity.hpp); returned in SI (rad).
  double quantity(const YAML::Node& node, const std::string& key, QuantityKind kind) const {
    const std::string bare = bare_unit(kind);
    const std::string expected =
        kind == QuantityKind::dimensionless
            ? "a number (-)"
            : "a number (" + bare + ") or a number with a unit (" + unit_names(kind) + ")";
    if (!node.IsScalar()) {
      fail(where(node), key, "expected " + expected + ", got " + describe(node));
    }
    double value = 0.0;
    if (node.Tag() != "!" && !looks_boolean(node.Scalar()) &&
        YAML::convert<double>::decode(node, value)) {
      if (!std::isfinite(value)) {
        fail(node.Mark(), key,
             "expected a finite number (" + bare + "), got " + sys::quoted(node.Scalar()));
      }
      return kind == QuantityKind::angle ? value * kDegree : value;
    }
    std::string unit;
    if (kind == QuantityKind::dimensionless || !split_quantity(node.Scalar(), value, unit) ||
        unit.empty()) {
      fail(node.Mark(), key, "expected " + expected + ", got " + sys::quoted(node.Scalar()));
    }
    const double factor = unit_factor(kind, unit);
    if (factor == 0.0) {
      fail(node.Mark(), key,
           "unknown unit " + sys::quoted(unit) + ", expected one of " + unit_names(kind));
    }
    return value * factor;
  }

  // The same in the file's bare unit (degrees for angles), a bare number exactly as written
  // (15, not 15 deg to rad and back, 15.000000000000002): for values that are reported as given.
  double quantity_as_written(const YAML::Node& node, const std::string& key,
                             QuantityKind kind) const {
    double value = 0.0;
    if (node.IsScalar() && node.Tag() != "!" && !looks_boolean(node.Scalar()) &&
        YAML::convert<double>::decode(node, value) && std::isfinite(value)) {
      return value;
    }
    const double si = quantity(node, key, kind);
    return kind == QuantityKind::angle ? si / kDegree : si;
  }

  std::string text(const YAML::Node& node, const std::string& key, const std::string& what) const {
    if (!node.IsScalar()) {
      fail(where(node), key, "expected " + what + ", got " + describe(node));
    }
    return node.Scalar();
  }

  // Runs a library constructor; its InvalidInput is reported at the node of the quantity it names
  // (a child of `node` when there is one, else `node` itself).
  template <class Function>
  auto located(const YAML::Node& node, const std::string& key, Function&& build) const {
    try {
      return build();
    } catch (const InvalidInput& error) {
      // (A default YAML::Node() is a valid null node without a mark: test the child itself.)
      if (node.IsMap()) {
        if (const YAML::Node child = node[error.quantity()]) {
          fail(child.Mark(), join_key(key, error.quantity()),
               "expected " + error.expected() + ", got " + as_written(child, error.got()));
        }
      }
      const std::string& quantity = error.quantity();
      const bool names_key =
          key == quantity ||
          (key.size() > quantity.size() &&
           key.compare(key.size() - quantity.size() - 1, std::string::npos, "." + quantity) == 0);
      fail(where(node), key,
           names_key ? "expected " + error.expected() + ", got " + error.got()
                     : std::string(error.what()));
    }
  }

  // A value as the file writes it ("0.6", not the 17 digits of the double 0.59999999999999998).
  static std::string as_written(const YAML::Node& node, const std::string& got) {
    return node.IsScalar() && node.Tag() != "!" ? sys::escaped(node.Scalar()) : got;
  }

  static std::string join_key(const std::string& parent, const std::string& name) {
    return parent.empty() ? name : parent + "." + name;
  }

 private:
  static bool looks_boolean(const std::string& s) {
    return s == "true" || s == "false" || s == "True" || s == "False" || s == "yes" || s == "no";
  }
  static std::string describe(const YAML::Node& node) {
    switch (node.Type()) {
      case YAML::NodeType::Null:
        return "nothing";
      case YAML::NodeType::Scalar:
        return sys::quoted(node.Scalar());
      case YAML::NodeType::Sequence:
        return "a list";
      case YAML::NodeType::Map:
        return "a mapping";
      default:
        return "an undefined value";
    }
  }
  static std::string join(const std::vector<std::string>& names) {
    std::string joined;
    for (const std::string& name : names) {
      joined += (joined.empty() ? "" : ", ") + name;
    }
    return joined;
  }

  std::string source_;
  mutable std::vector<std::pair<YAML::Node, YAML::Mark>> empty_values_;
};

}  // namespace msa::io::detail
