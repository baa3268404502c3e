#pragma once
/// @file
/// The geometrically nonlinear static solution of a structure of co-rotational elements under a
/// wrench at its output node: large displacements and rotations, small strains
/// (docs/model.md, section 8: M44-M46).
///
/// It solves the general structure model (engine/structure.hpp, M30-M31) with one output node:
/// its flexible elements become co-rotational elements (M40-M43) with their linear stiffness at
/// rest, its rigid bodies stay rigid (each moves with its reference node's state), and its joints
/// keep their constraints exactly at large rotations (M47), with Lagrange multipliers.
/// Newton-Raphson with load stepping follows the load from zero; along the path the tangent is
/// watched, and where it stops being positive definite (buckling, a limit point) the solver stops
/// and reports the critical load factor instead of iterating through it.

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "msa/elements/corotational.hpp"
#include "msa/engine/structure.hpp"
#include "msa/types.hpp"

namespace msa::engine {

/// The most load steps a solution may ask for (`--steps`): with the budget below, the work of one
/// solution stays bounded (docs/commands.md, deflection; docs/reliability.md).
constexpr int kMaxLoadSteps = 100;
/// The most straight or arc segments a curved link is cut into for a large-displacement model of
/// a robot (`--link-segments`, Python's link_segments): the cost of a Newton iteration grows with
/// them (about 1.3 ms at 32 for the spherical robot).
constexpr int kMaxLinkSegments = 32;

struct NonlinearOptions {
  /// The largest load step is the wrench over load_steps; steps are halved where Newton fails
  /// or the path control asks, and double back (up to that) after a success.
  int load_steps = 10;
  int max_iterations = 30;  ///< Newton iterations per step before the step is halved
  /// Halvings of a step that does not converge, from the last success; the smallest step is
  /// the largest over 2^max_halvings.
  int max_halvings = 8;
  /// The work budget of one solution (M45): its Newton iterations, each one assembly and one
  /// sparse factorisation, over every step tried (failed ones too) and the limit's bisection.
  /// 0: 10 per load step and 400 (newton_iteration_budget). When it runs out the solution stops
  /// (diverged, or a limit point located only to the bracket reached).
  int max_total_iterations = 0;
  /// Converged when the residual (out-of-balance forces, moments divided by the structure's
  /// size) is below tolerance times the applied load, and the last correction moved no node by
  /// more than tolerance times the structure's size.
  double tolerance = 1e-10;
  /// Locate a limit point to this fraction of the load (bisection of the load factor).
  double critical_tolerance = 1e-6;
  /// Path control (M45): a step in which a Newton iterate moves the structure further from the
  /// step's Euler prediction than this fraction of the prediction is halved (the path bends
  /// within it, or Newton is heading for another branch), down to the smallest step.
  double largest_correction = 0.25;
  /// Run the linear model's mobility test (M32) before any load, so that an internal mobility is
  /// named with its free motion and elements (StructureSingular). Off only where the structure's
  /// linear stiffness has just been computed and found regular (the map's indices, M49): a
  /// singular unloaded tangent is then still refused, and named when the linear test agrees.
  bool check_mobility = true;
  /// Follow the wrench on past itself, to this multiple of it (>= 1; the critical-load and
  /// linear-valid-load indices, M50, M51): the load factor 1 is always a step's end (its
  /// equilibrium is one of `steps`, reached exactly as without the extension), and beyond it the
  /// largest step grows to final_load_factor / load_steps (doubling after each success, halved
  /// by the path control where the path bends). The budget, the halvings and the smallest step
  /// stay those of the wrench.
  double final_load_factor = 1.0;
  /// A quantity watched along the path (empty: none), a function of an equilibrium's load
  /// factor and of its output's (dp; phi): the first load factor where it turns positive is
  /// located by bisection between the last accepted equilibrium where it is not and the first
  /// where it is, each midpoint solved from the last one below (Newton, no path control), until
  /// the bracket is within watch_tolerance of its upper end (NonlinearSolution::watch_crossing).
  /// The path itself goes on from the accepted equilibrium, unchanged (M51).
  std::function<double(double load_factor, const Vector6d& output_deflection)> watch;
  double watch_tolerance = 1e-3;
};

struct LoadStep {
  double load_factor = 0.0;  ///< fraction of the wrench applied
  int iterations = 0;        ///< Newton iterations to converge
  double residual = 0.0;     ///< final relative residual
  /// The output node's displacement and rotation vector (dp; phi) at the step's equilibrium.
  Vector6d output_deflection = Vector6d::Zero();
};

enum class NonlinearStatus {
  converged,    ///< the whole wrench is carried
  limit_point,  ///< the tangent lost positive definiteness at critical_load_factor
  diverged,     ///< Newton failed even with the smallest step
};

struct NonlinearSolution {
  NonlinearStatus status = NonlinearStatus::converged;
  /// Every node at the last equilibrium reached (the full load when converged).
  std::vector<NodeState> nodes;
  double load_factor = 0.0;  ///< the load factor of that equilibrium
  /// The output node's displacement and rotation vector there, (dp; phi), m and rad.
  Vector6d output_deflection = Vector6d::Zero();
  /// The tangent compliance at the output there (material plus geometric parts, every other node
  /// free to follow): dt = C dW for a small extra wrench dW (dt = (dp; dphi), spatial). At zero
  /// load it is the linear condensed compliance.
  Matrix6d tangent_compliance = Matrix6d::Zero();
  /// Its inverse, dW = K dt: empty when a joint holds the output rigidly in some direction (C is
  /// singular there and K infinite).
  std::optional<Matrix6d> tangent_stiffness;
  std::vector<LoadStep> steps;
  /// Where the tangent stopped being positive definite, as a fraction of the wrench.
  std::optional<double> critical_load_factor;
  /// With NonlinearOptions::watch: the largest load factor found where the watched quantity is
  /// not positive, below the first where it is (within watch_tolerance of it); empty when it
  /// stays not positive along the whole path followed.
  std::optional<double> watch_crossing;
  std::string message;  ///< what happened, for a report
  /// Newton iterations made (assemblies and factorisations), at most the budget.
  int newton_iterations = 0;
};

/// The budget of Newton iterations of one solution: max_total_iterations, or when 0
/// 10 * load_steps + 400 (M45).
int newton_iteration_budget(const NonlinearOptions& options);

/// The solver's work buffers (opaque), reusable from one call to the next: what depends only on
/// the structure's sparsity pattern (the Jacobian's layout, the orderings of its factorisations,
/// the linear model's) is computed once while it stays the same, so that solving many poses of
/// one robot only refactorises. The results are the same to the last bit as with new buffers.
/// One per thread.
class NonlinearData {
 public:
  NonlinearData();
  ~NonlinearData();
  NonlinearData(NonlinearData&&) noexcept;
  NonlinearData& operator=(NonlinearData&&) noexcept;

  struct Impl;
  Impl& impl() { return *impl_; }

 private:
  std::unique_ptr<Impl> impl_;
};

/// Follows `wrench` (F; M at the output node, global axes, N and N m) from zero. Throws
/// InvalidInput for bad options, a structure without exactly one output or a joint without a
/// large-motion law, SingularConfiguration when the unloaded structure is a mechanism.
NonlinearSolution solve_nonlinear(const Structure& structure, const Vector6d& wrench,
                                  const NonlinearOptions& options = {});

/// The same with the caller's work buffers (many structures of one topology: a map's poses).
NonlinearSolution solve_nonlinear(const Structure& structure, const Vector6d& wrench,
                                  const NonlinearOptions& options, NonlinearData& work);

/// How far a model's vector is from a reference one, relative to the reference's size:
/// |a - b| / |b|, which counts a difference of direction as well as of size, and
/// ||a| - |b|| / |b|, of size only (a linear deflection can be as long as the large-displacement
/// one and still point elsewhere). Both empty when |b| is zero and a is not (0 when a = b).
/// The commands and the validation report print both, named.
struct RelativeDifference {
  std::optional<double> direction_and_size;
  std::optional<double> size;
};
RelativeDifference relative_difference(const Vector3d& a, const Vector3d& b);

}  // namespace msa::engine
