#pragma once
/// @file
/// Stiffness of many poses of one design (docs/model.md, M23): everything that does not depend on
/// the pose is computed once (BatchPlan); each pose costs a fixed-size kernel with no heap
/// allocation; poses are split over threads in contiguous blocks, so the results do not depend on
/// the thread count (bit for bit).
///
/// The fast kernel uses the structure of a spherical leg: every joint axis passes through O, so the
/// passive joints' free twists are pure rotations (0; s1), (0; s2), and the wrenches a leg can
/// carry are W = (F; mu m) with m = s1 x s2. With C0 the compliance of the leg's elastic chain at
/// O, the leg's stiffness is K_i = P^T (P C0 P^T)^-1 P, P = [I 0; 0 m^T] (4 x 6): a 4x4 inverse.
/// The links' compliances at O in their own tip frames are constants of the design.

#include <array>
#include <functional>
#include <string>
#include <vector>

#include "msa/engine/stiffness.hpp"
#include "msa/spm/indices.hpp"  // the index table of PoseResults (PoseIndex, pose_indices())
#include "msa/spm/stiffness.hpp"

namespace msa::spm {

constexpr int kMaxBatchLegs = 8;

/// Pose-independent data of a design, built once.
struct BatchPlan {
  Design design;
  int legs = 0;
  double cos_alpha1 = 0.0, sin_alpha1 = 0.0, cos_alpha2 = 0.0, sin_alpha2 = 0.0;
  double inverse_sin_alpha1 = 0.0, inverse_sin_alpha2 = 0.0;
  std::array<LegAxes, kMaxBatchLegs> axes;
  std::array<bool, kMaxBatchLegs> base_actuated{};
  double actuator_compliance = 0.0;  ///< 1 / K_act, rad/(N m)
  /// A link's compliance at O (clamped at its base-side end) in its tip frame. Transport along
  /// the in-plane radius keeps the arc's in-plane / out-of-plane decoupling, so only 12 entries
  /// are non-zero (checked when the plan is made): force-force a = C(u1,u1), b = C(u1,u2),
  /// c = C(u2,u2), e = C(u3,u3) (m/N); force-moment p = C(u1,th3), q = C(u2,th3), r = C(u3,th1),
  /// s = C(u3,th2) (1/N); moment-moment t = C(th1,th1), u = C(th1,th2), v = C(th2,th2),
  /// w = C(th3,th3) (rad/(N m)).
  struct LinkAtCentre {
    double a, b, c, e, p, q, r, s, t, u, v, w;
  };
  LinkAtCentre proximal{}, distal{};
};

/// Throws InvalidInput for more than kMaxBatchLegs legs.
BatchPlan make_batch_plan(const Design& design);

enum class PoseStatus { ok, unreachable, singular };
std::string to_string(PoseStatus status);

/// What to compute beyond K_C.
struct BatchRequest {
  bool theta = true;     ///< the actuated angles (one atan2 per leg); w_i needs none
  bool indices = false;  ///< stiffness indices (eigenvalues, worst deflections)
  bool deflection = false;
  /// The conditioning index (with `indices`): a 3x3 SVD, about 15 % of a pose's cost, so only
  /// when asked.
  bool conditioning = false;
  Vector6d wrench = Vector6d::Zero();  ///< for `deflection`, N and N m at the point below
  /// The point the indices and the deflection refer to, in the platform frame (m): O by default,
  /// the design's tool point for `--point tool`. K is transported there (docs/model.md, M3); the
  /// PoseResult's K stays K_C at O.
  Vector3d point = Vector3d::Zero();
  double singularity_threshold = 1e-6;
  engine::Solver solver = engine::Solver::fast;
};

struct PoseResult {
  PoseStatus status = PoseStatus::ok;
  std::array<double, kMaxBatchLegs> theta{};  ///< rad
  Matrix6d K = Matrix6d::Zero();
  SingularityMeasures singularity;
  // Filled when requested (and status ok):
  Vector3d translational_eigenvalues = Vector3d::Zero();  ///< ascending, N/m
  Vector3d rotational_eigenvalues = Vector3d::Zero();     ///< ascending, N m/rad
  double worst_force_deflection = 0.0;                    ///< m/N
  double worst_moment_deflection = 0.0;                   ///< rad/(N m)
  double deflection_magnitude = 0.0;                      ///< |dp| (m) under the wrench
  double rotation_magnitude = 0.0;                        ///< |dphi| (rad) under the wrench
  /// Kinematic conditioning sigma_min(J) / sigma_max(J) of omega = J theta_dot (docs/model.md,
  /// M28), dimensionless in [0, 1], 0 at a serial or parallel singularity of the actuated joints.
  /// Filled with `indices` for every reachable pose, singular ones included.
  double conditioning = 0.0;
};

/// One pose: orientation Q, working mode (one sign per leg). No heap allocation for Solver::fast.
void evaluate_pose(const BatchPlan& plan, const Matrix3d& Q, const WorkingMode& mode,
                   const BatchRequest& request, PoseResult& result);

/// Many poses given as Z-Y-X Euler angles (rad). `threads` <= 0 means all hardware threads.
/// `progress`, if set, is called from the calling thread with the number of poses done.
void evaluate_batch(const BatchPlan& plan, const std::vector<Vector3d>& zyx,
                    const WorkingMode& mode, const BatchRequest& request, int threads,
                    std::vector<PoseResult>& results,
                    const std::function<void(std::size_t)>& progress = {});

}  // namespace msa::spm
