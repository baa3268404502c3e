#pragma once
/// @file
/// Reading planar 3-RRR design files (YAML, `robot: planar-3rrr`; docs/planar-3rrr.md, section 8).
/// Every key is validated; unknown, duplicated or missing keys and bad values raise
/// DesignFileError with a one-line message "FILE:LINE:COLUMN: key 'a.b': expected ..., got ...",
/// as for the spherical design files (io/design_yaml.hpp). Bare numbers are SI (angles in deg);
/// quantities with units ("400 mm", "210 GPa", "5e5 N m/rad") are converted when read.

#include <string>

#include "msa/io/input_file.hpp"
#include "msa/planar/design.hpp"
#include "msa/planar/kinematics.hpp"

namespace msa::io {

/// The value of the `robot` key that marks a planar 3-RRR design file.
constexpr const char* kPlanarRobotName = "planar-3rrr";

/// Reads and validates a planar design file (at most kMaxTextFileBytes).
planar::Design load_planar_design(const std::string& path);

/// Same, from text; `source` names it in messages (a file path or e.g. "<string>").
planar::Design parse_planar_design(const std::string& text, const std::string& source);

/// The design as a design file that parse_planar_design reads back to the same Design, value for
/// value (numbers in SI as their shortest exact decimal, angles in degrees when that reads back
/// exactly and in rad otherwise, materials as {E, nu, density}).
std::string planar_design_to_yaml(const planar::Design& design);
/// The same keys as JSON text (Python's PlanarDesign.to_dict).
std::string planar_design_to_json(const planar::Design& design);

/// The robot at `pose` with the leg configurations `ik` (every leg reachable, else
/// planar::Unreachable) as a mechanism file (docs/mechanism-file.md): per leg the revolute joints
/// about z at A_i, B_i, C_i (the actuated one with the actuator stiffness), the proximal and distal
/// links as straight beams (section radial axis in the plane), a rigid link C_i -> P; ground the
/// base points, output P. Its stiffness is planar::robot_stiffness's K_C (tested to 1e-10).
std::string planar_mechanism_to_yaml(const planar::Design& design, const planar::Pose& pose,
                                     const planar::InverseKinematics& ik);

}  // namespace msa::io
