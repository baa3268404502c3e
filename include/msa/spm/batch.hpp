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
#include "msa/robot/pose_indices.hpp"  // the index table of PoseResults (PoseIndex, pose_indices())
#include "msa/robot/pose_result.hpp"
#include "msa/spm/stiffness.hpp"

namespace msa::spm {

constexpr int kMaxBatchLegs = robot::kMaxActuatedJoints;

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

/// One pose: orientation Q, working mode (one sign per leg). No heap allocation for Solver::fast.
void evaluate_pose(const BatchPlan& plan, const Matrix3d& Q, const WorkingMode& mode,
                   const robot::BatchRequest& request, robot::PoseResult& result);

/// Many poses given as Z-Y-X Euler angles (rad). `threads` <= 0 means all hardware threads.
/// `progress`, if set, is called from the calling thread with the number of poses done.
void evaluate_batch(const BatchPlan& plan, const std::vector<Vector3d>& zyx,
                    const WorkingMode& mode, const robot::BatchRequest& request, int threads,
                    std::vector<robot::PoseResult>& results,
                    const std::function<void(std::size_t)>& progress = {});

}  // namespace msa::spm
