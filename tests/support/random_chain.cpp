#include "support/random_chain.hpp"

#include "msa/material.hpp"
#include "msa/section.hpp"
#include "msa/spatial.hpp"
#include "support/random.hpp"

namespace msa::test {

// A straight beam's tip compliance in global axes, for a beam from p to q.
Matrix6d beam_compliance(const StraightBeam& beam, const Vector3d& p, const Vector3d& q,
                         const Vector3d& y_hint) {
  return rotate_6x6(straight_beam_tip_compliance(beam), straight_beam_frame(p, q, y_hint));
}

StraightBeam beam_of_length(double length, BeamTheory theory) {
  return make_straight_beam(length, rectangle_section(0.02, 0.012), make_material(70e9, 0.33),
                            theory);
}

Vector3d random_unit(std::mt19937& rng) {
  std::normal_distribution<double> normal(0.0, 1.0);
  return test::draw_three(normal, rng).normalized();
}

// Random chains: flexible links (random straight beams), rigid links, and joints of every kind,
// elastic or passive, with at most 4 passive freedoms so that the chain keeps a stiffness.
engine::Model random_chain(std::mt19937& rng) {
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  Vector3d point = 0.3 * random_unit(rng);
  engine::ChainBuilder builder(point);
  int passive = 0;
  const int elements = 3 + static_cast<int>(uniform(rng) * 6);
  bool has_flexible = false;
  bool last_was_passive = false;
  for (int k = 0; k < elements || !has_flexible; ++k) {
    const double pick = uniform(rng);
    if (pick < 0.4) {
      const Vector3d next = point + (0.1 + 0.4 * uniform(rng)) * random_unit(rng);
      builder.add_flexible_link(next, beam_compliance(beam_of_length((next - point).norm()), point,
                                                      next, random_unit(rng)));
      point = next;
      has_flexible = true;
      last_was_passive = false;
    } else if (pick < 0.55) {
      const Vector3d next = point + 0.2 * uniform(rng) * random_unit(rng);
      builder.add_rigid_link(next);
      point = next;
      last_was_passive = false;
    } else if (last_was_passive) {
      continue;  // two passive joints at one point can be dependent (a revolute in a spherical)
    } else if (pick < 0.7) {
      builder.add_joint(revolute_joint(random_unit(rng), 1e3 + 1e4 * uniform(rng)), "elastic");
    } else if (pick < 0.8) {
      builder.add_joint(prismatic_joint(random_unit(rng), 1e5 + 1e6 * uniform(rng)), "elastic");
    } else if (passive < 4) {
      last_was_passive = true;
      const double kind = uniform(rng);
      if (kind < 0.5 || passive == 3) {
        builder.add_joint(revolute_joint(random_unit(rng)), "passive revolute");
        passive += 1;
      } else if (kind < 0.7) {
        builder.add_joint(prismatic_joint(random_unit(rng)), "passive prismatic");
        passive += 1;
      } else if (kind < 0.9) {
        builder.add_joint(universal_joint(random_unit(rng), random_unit(rng)), "universal");
        passive += 2;
      } else if (passive <= 1) {
        builder.add_joint(spherical_joint(), "spherical");
        passive += 3;
      }
    }
  }
  return builder.build();
}

}  // namespace msa::test
