#include "msa/spm/robot_structure.hpp"

#include "msa/spm/stiffness.hpp"

namespace msa::spm {

engine::Structure robot_structure(const Design& design, const Matrix3d& Q,
                                  const std::vector<double>& theta) {
  engine::StructureBuilder builder;
  int platform = -1;
  for (int leg = 0; leg < design.legs; ++leg) {
    const int output = engine::add_chain(builder, leg_model(design, leg, Q, theta[leg]),
                                         "leg " + std::to_string(leg + 1) + " ");
    if (platform < 0) {
      platform = output;
    } else {
      // Every leg's last element ends on the rigid platform at O (eq. 10): one body.
      builder.add_rigid_link(platform, output, "platform");
    }
  }
  builder.add_output(platform);
  return builder.build();
}

}  // namespace msa::spm
