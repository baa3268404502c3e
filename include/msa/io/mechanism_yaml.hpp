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
#include <string_view>
#include <vector>

#include "msa/engine/structure.hpp"
#include "msa/io/input_file.hpp"

namespace msa::io {

/// Ranges of a mechanism file's own values (docs/mechanism-file.md, docs/reliability.md "Ranges
/// of input values"); its materials, sections and coordinates have those of design files. Within
/// them every stiffness of an element lies in about 1e-36 .. 1e36 (SI) and there are at most some
/// 1e5 elements (a file of at most 1 MiB), so no condensed stiffness, deflection or index comes
/// near the range of a double (1e308): every result is finite.
/// The wrench's components, N and N m: those of --wrench (cli::kMaxWrench, checked equal).
inline constexpr double kMaxMechanismWrench = 1e9;
/// A joint's spring (N m/rad, N/m) when not 0 (passive), and the stiffness C^-1 of a compliance
/// element (the inverse of its smallest eigenvalue): what turns a wrench into a deflection. The
/// floor keeps a spring of 1e-320 (a subnormal, below any physics) from making K^-1 overflow.
inline constexpr double kMinSpringStiffness = 1e-6;
inline constexpr double kMaxSpringStiffness = 1e15;
/// The entries of a compliance element's matrix (SI): a stiffness of at least 1e-12 (a deflection
/// under the largest wrench of at most 1e21 m).
inline constexpr double kMaxComplianceEntry = 1e12;
/// The entries of a stiffness element's 12x12 matrix (SI): a spring of kMaxSpringStiffness across
/// the largest distance two nodes may be apart (3.5e3 m: within 1000 m of the origin), k d^2. Its
/// largest entry must be at least kMinSpringStiffness.
inline constexpr double kMaxStiffnessEntry = 1e22;
/// The length of a beam and the radius of an arc, m (the smallest section length): shorter, a
/// beam's 12 E I / L^3 would overflow.
inline constexpr double kMinElementLength = 1e-6;
/// The file's `name`, bytes (printable UTF-8 on one line): it reaches JSON and terminals.
inline constexpr std::size_t kMaxMechanismNameBytes = 200;

/// The `name` of a robot's design written at one pose (mechanism_to_yaml): "NAME at one pose",
/// NAME cut at a character boundary and marked "..." when the whole would pass
/// kMaxMechanismNameBytes, so that the written file is always read back.
std::string mechanism_name_at_pose(std::string_view design_name);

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
