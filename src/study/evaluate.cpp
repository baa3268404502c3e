// One design over the study's workspace (docs/design-studies.md, "Evaluation"): its robot's
// evaluation of the poses (StudyRobot::prepare), each pose measure reduced over the reachable,
// non-singular poses, the design properties, the constraints' margins.
#include <algorithm>
#include <cmath>
#include <limits>

#include "msa/constants.hpp"
#include "msa/errors.hpp"
#include "msa/robot/workspace_reduction.hpp"
#include "msa/study/study.hpp"

namespace msa::study {

namespace {
// Design properties: no aggregate.
const std::vector<std::pair<std::string, std::string>>& design_properties() {
  static const std::vector<std::pair<std::string, std::string>> properties{
      {"mass", "kg"}, {"proximal-mass", "kg"}, {"distal-mass", "kg"}, {"reachable", "-"}};
  return properties;
}

double property_value(const RobotDesign& design, const std::string& name, double reachable) {
  const StudyRobot& robot = study_robot(design);
  const double proximal = robot.link_mass(design, true);
  const double distal = robot.link_mass(design, false);
  if (name == "mass") {
    return proximal + distal;
  }
  if (name == "proximal-mass") {
    return proximal;
  }
  if (name == "distal-mass") {
    return distal;
  }
  return reachable;
}

// The index of a pose measure and whether its worst value is its smallest.
struct PoseMeasureRef {
  const robot::PoseIndex* index = nullptr;  // nullptr: clearance
};

double pose_value(const PoseMeasureRef& ref, const robot::PoseResult& result, double clearance) {
  return ref.index == nullptr ? clearance : ref.index->value(result);
}

PoseMeasureRef pose_measure(const std::string& name) {
  return {name == "clearance" ? nullptr : robot::find_pose_index(name)};
}

// A pose measure, the sense of its worst value, and its reduction over the usable poses.
struct MeasureReduction {
  const Measure* measure = nullptr;
  PoseMeasureRef ref;
  robot::WorkspaceReduction reduction;

  double value() {
    switch (measure->over) {
      case Aggregate::min:
        return reduction.min();
      case Aggregate::max:
        return reduction.max();
      case Aggregate::mean:
        return reduction.mean();
      case Aggregate::quantile:
        return reduction.quantile(measure->quantile);
      case Aggregate::none:
        break;
    }
    return kNaN;
  }
};

// The objectives' then the constraints' pose measures, each with the sense of its worst value.
std::vector<MeasureReduction> pose_reductions(const Study& study) {
  std::vector<MeasureReduction> reductions;
  const auto add = [&](const Measure& m, bool worst_is_smallest) {
    if (is_pose_measure(m.index)) {
      reductions.push_back(
          {&m, pose_measure(m.index),
           robot::WorkspaceReduction(worst_is_smallest, m.over == Aggregate::quantile)});
    }
  };
  for (const Objective& o : study.objectives) {
    add(o.measure, o.maximize);
  }
  for (const Constraint& c : study.constraints) {
    add(c.measure, c.min.has_value());
  }
  return reductions;
}

Evaluation evaluate_in_mode(const Study& study, const RobotDesign& design,
                            const PoseEvaluator& evaluate, const WorkingMode& mode,
                            const ClearanceFunction& clearance, EvaluationBuffers& buffers) {
  Evaluation e;
  e.valid = true;
  e.mode = mode;
  const std::vector<robot::Pose>& poses = study.workspace.poses;
  std::vector<MeasureReduction> reductions = pose_reductions(study);
  std::size_t ok = 0;
  robot::evaluate_workspace_in_chunks(
      poses, buffers.chunk, buffers.results,
      [&](const std::vector<robot::Pose>& chunk, std::vector<robot::PoseResult>& results) {
        evaluate(mode, chunk, results);
      },
      [&](std::size_t first, const std::vector<robot::Pose>& chunk,
          const std::vector<robot::PoseResult>& results) {
        for (std::size_t k = 0; k < chunk.size(); ++k) {
          const robot::PoseResult& r = results[k];
          const bool usable = r.status == robot::PoseStatus::ok;
          if (!usable && !robot::load_not_carried(r.status)) {
            continue;
          }
          ok += usable ? 1 : 0;
          const double clearance_value = usable && clearance ? clearance(chunk[k], r) : kNaN;
          // Each measure over the poses it is given at: every one at the usable poses, the load
          // limits also at those whose structure does not carry the wrench (M50, M51).
          for (MeasureReduction& m : reductions) {
            if (m.ref.index == nullptr ? usable : robot::index_defined(*m.ref.index, r.status)) {
              m.reduction.add(pose_value(m.ref, r, clearance_value), first + k);
            }
          }
        }
      });
  e.reachable = poses.empty() ? 0.0 : static_cast<double>(ok) / static_cast<double>(poses.size());
  if (!reductions.empty() && reductions.front().reduction.count() > 0) {
    // Where the first pose measure (of the objectives, else of the constraints) is worst.
    e.worst_pose = poses[reductions.front().reduction.worst_pose()];
  }
  std::size_t next_reduction = 0;
  const auto measure_value = [&](const Measure& m, bool) {
    if (!is_pose_measure(m.index)) {
      return property_value(design, m.index, e.reachable);
    }
    MeasureReduction& reduction = reductions[next_reduction++];
    return reduction.reduction.count() == 0 ? kNaN : reduction.value();
  };

  for (const Objective& objective : study.objectives) {
    e.objectives.push_back(measure_value(objective.measure, objective.maximize));
  }
  e.feasible = true;
  for (std::size_t c = 0; c < study.constraints.size(); ++c) {
    const Constraint& constraint = study.constraints[c];
    const double value = measure_value(constraint.measure, constraint.min.has_value());
    double margin = std::numeric_limits<double>::infinity();
    double relative = 0.0;
    const auto add = [&](double limit, double signed_margin) {
      margin = std::min(margin, signed_margin);
      const double scale = std::abs(limit) > 0.0 ? std::abs(limit) : 1.0;
      relative += std::max(0.0, -signed_margin) / scale;
    };
    if (constraint.min) {
      add(*constraint.min, value - *constraint.min);
    }
    if (constraint.max) {
      add(*constraint.max, *constraint.max - value);
    }
    e.constraints.push_back(value);
    e.margins.push_back(std::isnan(value) ? kNaN : margin);
    if (std::isnan(value) || margin < 0.0) {
      e.feasible = false;
      e.violation += std::isnan(value) ? 1.0 : relative;
      if (e.violated < 0) {
        e.violated = static_cast<int>(c);
      }
    }
  }
  for (const double value : e.objectives) {
    if (std::isnan(value)) {
      e.feasible = false;
      e.violation += 1.0;
    }
  }
  return e;
}

}  // namespace

std::vector<std::string> measure_names() {
  std::vector<std::string> names;
  for (const robot::PoseIndex& index : robot::pose_indices()) {
    names.push_back(index.name);
  }
  names.push_back("clearance");
  for (const auto& [name, unit] : design_properties()) {
    names.push_back(name);
  }
  return names;
}

bool is_pose_measure(const std::string& index) {
  return index == "clearance" || robot::find_pose_index(index) != nullptr;
}

bool is_known_measure(const std::string& index) {
  const std::vector<std::string> names = measure_names();
  return std::find(names.begin(), names.end(), index) != names.end();
}

std::string Measure::name() const {
  switch (over) {
    case Aggregate::none:
      return index;
    case Aggregate::min:
      return index + ":min";
    case Aggregate::mean:
      return index + ":mean";
    case Aggregate::max:
      return index + ":max";
    case Aggregate::quantile: {
      const double percent = quantile * 100.0;
      std::string digits = format_value(percent);
      return index + ":q" + digits;
    }
  }
  return index;
}

std::string Measure::unit() const {
  if (index == "clearance") {
    return "m";
  }
  if (const robot::PoseIndex* pose = robot::find_pose_index(index)) {
    return pose->unit;
  }
  for (const auto& [name, unit] : design_properties()) {
    if (name == index) {
      return unit;
    }
  }
  return "-";
}

robot::Pose worst_pose_as_written(const Study& study, const Evaluation& e) {
  const robot::PoseCoordinates& coordinates = pose_coordinates(study.robot(), study.bases.front());
  if (e.worst_pose.size() != coordinates.count) {
    return robot::Pose::Constant(coordinates.count, kNaN);
  }
  return pose_as_written(coordinates, e.worst_pose);
}

std::vector<Violation> violations(const Study& study, const Evaluation& e) {
  std::vector<Violation> found;
  for (std::size_t k = 0; e.valid && k < study.constraints.size() && k < e.margins.size(); ++k) {
    if (e.margins[k] >= 0.0) {  // met (a NaN margin is an undefined value: not met)
      continue;
    }
    const Constraint& c = study.constraints[k];
    const double value = e.constraints[k];
    // The limit missed: the min when the value is below it (or undefined and there is a min).
    const bool minimum = c.min.has_value() && !(c.max && value > *c.max);
    found.push_back({k, value, minimum ? *c.min : *c.max, minimum});
  }
  return found;
}

bool better(const Study& study, const Evaluation& a, const Evaluation& b) {
  if (a.valid != b.valid) {
    return a.valid;
  }
  if (a.feasible != b.feasible) {
    return a.feasible;
  }
  if (a.violation != b.violation) {
    return a.violation < b.violation;
  }
  if (study.objectives.empty() || a.objectives.empty() || b.objectives.empty()) {
    return false;
  }
  const double fa = a.objectives[0], fb = b.objectives[0];
  if (std::isnan(fb)) {
    return !std::isnan(fa);
  }
  if (std::isnan(fa)) {
    return false;
  }
  return study.objectives[0].maximize ? fa > fb : fa < fb;
}

Evaluation evaluate_design(const Study& study, const RobotDesign& design, int threads,
                           EvaluationBuffers& buffers) {
  return evaluate_design(study, design, study.mode, threads, buffers);
}

Evaluation evaluate_design(const Study& study, const RobotDesign& design,
                           const std::optional<WorkingMode>& mode, int threads,
                           EvaluationBuffers& buffers) {
  const StudyRobot& robot = study_robot(design);
  robot::BatchRequest request;
  request.theta = true;
  request.point = study.at_tool_point ? robot.tool_point(design) : Vector3d::Zero();
  request.singularity_threshold = study.singularity_threshold;
  request.wrench = study.wrench;
  request.wrench_frame = study.wrench_frame;
  request.linear_tolerance = study.linear_tolerance;
  bool with_clearance = false;
  const auto need = [&](const Measure& m) {
    if (m.index == "clearance") {
      with_clearance = true;
    } else if (const robot::PoseIndex* index = robot::find_pose_index(m.index)) {
      robot::request_index(request, *index);
    }
  };
  for (const Objective& o : study.objectives) {
    need(o.measure);
  }
  for (const Constraint& c : study.constraints) {
    need(c.measure);
  }
  const PoseEvaluator evaluate = robot.prepare(design, request, threads);
  // The study reader refuses `clearance` for a robot without it.
  const ClearanceFunction clearance =
      with_clearance && robot.has_clearance ? robot.clearance(design) : ClearanceFunction();
  if (mode) {
    return evaluate_in_mode(study, design, evaluate, *mode, clearance, buffers);
  }
  Evaluation best;
  bool first = true;
  for (const WorkingMode& each : robot.working_modes(design)) {
    Evaluation e = evaluate_in_mode(study, design, evaluate, each, clearance, buffers);
    if (first || better(study, e, best)) {
      best = std::move(e);
      first = false;
    }
  }
  return best;
}

RobotDesign make_design(const Study& study, std::size_t combination, const std::vector<double>& x) {
  RobotDesign design = study.bases.at(combination);
  for (std::size_t i = 0; i < study.variables.size(); ++i) {
    study.variables[i].key->set(design, from_file_units(*study.variables[i].key, x.at(i)));
  }
  study_robot(design).check(design);
  return design;
}

}  // namespace msa::study
