// One design over the study's workspace (docs/design-studies.md, "Evaluation"): the batch
// kernel's poses, each pose measure reduced over the reachable, non-singular poses, the design
// properties, the constraints' margins.
#include <algorithm>
#include <cmath>
#include <limits>

#include "msa/constants.hpp"
#include "msa/errors.hpp"
#include "msa/spm/clearance.hpp"
#include "msa/study/study.hpp"

namespace msa::study {

namespace {
// Design properties: no aggregate.
const std::vector<std::pair<std::string, std::string>>& design_properties() {
  static const std::vector<std::pair<std::string, std::string>> properties{
      {"mass", "kg"}, {"proximal-mass", "kg"}, {"distal-mass", "kg"}, {"reachable", "-"}};
  return properties;
}

// The mass of one curved link: density times section area times arc length R alpha (kg).
double link_mass(const spm::LinkDesign& link, double arc_angle) {
  return link.material.density * link.section.area * link.radius * arc_angle;
}

double property_value(const spm::Design& design, const std::string& name, double reachable) {
  const double proximal = design.legs * link_mass(design.proximal, design.alpha1);
  const double distal = design.legs * link_mass(design.distal, design.alpha2);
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

// Linear interpolation between order statistics (numpy's default "linear" method), so that a
// user can recompute any qNN from the pose values.
double quantile_of(std::vector<double>& values, double q) {
  std::sort(values.begin(), values.end());
  const double position = q * static_cast<double>(values.size() - 1);
  const std::size_t below = static_cast<std::size_t>(std::floor(position));
  const std::size_t above = std::min(values.size() - 1, below + 1);
  const double fraction = position - static_cast<double>(below);
  return values[below] + fraction * (values[above] - values[below]);
}

// The index of a pose measure and whether its worst value is its smallest.
struct PoseMeasureRef {
  const spm::PoseIndex* index = nullptr;  // nullptr: clearance
};

double pose_value(const PoseMeasureRef& ref, const spm::PoseResult& result, double clearance) {
  return ref.index == nullptr ? clearance : ref.index->value(result);
}

PoseMeasureRef pose_measure(const std::string& name) {
  return {name == "clearance" ? nullptr : spm::find_pose_index(name)};
}

Evaluation evaluate_in_mode(const Study& study, const spm::Design& design,
                            const spm::BatchPlan& plan, const spm::WorkingMode& mode,
                            const spm::BatchRequest& request, const spm::ClearancePlan* clearance,
                            int threads, EvaluationBuffers& buffers) {
  Evaluation e;
  e.valid = true;
  e.mode = mode;
  const std::vector<Vector3d>& poses = study.workspace.zyx;
  spm::evaluate_batch(plan, poses, mode, request, threads, buffers.results);
  std::size_t ok = 0;
  buffers.clearance.assign(poses.size(), kNaN);
  for (std::size_t k = 0; k < poses.size(); ++k) {
    const spm::PoseResult& r = buffers.results[k];
    if (r.status != spm::PoseStatus::ok) {
      continue;
    }
    ++ok;
    if (clearance != nullptr) {
      const Matrix3d Q = spm::orientation_from_zyx(poses[k](0), poses[k](1), poses[k](2));
      buffers.clearance[k] = spm::link_clearance(*clearance, Q, r.theta).distance;
    }
  }
  e.reachable = poses.empty() ? 0.0 : static_cast<double>(ok) / static_cast<double>(poses.size());

  // A measure's value; for the first pose measure of the objectives (else constraints) also
  // where it is worst.
  bool worst_found = false;
  const auto measure_value = [&](const Measure& m, bool worst_is_smallest) {
    if (!is_pose_measure(m.index)) {
      return property_value(design, m.index, e.reachable);
    }
    if (ok == 0) {
      return kNaN;
    }
    const PoseMeasureRef ref = pose_measure(m.index);
    std::vector<double>& values = buffers.values;
    values.clear();
    double worst = worst_is_smallest ? std::numeric_limits<double>::infinity()
                                     : -std::numeric_limits<double>::infinity();
    std::size_t worst_pose = 0;
    for (std::size_t k = 0; k < poses.size(); ++k) {
      if (buffers.results[k].status != spm::PoseStatus::ok) {
        continue;
      }
      const double v = pose_value(ref, buffers.results[k], buffers.clearance[k]);
      values.push_back(v);
      if (worst_is_smallest ? v < worst : v > worst) {
        worst = v;
        worst_pose = k;
      }
    }
    if (!worst_found) {
      worst_found = true;
      e.worst_pose = poses[worst_pose];
    }
    switch (m.over) {
      case Aggregate::min:
        return *std::min_element(values.begin(), values.end());
      case Aggregate::max:
        return *std::max_element(values.begin(), values.end());
      case Aggregate::mean: {
        double sum = 0.0;
        for (const double v : values) {
          sum += v;
        }
        return sum / static_cast<double>(values.size());
      }
      case Aggregate::quantile:
        return quantile_of(values, m.quantile);
      case Aggregate::none:
        break;
    }
    return kNaN;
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

std::vector<spm::WorkingMode> all_working_modes(int legs) {
  std::vector<spm::WorkingMode> modes;
  for (unsigned bits = 0; bits < (1u << legs); ++bits) {
    spm::WorkingMode mode(legs);
    for (int leg = 0; leg < legs; ++leg) {
      mode[leg] = (bits >> (legs - 1 - leg)) & 1u ? -1 : +1;
    }
    modes.push_back(mode);
  }
  return modes;
}

std::vector<std::string> measure_names() {
  std::vector<std::string> names;
  for (const spm::PoseIndex& index : spm::pose_indices()) {
    names.push_back(index.name);
  }
  names.push_back("clearance");
  for (const auto& [name, unit] : design_properties()) {
    names.push_back(name);
  }
  return names;
}

bool is_pose_measure(const std::string& index) {
  return index == "clearance" || spm::find_pose_index(index) != nullptr;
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
  if (const spm::PoseIndex* pose = spm::find_pose_index(index)) {
    return pose->unit;
  }
  for (const auto& [name, unit] : design_properties()) {
    if (name == index) {
      return unit;
    }
  }
  return "-";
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

Evaluation evaluate_design(const Study& study, const spm::Design& design, int threads,
                           EvaluationBuffers& buffers) {
  return evaluate_design(study, design, study.mode, threads, buffers);
}

Evaluation evaluate_design(const Study& study, const spm::Design& design,
                           const std::optional<spm::WorkingMode>& mode, int threads,
                           EvaluationBuffers& buffers) {
  spm::BatchRequest request;
  request.theta = true;
  request.point = study.at_tool_point ? design.tool_point : Vector3d::Zero();
  request.singularity_threshold = study.singularity_threshold;
  request.wrench = study.wrench;
  bool with_clearance = false;
  const auto need = [&](const Measure& m) {
    if (m.index == "clearance") {
      with_clearance = true;
    } else if (const spm::PoseIndex* index = spm::find_pose_index(m.index)) {
      spm::request_index(request, *index);
    }
  };
  for (const Objective& o : study.objectives) {
    need(o.measure);
  }
  for (const Constraint& c : study.constraints) {
    need(c.measure);
  }
  const spm::BatchPlan plan = spm::make_batch_plan(design);
  std::optional<spm::ClearancePlan> clearance;
  if (with_clearance) {
    clearance = spm::make_clearance_plan(design);
  }
  const spm::ClearancePlan* clearance_plan = clearance ? &*clearance : nullptr;
  if (mode) {
    return evaluate_in_mode(study, design, plan, *mode, request, clearance_plan, threads, buffers);
  }
  Evaluation best;
  bool first = true;
  for (const spm::WorkingMode& each : all_working_modes(design.legs)) {
    Evaluation e =
        evaluate_in_mode(study, design, plan, each, request, clearance_plan, threads, buffers);
    if (first || better(study, e, best)) {
      best = std::move(e);
      first = false;
    }
  }
  return best;
}

spm::Design make_design(const Study& study, std::size_t combination, const std::vector<double>& x) {
  spm::Design design = study.bases.at(combination);
  for (std::size_t i = 0; i < study.variables.size(); ++i) {
    study.variables[i].key->set(design, from_file_units(*study.variables[i].key, x.at(i)));
  }
  spm::check_design_ranges(design);
  spm::validate_design(design);
  return design;
}

}  // namespace msa::study
