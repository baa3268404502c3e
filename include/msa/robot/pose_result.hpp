#pragma once
/// @file
/// What any parallel manipulator's evaluation of many poses gives, whatever the robot
/// (docs/model.md, M22, M23): the status of a pose, its actuated angles, K_C, the distances to
/// singularity and the stiffness indices read from K_C; the request saying what to compute; and
/// the one split of many poses over threads. The robots (spm, planar) fill PoseResults their own
/// way; the index table (msa/robot/pose_indices.hpp), the batch and map commands, the studies and
/// Python read them without knowing which robot filled them.

#include <array>
#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "msa/engine/stiffness.hpp"
#include "msa/types.hpp"

namespace msa::robot {

/// The most actuated joints a PoseResult holds (fixed-size: no heap allocation per pose).
constexpr int kMaxActuatedJoints = 8;

/// A pose's status; its value is the status code of the binary outputs (batch's .npy, map's .npz,
/// Python's status_code), which only ever gain codes: 3 is map's below-cut (kBelowCutCode).
/// limit_point and diverged are reachable, regular poses whose structure does not carry the
/// whole wrench along the large-displacement path (M49): it meets a limit point (buckling,
/// snap-through) before it, or Newton cannot follow the path even with its smallest steps (no
/// limit seen: neither a kinematic singularity nor a proven limit point). Only the load path's
/// indices (critical-load, linear-valid-load) are given there (index_defined).
enum class PoseStatus { ok = 0, unreachable = 1, singular = 2, limit_point = 4, diverged = 5 };
/// map's status code for an ok cell masked by --cut.
constexpr int kBelowCutCode = 3;
/// "ok", "unreachable", "singular", "limit-point", "diverged" (the outputs' status column).
std::string to_string(PoseStatus status);
/// Every status in code order.
const std::vector<PoseStatus>& pose_statuses();
/// The status names by code, "" where no status has the code: ok, unreachable, singular,
/// below-cut, limit-point, diverged (Python's STATUS_NAMES, the Categorical's categories).
std::vector<std::string> status_code_names();
/// limit_point or diverged: reachable and regular, but the wrench is not carried.
bool load_not_carried(PoseStatus status);

/// The load path's limits (M50, M51): the path followed on to this multiple of the wrench at
/// most, and the limit point and the linear model's validity located to this fraction of the
/// wrench.
constexpr double kLoadFactorCap = 100.0;
constexpr double kLoadLimitTolerance = 1e-3;

/// Distances to singularity in [0, 1], both 0 at a singularity and larger away from it: serial
/// (a leg's own Jacobian loses rank) and parallel (the platform gains a free motion). Each robot
/// defines its measures (docs/model.md, docs/planar-3rrr.md).
struct SingularityMeasures {
  double serial = 0.0;
  double parallel = 0.0;
};

/// The axes a request's wrench is given in: the base's (as before) or the platform's, which turn
/// with the pose (a handle load the user thinks of in the hand's frame).
enum class WrenchFrame { base, platform };
/// "base", "platform" (the outputs' wrench_frame).
std::string to_string(WrenchFrame frame);
/// The frame to_string names `name`; none for another name (each reader words its own error: a
/// flag, a study key, a Python argument).
std::optional<WrenchFrame> wrench_frame_named(const std::string& name);

/// What to compute beyond K_C.
struct BatchRequest {
  bool theta = true;     ///< the actuated angles
  bool indices = false;  ///< stiffness indices (eigenvalues, worst deflections)
  bool deflection = false;
  /// The conditioning index (with `indices`): an SVD per pose, so only when asked.
  bool conditioning = false;
  Vector6d wrench = Vector6d::Zero();  ///< for `deflection`, N and N m at the point below
  /// The axes of `wrench`; every use reads it through wrench_in_base.
  WrenchFrame wrench_frame = WrenchFrame::base;
  /// The point the indices and the deflection refer to, in the platform frame (m): the robot's
  /// output point by default. K is transported there (docs/model.md, M3); the PoseResult's K
  /// stays K_C at the output point.
  Vector3d point = Vector3d::Zero();
  double singularity_threshold = 1e-6;
  engine::Solver solver = engine::Solver::fast;
  /// The large-displacement solution under `wrench` at `point` (the indices loaded-deflection and
  /// linear-error, M49): one Newton path per pose, its largest load step the wrench over
  /// load_steps (1: the whole wrench at once where the path is nearly straight, halved by the
  /// path control where it bends, M45), each curved link in link_segments co-rotational arcs.
  /// Robots without a large-displacement model refuse it.
  bool large_displacement = false;
  int link_segments = 4;
  int load_steps = 1;
  /// With large_displacement: the path followed on past the wrench to kLoadFactorCap times it,
  /// its first limit point located (critical-load, M50); with linear_valid_load also the largest
  /// multiple of the wrench whose linear-error stays within linear_tolerance (M51).
  bool load_limits = false;
  bool linear_valid_load = false;
  double linear_tolerance = 0.05;
};

struct PoseResult {
  PoseStatus status = PoseStatus::ok;
  std::array<double, kMaxActuatedJoints> theta{};  ///< the actuated angles, rad
  Matrix6d K = Matrix6d::Zero();
  SingularityMeasures singularity;
  // Filled when requested (and status ok):
  Vector3d translational_eigenvalues = Vector3d::Zero();  ///< ascending, N/m
  Vector3d rotational_eigenvalues = Vector3d::Zero();     ///< ascending, N m/rad
  double worst_force_deflection = 0.0;                    ///< m/N
  double worst_moment_deflection = 0.0;                   ///< rad/(N m)
  double deflection_magnitude = 0.0;                      ///< |dp| (m) under the wrench
  double rotation_magnitude = 0.0;                        ///< |dphi| (rad) under the wrench
  /// With `large_displacement`: |dp| (m) of the point in the large-displacement solution under
  /// the wrench, and the linear deflection's relative difference from it,
  /// |d_lin - d| / |d| with d = (dp; R dphi), R the structure's size (M49).
  double loaded_deflection = 0.0;
  double linear_error = 0.0;
  /// With load_limits (M50, M51), in the wrench's magnitude (load_magnitude: N, or N m for a pure
  /// moment): the load at the first limit point along the path, or where the path stopped short
  /// of one (the cap, or a divergence) with critical_load_bounded 1 (then only a lower bound);
  /// the largest load whose linear-error stays within the tolerance, never beyond the limit.
  double critical_load = 0.0;
  double critical_load_bounded = 0.0;
  double linear_valid_load = 0.0;
  /// Kinematic conditioning sigma_min(J) / sigma_max(J) of the Jacobian between the actuated
  /// rates and the platform's velocity (docs/model.md, M28; each robot defines J), dimensionless
  /// in [0, 1], 0 at a serial or parallel singularity. Filled with `indices` and `conditioning`
  /// for every reachable pose, singular ones included.
  double conditioning = 0.0;
};

/// request.wrench in base axes at a pose whose platform orientation in the base is
/// `platform_rotation`: as given for WrenchFrame::base, (R F; R M) for WrenchFrame::platform
/// (a wrench's force and moment are vectors, so a change of axes rotates both; the point it
/// acts at is request.point either way).
Vector6d wrench_in_base(const BatchRequest& request, const Matrix3d& platform_rotation);
/// The same for one wrench given in `frame` (the pose commands' --wrench-frame).
Vector6d wrench_in_base(const Vector6d& wrench, WrenchFrame frame,
                        const Matrix3d& platform_rotation);

/// The size of a load along `wrench`'s direction (critical-load, linear-valid-load): its force's
/// magnitude (N), or its moment's (N m) for a pure moment.
double load_magnitude(const Vector6d& wrench);

/// The stiffness indices and the deflection of `result.K` (K_C at the output point, base axes)
/// at request.point, given in the platform frame whose orientation in the base is
/// `platform_rotation` (docs/model.md, M22): K transported there (M3), its 3x3 block eigenvalues,
/// the largest eigenvalues of the compliance's blocks (worst deflections) and the deflection under
/// request.wrench. Sets status singular when the transported K is not positive definite.
void fill_pose_indices(const BatchRequest& request, const Matrix3d& platform_rotation,
                       PoseResult& result);

/// Runs `evaluate(begin, end)` over [0, count) on `threads` threads (<= 0: all hardware threads)
/// in contiguous blocks whose starts are multiples of `step`, each block in calls of at most
/// `step` items: a pose is computed by the same code whatever the split, so the results do not
/// depend on the thread count (bit for bit). The first block runs on the calling thread unless
/// `progress` is set (then it is called from the calling thread, every 100 ms, with the number of
/// items done). The first exception of any thread is rethrown on the calling thread once every
/// thread has stopped; a thread the system refuses stops and joins the started ones, then throws
/// std::system_error.
void evaluate_in_blocks(std::size_t count, int threads, std::size_t step,
                        const std::function<void(std::size_t begin, std::size_t end)>& evaluate,
                        const std::function<void(std::size_t)>& progress = {});

}  // namespace msa::robot
