// The pose-independent data of a design for batch evaluation (BatchPlan, docs/model.md M23).
#include <cmath>
#include <stdexcept>
#include <string>

#include "msa/errors.hpp"
#include "msa/spatial.hpp"
#include "msa/spm/batch.hpp"

namespace msa::spm {

namespace {

// The compliance at O of an arc clamped at its base-side end, in its tip frame: the tip is at
// R e2, so O - tip = (0, -R, 0) there (eq. M3 with d = -R e2).
Matrix6d compliance_at_centre(const CurvedBeam& beam) {
  return transport_compliance(curved_beam_tip_compliance(beam), Vector3d(0.0, -beam.radius, 0.0));
}

BatchPlan::LinkAtCentre link_at_centre(const CurvedBeam& beam) {
  const Matrix6d C = compliance_at_centre(beam);
  BatchPlan::LinkAtCentre k{C(0, 0), C(0, 1), C(1, 1), C(2, 2), C(0, 5), C(1, 5),
                            C(2, 3), C(2, 4), C(3, 3), C(3, 4), C(4, 4), C(5, 5)};
  // The decoupling is exact (products with exact zeros), so the rebuilt matrix must match.
  Matrix6d rebuilt = Matrix6d::Zero();
  rebuilt(0, 0) = k.a;
  rebuilt(0, 1) = rebuilt(1, 0) = k.b;
  rebuilt(1, 1) = k.c;
  rebuilt(2, 2) = k.e;
  rebuilt(0, 5) = rebuilt(5, 0) = k.p;
  rebuilt(1, 5) = rebuilt(5, 1) = k.q;
  rebuilt(2, 3) = rebuilt(3, 2) = k.r;
  rebuilt(2, 4) = rebuilt(4, 2) = k.s;
  rebuilt(3, 3) = k.t;
  rebuilt(3, 4) = rebuilt(4, 3) = k.u;
  rebuilt(4, 4) = k.v;
  rebuilt(5, 5) = k.w;
  if (!(rebuilt == C)) {
    throw std::logic_error("curved link compliance at O lost its in-plane/out-of-plane structure");
  }
  return k;
}

}  // namespace

BatchPlan make_batch_plan(const Design& design) {
  validate_design(design);
  if (design.legs > kMaxBatchLegs) {
    throw InvalidInput("legs", "at most " + std::to_string(kMaxBatchLegs) + " for batch evaluation",
                       std::to_string(design.legs));
  }
  BatchPlan plan;
  plan.design = design;
  plan.legs = design.legs;
  plan.cos_alpha1 = std::cos(design.alpha1);
  plan.sin_alpha1 = std::sin(design.alpha1);
  plan.cos_alpha2 = std::cos(design.alpha2);
  plan.sin_alpha2 = std::sin(design.alpha2);
  plan.inverse_sin_alpha1 = 1.0 / plan.sin_alpha1;
  plan.inverse_sin_alpha2 = 1.0 / plan.sin_alpha2;
  for (int i = 0; i < design.legs; ++i) {
    plan.axes[i] = leg_axes(design, i);
    plan.base_actuated[i] = design.actuation[i] == Actuation::base;
  }
  plan.actuator_compliance = 1.0 / design.actuator_stiffness;
  plan.proximal = link_at_centre(proximal_beam(design));
  plan.distal = link_at_centre(distal_beam(design));
  return plan;
}

}  // namespace msa::spm
