#include "msa/spm/kinematics.hpp"
#include "msa/constants.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "msa/errors.hpp"
#include "msa/spatial.hpp"
#include "msa/sys/text.hpp"

namespace msa::spm {

Matrix3d orientation_from_zyx(double z, double y, double x) {
  // Rz(z) Ry(y) Rx(x) written out (three sine-cosine pairs, no matrix products); glibc's sincos
  // computes each pair at about the cost of one of them (batch evaluation calls this per pose).
  double cz, sz, cy, sy, cx, sx;
#ifdef __GLIBC__
  ::sincos(z, &sz, &cz);
  ::sincos(y, &sy, &cy);
  ::sincos(x, &sx, &cx);
#else
  cz = std::cos(z), sz = std::sin(z), cy = std::cos(y), sy = std::sin(y);
  cx = std::cos(x), sx = std::sin(x);
#endif
  Matrix3d Q;
  Q << cz * cy, cz * sy * sx - sz * cx, cz * sy * cx + sz * sx,  //
      sz * cy, sz * sy * sx + cz * cx, sz * sy * cx - cz * sx,   //
      -sy, cy * sx, cy * cx;
  return Q;
}

Vector3d zyx_from_orientation(const Matrix3d& Q) {
  // Q = Rz Ry Rx: Q(2,0) = -sin y, Q(2,1) = cos y sin x, Q(2,2) = cos y cos x,
  // Q(1,0) = sin z cos y, Q(0,0) = cos z cos y.
  const double y = std::asin(std::clamp(-Q(2, 0), -1.0, 1.0));
  const double x = std::atan2(Q(2, 1), Q(2, 2));
  const double z = std::atan2(Q(1, 0), Q(0, 0));
  return Vector3d(z, y, x);
}

LegAxes leg_axes(const Design& design, int leg) {
  const double eta = 2.0 * kPi * leg / design.legs;
  const Matrix3d Rz = rotation_z(eta);
  const double sb1 = std::sin(design.beta1);
  const double cb1 = std::cos(design.beta1);
  LegAxes axes;
  axes.u = Rz * Vector3d(sb1, 0.0, -cb1);
  axes.a = Rz * Vector3d(cb1, 0.0, sb1);
  axes.b = axes.u.cross(axes.a);
  axes.v_platform = Rz * Vector3d(std::sin(design.beta2), 0.0, std::cos(design.beta2));
  return axes;
}

Vector3d intermediate_axis(const Design& design, int leg, double theta) {
  const LegAxes axes = leg_axes(design, leg);
  return std::cos(design.alpha1) * axes.u +
         std::sin(design.alpha1) * (std::cos(theta) * axes.a + std::sin(theta) * axes.b);
}

LegGeometry leg_geometry(const Design& design, int leg, const Matrix3d& Q, double theta) {
  const LegAxes axes = leg_axes(design, leg);
  LegGeometry g;
  g.u = axes.u;
  g.w = intermediate_axis(design, leg, theta);
  g.v = Q * axes.v_platform;
  g.proximal_arc = ArcPlacement{Vector3d::Zero(), g.u, g.u.cross(g.w).normalized()};
  g.distal_arc = ArcPlacement{Vector3d::Zero(), g.w, g.w.cross(g.v).normalized()};
  return g;
}

WorkingMode default_mode(const Design& design) {
  if (static_cast<int>(design.working_mode.size()) == design.legs) {
    return design.working_mode;
  }
  return WorkingMode(design.legs, +1);
}

std::string to_string(const WorkingMode& mode) {
  std::string text;
  for (int sigma : mode) {
    text += sigma > 0 ? '+' : '-';
  }
  return text;
}

std::optional<WorkingMode> parse_working_mode(const std::string& text) {
  WorkingMode mode;
  for (const char c : text) {
    if (c != '+' && c != '-') {
      return std::nullopt;
    }
    mode.push_back(c == '+' ? +1 : -1);
  }
  return mode;
}

WorkingMode working_mode_for(const Design& design, const std::string& text) {
  if (text.empty()) {
    return default_mode(design);
  }
  const std::optional<WorkingMode> mode = parse_working_mode(text);
  if (!mode || static_cast<int>(mode->size()) != design.legs) {
    throw InvalidInput("mode",
                       "one + or - per leg (" + std::to_string(design.legs) + " characters, e.g. " +
                           std::string(design.legs, '+') + ")",
                       sys::quoted(text));
  }
  return *mode;
}

std::optional<double> leg_inverse_kinematics(const Design& design, int leg, const Matrix3d& Q,
                                             int sigma) {
  const LegAxes axes = leg_axes(design, leg);
  const Vector3d v = Q * axes.v_platform;
  // w . v = cos alpha2  <=>  A cos theta + B sin theta = C.
  const double A = std::sin(design.alpha1) * axes.a.dot(v);
  const double B = std::sin(design.alpha1) * axes.b.dot(v);
  const double C = std::cos(design.alpha2) - std::cos(design.alpha1) * axes.u.dot(v);
  const double rho = std::hypot(A, B);
  // Rounding of unit vectors is ~1e-16; a pose within 1e-12 of the workspace boundary is taken as
  // on it (gamma = 0), anything beyond is out of reach. rho below kDegenerateIk (v on the axis u:
  // theta undefined) is out of reach too; a threshold far above rounding, not rho == 0, so that
  // the batch kernel's arithmetic (M23) gives the same verdict.
  if (!(std::abs(C) <= rho * (1.0 + 1e-12)) || !(rho > kDegenerateIk)) {
    return std::nullopt;
  }
  const double phi = std::atan2(B, A);
  const double gamma = std::acos(std::clamp(C / rho, -1.0, 1.0));
  return wrap_angle(sigma > 0 ? phi - gamma : phi + gamma);
}

bool InverseKinematics::all_reachable() const {
  for (bool ok : reachable) {
    if (!ok) {
      return false;
    }
  }
  return true;
}

InverseKinematics inverse_kinematics(const Design& design, const Matrix3d& Q,
                                     const WorkingMode& mode) {
  if (static_cast<int>(mode.size()) != design.legs) {
    throw InvalidInput("mode", "one sign per leg (" + std::to_string(design.legs) + ")",
                       std::to_string(mode.size()) + " signs");
  }
  InverseKinematics result;
  for (int leg = 0; leg < design.legs; ++leg) {
    const std::optional<double> theta = leg_inverse_kinematics(design, leg, Q, mode[leg]);
    result.reachable.push_back(theta.has_value());
    result.theta.push_back(theta.value_or(std::numeric_limits<double>::quiet_NaN()));
  }
  return result;
}

}  // namespace msa::spm
