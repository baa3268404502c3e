#pragma once
/// @file
/// A 3-RRR (N-RRR) spherical parallel manipulator design (../shared/docs/spm-convention.md).
/// SI units inside: angles in rad, lengths in m, moduli in Pa, stiffness in N m/rad.

#include <string>
#include <vector>

#include "msa/elements/curved_beam.hpp"

namespace msa::spm {

/// Which joint of a leg carries the motor: base = joint 1-2 about u_i (the paper's),
/// middle = joint 3-4 about w_i.
enum class Actuation { base, middle };

std::string to_string(Actuation actuation);

/// One set of curved links (all legs' proximal links, or all distal links).
struct LinkDesign {
  double radius = 0.0;  ///< arc radius about O, m
  Section section;
  Material material;
};

struct Design {
  std::string name;
  int legs = 3;
  double alpha1 = 0.0;  ///< proximal arc angle, u_i to w_i, rad
  double alpha2 = 0.0;  ///< distal arc angle, w_i to v_i, rad
  double beta1 = 0.0;   ///< u_i from -z_B, rad
  double beta2 = 0.0;   ///< v_i from +z_P, rad
  LinkDesign proximal;
  LinkDesign distal;
  double actuator_stiffness = 0.0;   ///< torsional stiffness of each actuated joint, N m/rad
  std::vector<Actuation> actuation;  ///< one per leg
  BeamTheory beam_theory = BeamTheory::timoshenko;
};

/// Throws InvalidInput (naming the key, e.g. "angles.alpha1") unless every value is physical:
/// legs >= 1, arc angles in (0, 180) deg, beta angles in [0, 180] deg, positive radii and actuator
/// stiffness, one actuation per leg, sections with a shear factor under timoshenko.
void validate_design(const Design& design);

/// The curved beams of the design's proximal and distal links.
CurvedBeam proximal_beam(const Design& design);
CurvedBeam distal_beam(const Design& design);

}  // namespace msa::spm
