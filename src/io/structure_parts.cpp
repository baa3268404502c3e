// The element builders shared by mechanism files and `robot: parallel` files (structure_parts.hpp).
#include "structure_parts.hpp"

#include <cmath>
#include <sstream>
#include <utility>
#include <vector>

#include "msa/constants.hpp"
#include "msa/elements/curved_beam.hpp"
#include "msa/elements/straight_beam.hpp"
#include "msa/errors.hpp"
#include "msa/io/mechanism_yaml.hpp"
#include "msa/spatial.hpp"
#include "msa/sys/text.hpp"
#include "schema_parts.hpp"

namespace msa::io::detail {

std::string bound_text(double bound) {
  std::string text = format_value(bound);
  for (const auto& [from, to] :
       {std::pair<const char*, const char*>{"e+0", "e"}, {"e+", "e"}, {"e-0", "e-"}}) {
    const std::size_t at = text.find(from);
    if (at != std::string::npos) {
      text.replace(at, std::string(from).size(), to);
    }
  }
  return text;
}

void require_unique_names(const Reader& reader, const YAML::Node& table, const std::string& key) {
  std::vector<std::string> names;
  for (const auto& entry : table) {
    names.push_back(entry.first.Scalar());
  }
  reader.mapping(table, key, names);
}

Vector3d read_point(const Reader& reader, const YAML::Node& node, const std::string& key) {
  if (!node.IsSequence() || node.size() != 3) {
    reader.fail(reader.where(node), key, "expected a point [x, y, z] (m, or with units)");
  }
  Vector3d point;
  for (std::size_t k = 0; k < 3; ++k) {
    point(static_cast<Eigen::Index>(k)) =
        reader.quantity(node[k], key + "[" + std::to_string(k + 1) + "]", QuantityKind::length);
    if (std::abs(point(static_cast<Eigen::Index>(k))) > 1e3) {
      reader.fail(node[k].Mark(), key, "expected coordinates within 1000 m of the origin");
    }
  }
  return point;
}

Vector3d read_direction(const Reader& reader, const YAML::Node& node, const std::string& key) {
  if (!node.IsSequence() || node.size() != 3) {
    reader.fail(reader.where(node), key, "expected a direction [x, y, z]");
  }
  Vector3d direction;
  for (std::size_t k = 0; k < 3; ++k) {
    direction(static_cast<Eigen::Index>(k)) =
        reader.number(node[k], key + "[" + std::to_string(k + 1) + "]", "-");
  }
  if (!(direction.norm() > 1e-12) || !(direction.norm() < 1e12)) {
    reader.fail(node.Mark(), key, "expected a non-zero direction");
  }
  return direction.normalized();
}

Vector6d read_wrench(const Reader& reader, const YAML::Node& node, const std::string& key) {
  if (!node.IsSequence() || node.size() != 6) {
    reader.fail(reader.where(node), key,
                "expected six numbers [F_x, F_y, F_z, M_x, M_y, M_z] (N, N m)");
  }
  Vector6d six;
  for (std::size_t k = 0; k < 6; ++k) {
    const std::string entry = key + "[" + std::to_string(k + 1) + "]";
    const char* unit = k < 3 ? "N" : "N m";
    six(static_cast<Eigen::Index>(k)) = reader.number(node[k], entry, unit);
    if (std::abs(six(static_cast<Eigen::Index>(k))) > kMaxMechanismWrench) {
      reader.fail(node[k].Mark(), entry,
                  "expected a number within +-" + bound_text(kMaxMechanismWrench) + " (" + unit +
                      "), got " + Reader::as_written(node[k], ""));
    }
  }
  return six;
}

namespace {

// A mapping of names to values (`materials`, `sections`), each read by `read`.
template <class Value, class Read>
void read_named_table(const Reader& reader, const YAML::Node& root, const std::string& key,
                      const std::string& what, std::map<std::string, Value>& table, Read&& read) {
  const YAML::Node node = root[key];
  if (!node) {
    return;
  }
  if (!node.IsMap()) {
    reader.fail(node.Mark(), key, "expected a mapping of names to " + what);
  }
  require_unique_names(reader, node, key);
  for (const auto& entry : node) {
    const std::string name = entry.first.Scalar();
    table.emplace(name, read(reader, entry.second, key + "." + name));
  }
}

}  // namespace

void ElementTables::read(const Reader& reader, const YAML::Node& root) {
  if (const YAML::Node theory = root["beam_theory"]) {
    theory_ = read_beam_theory(reader, theory, "beam_theory");
  }
  read_named_table(reader, root, "materials", "materials", materials_,
                   [](const Reader& r, const YAML::Node& n, const std::string& k) {
                     return read_material(r, n, k);
                   });
  read_named_table(reader, root, "sections", "sections", sections_,
                   [](const Reader& r, const YAML::Node& n, const std::string& k) {
                     return read_section(r, n, k);
                   });
}

Section ElementTables::section_of(const Reader& reader, const YAML::Node& element,
                                  const std::string& key) const {
  const YAML::Node node = reader.required(element, key, "section");
  if (node.IsScalar()) {
    const auto found = sections_.find(node.Scalar());
    if (found == sections_.end()) {
      reader.fail(node.Mark(), key + ".section",
                  "no section named " + sys::quoted(node.Scalar()) + " in 'sections'");
    }
    return found->second;
  }
  return read_section(reader, node, key + ".section");
}

Material ElementTables::material_of(const Reader& reader, const YAML::Node& element,
                                    const std::string& key) const {
  const YAML::Node node = reader.required(element, key, "material");
  if (node.IsScalar()) {
    const auto found = materials_.find(node.Scalar());
    if (found != materials_.end()) {
      return found->second;
    }
  }
  return read_material(reader, node, key + ".material");  // a preset or a mapping
}

BeamTheory ElementTables::theory_of(const Reader& reader, const YAML::Node& element,
                                    const std::string& key) const {
  const YAML::Node theory = element["beam_theory"];
  return theory ? read_beam_theory(reader, theory, key + ".beam_theory") : theory_;
}

BuiltElement add_beam(const Reader& reader, const ElementTables& tables, const YAML::Node& element,
                      const std::string& key, const ElementPlacement& placement,
                      const std::string& name, engine::StructureBuilder& builder) {
  const Section section = tables.section_of(reader, element, key);
  const Material material = tables.material_of(reader, element, key);
  const Vector3d& p = placement.from;
  const Vector3d& q = placement.to;
  const Vector3d axis = q - p;
  if (!(axis.norm() >= kMinElementLength)) {
    reader.fail(element.Mark(), key,
                "expected a beam of at least " + bound_text(kMinElementLength) +
                    " m from 'from' to 'to', got " + format_value(axis.norm()) + " m");
  }
  // The section's radial axis: `y` when given, else the global axis least aligned with the
  // beam (any is right for a symmetric section).
  Vector3d y_hint;
  if (element["y"]) {
    y_hint = placement.turn * read_direction(reader, element["y"], key + ".y");
  } else {
    Eigen::Index least = 0;
    axis.cwiseAbs().minCoeff(&least);
    y_hint = Vector3d::Unit(least);
  }
  const BeamTheory theory = tables.theory_of(reader, element, key);
  const Matrix3d frame =
      reader.located(element, key, [&] { return straight_beam_frame(p, q, y_hint); });
  const StraightBeam beam = reader.located(
      element, key, [&] { return make_straight_beam(axis.norm(), section, material, theory); });
  BuiltElement result;
  result.compliance = rotate_6x6(straight_beam_tip_compliance(beam), frame);
  result.frame = frame;
  result.mass = material.density * section.area * axis.norm();
  std::ostringstream description;
  description.precision(6);
  description << "straight beam, " << axis.norm() << " m";
  result.description = description.str();
  reader.located(element, key, [&] {
    builder.add_element_stiffness(placement.i, placement.j,
                                  straight_beam_global_stiffness(beam, frame), name);
    return 0;
  });
  return result;
}

BuiltElement add_arc(const Reader& reader, const ElementTables& tables, const YAML::Node& element,
                     const std::string& key, const ElementPlacement& placement,
                     const std::string& name, engine::StructureBuilder& builder) {
  const Vector3d centre =
      placement.turn * read_point(reader, reader.required(element, key, "centre"), key + ".centre");
  const Vector3d start = placement.from - centre;
  const Vector3d tip = placement.to - centre;
  const double radius = start.norm();
  if (!(radius >= kMinElementLength)) {
    reader.fail(element["centre"].Mark(), key + ".centre",
                "expected an arc of radius at least " + bound_text(kMinElementLength) +
                    " m (the distance from 'centre' to 'from'), got " + format_value(radius) +
                    " m");
  }
  if (std::abs(tip.norm() - radius) > 1e-9 * radius) {
    reader.fail(element["centre"].Mark(), key + ".centre",
                "expected a point equidistant from 'from' and 'to' (the arc's centre), got "
                "distances " +
                    format_value(radius) + " m and " + format_value(tip.norm()) + " m");
  }
  // The arc runs from `from` to `to` by a right-handed turn about its normal: `normal` when
  // given (arcs beyond 180 deg), else the shorter arc.
  Vector3d normal = start.cross(tip);
  if (element["normal"]) {
    const Vector3d given =
        placement.turn * read_direction(reader, element["normal"], key + ".normal");
    if (std::abs(given.dot(start)) > 1e-9 * radius || std::abs(given.dot(tip)) > 1e-9 * radius) {
      reader.fail(element["normal"].Mark(), key + ".normal",
                  "expected the normal of the arc's plane (perpendicular to centre->from and "
                  "centre->to)");
    }
    normal = given;
  } else if (!(normal.norm() > 1e-9 * radius * radius)) {
    reader.fail(element["centre"].Mark(), key,
                "'from', 'to' and 'centre' are aligned: give the arc plane's 'normal'");
  }
  normal.normalize();
  double angle = std::atan2(start.cross(tip).dot(normal), start.dot(tip));
  if (angle <= 0.0) {
    angle += 2.0 * kPi;
  }
  const Section section = tables.section_of(reader, element, key);
  const Material material = tables.material_of(reader, element, key);
  const BeamTheory theory = tables.theory_of(reader, element, key);
  const CurvedBeam beam = reader.located(
      element, key, [&] { return make_curved_beam(radius, angle, section, material, theory); });
  const ArcPlacement arc{centre, start / radius, normal};
  BuiltElement result;
  result.compliance = curved_beam_global_tip_compliance(beam, arc);
  result.frame = arc_tip_frame(beam, arc);
  result.mass = material.density * section.area * radius * angle;
  std::ostringstream description;
  description.precision(6);
  description << "circular arc, radius " << radius << " m, " << angle / kDegree << " deg";
  result.description = description.str();
  reader.located(element, key, [&] {
    builder.add_flexible_link(placement.i, placement.j, *result.compliance, name);
    return 0;
  });
  return result;
}

JointSpec read_joint_spec(const Reader& reader, const YAML::Node& element, const std::string& key,
                          const Matrix3d& turn) {
  const YAML::Node kind_node = reader.required(element, key, "joint");
  JointSpec spec;
  spec.kind =
      reader.text(kind_node, key + ".joint", "revolute, prismatic, universal, spherical or weld");
  const std::string& kind = spec.kind;
  const auto no_key = [&](const char* name) {
    if (element[name]) {
      reader.fail(element[name].Mark(), key + "." + name,
                  "a " + kind + " joint has no '" + name + "'");
    }
  };
  if (kind == "revolute" || kind == "prismatic") {
    no_key("axes");
    const Vector3d axis =
        turn * read_direction(reader, reader.required(element, key, "axis"), key + ".axis");
    if (const YAML::Node k = element["stiffness"]) {
      spec.stiffness = kind == "revolute" ? reader.quantity(k, key + ".stiffness",
                                                            QuantityKind::torsional_stiffness)
                                          : reader.number(k, key + ".stiffness", "N/m");
      if (spec.stiffness != 0.0 &&
          !(spec.stiffness >= kMinSpringStiffness && spec.stiffness <= kMaxSpringStiffness)) {
        reader.fail(k.Mark(), key + ".stiffness",
                    "expected 0 (passive) or a stiffness in [" + bound_text(kMinSpringStiffness) +
                        ", " + bound_text(kMaxSpringStiffness) + "], got " +
                        Reader::as_written(k, format_value(spec.stiffness)));
      }
    }
    spec.joint = kind == "revolute" ? revolute_joint(axis, spec.stiffness)
                                    : prismatic_joint(axis, spec.stiffness);
    spec.description = kind + " joint, " +
                       (spec.stiffness > 0.0 ? "elastic " + format_value(spec.stiffness) +
                                                   (kind == "revolute" ? " N m/rad" : " N/m")
                                             : std::string("passive"));
  } else if (kind == "universal") {
    no_key("axis");
    no_key("stiffness");
    const YAML::Node axes = reader.required(element, key, "axes");
    if (!axes.IsSequence() || axes.size() != 2) {
      reader.fail(reader.where(axes), key + ".axes",
                  "expected two directions [[x, y, z], [x, y, z]]");
    }
    const Vector3d a = turn * read_direction(reader, axes[0], key + ".axes[0]");
    const Vector3d b = turn * read_direction(reader, axes[1], key + ".axes[1]");
    if (a.cross(b).norm() < 1e-6) {
      reader.fail(axes.Mark(), key + ".axes", "expected two axes that are not parallel");
    }
    spec.joint = universal_joint(a, b);
    spec.description = "universal joint, passive";
  } else if (kind == "spherical" || kind == "weld") {
    no_key("axis");
    no_key("axes");
    no_key("stiffness");
    spec.joint = kind == "spherical" ? spherical_joint() : rigid_joint();
    spec.description = kind + " joint" + (kind == "spherical" ? ", passive" : "");
  } else {
    reader.fail(
        kind_node.Mark(), key + ".joint",
        "expected revolute, prismatic, universal, spherical or weld, got " + sys::quoted(kind));
  }
  return spec;
}

}  // namespace msa::io::detail
