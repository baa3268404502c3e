#pragma once
/// @file
/// Reading `robot: parallel` design files (docs/parallel-robot.md): a parallel robot described in
/// one reference assembly as legs of joints and links from the base to the platform point P,
/// with the vocabulary of mechanism files (docs/mechanism-file.md), expanded into
/// parallel::Design (its reference structure: base nodes grounded, P the only output, each leg's
/// last node joined rigidly to P). Every key is validated; unknown, duplicated or missing keys,
/// bad values, and a reference structure with an internal mobility raise DesignFileError with a
/// one-line message "FILE:LINE:COLUMN: key 'a.b': expected ..., got ..." (exit status 2).

#include <string>
#include <utility>
#include <vector>

#include "msa/io/input_file.hpp"
#include "msa/io/quantity.hpp"
#include "msa/parallel/design.hpp"

namespace YAML {
class Node;
}

namespace msa::io {

/// The value of the `robot` key that marks a generic parallel robot's design file.
constexpr const char* kParallelRobotName = "parallel";
/// Legs after `copies` are expanded, and a `copies` count.
inline constexpr int kMaxParallelLegs = 64;

/// Reads and validates a parallel design file (at most kMaxTextFileBytes).
parallel::Design load_parallel_design(const std::string& path);

/// Same, from text; `source` names it in messages (a file path or e.g. "<string>").
parallel::Design parse_parallel_design(const std::string& text, const std::string& source);

/// A numeric value of a parallel design file that a design study may vary
/// (docs/parallel-robot.md, "Design studies"): `parameters.NAME`, `sections.NAME.FIELD`,
/// `materials.NAME.FIELD` (tables' mappings only) and `legs[N].chain[M].stiffness` (actuated
/// joints), with its kind and its value in the design as read (SI).
struct ParallelDesignValue {
  std::string key;
  QuantityKind kind = QuantityKind::dimensionless;
  double value = 0.0;
};

/// Values given to some of those keys (SI, with the keys' kinds), in place of the file's.
using ParallelDesignValues = std::vector<ParallelDesignValue>;

/// The design of a parallel design document (the root mapping of a file or of a study's inline
/// design; not changed) with `values` in place of the file's; `keys`, when given, receives every
/// key a study may vary with its value in this design.
parallel::Design read_parallel_design_document(const YAML::Node& root, const std::string& source,
                                               const ParallelDesignValues& values,
                                               std::vector<ParallelDesignValue>* keys = nullptr);

/// The document with `values` written in, as YAML that reads back to the same design (the file's
/// comments are not kept; a value is written in SI with its unit, "0.31 m").
std::string parallel_design_to_yaml(const YAML::Node& root, const ParallelDesignValues& values);

/// Every key the reader accepts, by the mapping that holds it: "" (the top level), "pose",
/// "pose.reference", "platform", "legs[]", "copies", "joint" (a chain's joint item), and "rigid",
/// "beam", "arc", "parallelogram" (a chain's link items). docs/parallel-robot.md's tables are
/// checked against it (tests/io/parallel_design_yaml_test.cpp).
std::vector<std::pair<std::string, std::vector<std::string>>> parallel_design_keys();

}  // namespace msa::io
