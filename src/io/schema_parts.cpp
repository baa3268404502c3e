#include "schema_parts.hpp"

#include <optional>

#include "msa/io/quantity.hpp"
#include "msa/sys/text.hpp"

namespace msa::io::detail {

namespace {

std::optional<double> optional_shear_factor(const Reader& reader, const YAML::Node& section,
                                            const std::string& key) {
  if (!section["shear_factor"]) {
    return std::nullopt;
  }
  return reader.quantity(section["shear_factor"], key + ".shear_factor",
                         QuantityKind::dimensionless);
}

// Runs a section constructor; its InvalidInput names the library's quantity ("radial"), which is
// renamed to the schema's key ("width") so that the reader locates it.
template <class Build>
Section in_schema_names(const SectionKeys& keys, Build&& build) {
  try {
    return build();
  } catch (const InvalidInput& error) {
    const std::pair<const char*, const char*> names[] = {{"radial", keys.radial},
                                                         {"normal", keys.normal},
                                                         {"I_radial", keys.inertia_radial},
                                                         {"I_normal", keys.inertia_normal}};
    for (const auto& [library, schema] : names) {
      if (error.quantity() == library) {
        throw InvalidInput(schema, error.expected(), error.got());
      }
    }
    throw;
  }
}

}  // namespace

Section read_section(const Reader& reader, const YAML::Node& node, const std::string& key,
                     const SectionKeys& keys) {
  if (!node.IsMap()) {
    reader.mapping(node, key, {"shape"});
  }
  const YAML::Node shape_node = reader.required(node, key, "shape");
  const std::string shape = reader.text(shape_node, key + ".shape", "a section shape");
  const auto field = [&](const char* name, QuantityKind kind) {
    return reader.quantity(reader.required(node, key, name), key + "." + name, kind);
  };
  if (shape == "rectangle") {
    reader.mapping(node, key, {"shape", keys.radial, keys.normal, "shear_factor"});
    const double radial = field(keys.radial, QuantityKind::length);
    const double normal = field(keys.normal, QuantityKind::length);
    const auto k = optional_shear_factor(reader, node, key);
    return reader.located(node, key, [&] {
      return in_schema_names(keys, [&] { return rectangle_section(radial, normal, k); });
    });
  }
  if (shape == "circle") {
    reader.mapping(node, key, {"shape", "diameter", "shear_factor"});
    const double diameter = field("diameter", QuantityKind::length);
    const auto k = optional_shear_factor(reader, node, key);
    return reader.located(node, key, [&] { return circle_section(diameter, k); });
  }
  if (shape == "tube") {
    reader.mapping(node, key, {"shape", "outer_diameter", "wall", "shear_factor"});
    const double outer = field("outer_diameter", QuantityKind::length);
    const double wall = field("wall", QuantityKind::length);
    const auto k = optional_shear_factor(reader, node, key);
    return reader.located(node, key, [&] { return tube_section(outer, wall, k); });
  }
  if (shape == "custom") {
    reader.mapping(node, key,
                   {"shape", "A", keys.inertia_radial, keys.inertia_normal, "J", "shear_factor"});
    const double area = field("A", QuantityKind::area);
    const double i_radial = field(keys.inertia_radial, QuantityKind::second_moment);
    const double i_normal = field(keys.inertia_normal, QuantityKind::second_moment);
    const double torsion = field("J", QuantityKind::second_moment);
    const auto k = optional_shear_factor(reader, node, key);
    return reader.located(node, key, [&] {
      return in_schema_names(keys,
                             [&] { return custom_section(area, i_radial, i_normal, torsion, k); });
    });
  }
  reader.fail(shape_node.Mark(), key + ".shape",
              "expected one of rectangle, circle, tube, custom, got " + sys::quoted(shape));
}

Material read_material(const Reader& reader, const YAML::Node& node, const std::string& key) {
  if (node.IsScalar()) {
    const std::string name = node.Scalar();
    return reader.located(node, key, [&] { return material_preset(name); });
  }
  reader.mapping(node, key, {"E", "nu", "density"});
  const double E =
      reader.quantity(reader.required(node, key, "E"), key + ".E", QuantityKind::modulus);
  const double nu =
      reader.quantity(reader.required(node, key, "nu"), key + ".nu", QuantityKind::dimensionless);
  const double density =
      node["density"] ? reader.quantity(node["density"], key + ".density", QuantityKind::density)
                      : 0.0;
  return reader.located(node, key, [&] {
    require_in_range("E", E, kMinYoungsModulus, kMaxYoungsModulus, "Pa");
    if (node["density"]) {
      require_in_range("density", density, kMinDensity, kMaxDensity, "kg/m^3");
    }
    return make_material(E, nu, density);
  });
}

// The node at a dotted key path, as deep as the file has it; whether the whole path was found.
std::pair<YAML::Node, bool> locate(const YAML::Node& root, const std::string& path) {
  YAML::Node at = root;
  std::string remaining = path;
  while (!remaining.empty()) {
    const std::size_t dot = remaining.find('.');
    const std::string head = remaining.substr(0, dot);
    YAML::Node next = at.IsMap() ? at[head] : YAML::Node();
    if (!next) {
      break;
    }
    // reset(), not operator=: assigning a yaml-cpp node writes into the tree it refers to.
    at.reset(next);
    remaining = dot == std::string::npos ? "" : remaining.substr(dot + 1);
  }
  return {at, remaining.empty()};
}

BeamTheory read_beam_theory(const Reader& reader, const YAML::Node& node, const std::string& key) {
  return read_choice<BeamTheory>(
      reader, node, key,
      {{"euler-bernoulli", BeamTheory::euler_bernoulli}, {"timoshenko", BeamTheory::timoshenko}});
}

void located_document_check(const Reader& reader, const YAML::Node& root,
                            const std::function<void()>& check) {
  try {
    check();
  } catch (const InvalidInput& error) {
    const auto [at, found] = locate(root, error.quantity());
    reader.fail(reader.where(at), error.quantity(),
                "expected " + error.expected() + ", got " +
                    (found ? Reader::as_written(at, error.got()) : error.got()));
  }
}

}  // namespace msa::io::detail
