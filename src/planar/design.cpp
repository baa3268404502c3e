#include "msa/planar/design.hpp"
#include "msa/constants.hpp"

#include <cmath>
#include <utility>

#include "msa/errors.hpp"

namespace msa::planar {

namespace {
void require_finite_angle(const std::string& key, double angle) {
  if (!std::isfinite(angle)) {
    throw InvalidInput(key, "a finite angle (deg)", format_value(angle));
  }
}

StraightBeam link_beam(const std::string& key, const LinkDesign& link, BeamTheory theory) {
  try {
    return make_straight_beam(link.length, link.section, link.material, theory);
  } catch (const InvalidInput& error) {
    // Name the key of the design file that holds the offending value.
    const std::string quantity =
        error.quantity() == "shear_factor" ? "section.shear_factor" : error.quantity();
    throw InvalidInput(key + "." + quantity, error.expected(), error.got());
  }
}
}  // namespace

std::string to_string(Actuation actuation) {
  return actuation == Actuation::base ? "base" : "middle";
}

std::string to_string(const WorkingMode& mode) {
  std::string text;
  for (const int sigma : mode) {
    text += sigma < 0 ? '-' : '+';
  }
  return text;
}

WorkingMode parse_working_mode(const std::string& text) {
  WorkingMode mode{};
  bool valid = text.size() == kLegs;
  for (int i = 0; valid && i < kLegs; ++i) {
    valid = text[i] == '+' || text[i] == '-';
    mode[i] = text[i] == '-' ? -1 : 1;
  }
  if (!valid) {
    throw InvalidInput("mode", "three signs + or -, one per leg (e.g. +-+)", text);
  }
  return mode;
}

std::array<WorkingMode, 8> all_working_modes() {
  std::array<WorkingMode, 8> modes{};
  for (int m = 0; m < 8; ++m) {
    for (int i = 0; i < kLegs; ++i) {
      modes[m][i] = (m >> (kLegs - 1 - i)) & 1 ? -1 : 1;
    }
  }
  return modes;
}

void validate_design(const Design& design) {
  require_positive("base_radius", design.base_radius, "m");
  require_positive("platform_radius", design.platform_radius, "m");
  for (int i = 0; i < kLegs; ++i) {
    require_finite_angle("base_angles[" + std::to_string(i + 1) + "]", design.base_angles[i]);
    require_finite_angle("platform_angles[" + std::to_string(i + 1) + "]",
                         design.platform_angles[i]);
    if (design.working_mode[i] != 1 && design.working_mode[i] != -1) {
      throw InvalidInput("mode", "one sign +1 or -1 per leg",
                         std::to_string(design.working_mode[i]));
    }
  }
  require_positive("actuator_stiffness", design.actuator_stiffness, "N m/rad");
  if (!(design.passive_joint_stiffness >= 0.0) || !std::isfinite(design.passive_joint_stiffness)) {
    throw InvalidInput("passive_stiffness", "a finite value >= 0 (N m/rad)",
                       format_value(design.passive_joint_stiffness));
  }
  proximal_beam(design);
  distal_beam(design);
}

void check_design_ranges(const Design& design) {
  require_in_range("base_radius", design.base_radius, kMinLength, kMaxLength, "m");
  require_in_range("platform_radius", design.platform_radius, kMinLength, kMaxLength, "m");
  for (const auto& [key, link] :
       {std::pair<std::string, const LinkDesign&>{"proximal", design.proximal},
        {"distal", design.distal}}) {
    require_in_range(key + ".length", link.length, kMinLength, kMaxLength, "m");
    require_in_range(key + ".material.E", link.material.youngs_modulus, kMinYoungsModulus,
                     kMaxYoungsModulus, "Pa");
  }
  require_in_range("actuator_stiffness", design.actuator_stiffness, kMinActuatorStiffness,
                   kMaxActuatorStiffness, "N m/rad");
  require_in_range("passive_stiffness", design.passive_joint_stiffness, 0.0, kMaxActuatorStiffness,
                   "N m/rad");
}

Design default_design() {
  Design design;
  design.name = "planar-3rrr";
  design.base_radius = 0.5;
  design.platform_radius = 0.1;
  for (int i = 0; i < kLegs; ++i) {
    design.base_angles[i] = (90.0 + 120.0 * i) * kDegree;
    design.platform_angles[i] = (90.0 + 120.0 * i) * kDegree;
  }
  // Illustrative numbers of a machining-size robot (docs/planar-3rrr.md): solid steel bars,
  // 40 mm wide in the plane and 60 mm high out of it (the transverse direction, which machining
  // forces load, gets the larger second moment).
  const LinkDesign link{0.4, rectangle_section(0.040, 0.060), material_preset("steel")};
  design.proximal = link;
  design.distal = link;
  design.actuator_stiffness = 5e5;
  validate_design(design);
  return design;
}

StraightBeam proximal_beam(const Design& design) {
  return link_beam("proximal", design.proximal, design.beam_theory);
}

StraightBeam distal_beam(const Design& design) {
  return link_beam("distal", design.distal, design.beam_theory);
}

}  // namespace msa::planar
