#pragma once
/// @file
/// Design studies (docs/design-studies.md): which geometry, working mode and actuation to build.
/// A Study is an immutable description (base designs, workspace, variables, objectives,
/// constraints); evaluate_design() measures one design over the workspace with its robot's
/// evaluation of many poses (the spherical robot's batch kernel, docs/model.md, M23; the planar
/// robot's planar::evaluate_batch), sweep() and optimize() explore the variables. The robot is the
/// base design's (msa/study/robot.hpp). Results never depend on the thread count: designs are
/// independent and each is evaluated in a fixed order.

#include <cstdint>
#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "msa/io/quantity.hpp"
#include "msa/robot/pose_grid.hpp"
#include "msa/robot/pose_indices.hpp"
#include "msa/spm/kinematics.hpp"
#include "msa/study/robot.hpp"

namespace msa::study {

/// How a pose index is reduced over the workspace's reachable, non-singular poses.
enum class Aggregate { none, min, mean, max, quantile };

/// A quantity of a design: a pose index (robot::pose_indices(), or `clearance`) reduced over the
/// workspace, or a design property (`mass`, `proximal-mass`, `distal-mass`: kg; `reachable`: the
/// fraction of the workspace's poses that are reachable and not singular), which has no
/// aggregate.
struct Measure {
  std::string index;
  Aggregate over = Aggregate::none;
  double quantile = 0.0;  ///< in [0, 1] for Aggregate::quantile ("q10" is 0.10)
  /// "INDEX:OVER" (e.g. "effective-rot-stiffness:min", "deflection:q95") or "INDEX".
  std::string name() const;
  /// The unit of the value ("N m/rad", "kg", "-").
  std::string unit() const;
};

/// The names a Measure's index may take, in the documented order, for messages.
std::vector<std::string> measure_names();
/// Whether `index` is a pose index (needs an aggregate) rather than a design property.
bool is_pose_measure(const std::string& index);
/// Whether `index` is known.
bool is_known_measure(const std::string& index);

struct Objective {
  Measure measure;
  bool maximize = true;
};

/// value >= min and/or value <= max (the measure's unit).
struct Constraint {
  Measure measure;
  std::optional<double> min, max;
};

/// A continuous variable: a design key between bounds, in the design file's units (deg for
/// angles, SI otherwise): the values a user reads in designs.csv, exactly (a grid's 60 deg is
/// 60, not 59.99999999999999).
struct Variable {
  const DesignKey* key = nullptr;
  double lower = 0.0, upper = 0.0;
};

/// A discrete choice: a design-file key and its alternatives as written (YAML flow text).
struct Choice {
  std::string key;
  std::vector<std::string> labels;
};

/// The poses over which designs are measured, in the coordinates of the study's robot
/// (StudyRobot::coordinates: the spherical robot's Z, Y, X; the planar robot's x, y, phi).
struct Workspace {
  std::string kind;                   ///< "preset", "grid" or "poses"
  std::string spec;                   ///< the preset name, grid spec or poses file as written
  std::vector<robot::GridAxis> grid;  ///< preset and grid
  /// The fixed coordinates of a grid, as written (deg for angles, m for lengths).
  robot::Pose at = robot::Pose::Zero(3);
  std::vector<robot::Pose> poses;    ///< every pose, SI (rad, m; a grid in row-major order)
  std::vector<robot::Pose> written;  ///< `poses`: as read (deg for angles, m for lengths)
};

struct SweepSettings {
  enum class Method { grid, lhs };
  Method method = Method::grid;
  int points = 5;             ///< grid: values per variable
  std::size_t samples = 100;  ///< lhs
  std::uint64_t seed = 1;     ///< lhs
};

struct OptimizeSettings {
  std::uint64_t seed = 1;
  std::size_t evaluations = 2000;  ///< the whole budget, split over the combinations
  int population = 48;             ///< several objectives (NSGA-II): a multiple of 4
};

/// The largest number of designs a sweep may ask for (points^variables x combinations, or
/// samples x combinations): a bound of its time (docs/reliability.md, "Bounds").
constexpr std::size_t kMaxSweepDesigns = 1000000;
/// The range of an optimisation's budget (`optimize.evaluations`, `--evaluations`). Every design
/// evaluated is kept for evaluations.csv and the front (about 0.6 kB each): the upper bound
/// bounds the memory.
constexpr std::size_t kMinEvaluations = 10;
constexpr std::size_t kMaxEvaluations = 100000;
/// The largest seed (sweep and optimize): NLopt and pagmo2 take 32-bit seeds.
constexpr std::uint64_t kMaxSeed = 4294967295u;

struct Study {
  std::string name;    ///< from the study file's name
  std::string source;  ///< the study file, for messages
  std::vector<Choice> choices;
  /// One base design per combination of the choices' alternatives, in odometer order (the last
  /// choice varies fastest); a single one without choices. All of one robot.
  std::vector<RobotDesign> bases;
  std::vector<std::vector<int>> combinations;  ///< the alternative of each choice, per base
  std::vector<Variable> variables;
  Workspace workspace;
  std::optional<WorkingMode> mode;  ///< empty: `any`, the best single mode of each design
  std::vector<Objective> objectives;
  std::vector<Constraint> constraints;
  Vector6d wrench = Vector6d::Zero();  ///< for the `deflection` index: N, N m at the point
  /// The axes of `wrench` (the study key wrench_frame: base, the default, or platform).
  robot::WrenchFrame wrench_frame = robot::WrenchFrame::base;
  bool at_tool_point = false;  ///< indices, wrench and deflection at the tool point
  double singularity_threshold = 1e-6;
  /// linear-valid-load's limit on linear-error (M51), the study key linear_tolerance.
  double linear_tolerance = 0.05;
  SweepSettings sweep;
  OptimizeSettings optimize;
  /// The study as one self-contained study file (io: study_to_yaml).
  std::string document;

  /// The robot of the base designs.
  const StudyRobot& robot() const { return study_robot(bases.front()); }
};

/// The design of combination `combination` with the variables at `x` (file units). Throws
/// InvalidInput naming the key when the values make an invalid design (the robot's
/// validate_design and the design file's ranges).
RobotDesign make_design(const Study& study, std::size_t combination, const std::vector<double>& x);

/// One design measured over the workspace.
struct Evaluation {
  bool valid = false;  ///< false: the variables made an invalid design (`error` says why)
  std::string error;
  WorkingMode mode;
  /// In the measures' units; NaN when undefined (no pose reachable for a pose measure).
  std::vector<double> objectives, constraints;
  /// constraint value - min, or max - value (the smaller of both): >= 0 when met; NaN undefined.
  std::vector<double> margins;
  bool feasible = false;
  int violated = -1;       ///< the first constraint not met, -1 none
  double violation = 0.0;  ///< sum of the relative violations (ranks infeasible designs)
  double reachable = 0.0;  ///< fraction of the poses reachable and not singular
  /// The pose (the robot's coordinates, SI) where the first objective's index is worst (no
  /// coordinates without one: worst_pose_as_written gives NaNs then).
  robot::Pose worst_pose;
};

/// A constraint a design does not meet (issue 27, item 9): its index in Study::constraints, its
/// value in the measure's unit (NaN: undefined, e.g. no usable pose) and the limit it misses.
struct Violation {
  std::size_t constraint = 0;
  double value = 0.0;
  double limit = 0.0;
  bool minimum = true;  ///< the limit is the constraint's min (else its max)
};
/// e.worst_pose as files write it (pose_as_written), one value per coordinate of the study's
/// robot; NaN ones without a worst pose (an invalid design, no usable pose).
robot::Pose worst_pose_as_written(const Study& study, const Evaluation& e);

/// Every constraint `e` does not meet, in the study's order: empty for a feasible design and for
/// an invalid one (which has no values).
std::vector<Violation> violations(const Study& study, const Evaluation& e);

/// Work buffers of evaluate_design, one per thread.
struct EvaluationBuffers {
  std::vector<robot::Pose> chunk;          ///< the poses of one chunk of the workspace
  std::vector<robot::PoseResult> results;  ///< their results
};

/// Measures `design` over the study's workspace in the study's mode (or in every mode, keeping
/// the best: feasible first, then the smallest violation, then the first objective). `threads`
/// for the poses (results are the same for any count).
Evaluation evaluate_design(const Study& study, const RobotDesign& design, int threads,
                           EvaluationBuffers& buffers);

/// The same in the given mode, or in every mode when empty.
Evaluation evaluate_design(const Study& study, const RobotDesign& design,
                           const std::optional<WorkingMode>& mode, int threads,
                           EvaluationBuffers& buffers);

/// Every working mode of a spherical robot of `legs` legs (at most 8), "+++" first, the last
/// leg's sign fastest.
std::vector<spm::WorkingMode> all_working_modes(int legs);

/// Whether evaluation a is better than b for the study (feasible first, then the smaller
/// violation, then the first objective).
bool better(const Study& study, const Evaluation& a, const Evaluation& b);

/// A design of a sweep or an optimisation and its evaluation.
struct DesignRecord {
  std::size_t combination = 0;
  std::vector<double> x;  ///< the variables, in the design file's units
  Evaluation evaluation;
};

/// The number of designs of the study's sweep (points times combinations).
std::size_t sweep_size(const Study& study);
/// The variables of sweep design k (the combination varies slowest): a full-factorial grid or a
/// Latin hypercube drawn from the seed.
DesignRecord sweep_design(const Study& study, std::size_t k);
/// Evaluates sweep designs [first, last) on `threads` threads (designs split in fixed blocks).
/// `progress` (if set) is called from the calling thread with the number done.
std::vector<DesignRecord> sweep(const Study& study, std::size_t first, std::size_t last,
                                int threads, const std::function<void(std::size_t)>& progress = {});
/// The unit-cube values of the study's Latin hypercube (samples x variables, row-major; empty for
/// a grid): computed once, then given to sweep() block after block.
std::vector<double> sweep_hypercube(const Study& study);
/// sweep() with the study's hypercube computed beforehand.
std::vector<DesignRecord> sweep(const Study& study, std::size_t first, std::size_t last,
                                int threads, const std::function<void(std::size_t)>& progress,
                                const std::vector<double>& hypercube);

struct ConvergencePoint {
  std::size_t evaluations = 0;
  double best = 0.0;  ///< the best feasible objective so far (one objective), or the front size
  /// Several objectives: the front's hypervolume in the normalised objectives of
  /// OptimizeResult::hypervolume_ideal/nadir (reference point kHypervolumeReference in each);
  /// NaN before the first feasible design or with more than three objectives.
  double hypervolume = std::numeric_limits<double>::quiet_NaN();
  /// Several objectives: the best feasible value of each objective so far (file units, SI);
  /// empty for one objective or before the first feasible design.
  std::vector<double> best_objectives;
};

/// The hypervolume's reference point, the same in each normalised objective (0 at the final
/// front's best value, 1 at its worst): 10 % beyond the final front's nadir, so that its ends
/// count (a reference at the nadir itself gives them no volume).
constexpr double kHypervolumeReference = 1.1;

struct OptimizeResult {
  bool feasible = false;
  DesignRecord best;  ///< the optimum (one objective) or the front's compromise (several)
  RobotDesign best_design;
  std::vector<DesignRecord> pareto;  ///< several objectives: the feasible non-dominated designs
  std::vector<DesignRecord> all;     ///< every design evaluated, in order
  std::vector<ConvergencePoint> history;
  /// Several objectives: the final front's best and worst of each objective (minimised, signed:
  /// -value for a maximised one), which normalise the history's hypervolume.
  std::vector<double> hypervolume_ideal, hypervolume_nadir;
  std::size_t evaluations = 0;  ///< designs evaluated: `all.size()`, never above the budget
  std::size_t population = 0;   ///< several objectives: NSGA-II's population
  std::string method;           ///< e.g. "DIRECT-L + COBYLA (NLopt)"
};

/// One objective: per combination (and per mode for `any`), NLopt's DIRECT-L on the penalised
/// objective, then COBYLA from its best point with the constraints; the best feasible design
/// evaluated wins. Several: pagmo2's NSGA-II over the variables and the combination; the
/// feasible non-dominated designs of every generation form the front. Deterministic for a seed
/// and any thread count.
OptimizeResult optimize(const Study& study, int threads,
                        const std::function<void(std::size_t)>& progress = {});

/// The smallest budget optimize() accepts for `study`: kMinEvaluations, and with one objective one
/// design for each subproblem (combination of the choices, times the working modes for `any`).
std::size_t minimum_evaluations(const Study& study);
/// "an evaluation budget in [N, 100000] ...": what optimize() expects, for messages.
std::string evaluations_expected(const Study& study);

/// The columns of designs.csv: each variable and choice by its key, `mode`, each objective and
/// constraint by its measure's name, then `margin:NAME` per constraint, `feasible`, `violated`,
/// `worst_` and each pose coordinate (the spherical robot's `worst_z`, `worst_y`, `worst_x` in deg;
/// the planar robot's `worst_x`, `worst_y` in m and `worst_phi` in deg), `error`.
std::vector<std::string> record_columns(const Study& study);
/// One row of designs.csv (variables in the design file's units: deg for angles, SI otherwise;
/// an undefined value is an empty field, never NaN).
std::vector<std::string> record_cells(const Study& study, const DesignRecord& record);

/// A value in the design file's units (deg for angles, SI otherwise).
double to_file_units(const DesignKey& key, double si);
/// A value in the design file's units to SI (rad for angles).
double from_file_units(const DesignKey& key, double value);

}  // namespace msa::study
