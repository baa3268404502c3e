#pragma once
/// @file
/// Reading design files (YAML, ../shared/docs/interface.md). Every key is validated; unknown,
/// duplicated or missing keys and bad values raise DesignFileError with a one-line message
/// "FILE:LINE:COLUMN: key 'a.b': expected ..., got ...".

#include <stdexcept>
#include <string>

#include "msa/spm/design.hpp"

namespace msa::io {

class DesignFileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Reads and validates a design file. Angles in the file are degrees; the Design is SI (rad).
spm::Design load_design(const std::string& path);

/// Same, from text; `source` names it in messages (a file path or e.g. "<string>").
spm::Design parse_design(const std::string& text, const std::string& source);

}  // namespace msa::io
