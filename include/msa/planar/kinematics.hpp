#pragma once
/// @file
/// Kinematics of the planar 3-RRR manipulator (docs/planar-3rrr.md, sections 2-5). Everything lies
/// in the base plane z = 0; points are 3-vectors with z = 0 so that they feed the 3-D engine
/// directly. Lengths m, angles rad, legs numbered from 0.

#include <array>
#include <stdexcept>
#include <string>
#include <vector>

#include "msa/planar/design.hpp"
#include "msa/robot/pose.hpp"
#include "msa/robot/pose_result.hpp"
#include "msa/spatial.hpp"
#include "msa/types.hpp"

namespace msa::planar {

/// Platform pose (x, y, phi): the position of the platform centre P in the base frame (m) and the
/// rotation of the platform frame about z (rad).
using Pose = Vector3d;

/// Wraps an angle to (-pi, pi] (msa/spatial.hpp).
using msa::wrap_angle;

/// The unit vector (cos angle, sin angle, 0).
Vector3d planar_direction(double angle);

/// A_i in the base frame, m.
Vector3d base_point(const Design& design, int leg);
/// C_i in the platform frame, m.
Vector3d platform_point_local(const Design& design, int leg);
/// R(phi): the platform frame's orientation in the base, a rotation by phi about z (the axes a
/// platform-frame wrench turns with, robot::wrench_in_base).
Matrix3d platform_rotation(const Pose& pose);
/// C_i = P + R(phi) c_i in the base frame, m.
Vector3d platform_point(const Design& design, int leg, const Pose& pose);

/// One leg's configuration at a pose.
struct LegConfiguration {
  bool reachable = false;
  double theta = 0.0;           ///< absolute angle of A_i B_i from the base x axis (joint A), rad
  double middle_angle = 0.0;    ///< q_i: angle of B_i C_i relative to A_i B_i (joint B), rad
  double platform_angle = 0.0;  ///< angle of the platform relative to B_i C_i (joint C), rad
  Vector3d A = Vector3d::Zero();
  Vector3d B = Vector3d::Zero();
  Vector3d C = Vector3d::Zero();
};

/// Below this, |C_i - A_i| / (l1 + l2) is taken as zero: the direction of A_i C_i, hence theta_i,
/// is undefined and the leg is reported unreachable.
constexpr double kDegenerateIk = 1e-12;

/// The leg's configuration for `pose` with elbow sign sigma (+1 or -1):
/// theta = atan2(C - A) - sigma gamma, cos gamma = (l1^2 + rho^2 - l2^2) / (2 l1 rho),
/// rho = |C_i - A_i|; angles wrapped to (-pi, pi]. Unreachable (reachable == false, the angles 0)
/// when |cos gamma| > 1 (beyond 1e-12) or rho is degenerate.
LegConfiguration leg_inverse_kinematics(const Design& design, int leg, const Pose& pose, int sigma);

struct InverseKinematics {
  std::array<LegConfiguration, kLegs> legs;
  bool all_reachable() const;
};
InverseKinematics inverse_kinematics(const Design& design, const Pose& pose,
                                     const WorkingMode& mode);

/// The pose is out of reach of at least one leg in the working mode (exit status 3 at the CLI):
/// the robot layer's one exception for it.
using Unreachable = robot::Unreachable;

/// "(x, y, phi) = (X mm, Y mm, PHI deg)", six significant digits: the pose in messages.
std::string describe_pose(const Pose& pose);

/// inverse_kinematics() that refuses a pose some leg cannot reach: throws Unreachable "the pose
/// (x, y, phi) = (...) is out of reach of leg(s) 1, 3 in working mode +-+".
InverseKinematics checked_inverse_kinematics(const Design& design, const Pose& pose,
                                             const WorkingMode& mode);

/// The actuated angle of each leg: theta_i with base actuation, q_i with middle actuation, rad.
Vector3d actuated_angles(const Design& design, const InverseKinematics& ik);

/// Elbow sign of a leg: sign(((B - A) x (C - B)) . z), +1 when 0.
int elbow_sign(const LegConfiguration& leg);

/// One assembly mode: a platform pose that closes all three loops for the given actuated angles,
/// with the leg configurations it implies and its labels.
struct AssemblyMode {
  Pose pose = Pose::Zero();
  InverseKinematics ik;  ///< every leg reachable, in `mode`
  WorkingMode mode{};    ///< the elbow sign of each leg
  /// The platform-side signs: sign(((C_i - P) x l_i) . z), l_i the leg's transmission line
  /// (below): on which side of the line the platform centre lies.
  std::array<int, kLegs> platform_signs{};
  int parallel_sign = 1;  ///< sign(det A) of the Jacobian matrices (+1 when 0)
};

/// The largest error with which a forward-kinematics solution closes a loop, relative to
/// l1 + l2 + R_b + r_p: | |C_i - G_i| - L_i | (docs/planar-3rrr.md, section 3).
constexpr double kLoopClosureTolerance = 1e-10;

/// Forward kinematics: every platform pose that closes all three loops for the actuated angles
/// (theta_i for base-actuated legs, q_i for middle-actuated legs, rad), up to 6 (the classic
/// sextic). Each leg is a distance constraint |C_i - G_i| = L_i: G_i = B_i, L_i = l2 with base
/// actuation, G_i = A_i, L_i = |l1 + l2 e^{i q_i}| with middle actuation. Method: for a fixed phi
/// the differences of the three circle equations are linear in P; substituting P into the first
/// gives one trigonometric polynomial F(phi) (no poles), scanned at 4096 points; sign changes are
/// bisected and local minima of |F| kept (double roots); each candidate is polished by Newton's
/// method on the three loop closures, kept if they close to kLoopClosureTolerance, and
/// de-duplicated. Sorted by phi. Throws SingularConfiguration when F vanishes identically (a
/// continuum of poses: a self-motion).
std::vector<AssemblyMode> forward_kinematics(const Design& design, const Vector3d& actuated);

/// The matrices of A x_dot = B q_dot (x_dot = (x_dot, y_dot, phi_dot), q_dot the actuated rates),
/// from the derivative of each leg's distance constraint along its unit transmission line l_i
/// (from G_i toward C_i: the distal link B_i C_i with base actuation, the line A_i C_i with middle
/// actuation):
///   row i of A = (l_x, l_y, ((C_i - P) x l_i) . z),
///   B_ii = ((B_i - A_i) x l_i) . z               (base), or
///   B_ii = -l1 l2 sin(q_i) / |C_i - A_i|          (middle).
struct JacobianMatrices {
  Matrix3d A = Matrix3d::Zero();  ///< rows: the unit transmission lines (-, -, m)
  Matrix3d B = Matrix3d::Zero();  ///< diagonal, m
};
JacobianMatrices jacobian_matrices(const Design& design, const Pose& pose,
                                   const InverseKinematics& ik);

/// theta_dot = J x_dot, J = B^-1 A (rad/m, rad/m, 1). Throws SingularConfiguration at a serial
/// singularity (serial measure below 1e-12).
Matrix3d velocity_jacobian(const Design& design, const Pose& pose, const InverseKinematics& ik);

/// Distances to singularity in [0, 1], both 0 at a singularity and 1 at the best configuration:
///  - serial = min_i |sin(q_i)|, the sine of each elbow angle: 0 when a leg is stretched or
///    folded (B singular, whichever actuation);
///  - parallel = |det[l_x, l_y, m_i / r_p]| / (3 sqrt(3) / 2), m_i = ((C_i - P) x l_i) . z: 0 when
///    the three transmission lines are concurrent or parallel (A singular); 3 sqrt(3) / 2 is the
///    largest value, lines tangent to the platform circle at 120 deg.
/// (The engine's pair, msa/robot/pose_result.hpp, which every robot's pose results share.)
robot::SingularityMeasures singularity_measures(const Design& design, const Pose& pose,
                                                const InverseKinematics& ik);

}  // namespace msa::planar
