// Builds against the installed library and checks one number: the tip stiffness of a straight
// cantilever, 12 E I / L^3, through the public headers.
#include <cmath>
#include <cstdio>

#include "msa/elements/straight_beam.hpp"
#include "msa/engine/stiffness.hpp"
#include "msa/spatial.hpp"

int main() {
  using namespace msa;
  const StraightBeam beam = make_straight_beam(
      0.5, rectangle_section(0.01, 0.02), make_material(70e9, 0.33), BeamTheory::euler_bernoulli);
  const engine::Model model =
      engine::ChainBuilder(Vector3d::Zero())
          .add_flexible_link(Vector3d(0.5, 0, 0), straight_beam_tip_compliance(beam))
          .build();
  const Matrix6d K = engine::cartesian_stiffness_fast(model);
  const double expected = 12.0 * 70e9 * beam.section.inertia_normal / std::pow(0.5, 3);
  const double error = std::abs(K(1, 1) / expected - 1.0);
  std::printf("consumer: K22 = %.6e N/m, 12EI/L^3 = %.6e N/m\n", K(1, 1), expected);
  return error < 1e-9 ? 0 : 1;
}
