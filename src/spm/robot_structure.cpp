#include "msa/spm/robot_structure.hpp"

#include <algorithm>

#include "msa/elements/straight_beam.hpp"
#include "msa/engine/nonlinear.hpp"
#include "msa/errors.hpp"
#include "msa/robot/large_displacement.hpp"
#include "msa/spatial.hpp"
#include "msa/spm/stiffness.hpp"

namespace msa::spm {

namespace {

// The output at O, or at a point of the platform joined rigidly to it.
void add_output(engine::StructureBuilder& builder, int platform, const Design& design,
                const Matrix3d& Q, const Vector3d& output_point) {
  if (!output_point.allFinite()) {
    throw InvalidInput("output point", "finite coordinates (m)", "non-finite ones");
  }
  if (output_point.norm() <= 1e-12 * design.distal.radius) {
    builder.add_output(platform);
    return;
  }
  const int point = builder.add_node(Q * output_point, "output point");
  builder.add_rigid_link(platform, point, "platform to the output point");
  builder.add_output(point);
}

}  // namespace

engine::Structure robot_structure(const Design& design, const Matrix3d& Q,
                                  const std::vector<double>& theta,
                                  const RobotStructureOptions& options) {
  const int link_segments = options.link_segments;
  engine::StructureBuilder builder;
  if (!has_elastic_platform(design)) {
    int platform = -1;
    for (int leg = 0; leg < design.legs; ++leg) {
      const int output =
          engine::add_chain(builder, leg_model(design, leg, Q, theta[leg], link_segments),
                            "leg " + std::to_string(leg + 1) + " ");
      if (platform < 0) {
        platform = output;
      } else {
        // Every leg's last element ends on the rigid platform at O (eq. 10): one body.
        builder.add_rigid_link(platform, output, "platform");
      }
    }
    add_output(builder, platform, design, Q, options.output_point);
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
    const int end =
        engine::add_chain(builder, leg_model_to_platform(design, leg, Q, theta[leg], link_segments),
                          "leg " + name + " ");
    // The spoke's axes rotate with the platform (straight_beam_frame in the platform frame).
    const Matrix3d frame = Q * platform_spoke_frame(design, leg);
    builder.add_element_stiffness(
        end, hub, straight_beam_global_stiffness(platform_spoke(design, leg), frame),
        "platform spoke " + name);
  }
  add_output(builder, centre, design, Q, options.output_point);
  return builder.build();
}

engine::NonlinearOptions large_displacement_path(int load_steps) {
  return robot::large_displacement_path(load_steps);
}

void fill_large_displacement_indices(const Design& design, const Matrix3d& Q,
                                     const robot::BatchRequest& request,
                                     robot::PoseResult& result) {
  RobotStructureOptions options;
  options.link_segments = request.link_segments;
  options.output_point = request.point;
  const std::vector<double> theta(result.theta.begin(), result.theta.begin() + design.legs);
  // The rotations on one scale with translations at the distal links' radius (M49).
  robot::fill_large_displacement_indices(robot_structure(design, Q, theta, options), Q,
                                         design.distal.radius, request, result);
}

}  // namespace msa::spm
