#pragma once
/// @file
/// Kinematics of the spherical manipulator (../shared/docs/spm-convention.md; docs/model.md,
/// M18-M20, section 6). Legs are numbered from 0 here (leg i of the convention is index i - 1).
/// Angles rad.

#include <optional>
#include <string>
#include <vector>

#include "msa/elements/curved_beam.hpp"
#include "msa/robot/pose_result.hpp"
#include "msa/spatial.hpp"
#include "msa/spm/design.hpp"
#include "msa/types.hpp"

namespace msa::spm {

/// Q = Rz(z) Ry(y) Rx(x): intrinsic Z-Y-X Euler angles (rad) to the platform orientation R_BP.
Matrix3d orientation_from_zyx(double z, double y, double x);
/// The inverse of orientation_from_zyx: (z, y, x) in rad, y in [-pi/2, pi/2].
Vector3d zyx_from_orientation(const Matrix3d& Q);

/// Wraps an angle to (-pi, pi] (msa/spatial.hpp).
using msa::wrap_angle;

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

/// The geometry of leg i at a pose, the one definition every model of the leg uses (the MSA chain
/// of spm/stiffness.cpp, the VJM, the CalculiX deck, the `link` command): the joint axes through O
/// (u_i fixed, w_i from theta_i, v_i = Q v_i^P) and the placements of the two arcs on the unit
/// sphere's great circles (spm-convention.md, section principal axes): the proximal arc from u_i
/// toward w_i in the plane of normal u_i x w_i, the distal arc from w_i toward v_i, normal
/// w_i x v_i, both centred at O (scaled by each link's radius R1, R2 through its CurvedBeam).
struct LegGeometry {
  Vector3d u = Vector3d::Zero();
  Vector3d w = Vector3d::Zero();
  Vector3d v = Vector3d::Zero();
  ArcPlacement proximal_arc;
  ArcPlacement distal_arc;
};
LegGeometry leg_geometry(const Design& design, int leg, const Matrix3d& Q, double theta);

/// Working mode: one sign per leg, +1 or -1 (spm-convention.md).
using WorkingMode = std::vector<int>;
/// The design's own working mode (Design::working_mode), else all '+' for its number of legs.
WorkingMode default_mode(const Design& design);
/// "+-+" from a mode.
std::string to_string(const WorkingMode& mode);
/// The mode written "+-+" (one sign per character), the converse of to_string; nullopt when a
/// character is not + or -. Empty text gives an empty mode: each caller chooses the default
/// (default_mode) and checks the number of legs with a message of its own.
std::optional<WorkingMode> parse_working_mode(const std::string& text);
/// The mode written `text` for `design` (empty: default_mode): the design file's `mode`, the
/// commands' --mode and Python's `mode`. Throws InvalidInput("mode", ...) unless it is one + or -
/// per leg.
WorkingMode working_mode_for(const Design& design, const std::string& text);

/// Below this, rho = |(A, B)| of the inverse kinematics (M18) is taken as zero: the platform axis
/// v_i lies on the base axis u_i and theta_i is undefined; the pose is out of reach for that leg.
constexpr double kDegenerateIk = 1e-9;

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

namespace msa::spm {

/// One assembly mode: the platform orientation and the working mode it puts each leg in.
struct AssemblyMode {
  Matrix3d Q;
  WorkingMode mode;
};

/// Forward kinematics of a 3-leg design: every real platform orientation Q with
/// w_i . (Q v_i^P) = cos alpha2 for the given actuated angles (rad) (docs/model.md, M20).
/// Method: the passive angle psi_1 of v_1 on its cone about w_1 is the one unknown; v_2 and v_3 on
/// their cones follow from the platform angles v_1 . v_j (two roots each), and the last loop
/// closure v_2 . v_3 = c_23, with both square roots eliminated, is a trigonometric polynomial of
/// degree <= 16 in psi_1. It is sampled exactly by 64 values, its Fourier coefficients found by a
/// DFT, and all its 32 complex roots by the eigenvalues of the companion matrix; the roots on the
/// unit circle give candidate psi_1. Where the eliminant has multiple roots (the Agile Eye's are
/// 4-fold) their computed values scatter, so a scan of the four square-root branches of the last
/// closure (2048 steps, sign changes bisected, near-zero minima kept) adds candidates. Each is
/// checked on the original equations (all sign choices), turned into Q by orthogonal Procrustes,
/// polished by Newton's method and de-duplicated. At most 8.
/// Throws InvalidInput unless design.legs == 3, and SingularConfiguration when the platform has a
/// continuum of orientations for these angles (a self-motion: more than 8 isolated solutions).
std::vector<AssemblyMode> forward_kinematics(const Design& design,
                                             const std::vector<double>& theta);

/// Working mode of each leg at (Q, theta): sign((u_i x w_i) . v_i) (+1 when 0).
WorkingMode working_mode(const Design& design, const Matrix3d& Q, const std::vector<double>& theta);

/// Row i of A in A omega = B theta_dot (docs/model.md, M19): n_i = p_i x q_i, the cross product
/// of leg i's two passive joint axes, which eliminates their rates from omega = sum of the joint
/// rates times their axes: w_i x v_i when joint 1-2 (u_i) is actuated, u_i x v_i when joint 3-4
/// (w_i) is. B_ii = a_i . n_i = +-det[u_i, w_i, v_i] with a_i the actuated axis.
inline Vector3d actuation_normal(Actuation actuation, const Vector3d& u, const Vector3d& w,
                                 const Vector3d& v) {
  return actuation == Actuation::base ? Vector3d(w.cross(v)) : Vector3d(u.cross(v));
}

/// Leg `leg`'s actuation: Design::actuation, base when the design has no such entry (a design of
/// angles only, not validated).
inline Actuation leg_actuation(const Design& design, int leg) {
  return leg < static_cast<int>(design.actuation.size()) ? design.actuation[leg] : Actuation::base;
}

/// Distances to singularity in [0, 1] (msa/robot/pose_result.hpp; docs/model.md, M19): serial =
/// min_i |det[u_i, w_i, v_i]|; parallel = |det of the normalised rows n_i of A|
/// (actuation_normal: they follow each leg's actuation; 3 legs; for other leg counts the smallest
/// singular value of the stacked normalised rows). Both 0 at a singularity.
robot::SingularityMeasures singularity_measures(const Design& design, const Matrix3d& Q,
                                                const std::vector<double>& theta);

}  // namespace msa::spm
