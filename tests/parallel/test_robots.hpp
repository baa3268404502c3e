#pragma once
// Generic parallel robots built in C++ with engine::StructureBuilder for the tests of
// msa_parallel (the file reader has its own tests): a 6-UPS Gough-Stewart hexapod, a Delta with
// parallelograms (the geometry of examples/mechanisms/delta.yaml) and a 3-PRS spindle head.

#include <array>
#include <string>
#include <vector>

#include "msa/constants.hpp"
#include "msa/elements/joint.hpp"
#include "msa/elements/straight_beam.hpp"
#include "msa/material.hpp"
#include "msa/parallel/design.hpp"
#include "msa/section.hpp"

namespace msa::test {

/// Adds a leg's elements to a Design as they are built.
class DesignBuilder {
 public:
  engine::StructureBuilder builder;
  parallel::Design design;

  int node(const Vector3d& p, const std::string& label) { return builder.add_node(p, label); }
  void begin_leg(const std::string& name) { design.legs.push_back({name, {}}); }
  void rigid(int i, int j, const std::string& label) {
    builder.add_rigid_link(i, j, label);
    record(label);
  }
  void joint(int i, int j, const Joint& joint, const std::string& label) {
    builder.add_joint(i, j, joint, label);
    record(label);
  }
  /// A straight tube beam as the mechanism reader builds it (io/structure_parts.cpp).
  void beam(int i, int j, const Vector3d& p, const Vector3d& q, const Section& section,
            const Material& material, const Vector3d& y_hint, const std::string& label) {
    const StraightBeam b =
        make_straight_beam((q - p).norm(), section, material, BeamTheory::timoshenko);
    builder.add_element_stiffness(
        i, j, straight_beam_global_stiffness(b, straight_beam_frame(p, q, y_hint)), label);
    record(label);
  }
  void actuator(const std::string& name, bool prismatic, double reference_value) {
    parallel::Actuator a;
    a.name = name;
    a.element = count_ - 1;
    a.leg = static_cast<int>(design.legs.size()) - 1;
    a.prismatic = prismatic;
    a.reference_value = reference_value;
    design.actuators.push_back(a);
  }
  parallel::Design finish(const std::vector<parallel::Coordinate>& chosen,
                          const std::vector<parallel::Coordinate>& kept,
                          const parallel::FullPose& reference) {
    design.reference = builder.build();
    design.pose.chosen = chosen;
    design.pose.role.fill(parallel::CoordinateRole::free);
    for (const parallel::Coordinate c : chosen) {
      design.pose.role[static_cast<int>(c)] = parallel::CoordinateRole::chosen;
    }
    for (const parallel::Coordinate c : kept) {
      design.pose.role[static_cast<int>(c)] = parallel::CoordinateRole::kept;
    }
    design.pose.reference = reference;
    return design;
  }

 private:
  void record(const std::string& /*label*/) {
    if (!design.legs.empty()) {
      design.legs.back().elements.push_back(count_);
    }
    ++count_;
  }
  int count_ = 0;
};

inline Vector3d unit_z() {
  return Vector3d::UnitZ();
}

/// The hexapod's base and platform joints in the reference assembly (platform centre P at
/// (0, 0, 0.8) m, level): base radius 0.5 m, platform radius 0.3 m, pairs 30 deg apart.
struct HexapodGeometry {
  std::array<Vector3d, 6> base;
  std::array<Vector3d, 6> platform;
  Vector3d point{0.0, 0.0, 0.8};
};

inline HexapodGeometry hexapod_geometry() {
  HexapodGeometry g;
  for (int i = 0; i < 6; ++i) {
    const double pair = (i / 2) * 120.0 * kDegree;
    const double side = (i % 2 == 0 ? -1.0 : 1.0);
    const double b = pair + side * 15.0 * kDegree;
    const double p = pair + side * 45.0 * kDegree;
    g.base[i] = Vector3d(0.5 * std::cos(b), 0.5 * std::sin(b), 0.0);
    g.platform[i] = g.point + Vector3d(0.3 * std::cos(p), 0.3 * std::sin(p), 0.0);
  }
  return g;
}

/// A 6-UPS hexapod: per leg a universal joint at the base, a rigid link to the leg's middle, an
/// elastic prismatic actuator (k, N/m) along the leg and a rigid link (or, with `beam_legs`, a
/// steel tube 40 x 3 mm) to a spherical joint at the platform; the platform rigid. Pose: x, y,
/// z, roll, pitch, yaw.
inline parallel::Design hexapod(double k, bool beam_legs = false) {
  using parallel::Coordinate;
  const HexapodGeometry g = hexapod_geometry();
  DesignBuilder d;
  const int P = d.node(g.point, "P");
  const Section tube = tube_section(0.040, 0.003);
  const Material steel = make_material(210e9, 0.3);
  for (int i = 0; i < 6; ++i) {
    const std::string n = std::to_string(i + 1);
    d.begin_leg("leg " + n);
    const Vector3d u = (g.platform[i] - g.base[i]).normalized();
    const Vector3d middle = g.base[i] + 0.5 * (g.platform[i] - g.base[i]);
    const int base = d.node(g.base[i], "base " + n);
    const int lower = d.node(g.base[i], "lower " + n);
    const int m1 = d.node(middle, "slider " + n);
    const int m2 = d.node(middle, "rod " + n);
    const int top = d.node(g.platform[i], "top " + n);
    const int foot = d.node(g.platform[i], "foot " + n);
    const Vector3d u1 = u.cross(Vector3d::UnitZ()).normalized();
    d.joint(base, lower, universal_joint(u1, u.cross(u1).normalized()), "U" + n);
    d.rigid(lower, m1, "lower link " + n);
    d.joint(m1, m2, prismatic_joint(u, k), "actuator " + n);
    d.actuator("actuator " + n, true, (g.platform[i] - g.base[i]).norm());
    if (beam_legs) {
      d.beam(m2, top, middle, g.platform[i], tube, steel, u1, "rod " + n);
    } else {
      d.rigid(m2, top, "upper link " + n);
    }
    d.joint(top, foot, spherical_joint(), "S" + n);
    d.rigid(P, foot, "platform " + n);
    d.builder.ground(base);
  }
  d.builder.add_output(P);
  parallel::FullPose reference;
  reference << g.point, 0.0, 0.0, 0.0;
  return d.finish({Coordinate::x, Coordinate::y, Coordinate::z, Coordinate::roll, Coordinate::pitch,
                   Coordinate::yaw},
                  {}, reference);
}

/// The Delta of examples/mechanisms/delta.yaml: base radius 0.2 m, platform radius 0.05 m,
/// arms 0.25 m, rods 0.5 m, parallelograms 0.06 m wide, in a reference assembly with the arms
/// `arm_angle` below the base plane (delta.yaml: 30 deg). Leg i's motor axis t = e_z x e_r;
/// its angle is the arm's angle below the base plane.
struct DeltaGeometry {
  double base = 0.2, platform = 0.05, arm = 0.25, rod = 0.5, width = 0.06;
  Vector3d radial(int i) const {
    const double a = (90.0 + 120.0 * i) * kDegree;
    return {std::cos(a), std::sin(a), 0.0};
  }
  Vector3d tangent(int i) const { return Vector3d::UnitZ().cross(radial(i)); }
  /// P's height when every arm is `angle` below the base plane.
  double height(double angle) const {
    const double r = base + arm * std::cos(angle) - platform;
    return -arm * std::sin(angle) - std::sqrt(rod * rod - r * r);
  }
};

inline parallel::Design delta(double arm_angle) {
  using parallel::Coordinate;
  const DeltaGeometry g;
  DesignBuilder d;
  const Vector3d p(0.0, 0.0, g.height(arm_angle));
  const int P = d.node(p, "P");
  const Section arm = tube_section(0.030, 0.002);
  const Section rod = tube_section(0.010, 0.001);
  const Material aluminium = make_material(70e9, 0.33, 2700);
  const Material carbon = make_material(120e9, 0.3, 1550);
  for (int i = 0; i < 3; ++i) {
    const std::string n = std::to_string(i + 1);
    d.begin_leg("leg " + n);
    const Vector3d er = g.radial(i);
    const Vector3d t = g.tangent(i);
    const Vector3d b = g.base * er;
    const Vector3d elbow =
        b + g.arm * (std::cos(arm_angle) * er - std::sin(arm_angle) * Vector3d::UnitZ());
    const int base = d.node(b, "base " + n);
    const int shoulder = d.node(b, "shoulder " + n);
    const int e = d.node(elbow, "elbow " + n);
    d.joint(base, shoulder, revolute_joint(t, 2e4), "motor " + n);
    d.actuator("motor " + n, false, arm_angle);
    d.beam(shoulder, e, b, elbow, arm, aluminium, t, "arm " + n);
    for (const double side : {1.0, -1.0}) {
      const std::string s = n + (side > 0 ? "a" : "b");
      const Vector3d hand_point = elbow + side * 0.5 * g.width * t;
      const Vector3d foot_point = p + g.platform * er + side * 0.5 * g.width * t;
      const Vector3d along = (foot_point - hand_point).normalized();
      const int hand = d.node(hand_point, "hand " + s);
      const int top = d.node(hand_point, "rod " + s + " top");
      const int bottom = d.node(foot_point, "rod " + s + " bottom");
      const int foot = d.node(foot_point, "foot " + s);
      d.rigid(e, hand, "elbow bar " + s);
      d.joint(hand, top, universal_joint(t, along.cross(t).normalized()), "upper joint " + s);
      const Eigen::Index least = [&] {
        Eigen::Index k = 0;
        (foot_point - hand_point).cwiseAbs().minCoeff(&k);
        return k;
      }();
      d.beam(top, bottom, hand_point, foot_point, rod, carbon, Vector3d::Unit(least), "rod " + s);
      d.joint(bottom, foot, spherical_joint(), "ball " + s);
      d.rigid(P, foot, "platform " + s);
    }
    d.builder.ground(base);
  }
  d.builder.add_output(P);
  parallel::FullPose reference;
  reference << p, 0.0, 0.0, 0.0;
  return d.finish({Coordinate::x, Coordinate::y, Coordinate::z},
                  {Coordinate::roll, Coordinate::pitch, Coordinate::yaw}, reference);
}

/// A 3-PRS spindle head: vertical elastic prismatic actuators at radius 0.3 m, a revolute joint
/// 0.1 m above each slider (axis tangent), a steel rod (tube 30 x 3 mm) to a spherical joint at
/// radius 0.1 m on the platform, P at (0, 0, 0.5) m. Pose: z, roll, pitch; x, y and yaw free.
inline parallel::Design three_prs() {
  using parallel::Coordinate;
  DesignBuilder d;
  const Vector3d p(0.0, 0.0, 0.5);
  const int P = d.node(p, "P");
  const Section tube = tube_section(0.030, 0.003);
  const Material steel = make_material(210e9, 0.3);
  for (int i = 0; i < 3; ++i) {
    const std::string n = std::to_string(i + 1);
    d.begin_leg("leg " + n);
    const double a = (90.0 + 120.0 * i) * kDegree;
    const Vector3d er(std::cos(a), std::sin(a), 0.0);
    const Vector3d t = Vector3d::UnitZ().cross(er);
    const Vector3d b = 0.3 * er;
    const Vector3d knee = b + Vector3d(0.0, 0.0, 0.1);
    const Vector3d top = p + 0.1 * er;
    const int base = d.node(b, "base " + n);
    const int slider = d.node(b, "slider " + n);
    const int k1 = d.node(knee, "knee " + n);
    const int k2 = d.node(knee, "rod " + n + " start");
    const int r2 = d.node(top, "rod " + n + " end");
    const int foot = d.node(top, "foot " + n);
    d.joint(base, slider, prismatic_joint(Vector3d::UnitZ(), 1e7), "actuator " + n);
    d.actuator("actuator " + n, true, 0.0);
    d.rigid(slider, k1, "carriage " + n);
    d.joint(k1, k2, revolute_joint(t), "R" + n);
    d.beam(k2, r2, knee, top, tube, steel, t, "rod " + n);
    d.joint(r2, foot, spherical_joint(), "S" + n);
    d.rigid(P, foot, "platform " + n);
    d.builder.ground(base);
  }
  d.builder.add_output(P);
  parallel::FullPose reference;
  reference << p, 0.0, 0.0, 0.0;
  return d.finish({Coordinate::z, Coordinate::roll, Coordinate::pitch}, {}, reference);
}

}  // namespace msa::test
