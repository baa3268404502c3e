#pragma once
// The planar robot's pieces of the command line that other commands share (fea): its pose and
// working-mode flags and the header of its JSON outputs (apps/planar_commands.cpp).

#include <nlohmann/json.hpp>
#include <string>

#include "msa/planar/design.hpp"
#include "msa/planar/kinematics.hpp"

namespace msa::cli {
struct CommonOptions;
}

namespace msa::cli {

/// --pose X,Y,PHI (m, m, deg) as a pose (rad inside); UsageError naming --pose otherwise (also when
/// empty: required for a planar design).
planar::Pose parse_planar_pose(const std::string& text);

/// --mode for a planar design: the design's working mode when empty; UsageError otherwise.
planar::WorkingMode parse_planar_mode(const std::string& text, const planar::Design& design);

/// The planar design of the command's design file (its text read once, CommonOptions::file).
planar::Design planar_design_of(const CommonOptions& common);

/// design, robot, pose (x_m, y_m, phi_deg), mode and theta_deg (the actuated angles).
nlohmann::json planar_header_json(const planar::Design& design, const planar::Pose& pose,
                                  const planar::WorkingMode& mode, const Vector3d& actuated);

}  // namespace msa::cli
