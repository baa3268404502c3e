// A joint's exact constraints and spring for large motions (docs/model.md, M47), differentiated
// like the co-rotational element (perturbed_ends.hpp).
#include "msa/elements/joint_constraints.hpp"

#include <cmath>

#include "msa/errors.hpp"
#include "perturbed_ends.hpp"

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

}  // namespace

JointResponse joint_response(const Joint& joint, const BodyEnd& i, const BodyEnd& j) {
  const bool elastic = joint.is_elastic();
  if (elastic && joint.kind != JointKind::revolute && joint.kind != JointKind::prismatic) {
    throw InvalidInput("elastic " + to_string(joint.kind) + " joint",
                       "a passive one for large displacements (springs are modelled on "
                       "revolute and prismatic joints)",
                       "an elastic one");
  }
  const double k = elastic ? joint.stiffness(0, 0) : 0.0;
  const JointAxes axes = axes_of(joint);
  const JointKind kind = joint.kind;
  const auto functions = [&](const PerturbedEnds<Outer>& e) {
    Eigen::Matrix<Outer, 7, 1> g;
    for (int r = 0; r < 7; ++r) {
      g(r) = Outer(0.0);
    }
    const Vec3<Outer> d = e.x_j - e.x_i;
    const auto on_i = [&](const Vector3d& a) { return Vec3<Outer>(e.R_i * a.cast<Outer>()); };
    const auto on_j = [&](const Vector3d& a) { return Vec3<Outer>(e.R_j * a.cast<Outer>()); };
    const Vec3<Outer> u_i = on_i(axes.u);
    const Vec3<Outer> v_i = on_i(axes.v);
    const Vec3<Outer> w_i = on_i(axes.w);
    int row = 0;
    const auto weld_rotations = [&] {
      g(row++) = u_i.dot(on_j(axes.v));
      g(row++) = v_i.dot(on_j(axes.w));
      g(row++) = w_i.dot(on_j(axes.u));
    };
    const auto same_point = [&] {
      for (int c = 0; c < 3; ++c) {
        g(row++) = d(c);
      }
    };
    switch (kind) {
      case JointKind::rigid:
        same_point();
        weld_rotations();
        break;
      case JointKind::revolute: {
        same_point();
        g(row++) = u_i.dot(on_j(axes.v));
        g(row++) = u_i.dot(on_j(axes.w));
        const Vec3<Outer> v_j = on_j(axes.v);
        using std::atan2;
        const Outer turn = atan2(v_i.cross(v_j).dot(u_i), v_i.dot(v_j));
        g(6) = 0.5 * k * turn * turn;
        break;
      }
      case JointKind::prismatic: {
        weld_rotations();
        g(row++) = d.dot(v_i);
        g(row++) = d.dot(w_i);
        const Outer slide = d.dot(u_i);
        g(6) = 0.5 * k * slide * slide;
        break;
      }
      case JointKind::universal:
        same_point();
        g(row++) = u_i.dot(on_j(axes.second)) - axes.u.dot(axes.second);
        break;
      case JointKind::spherical:
        same_point();
        break;
    }
    return g;
  };
  const SecondOrder<7> derivatives = differentiate<7>(i, j, functions);
  JointResponse response;
  response.count = 6 - joint.free_count();
  for (int r = 0; r < response.count; ++r) {
    response.value(r) = derivatives.value(r);
    response.jacobian.row(r) = derivatives.jacobian.row(r);
    response.curvature[static_cast<std::size_t>(r)] =
        derivatives.mixed[static_cast<std::size_t>(r)];
  }
  response.energy = derivatives.value(6);
  response.spring_force = derivatives.jacobian.row(6).transpose();
  response.spring_tangent = derivatives.mixed[6];
  return response;
}

}  // namespace msa
