#pragma once
/// @file
/// Reading and writing design files (YAML, docs/design-file.md). Every key is validated; unknown,
/// duplicated or missing keys and bad values raise DesignFileError with a one-line message
/// "FILE:LINE:COLUMN: key 'a.b': expected ..., got ...".

#include <stdexcept>
#include <string>
#include <vector>

#include "msa/io/input_file.hpp"
#include "msa/spm/design.hpp"

namespace msa::io {

/// Reads and validates a design file (at most kMaxTextFileBytes). Angles in the file are degrees;
/// the Design is SI (rad). Plausible but suspicious values (spm::design_warnings) are appended to
/// `warnings` as located one-line messages "FILE:LINE:COLUMN: warning: key 'a.b': ...".
spm::Design load_design(const std::string& path, std::vector<std::string>* warnings = nullptr);

/// Same, from text; `source` names it in messages (a file path or e.g. "<string>").
spm::Design parse_design(const std::string& text, const std::string& source,
                         std::vector<std::string>* warnings = nullptr);

/// The design as a design file (YAML) that parse_design reads back to the same Design, value for
/// value: numbers in SI as their shortest exact decimal, angles in degrees when that reads back
/// exactly and in rad otherwise, materials and sections by their defining values (a preset is
/// written out as {E, nu, density}).
std::string design_to_yaml(const spm::Design& design);

/// The robot at orientation Q with actuated angles theta (rad) as a mechanism file
/// (docs/mechanism-file.md): every leg's joints, arcs and rigid links as named elements, the
/// platform a rigid star to O, the output O. Its stiffness is the robot's K_C (tested to 1e-10);
/// it is the starting point for what a robot design cannot say (an elastic platform, added parts).
/// With `output_at_tool_point` and a design with a tool point, a node `tool` rigid to O is the
/// output: the file's stiffness is then K at the tool point (K_C transported, M3).
std::string mechanism_to_yaml(const spm::Design& design, const Matrix3d& Q,
                              const std::vector<double>& theta, bool output_at_tool_point = false);

/// The same content as JSON text (keys in the file's order), for Python's Design.to_dict().
std::string design_to_json(const spm::Design& design);

}  // namespace msa::io
