#include "msa/spm/robot_structure.hpp"

#include "msa/elements/straight_beam.hpp"
#include "msa/spm/stiffness.hpp"

namespace msa::spm {

engine::Structure robot_structure(const Design& design, const Matrix3d& Q,
                                  const std::vector<double>& theta) {
  engine::StructureBuilder builder;
  if (!has_elastic_platform(design)) {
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
  // The elastic platform (M34): each leg ends at the platform side of its joint 5-6 (R2 v_i),
  // a spoke joins it to the hub, the hub is rigidly joined to O, the output.
  const Vector3d hub_position = Q * platform_hub(design);
  const int centre = builder.add_node(Vector3d::Zero(), "platform O");
  int hub = centre;
  if (!hub_position.isZero(1e-12 * design.distal.radius)) {
    hub = builder.add_node(hub_position, "platform hub");
    builder.add_rigid_link(hub, centre, "platform hub to O");
  }
  for (int leg = 0; leg < design.legs; ++leg) {
    const std::string name = std::to_string(leg + 1);
    const int end = engine::add_chain(builder, leg_model_to_platform(design, leg, Q, theta[leg]),
                                      "leg " + name + " ");
    // The spoke's axes rotate with the platform (straight_beam_frame in the platform frame).
    const Matrix3d frame = Q * platform_spoke_frame(design, leg);
    builder.add_element_stiffness(
        end, hub, straight_beam_global_stiffness(platform_spoke(design, leg), frame),
        "platform spoke " + name);
  }
  builder.add_output(centre);
  return builder.build();
}

}  // namespace msa::spm
