#include "msa/spm/design.hpp"
#include "msa/constants.hpp"

#include <cmath>
#include <utility>

#include "msa/errors.hpp"
#include "msa/spm/kinematics.hpp"

namespace msa::spm {

namespace {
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
// Re-throws a beam builder's error at the design key that holds the value.
template <class Make>
auto at_key(const std::string& key, Make&& make) {
  try {
    return make();
  } catch (const InvalidInput& error) {
    const std::string quantity =
        error.quantity() == "shear_factor" ? "section.shear_factor" : error.quantity();
    throw InvalidInput(key + "." + quantity, error.expected(), error.got());
  }
}

Vector3d attachment_point(const Design& design, int leg) {
  return design.distal.radius * leg_axes(design, leg).v_platform;
}
}  // namespace

bool has_elastic_platform(const Design& design) {
  return design.platform.type == PlatformDesign::Type::elastic;
}

Vector3d platform_hub(const Design& design) {
  if (design.platform.hub) {
    return *design.platform.hub;
  }
  Vector3d centroid = Vector3d::Zero();
  for (int leg = 0; leg < design.legs; ++leg) {
    centroid += attachment_point(design, leg);
  }
  return centroid / design.legs;
}

StraightBeam platform_spoke(const Design& design, int leg) {
  const double length = (platform_hub(design) - attachment_point(design, leg)).norm();
  return at_key("platform", [&] {
    return make_straight_beam(length, design.platform.section, design.platform.material,
                              design.beam_theory);
  });
}

Matrix3d platform_spoke_frame(const Design& design, int leg) {
  // y along the platform axis made normal to the spoke: for a flat platform (beta2 = 90 deg,
  // hub in its plane) the rectangle's radial side stands along z_P.
  return straight_beam_frame(attachment_point(design, leg), platform_hub(design),
                             Vector3d::UnitZ());
}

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
  if (has_elastic_platform(design)) {
    require_in_range("platform.material.E", design.platform.material.youngs_modulus,
                     kMinYoungsModulus, kMaxYoungsModulus, "Pa");
    if (design.platform.hub && !(design.platform.hub->cwiseAbs().maxCoeff() <= kMaxToolDistance)) {
      throw InvalidInput("platform.hub",
                         "a point within +-" + format_value(kMaxToolDistance) + " m of O",
                         format_value(design.platform.hub->norm()) + " m away");
    }
  }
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
  if (!design.working_mode.empty()) {
    bool signs = static_cast<int>(design.working_mode.size()) == design.legs;
    for (const int sigma : design.working_mode) {
      signs = signs && (sigma == 1 || sigma == -1);
    }
    if (!signs) {
      throw InvalidInput("mode", "one sign +1 or -1 per leg (" + std::to_string(design.legs) + ")",
                         std::to_string(design.working_mode.size()) + " entries");
    }
  }
  proximal_beam(design);
  distal_beam(design);
  if (has_elastic_platform(design)) {
    const Vector3d hub = platform_hub(design);
    if (!hub.allFinite()) {
      throw InvalidInput("platform.hub", "a finite point (m)", "a non-finite value");
    }
    for (int leg = 0; leg < design.legs; ++leg) {
      const Vector3d spoke = hub - attachment_point(design, leg);
      const std::string which = "leg " + std::to_string(leg + 1) + "'s spoke";
      // A spoke needs a length and a direction off the platform axis (its section's y axis).
      if (!(spoke.norm() > 1e-6 * design.distal.radius)) {
        throw InvalidInput("platform.hub",
                           "a hub away from every attachment point R2 v_i (" + which + ")",
                           format_value(spoke.norm()) + " m long");
      }
      if (!(spoke.normalized().cross(Vector3d::UnitZ()).norm() > 1e-6)) {
        throw InvalidInput("platform.hub",
                           "spokes off the platform axis z_P (" + which + " lies along it)",
                           "a spoke along z_P");
      }
      platform_spoke(design, leg);
    }
  }
}

CurvedBeam proximal_beam(const Design& design) {
  return link_beam("proximal", design.proximal, design.alpha1, design.beam_theory);
}

CurvedBeam distal_beam(const Design& design) {
  return link_beam("distal", design.distal, design.alpha2, design.beam_theory);
}

}  // namespace msa::spm
