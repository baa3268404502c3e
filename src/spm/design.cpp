#include "msa/spm/design.hpp"

#include <cmath>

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
