#pragma once
/// @file
/// Internal: the robot families' design documents read from a YAML node with the shared reader
/// (yaml_reader.hpp), so that a study file's inline design is read, and located, as a design file
/// is. Each is defined by its family's reader (design_yaml.cpp in msa_spm, planar_design_yaml.cpp
/// in msa_planar_io), not by msa_io; study/ includes this header.

#include <string>
#include <vector>

#include "msa/planar/design.hpp"
#include "msa/spm/design.hpp"
#include "yaml_reader.hpp"

namespace msa::io::detail {

/// A design document (the root mapping of a design file, or a study's inline design) read and
/// validated as load_design does (design_yaml.cpp).
spm::Design read_design_document(const Reader& reader, const YAML::Node& root,
                                 const std::string& source, std::vector<std::string>* warnings);

/// The same for a planar 3-RRR design document, as load_planar_design (planar_design_yaml.cpp).
planar::Design read_planar_design_document(const Reader& reader, const YAML::Node& root,
                                           const std::string& source);

}  // namespace msa::io::detail
