// A joint's exact constraints and spring for large motions (docs/model.md, M47). Each function's
// gradient with respect to the bodies' spatial increments is in closed form (M47a), generic in
// the scalar type; one forward automatic differentiation of those gradients along the same
// increments gives the curvatures, as for the co-rotational element (M43a).
#include "msa/elements/joint_constraints.hpp"

#include <array>
#include <cmath>

#include "msa/errors.hpp"
#include "rotations.hpp"

namespace msa {

namespace {

using namespace detail;  // NOLINT(google-build-using-namespace): the AutoDiff helpers

// A unit vector normal to u.
Vector3d normal_to(const Vector3d& u) {
  const Vector3d other = std::abs(u.x()) < 0.9 ? Vector3d::UnitX() : Vector3d::UnitY();
  return u.cross(other).normalized();
}

struct JointAxes {
  Vector3d u;
  Vector3d v;
  Vector3d w;
  Vector3d second;  // the universal joint's axis on the second body
};

JointAxes axes_of(const Joint& joint) {
  JointAxes axes;
  axes.u = Vector3d::UnitX();
  if (joint.kind == JointKind::revolute || joint.kind == JointKind::universal) {
    axes.u = joint.free_twists.col(0).tail<3>().normalized();
  } else if (joint.kind == JointKind::prismatic) {
    axes.u = joint.free_twists.col(0).head<3>().normalized();
  }
  axes.v = normal_to(axes.u);
  axes.w = axes.u.cross(axes.v);
  axes.second = joint.kind == JointKind::universal
                    ? Vector3d(joint.free_twists.col(1).tail<3>().normalized())
                    : axes.u;
  return axes;
}

using JointJet = Eigen::AutoDiffScalar<Vector12d>;

// A function of the two bodies' states and its gradient with respect to their spatial
// increments (dx_i, dphi_i, dx_j, dphi_j), at the bodies' states perturbed by Delta.
struct JointFunction {
  JointJet value;
  Eigen::Matrix<JointJet, 12, 1> gradient;
};

JointFunction zero_function() {
  JointFunction f{JointJet(0.0, Vector12d::Zero()), {}};
  for (int k = 0; k < 12; ++k) {
    f.gradient(k) = JointJet(0.0, Vector12d::Zero());
  }
  return f;
}

// The ends, each on its body at the perturbed state: R <- (I + [Delta]x) R, x_ref <- x_ref +
// Delta, x = x_ref + R d0 (first order is all one derivative needs).
struct JointEnds {
  Mat3<JointJet> R_i;
  Mat3<JointJet> R_j;
  Vec3<JointJet> r_i;  // the ends' offsets from the references, turned
  Vec3<JointJet> r_j;
  Vec3<JointJet> d;  // x_j - x_i
};

JointEnds perturbed_joint_ends(const BodyEnd& i, const BodyEnd& j) {
  Eigen::Matrix<JointJet, 12, 1> delta;
  for (int k = 0; k < 12; ++k) {
    delta(k) = JointJet(0.0, Vector12d::Unit(k));
  }
  const Mat3<JointJet> I = Mat3<JointJet>::Identity();
  JointEnds e;
  e.R_i = Mat3<JointJet>(I + skew_of(Vec3<JointJet>(delta.segment<3>(3)))) * i.body.rotation;
  e.R_j = Mat3<JointJet>(I + skew_of(Vec3<JointJet>(delta.segment<3>(9)))) * j.body.rotation;
  e.r_i = e.R_i * i.offset;
  e.r_j = e.R_j * j.offset;
  const Vec3<JointJet> x_i = i.body.position + delta.segment<3>(0) + e.r_i;
  const Vec3<JointJet> x_j = j.body.position + delta.segment<3>(6) + e.r_j;
  e.d = x_j - x_i;
  return e;
}

// (x_j - x_i)_c: dx_i = dx_ref - [r_i]x dphi, so the gradient is (-e_c, -(r_i x e_c), e_c,
// r_j x e_c).
JointFunction separation(const JointEnds& e, int c) {
  JointFunction f = zero_function();
  const Vec3<JointJet> unit = Vector3d::Unit(c).cast<JointJet>();
  f.value = e.d(c);
  f.gradient(c) = JointJet(-1.0, Vector12d::Zero());
  f.gradient.segment<3>(3) = -e.r_i.cross(unit);
  f.gradient(6 + c) = JointJet(1.0, Vector12d::Zero());
  f.gradient.segment<3>(9) = e.r_j.cross(unit);
  return f;
}

// p . q with p turning with the first body and q with the second: d(p.q) = dphi_i . (p x q) +
// dphi_j . (q x p).
JointFunction dot_across(const Vec3<JointJet>& p, const Vec3<JointJet>& q) {
  JointFunction f = zero_function();
  f.value = p.dot(q);
  f.gradient.segment<3>(3) = p.cross(q);
  f.gradient.segment<3>(9) = -f.gradient.segment<3>(3);
  return f;
}

// d . p with p turning with the first body: the gradient is (-p, p x (r_i + d), p, r_j x p).
JointFunction separation_along(const JointEnds& e, const Vec3<JointJet>& p) {
  JointFunction f = zero_function();
  f.value = e.d.dot(p);
  f.gradient.segment<3>(0) = -p;
  f.gradient.segment<3>(3) = p.cross(Vec3<JointJet>(e.r_i + e.d));
  f.gradient.segment<3>(6) = p;
  f.gradient.segment<3>(9) = e.r_j.cross(p);
  return f;
}

// The turn about the axis, phi = atan2(s, c) with s = (R_i w).(R_j v) and c = (R_i v).(R_j v)
// (u x v = w: s is the sine of the turn about u): dphi = (c ds - s dc) / (s^2 + c^2).
JointFunction turn_about(const Vec3<JointJet>& v_i, const Vec3<JointJet>& w_i,
                         const Vec3<JointJet>& v_j) {
  const JointFunction s = dot_across(w_i, v_j);
  const JointFunction c = dot_across(v_i, v_j);
  JointFunction f = zero_function();
  f.value = atan2_of(s.value, c.value);
  const JointJet r2 = s.value * s.value + c.value * c.value;
  f.gradient = (s.gradient * c.value - c.gradient * s.value) / r2;
  return f;
}

// A spring k q^2 / 2 on the coordinate q: its energy's gradient is k q grad q.
JointFunction spring_on(const JointFunction& q, double k) {
  JointFunction f;
  f.value = 0.5 * k * q.value * q.value;
  f.gradient = q.gradient * JointJet(k * q.value);
  return f;
}

// Flattened: GCC otherwise calls, rather than inlines, the AutoDiff scalars' vector operations.
[[gnu::flatten]] JointResponse respond_flattened(const Joint& joint, bool elastic, const BodyEnd& i,
                                                 const BodyEnd& j) {
  const double k = elastic ? joint.stiffness(0, 0) : 0.0;
  const JointAxes axes = axes_of(joint);
  const JointEnds e = perturbed_joint_ends(i, j);
  const auto on_i = [&](const Vector3d& a) { return Vec3<JointJet>(e.R_i * a); };
  const auto on_j = [&](const Vector3d& a) { return Vec3<JointJet>(e.R_j * a); };
  std::array<JointFunction, 6> g;
  int count = 0;
  JointFunction spring = zero_function();
  const auto same_point = [&] {
    for (int c = 0; c < 3; ++c) {
      g[count++] = separation(e, c);
    }
  };
  const auto weld_rotations = [&] {
    g[count++] = dot_across(on_i(axes.u), on_j(axes.v));
    g[count++] = dot_across(on_i(axes.v), on_j(axes.w));
    g[count++] = dot_across(on_i(axes.w), on_j(axes.u));
  };
  switch (joint.kind) {
    case JointKind::rigid:
      same_point();
      weld_rotations();
      break;
    case JointKind::revolute: {
      same_point();
      const Vec3<JointJet> u_i = on_i(axes.u);
      g[count++] = dot_across(u_i, on_j(axes.v));
      g[count++] = dot_across(u_i, on_j(axes.w));
      if (elastic) {
        spring = spring_on(turn_about(on_i(axes.v), on_i(axes.w), on_j(axes.v)), k);
      }
      break;
    }
    case JointKind::prismatic:
      weld_rotations();
      g[count++] = separation_along(e, on_i(axes.v));
      g[count++] = separation_along(e, on_i(axes.w));
      if (elastic) {
        spring = spring_on(separation_along(e, on_i(axes.u)), k);
      }
      break;
    case JointKind::universal: {
      same_point();
      JointFunction cross_axes = dot_across(on_i(axes.u), on_j(axes.second));
      cross_axes.value -= axes.u.dot(axes.second);
      g[count++] = cross_axes;
      break;
    }
    case JointKind::spherical:
      same_point();
      break;
  }
  JointResponse response;
  response.count = count;
  // The gradient at the perturbed state: its value is the constraint's Jacobian row, its
  // derivatives along Delta the curvature's columns, row delta (M43's convention).
  const auto unpack = [](const JointFunction& f, auto&& row, Matrix12d& curvature) {
    for (int a = 0; a < 12; ++a) {
      row(a) = f.gradient(a).value();
      curvature.row(a) = f.gradient(a).derivatives().transpose();
    }
  };
  for (int r = 0; r < count; ++r) {
    response.value(r) = g[static_cast<std::size_t>(r)].value.value();
    unpack(g[static_cast<std::size_t>(r)], response.jacobian.row(r),
           response.curvature[static_cast<std::size_t>(r)]);
  }
  response.energy = spring.value.value();
  unpack(spring, response.spring_force, response.spring_tangent);
  return response;
}

}  // namespace

JointResponse joint_response(const Joint& joint, const BodyEnd& i, const BodyEnd& j) {
  const bool elastic = joint.is_elastic();
  if (elastic && joint.kind != JointKind::revolute && joint.kind != JointKind::prismatic) {
    throw InvalidInput("elastic " + to_string(joint.kind) + " joint",
                       "a passive one for large displacements (springs are modelled on "
                       "revolute and prismatic joints)",
                       "an elastic one");
  }
  return respond_flattened(joint, elastic, i, j);
}

}  // namespace msa
