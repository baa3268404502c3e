#pragma once
/// @file
/// Which beam theory an element uses (spm-convention.md, "Beam theory").

#include <string>

#include "msa/errors.hpp"
#include "msa/material.hpp"
#include "msa/section.hpp"

namespace msa {

/// euler_bernoulli: axial, bending and torsion flexibility, no transverse shear.
/// timoshenko: adds transverse shear with flexibility k / (G A), k the section's form factor.
enum class BeamTheory { euler_bernoulli, timoshenko };

std::string to_string(BeamTheory theory);

/// The flexibilities of a section per unit length (eq. M8): 1/(EA), k/(GA) (0 for
/// euler_bernoulli), 1/(GJ), 1/(E I_radial), 1/(E I_normal). Units 1/N, 1/N, 1/(N m^2).
/// Throws InvalidInput for a timoshenko beam whose section has no shear factor.
struct SectionFlexibility {
  double axial = 0.0;
  double shear = 0.0;
  double torsion = 0.0;
  double bending_radial = 0.0;  ///< about the radial axis (out-of-plane bending of an arc)
  double bending_normal = 0.0;  ///< about the arc-plane normal (in-plane bending)
};
SectionFlexibility section_flexibility(const Section& section, const Material& material,
                                       BeamTheory theory);

}  // namespace msa
