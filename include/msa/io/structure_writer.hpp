#pragma once
/// @file
/// Any engine::Structure as a mechanism file (docs/mechanism-file.md) that io::load_mechanism
/// reads back to the same structure: nodes by their labels, rigid links, joints (revolute and
/// prismatic with their springs, universal, spherical, welds), flexible links as `compliance`
/// elements (their compliance at `to` clamped at `from`) and element stiffnesses as `stiffness`
/// elements, every number the shortest decimal that reads back to the same double. What a robot
/// family without its own writer (the generic parallel robot at a pose) uses for `mechanism`.

#include <optional>
#include <string>
#include <vector>

#include "msa/engine/structure.hpp"

namespace msa::io {

/// The mechanism file of `structure` named `name` (cut to the reader's limit), its elements named
/// `element_names` (one per element, unique), its nodes by their labels (unique), the single
/// output's default load `wrench` when given. `comment` becomes the file's first line (after
/// "# ").
std::string structure_to_mechanism_yaml(const engine::Structure& structure, const std::string& name,
                                        const std::vector<std::string>& element_names,
                                        const std::optional<Vector6d>& wrench,
                                        const std::string& comment);

}  // namespace msa::io
