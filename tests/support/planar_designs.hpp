#pragma once
// The planar 3-RRR designs the planar tests run on: the default geometry under each actuation
// scheme.

#include <vector>

#include "msa/planar/design.hpp"

namespace msa::test {

/// The default planar design with the given actuated joint of each leg.
inline planar::Design with_actuation(planar::Actuation a0, planar::Actuation a1,
                                     planar::Actuation a2) {
  planar::Design design = planar::default_design();
  design.actuation = {a0, a1, a2};
  return design;
}

/// Base-actuated, middle-actuated, and the two mixed schemes (one leg differing).
inline std::vector<planar::Design> actuation_schemes() {
  using planar::Actuation;
  return {with_actuation(Actuation::base, Actuation::base, Actuation::base),
          with_actuation(Actuation::middle, Actuation::middle, Actuation::middle),
          with_actuation(Actuation::base, Actuation::middle, Actuation::base),
          with_actuation(Actuation::middle, Actuation::base, Actuation::middle)};
}

}  // namespace msa::test
