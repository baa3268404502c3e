// The CalculiX model of the planar 3-RRR robot at one pose (docs/planar-3rrr.md, validation):
// the links as straight C3D20R bars between the joint points, each end face a *RIGID BODY whose
// reference node sits at the joint; revolute joints about z as *EQUATIONs (equal translations,
// relative rotation about z only), the actuated joint (and passive ones with a stiffness) as
// springs; the platform a rigid body with its reference node at P through the three C_i.
#include <string>
#include <vector>

#include "deck_writer.hpp"
#include "msa/elements/straight_beam.hpp"
#include "msa/errors.hpp"
#include "msa/fea/calculix.hpp"
#include "msa/planar/kinematics.hpp"

namespace msa::fea {

Deck calculix_deck(const planar::Design& design, const planar::Pose& pose,
                   const planar::WorkingMode& mode, const MeshOptions& mesh,
                   const std::optional<Vector6d>& shape_wrench) {
  using namespace detail;
  for (const auto& [key, link] :
       {std::pair{"proximal", &design.proximal}, std::pair{"distal", &design.distal}}) {
    if (link->section.shape != SectionShape::rectangle) {
      throw InvalidInput(std::string(key) + ".section.shape", "rectangle for the CalculiX model",
                         to_string(link->section.shape));
    }
  }
  const planar::InverseKinematics ik = planar::checked_inverse_kinematics(design, pose, mode);
  const Vector3d z = Vector3d::UnitZ();
  const Vector3d P(pose.x(), pose.y(), 0.0);
  Writer w;
  // The platform's nodes at C_i first: the platform body is made of them, its reference at P.
  std::vector<int> platform_points;
  for (const planar::LegConfiguration& leg : ik.legs) {
    platform_points.push_back(w.node(leg.C));
  }
  const Body platform = rigid_body(w, "NPLATFORMBODY", platform_points, P);
  const auto [proximal_radial, proximal_normal] = rectangle_sides(design.proximal.section);
  const auto [distal_radial, distal_normal] = rectangle_sides(design.distal.section);
  const auto spring_or_free = [&](const Body& a, const Body& b, bool actuated, int index) {
    const double k = actuated ? design.actuator_stiffness : design.passive_joint_stiffness;
    if (k > 0.0) {
      torsion_spring(w, a, b, z, k, index);
    }
  };
  for (int i = 0; i < planar::kLegs; ++i) {
    const planar::LegConfiguration& leg = ik.legs[static_cast<std::size_t>(i)];
    const std::string name = std::to_string(i + 1);
    std::vector<int> p_start, p_end, d_start, d_end;
    // Local y = z x (along): the section's radial side (width) in the plane, as in MSA.
    bar_mesh(w, leg.A, leg.B, straight_beam_frame(leg.A, leg.B, z.cross(leg.B - leg.A)),
             proximal_radial, proximal_normal, mesh, mesh.elements_along, "EPROXIMAL", p_start,
             p_end);
    bar_mesh(w, leg.B, leg.C, straight_beam_frame(leg.B, leg.C, z.cross(leg.C - leg.B)),
             distal_radial, distal_normal, mesh, mesh.elements_along, "EDISTAL", d_start, d_end);
    const Body a = rigid_body(w, "NP" + name + "A", p_start, leg.A);
    const Body b1 = rigid_body(w, "NP" + name + "B", p_end, leg.B);
    const Body b2 = rigid_body(w, "ND" + name + "A", d_start, leg.B);
    const Body c = rigid_body(w, "ND" + name + "B", d_end, leg.C);
    const bool base = design.actuation[static_cast<std::size_t>(i)] == planar::Actuation::base;
    // Joint A to the ground: translations fixed, rotation about z only.
    w.constraints << "*BOUNDARY\n" << a.ref << ", 1, 3\n";
    rotation_parallel(w, Body{}, a, z);
    spring_or_free(Body{}, a, base, 3 * i + 1);
    // Joint B between the links.
    equal_translations(w, b1, b2);
    rotation_parallel(w, b1, b2, z);
    spring_or_free(b1, b2, !base, 3 * i + 2);
    // Joint C to the platform: the platform's node at C_i moves with it.
    equal_translations(w, Body{platform_points[static_cast<std::size_t>(i)], 0}, c);
    rotation_parallel(w, platform, c, z);
    spring_or_free(platform, c, false, 3 * i + 3);
  }
  return assemble_deck(
      w, "'" + design.name + "' (planar-3rrr)", platform,
      {{"EPROXIMAL", design.proximal.material.youngs_modulus,
        design.proximal.material.poisson_ratio},
       {"EDISTAL", design.distal.material.youngs_modulus, design.distal.material.poisson_ratio}},
      shape_wrench);
}

}  // namespace msa::fea
