#pragma once
/// @file
/// Internal: the element builders of the files that describe a structure by its geometry, shared
/// by mechanism files (docs/mechanism-file.md) and `robot: parallel` files
/// (docs/parallel-robot.md): the named materials and sections, points and directions, straight
/// beams, circular arcs and joints, each read from its YAML mapping (whose keys the caller has
/// checked) and added to an engine::StructureBuilder between two nodes the caller made.

#include <map>
#include <optional>
#include <string>

#include "msa/elements/beam_theory.hpp"
#include "msa/elements/joint.hpp"
#include "msa/engine/structure.hpp"
#include "msa/material.hpp"
#include "msa/section.hpp"
#include "msa/types.hpp"
#include "yaml_reader.hpp"

namespace msa::io::detail {

/// A range's bound as the documentation writes it: "1e9", "1e-6" (format_value gives "1e+09").
std::string bound_text(double bound);

/// A mapping of names (nodes, materials, sections): the reader's check of its keys, with every
/// name allowed, refuses a name given twice (YAML itself would keep one silently).
void require_unique_names(const Reader& reader, const YAML::Node& table, const std::string& key);

/// A point [x, y, z] (m, or with units), each coordinate within 1000 m of the origin.
Vector3d read_point(const Reader& reader, const YAML::Node& node, const std::string& key);
/// A non-zero direction [x, y, z], returned normalised.
Vector3d read_direction(const Reader& reader, const YAML::Node& node, const std::string& key);
/// A wrench [F_x, F_y, F_z, M_x, M_y, M_z] (N, N m), each within +-kMaxMechanismWrench.
Vector6d read_wrench(const Reader& reader, const YAML::Node& node, const std::string& key);

/// The file's `beam_theory`, `materials` and `sections` (top-level keys), and an element's own
/// `section`, `material` and `beam_theory`: a name of the tables or the value itself.
class ElementTables {
 public:
  void read(const Reader& reader, const YAML::Node& root);
  Section section_of(const Reader& reader, const YAML::Node& element, const std::string& key) const;
  Material material_of(const Reader& reader, const YAML::Node& element,
                       const std::string& key) const;
  BeamTheory theory_of(const Reader& reader, const YAML::Node& element,
                       const std::string& key) const;

 private:
  BeamTheory theory_ = BeamTheory::timoshenko;
  std::map<std::string, Material> materials_;
  std::map<std::string, Section> sections_;
};

/// What an element builder made: its description ("straight beam, 0.5 m"), and for beams and
/// arcs the compliance clamped at the first node, loaded at the second (global axes), and the
/// local frame at the second node.
struct BuiltElement {
  std::string description;
  double mass = 0.0;  ///< density x area x length, kg (0 without a density)
  std::optional<Matrix6d> compliance;
  std::optional<Matrix3d> frame;
};

/// Where an element's nodes are, and the turn applied to every point and direction its mapping
/// gives (a `robot: parallel` leg's copies turn the leg about an axis through the origin; the
/// identity elsewhere). `from` and `to` are already turned.
struct ElementPlacement {
  int i = -1;
  int j = -1;
  Vector3d from = Vector3d::Zero();
  Vector3d to = Vector3d::Zero();
  Matrix3d turn = Matrix3d::Identity();
};

/// A straight beam from node i to node j: `section`, `material`, `y` (the section's radial
/// axis; default the global axis least aligned with the beam) and `beam_theory` of `element`.
BuiltElement add_beam(const Reader& reader, const ElementTables& tables, const YAML::Node& element,
                      const std::string& key, const ElementPlacement& placement,
                      const std::string& name, engine::StructureBuilder& builder);

/// A circular arc from node i to node j about `centre` (right-handed about `normal`, default
/// the shorter arc): `centre`, `normal`, `section`, `material` and `beam_theory` of `element`.
BuiltElement add_arc(const Reader& reader, const ElementTables& tables, const YAML::Node& element,
                     const std::string& key, const ElementPlacement& placement,
                     const std::string& name, engine::StructureBuilder& builder);

/// A joint of a mapping: `joint` (its kind), `axis` (revolute, prismatic), `axes` (universal)
/// and `stiffness` (revolute, prismatic: 0 passive, else its spring), each refused where the kind
/// has none.
struct JointSpec {
  std::string kind;  ///< revolute, prismatic, universal, spherical or weld
  Joint joint;
  double stiffness = 0.0;   ///< N m/rad or N/m; 0 for a passive joint and the other kinds
  std::string description;  ///< e.g. "revolute joint, elastic 2e4 N m/rad"
};
JointSpec read_joint_spec(const Reader& reader, const YAML::Node& element, const std::string& key,
                          const Matrix3d& turn = Matrix3d::Identity());

}  // namespace msa::io::detail
