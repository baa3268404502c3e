// The generic parallel robot (`robot: parallel`) in design studies (docs/parallel-robot.md,
// "Design studies"): its design keys are the file's (its parameters, its sections' and materials'
// fields, its actuators' stiffnesses), a change re-reads the design from the kept document, the
// pose coordinates are the file's, the only working mode is the reference assembly's, and
// parallel::evaluate_batch evaluates the workspace with one BatchPlan per design.
#include <cmath>
#include <limits>
#include <memory>

#include <yaml-cpp/yaml.h>

#include "msa/errors.hpp"
#include "msa/io/input_file.hpp"
#include "msa/io/parallel_design_yaml.hpp"
#include "msa/parallel/batch.hpp"
#include "msa/study/study.hpp"

namespace msa::study {

namespace {

const ParallelStudyDesign& parallel_of(const RobotDesign& design) {
  return std::get<ParallelStudyDesign>(design);
}

// Re-reads the design from its document with the study's values.
void reread(ParallelStudyDesign& d) {
  std::vector<io::ParallelDesignValue> values;
  parallel::Design design =
      io::read_parallel_design_document(*d.document, d.source, d.changed, &values);
  d.name = design.name;
  d.coordinates = parallel::pose_coordinates(design.pose);
  d.design = std::make_shared<const parallel::Design>(std::move(design));
  d.values = std::move(values);
}

// The design's keys: each reads its value in `values` and sets it by re-reading the design.
std::shared_ptr<const std::vector<DesignKey>> keys_for(
    const std::vector<io::ParallelDesignValue>& values) {
  auto keys = std::make_shared<std::vector<DesignKey>>();
  for (const io::ParallelDesignValue& value : values) {
    const std::string key = value.key;
    const io::QuantityKind kind = value.kind;
    keys->push_back({key, kind,
                     [key](const RobotDesign& d) {
                       for (const io::ParallelDesignValue& v : parallel_of(d).values) {
                         if (v.key == key) {
                           return v.value;
                         }
                       }
                       return std::numeric_limits<double>::quiet_NaN();
                     },
                     [key, kind](RobotDesign& d, double v) {
                       ParallelStudyDesign& p = std::get<ParallelStudyDesign>(d);
                       bool given = false;
                       for (io::ParallelDesignValue& changed : p.changed) {
                         if (changed.key == key) {
                           changed.value = v;
                           given = true;
                         }
                       }
                       if (!given) {
                         p.changed.push_back({key, kind, v});
                       }
                       try {
                         reread(p);
                       } catch (const io::DesignFileError& error) {
                         throw InvalidInput(
                             key,
                             std::string("a value giving a valid design (") + error.what() + ")",
                             format_value(v));
                       }
                     }});
  }
  return keys;
}

WorkingMode reference_mode(const RobotDesign& d) {
  return WorkingMode(parallel_of(d).design->legs.size(), 1);
}

}  // namespace

StudyRobot parallel_study_robot() {
  StudyRobot robot;
  robot.name = io::kParallelRobotName;
  robot.design_coordinates = [](const RobotDesign& d) -> const robot::PoseCoordinates& {
    return parallel_of(d).coordinates;
  };
  robot.design_keys = [](const RobotDesign& d) -> const std::vector<DesignKey>& {
    return *parallel_of(d).keys;
  };
  robot.output_point = "the platform point P";
  robot.no_tool_point = "a parallel robot's loads and indices are at its platform point P";
  robot.no_clearance = "the clearance of links is a measure of the spherical robot only";
  robot.no_large_displacement =
      "the large-displacement indices are not available in studies of a parallel robot yet";
  robot.read = [](const YAML::Node& root, const std::string& source,
                  std::vector<std::string>*) -> RobotDesign {
    ParallelStudyDesign d;
    d.document = std::make_shared<const YAML::Node>(YAML::Clone(root));
    d.source = source;
    reread(d);
    d.keys = keys_for(d.values);
    return d;
  };
  robot.to_yaml = [](const RobotDesign& d) {
    const ParallelStudyDesign& p = parallel_of(d);
    return io::parallel_design_to_yaml(*p.document, p.changed);
  };
  // Every value was checked when the design was read (a key's set re-reads it).
  robot.check = [](const RobotDesign&) {};
  robot.default_mode = reference_mode;
  robot.set_mode = [](RobotDesign&, const WorkingMode&) {};
  robot.working_modes = [](const RobotDesign& d) {
    return std::vector<WorkingMode>{reference_mode(d)};
  };
  robot.parse_mode = [](const RobotDesign& d,
                        const std::string& text) -> std::optional<WorkingMode> {
    if (text == to_string(reference_mode(d))) {
      return reference_mode(d);
    }
    return std::nullopt;
  };
  // Proximal: each leg's first beam or arc from the base (a Delta's arm); distal: the others (its
  // parallelogram's rods). Density x area x length of each (ElementInfo::mass).
  robot.link_mass = [](const RobotDesign& d, bool proximal) {
    const parallel::Design& design = *parallel_of(d).design;
    double mass = 0.0;
    for (const parallel::Leg& leg : design.legs) {
      bool first = true;
      for (const int e : leg.elements) {
        const parallel::ElementInfo& info = design.elements[static_cast<std::size_t>(e)];
        if (info.type != "beam" && info.type != "arc") {
          continue;
        }
        mass += first == proximal ? info.mass : 0.0;
        first = false;
      }
    }
    return mass;
  };
  robot.tool_point = [](const RobotDesign&) { return Vector3d::Zero().eval(); };
  robot.prepare = [](const RobotDesign& d, const robot::BatchRequest& request,
                     int threads) -> PoseEvaluator {
    auto plan = std::make_shared<const parallel::BatchPlan>(
        parallel::make_batch_plan(*parallel_of(d).design));
    return [plan, request, threads](const WorkingMode&, const std::vector<robot::Pose>& poses,
                                    std::vector<robot::PoseResult>& results) {
      parallel::evaluate_batch(*plan, poses, request, threads, results);
    };
  };
  return robot;
}

}  // namespace msa::study
