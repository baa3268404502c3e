#include "cli_common.hpp"

#include <cmath>
#include <cstdio>
#include <iomanip>
#include <iostream>
#include <sstream>

namespace msa::cli {

void add_common_options(CLI::App& command, CommonOptions& options) {
  command.add_option("DESIGN", options.design_path, "design file (YAML, SI units, angles in deg)")
      ->required();
  command.add_flag("--json", options.json, "machine-readable JSON on stdout instead of a table");
}

std::vector<double> parse_number_list(const std::string& text, std::size_t count,
                                      const std::string& flag, const std::string& what) {
  std::vector<double> values;
  std::stringstream stream(text);
  std::string item;
  const auto fail = [&](const std::string& detail) {
    throw UsageError(flag + ": expected " + what + ", got '" + text + "'" + detail);
  };
  while (std::getline(stream, item, ',')) {
    std::size_t used = 0;
    double value = 0.0;
    try {
      value = std::stod(item, &used);
    } catch (const std::exception&) {
      fail(" ('" + item + "' is not a number)");
    }
    while (used < item.size() && std::isspace(static_cast<unsigned char>(item[used]))) {
      ++used;
    }
    if (used != item.size()) {
      fail(" ('" + item + "' is not a number)");
    }
    if (!std::isfinite(value)) {
      fail(" (not finite)");
    }
    values.push_back(value);
  }
  if (!text.empty() && text.back() == ',') {
    fail(" (trailing comma)");
  }
  if (values.size() != count) {
    fail(" (" + std::to_string(values.size()) + " values)");
  }
  return values;
}

nlohmann::json to_json(const Matrix6d& M) {
  nlohmann::json rows = nlohmann::json::array();
  for (int r = 0; r < 6; ++r) {
    nlohmann::json row = nlohmann::json::array();
    for (int c = 0; c < 6; ++c) {
      row.push_back(M(r, c));
    }
    rows.push_back(row);
  }
  return rows;
}

nlohmann::json to_json(const Vector3d& v) {
  return {v.x(), v.y(), v.z()};
}

void print_matrix(std::ostream& out, const Matrix6d& M, const std::vector<std::string>& row_labels,
                  const std::vector<std::string>& column_labels) {
  out << std::setw(10) << "";
  for (const std::string& label : column_labels) {
    out << std::setw(13) << label;
  }
  out << '\n';
  for (int r = 0; r < 6; ++r) {
    out << std::setw(10) << row_labels[r];
    for (int c = 0; c < 6; ++c) {
      std::ostringstream cell;
      cell << std::setprecision(5) << std::scientific << M(r, c);
      out << std::setw(13) << (M(r, c) == 0.0 ? std::string("0") : cell.str());
    }
    out << '\n';
  }
}

void print_json(const nlohmann::json& document) {
  // Numbers keep 17 significant digits, so the JSON round-trips the doubles exactly.
  std::cout << document.dump(2) << '\n';
}

}  // namespace msa::cli
