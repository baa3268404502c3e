#pragma once
/// @file
/// A 3-RRR (N-RRR) spherical parallel manipulator design (docs/conventions.md).
/// SI units inside: angles in rad, lengths in m, moduli in Pa, stiffness in N m/rad.

#include <optional>
#include <string>
#include <vector>

#include "msa/elements/curved_beam.hpp"
#include "msa/elements/straight_beam.hpp"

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

/// The moving platform (design key `platform`; docs/model.md, M34). Rigid: the legs' joints 5-6
/// are joined into one body with O (eq. 10). Elastic: a straight beam ("spoke") of `section` and
/// `material` from each leg's attachment point R2 v_i to a hub node, the hub rigidly joined to
/// O, where the output stays (so K_C keeps its meaning). A spoke's section axis y (the
/// rectangle's radial side) is the platform axis z_P made normal to the spoke.
struct PlatformDesign {
  enum class Type { rigid, elastic };
  Type type = Type::rigid;
  Section section;    ///< elastic only
  Material material;  ///< elastic only
  /// The hub in the platform frame, m; nullopt: the centroid of the attachment points R2 v_i^P.
  std::optional<Vector3d> hub;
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
  /// The tool (handle) point in the platform frame, m: where a patient's hand or a camera
  /// loads the platform (design key tool.point; O by default).
  Vector3d tool_point = Vector3d::Zero();
  PlatformDesign platform;  ///< rigid by default
  /// The design's working mode (design key `mode`), one sign per leg: the default of the
  /// commands' --mode, which overrides it; empty: every leg '+' (spm-convention.md).
  std::vector<int> working_mode;
};

/// True for a design with an elastic platform (PlatformDesign::Type::elastic).
bool has_elastic_platform(const Design& design);

/// The hub of an elastic platform in the platform frame, m: PlatformDesign::hub, or the centroid
/// of the attachment points R2 v_i^P when none is given.
Vector3d platform_hub(const Design& design);

/// The spoke of leg `leg` (from 0) of an elastic platform, in the platform frame: a straight beam
/// from R2 v_i^P to the hub, and its local axes (straight_beam_frame with y from z_P). At pose Q
/// the axes are Q times these.
StraightBeam platform_spoke(const Design& design, int leg);
Matrix3d platform_spoke_frame(const Design& design, int leg);

/// The largest tool-point distance from O a design file accepts, m (kMaxLinkRadius's scale).
constexpr double kMaxToolDistance = 1e3;

/// The meaningful ranges of a design file's values (check_design_ranges): link radii 0.1 mm to
/// 1 km, actuator stiffness 1e-6 to 1e12 N m/rad, E in material.hpp's range, a radial depth below
/// 2 R; section dimensions in section.hpp. Within them no compliance or stiffness overflows a
/// double. validate_design() asks only for positive values, so that limit studies (links 1e6
/// times stiffer) stay possible in code.
constexpr double kMinLinkRadius = 1e-4;
constexpr double kMaxLinkRadius = 1e3;
constexpr double kMinActuatorStiffness = 1e-6;
constexpr double kMaxActuatorStiffness = 1e12;
/// Accepted but warned about: likely a unit typed wrong.
constexpr double kSuspiciousLinkRadius = 2.0;     ///< m (a radius in mm typed as m)
constexpr double kSuspiciousYoungsModulus = 1e5;  ///< Pa (a modulus in GPa typed as Pa)

/// Throws InvalidInput (naming the key, e.g. "angles.alpha1") unless every value is physical:
/// legs in [1, 64], arc angles in (0, 180) deg, beta angles in [0, 180] deg, positive radii and
/// actuator stiffness, one actuation per leg, sections with a shear factor under timoshenko; for an
/// elastic platform, spokes of non-zero length not along the platform axis ("platform.hub").
void validate_design(const Design& design);

/// Throws InvalidInput (naming the key) for a value outside its meaningful range (above): what
/// the design-file reader (and so the command line and Python) applies before validate_design.
void check_design_ranges(const Design& design);

/// A plausible but suspicious value: the key (e.g. "proximal.radius") and why.
struct DesignWarning {
  std::string key;
  std::string message;
};
/// The warnings of a valid design: fewer than 3 legs (always singular), a radius above 2 m,
/// E below 1e5 Pa, a radial depth above R/5 (thin curved-beam theory), a nearly free actuator.
std::vector<DesignWarning> design_warnings(const Design& design);

/// The radial depth h of a section: the depth of the rectangle with the same area and in-plane
/// second moment (I_normal = A h^2 / 12), m.
double radial_depth(const Section& section);

/// The curved beams of the design's proximal and distal links.
CurvedBeam proximal_beam(const Design& design);
CurvedBeam distal_beam(const Design& design);

}  // namespace msa::spm
