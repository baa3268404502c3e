#pragma once
// Writing YAML the way design_to_yaml and mechanism_to_yaml do (src/io/design_writer.cpp), for the
// other robots' writers: not installed.

#include <nlohmann/json.hpp>
#include <string>

#include "msa/section.hpp"
#include "schema_parts.hpp"

namespace msa::io::detail {

/// A section as the design and mechanism files spell it (shape and dimensions, SI; a rectangle's
/// sides and a custom section's second moments named by `keys`, as the schema reads them).
nlohmann::ordered_json section_yaml_tree(const Section& section, const SectionKeys& keys = {});
/// An angle (rad) in degrees when the readers' conversion (deg * pi/180) gives it back exactly,
/// else as "X rad".
nlohmann::ordered_json angle_yaml(double radians);
/// A material as {E, nu, density} (density only when given).
nlohmann::ordered_json material_yaml_tree(const Material& material);

/// Appends `tree` as YAML: mappings in block style, a mapping of scalars and lists in flow style,
/// a list of mappings one flow mapping per line; numbers shortest exact, strings double-quoted.
void emit_yaml(const nlohmann::ordered_json& tree, std::string& out);

}  // namespace msa::io::detail
