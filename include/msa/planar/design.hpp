#pragma once
/// @file
/// A planar 3-RRR parallel manipulator design (docs/planar-3rrr.md; Popov and Klimchik 2018).
///
/// Three legs A_i -> B_i -> C_i in the base plane z = 0: a revolute joint about z at the base
/// point A_i, the proximal link A_i B_i (length l1), a revolute at B_i, the distal link B_i C_i
/// (length l2), a revolute at the platform point C_i. One joint per leg carries the motor: the base
/// joint at A_i or the middle joint at B_i (the "actuation schemes"). SI units inside: m, rad, Pa,
/// N m/rad. Legs are numbered from 0 here (leg i of the documentation is index i - 1).

#include <array>
#include <string>

#include "msa/elements/straight_beam.hpp"
#include "msa/section.hpp"

namespace msa::planar {

/// The number of legs: the planar 3-RRR has exactly three.
constexpr int kLegs = 3;

/// Which joint of a leg carries the motor: base = the joint at A_i (absolute angle theta_i of the
/// proximal link), middle = the joint at B_i (angle q_i of the distal link relative to the
/// proximal one).
enum class Actuation { base, middle };

std::string to_string(Actuation actuation);

/// Working mode: one elbow sign per leg, sigma_i = sign(((B_i - A_i) x (C_i - B_i)) . z), +1 or
/// -1 (+1 when 0). Eight working modes in all.
using WorkingMode = std::array<int, kLegs>;

/// "+-+" from a mode.
std::string to_string(const WorkingMode& mode);
/// The inverse of to_string: exactly three characters '+' or '-'. Throws InvalidInput("mode", ...)
/// for anything else.
WorkingMode parse_working_mode(const std::string& text);
/// The eight working modes, "+++" first, in binary order of '-' (leg 1 the slowest).
std::array<WorkingMode, 8> all_working_modes();

/// One set of links (all legs' proximal links, or all distal links): straight prismatic beams.
/// The section's "radial" axis (local y of the straight beam) lies in the base plane, normal to the
/// link; its "normal" axis is z, out of the plane. For rectangle_section(radial, normal) that is
/// the width in the plane and the height out of the plane: I_normal resists in-plane bending,
/// I_radial out-of-plane (transverse) bending.
struct LinkDesign {
  double length = 0.0;  ///< m
  Section section;
  Material material;
};

struct Design {
  std::string name;
  double base_radius = 0.0;      ///< R_b: A_i on the circle of this radius about the base origin, m
  double platform_radius = 0.0;  ///< r_p: C_i on the circle of this radius about P, m
  /// Azimuths of A_i in the base frame, rad (90 + 120 i deg by default).
  std::array<double, kLegs> base_angles{};
  /// Azimuths of C_i in the platform frame, rad (90 + 120 i deg by default).
  std::array<double, kLegs> platform_angles{};
  LinkDesign proximal;                   ///< A_i B_i, length l1
  LinkDesign distal;                     ///< B_i C_i, length l2
  double actuator_stiffness = 0.0;       ///< k, torsional stiffness of each actuated joint, N m/rad
  double passive_joint_stiffness = 0.0;  ///< torsional stiffness of the other joints, N m/rad (0)
  std::array<Actuation, kLegs> actuation{Actuation::base, Actuation::base, Actuation::base};
  WorkingMode working_mode{1, 1, 1};  ///< the design's default working mode
  BeamTheory beam_theory = BeamTheory::timoshenko;
};

/// The meaningful ranges of a design file's values (check_design_ranges): lengths and radii 0.1 mm
/// to 1 km, actuator stiffness 1e-6 to 1e12 N m/rad, passive stiffness 0 to 1e12 N m/rad, E in
/// material.hpp's range. validate_design() asks only for positive values, so that limit studies
/// (links 1e6 times stiffer) stay possible in code.
constexpr double kMinLength = 1e-4;
constexpr double kMaxLength = 1e3;
constexpr double kMinActuatorStiffness = 1e-6;
constexpr double kMaxActuatorStiffness = 1e12;

/// Throws InvalidInput (naming the design-file key, e.g. "proximal.length") unless every value is
/// physical: positive radii, lengths and actuator stiffness, a passive stiffness >= 0, finite
/// angles, sections that the straight beam accepts (a shear factor under timoshenko), modes of +-1.
void validate_design(const Design& design);

/// Throws InvalidInput (naming the key) for a value outside its meaningful range (above): what the
/// design-file reader applies before validate_design.
void check_design_ranges(const Design& design);

/// A plausible design of a planar machining robot; the numbers are illustrative, not taken from
/// Popov and Klimchik (2018): R_b = 0.5 m, r_p = 0.1 m, l1 = l2 = 0.4 m, steel links of solid
/// 40 mm (in plane) x 60 mm (out of plane) rectangles, k = 5e5 N m/rad (a servo motor with a
/// harmonic drive, 1e5..1e6 N m/rad), base actuation, mode "+++", Timoshenko beams.
Design default_design();

/// The straight beams of the design's proximal and distal links (throw InvalidInput naming
/// "proximal..." or "distal...").
StraightBeam proximal_beam(const Design& design);
StraightBeam distal_beam(const Design& design);

}  // namespace msa::planar
