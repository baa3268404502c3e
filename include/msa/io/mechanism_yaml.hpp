#pragma once
/// @file
/// Mechanism files (`kind: mechanism`, docs/mechanism-file.md): any structure at one
/// configuration, as named nodes (points), elements between them (straight beams, circular arcs,
/// rigid links, joints, elements given by a compliance or a stiffness), grounded nodes and output
/// nodes. Read with the design files' validating reader: unknown keys, dangling node names, an
/// element joining a node to itself, a joint without its axis and a structure with an internal
/// mobility are one-line located errors (DesignFileError, exit status 2).

#include <optional>
#include <string>
#include <vector>

#include "msa/engine/structure.hpp"
#include "msa/io/design_yaml.hpp"

namespace msa::io {

struct MechanismElement {
  std::string name;
  std::string type;         ///< beam, arc, rigid, joint, compliance or stiffness
  std::string description;  ///< e.g. "revolute joint, elastic 50 N m/rad", "beam 0.4 m"
  /// Compliance clamped at the first node, at the second (global axes, translation first) for
  /// beams, arcs and compliance elements; unset for the others.
  std::optional<Matrix6d> compliance;
  /// The element's local frame at its second node (columns in global axes) for beams (x along
  /// the beam, y the section's radial axis) and arcs (the tip frame e1, e2, e3); unset otherwise.
  std::optional<Matrix3d> frame;
};

struct Mechanism {
  std::string name;
  std::string source;                      ///< the file it was read from
  engine::Structure structure;             ///< node and element labels are the file's names
  std::vector<MechanismElement> elements;  ///< in the file's order, as the structure's elements
  /// The wrench at the (single) output from the file's `wrench:` key (F; M), if given.
  std::optional<Vector6d> wrench;
};

/// Reads a mechanism file. Throws DesignFileError (located, one line) for anything invalid,
/// including a structure that cannot be condensed; InputFileError-derived errors for an unreadable
/// file.
Mechanism load_mechanism(const std::string& path);
Mechanism parse_mechanism(const std::string& text, const std::string& source);

/// The file's top-level `kind:` (e.g. "mechanism"), or "" when it has none or is not a YAML
/// mapping (the caller's own reader then reports what is wrong).
std::string document_kind(const std::string& text);

/// A top-level scalar of a YAML mapping (e.g. a design file's `robot:`) and where it is.
struct DocumentScalar {
  bool present = false;  ///< false when the key is absent, not a scalar, or the text not YAML
  std::string value;
  int line = 0;    ///< 1-based
  int column = 0;  ///< 1-based
};
DocumentScalar document_scalar(const std::string& text, const std::string& key);

}  // namespace msa::io
