#pragma once
/// @file
/// Kinematics of the spherical manipulator (../shared/docs/spm-convention.md; docs/model.md,
/// section 6). Legs are numbered from 0 here (leg i of the convention is index i - 1). Angles rad.

#include <optional>
#include <string>
#include <vector>

#include "msa/spm/design.hpp"
#include "msa/types.hpp"

namespace msa::spm {

/// Q = Rz(z) Ry(y) Rx(x): intrinsic Z-Y-X Euler angles (rad) to the platform orientation R_BP.
Matrix3d orientation_from_zyx(double z, double y, double x);
/// The inverse of orientation_from_zyx: (z, y, x) in rad, y in [-pi/2, pi/2].
Vector3d zyx_from_orientation(const Matrix3d& Q);

/// Wraps an angle to (-pi, pi].
double wrap_angle(double angle);

/// The fixed axes of leg i (unit vectors in B): u_i (actuated base axis, from O toward the motor),
/// a_i and b_i = u_i x a_i (zero reference and quadrature of the actuated angle), and v_i^P
/// (platform axis in the platform frame).
struct LegAxes {
  Vector3d u;
  Vector3d a;
  Vector3d b;
  Vector3d v_platform;
};
LegAxes leg_axes(const Design& design, int leg);

/// w_i = cos alpha1 u_i + sin alpha1 (cos theta a_i + sin theta b_i).
Vector3d intermediate_axis(const Design& design, int leg, double theta);

/// Working mode: one sign per leg, +1 or -1 (spm-convention.md).
using WorkingMode = std::vector<int>;
/// All '+' for the design's number of legs.
WorkingMode default_mode(const Design& design);
/// "+-+" from a mode.
std::string to_string(const WorkingMode& mode);

/// Actuated angle of one leg for platform orientation Q in working mode sigma (+1 or -1), rad in
/// (-pi, pi]; empty when the leg cannot reach (|C| > sqrt(A^2 + B^2)).
std::optional<double> leg_inverse_kinematics(const Design& design, int leg, const Matrix3d& Q,
                                             int sigma);

struct InverseKinematics {
  std::vector<double> theta;    ///< rad, one per leg (NaN where unreachable)
  std::vector<bool> reachable;  ///< per leg
  bool all_reachable() const;
};
InverseKinematics inverse_kinematics(const Design& design, const Matrix3d& Q,
                                     const WorkingMode& mode);

}  // namespace msa::spm
