#include "support/mechanism_frame_model.hpp"

#include "msa/spatial.hpp"
#include "support/frame_fem.hpp"

namespace msa::test {

using namespace msa::spm;

// An independent model of the whole mechanism: every arc a chain of straight frame elements,
// joints and the rigid platform by constraint elimination (tests/support/frame_fem), condensed
// onto the platform node at O. Shares only the kinematics (axes, IK) with the code under test.
Matrix6d frame_model_stiffness(const spm::Design& design, const Matrix3d& Q,
                               int elements_per_link) {
  FrameModel model;
  const int platform = model.add_node(Vector3d::Zero());
  const InverseKinematics ik = inverse_kinematics(design, Q, default_mode(design));
  const auto add_arc = [&](int first_node, double radius, const Vector3d& from, const Vector3d& to,
                           const LinkDesign& link, double angle) {
    const Vector3d normal = from.cross(to).normalized();
    const StraightBeam beam =
        make_straight_beam(2.0 * radius * std::sin(angle / elements_per_link / 2.0), link.section,
                           link.material, design.beam_theory);
    int previous = first_node;
    for (int k = 1; k <= elements_per_link; ++k) {
      const int node =
          model.add_node(radius * (rotation_about(normal, angle * k / elements_per_link) * from));
      model.add_beam(previous, node, beam,
                     rotation_about(normal, angle * (k - 0.5) / elements_per_link) * from);
      previous = node;
    }
    return previous;
  };
  for (int i = 0; i < design.legs; ++i) {
    const LegAxes axes = leg_axes(design, i);
    const Vector3d u = axes.u;
    const Vector3d w = intermediate_axis(design, i, ik.theta[i]);
    const Vector3d v = Q * axes.v_platform;
    const double R1 = design.proximal.radius;
    const double R2 = design.distal.radius;
    const bool base = design.actuation[i] == Actuation::base;
    const auto hinge = [&](int leader, int follower, const Vector3d& axis, double stiffness) {
      Matrix6Xd S = Matrix6Xd::Zero(6, 1);
      S.block<3, 1>(3, 0) = axis;
      model.add_hinge(leader, follower, S, MatrixUpTo6d::Constant(1, 1, stiffness));
    };
    const int ground = model.add_node(R1 * u);
    model.clamp(ground);
    const int proximal_start = model.add_node(R1 * u);
    hinge(ground, proximal_start, u, base ? design.actuator_stiffness : 0.0);
    const int proximal_end = add_arc(proximal_start, R1, u, w, design.proximal, design.alpha1);
    const int distal_start = model.add_node(R1 * w);
    hinge(proximal_end, distal_start, w, base ? 0.0 : design.actuator_stiffness);
    int distal_root = distal_start;
    if (R1 != R2) {  // the rigid segment along w
      distal_root = model.add_node(R2 * w);
      model.add_rigid_tie(distal_start, distal_root);
    }
    const int distal_end = add_arc(distal_root, R2, w, v, design.distal, design.alpha2);
    // The platform is rigid: its point at R2 v_i moves with the platform node at O, and the
    // distal link's end turns about v_i relative to it.
    const int platform_point = model.add_node(R2 * v);
    model.add_rigid_tie(platform, platform_point);
    hinge(platform_point, distal_end, v, 0.0);
  }
  return model.condensed_stiffness(platform);
}

}  // namespace msa::test
