#include "msa/spm/design.hpp"

#include <cmath>
#include <utility>

#include "msa/errors.hpp"

namespace msa::spm {

namespace {
constexpr double kPi = 3.14159265358979323846;
constexpr double kDegree = kPi / 180.0;

void require_angle_in(const std::string& key, double angle, double low_deg, double high_deg,
                      bool open) {
  const double deg = angle / kDegree;
  const bool inside =
      open ? (deg > low_deg && deg < high_deg) : (deg >= low_deg && deg <= high_deg);
  if (!std::isfinite(angle) || !inside) {
    const std::string interval = (open ? "(" : "[") + format_value(low_deg) + ", " +
                                 format_value(high_deg) + (open ? ")" : "]");
    throw InvalidInput(key, "an angle in " + interval + " deg", format_value(deg));
  }
}

CurvedBeam link_beam(const std::string& key, const LinkDesign& link, double arc_angle,
                     BeamTheory theory) {
  try {
    return make_curved_beam(link.radius, arc_angle, link.section, link.material, theory);
  } catch (const InvalidInput& error) {
    // Name the key of the design file that holds the offending value.
    const std::string quantity =
        error.quantity() == "shear_factor" ? "section.shear_factor" : error.quantity();
    throw InvalidInput(key + "." + quantity, error.expected(), error.got());
  }
}
}  // namespace

void check_design_ranges(const Design& design) {
  for (const auto& [key, link] :
       {std::pair<std::string, const LinkDesign&>{"proximal", design.proximal},
        {"distal", design.distal}}) {
    require_in_range(key + ".radius", link.radius, kMinLinkRadius, kMaxLinkRadius, "m");
    require_in_range(key + ".material.E", link.material.youngs_modulus, kMinYoungsModulus,
                     kMaxYoungsModulus, "Pa");
    // A radial depth of 2 R would put the inner fibre at the arc's centre: no beam at all.
    const double depth = radial_depth(link.section);
    if (!(depth < 2.0 * link.radius)) {
      throw InvalidInput(
          key + ".section",
          "a radial depth below twice the radius (2 R = " + format_value(2.0 * link.radius) + " m)",
          format_value(depth) + " m");
    }
  }
  require_in_range("actuator.stiffness", design.actuator_stiffness, kMinActuatorStiffness,
                   kMaxActuatorStiffness, "N m/rad");
}

double radial_depth(const Section& section) {
  // The depth of the rectangle with the same area and in-plane second moment: I = A h^2 / 12.
  return std::sqrt(12.0 * section.inertia_normal / section.area);
}

std::vector<DesignWarning> design_warnings(const Design& design) {
  std::vector<DesignWarning> warnings;
  if (design.legs < 3) {
    warnings.push_back({"legs", "a design with " + std::to_string(design.legs) +
                                    " leg(s) is singular at every pose: the platform's three "
                                    "rotations need at least 3 legs"});
  }
  for (const auto& [key, link] :
       {std::pair<std::string, const LinkDesign&>{"proximal", design.proximal},
        {"distal", design.distal}}) {
    if (link.radius > kSuspiciousLinkRadius) {
      warnings.push_back({key + ".radius", "a radius of " + format_value(link.radius) +
                                               " m is unusually large for a link (a bare number "
                                               "is in m: did you mean mm?)"});
    }
    if (link.material.youngs_modulus < kSuspiciousYoungsModulus) {
      warnings.push_back({key + ".material.E",
                          "E = " + format_value(link.material.youngs_modulus) +
                              " Pa is softer than any structural material (a bare number is in "
                              "Pa: did you mean GPa?)"});
    }
    const double depth = radial_depth(link.section);
    if (depth > link.radius / 5.0) {
      warnings.push_back(
          {key + ".section", "the section's radial depth (" + format_value(depth) +
                                 " m) exceeds R/5 = " + format_value(link.radius / 5.0) +
                                 " m: the thin curved-beam model (eq. 1) loses accuracy"});
    }
  }
  if (design.actuator_stiffness < 1e-2) {
    warnings.push_back({"actuator.stiffness",
                        "an actuator stiffness of " + format_value(design.actuator_stiffness) +
                            " N m/rad is nearly free (a bare number is in N m/rad)"});
  }
  return warnings;
}

std::string to_string(Actuation actuation) {
  return actuation == Actuation::base ? "base" : "middle";
}

void validate_design(const Design& design) {
  if (design.legs < 1 || design.legs > 64) {
    throw InvalidInput("legs", "an integer in [1, 64]", std::to_string(design.legs));
  }
  require_angle_in("angles.alpha1", design.alpha1, 0.0, 180.0, true);
  require_angle_in("angles.alpha2", design.alpha2, 0.0, 180.0, true);
  require_angle_in("angles.beta1", design.beta1, 0.0, 180.0, false);
  require_angle_in("angles.beta2", design.beta2, 0.0, 180.0, false);
  require_positive("actuator.stiffness", design.actuator_stiffness, "N m/rad");
  if (static_cast<int>(design.actuation.size()) != design.legs) {
    throw InvalidInput("actuation", "one entry per leg (" + std::to_string(design.legs) + ")",
                       std::to_string(design.actuation.size()) + " entries");
  }
  proximal_beam(design);
  distal_beam(design);
}

CurvedBeam proximal_beam(const Design& design) {
  return link_beam("proximal", design.proximal, design.alpha1, design.beam_theory);
}

CurvedBeam distal_beam(const Design& design) {
  return link_beam("distal", design.distal, design.alpha2, design.beam_theory);
}

}  // namespace msa::spm
