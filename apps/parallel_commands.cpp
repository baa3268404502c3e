// The generic parallel robot's handlers of the pose commands (docs/parallel-robot.md, "The
// command line"): stiffness, deflection (linear and --nonlinear), ik, fk and mechanism on a
// design file with `robot: parallel`. The pose is --pose with the file's chosen coordinates
// (m and deg), the file's reference assembly without it; the robot at the pose is a general
// structure (msa::parallel::structure_at), reported as a mechanism file's is.
#include <array>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>

#include "mechanism_commands.hpp"
#include "msa/constants.hpp"
#include "msa/io/parallel_design_yaml.hpp"
#include "msa/io/quantity.hpp"
#include "msa/io/structure_writer.hpp"
#include "msa/parallel/batch.hpp"
#include "msa/parallel/kinematics.hpp"
#include "msa/sys/output_files.hpp"
#include "msa/sys/text.hpp"
#include "robots.hpp"

namespace msa::cli {

// A named namespace, not an anonymous one: the unity build compiles this file with the other
// robots' handlers, whose helpers have the same names.
namespace parallel_handlers {
constexpr const char* kParallel = "parallel";

// A coordinate or an actuator's value as written: m for lengths, deg for angles.
double as_written(double si, bool angle) {
  return angle ? si / kDegree : si;
}
const char* unit_of(bool angle) {
  return angle ? "deg" : "m";
}

// The other robots' flags, refused by name with what applies here.
void refuse_other_flags(const RobotRequest& request, const parallel::Design& design) {
  refuse_flag(request.pose.orientation, "--orientation", kParallel,
              "give the platform pose with --pose (the file's coordinates, m and deg)");
  refuse_flag(request.actuation, "--actuation", kParallel, "the file marks its actuated joints");
  if (request.point != "centre") {
    throw UsageError("--point tool: a parallel design has no tool point; loads act at P");
  }
  if (request.solver != "fast") {
    throw UsageError("--solver " + request.solver +
                     " does not apply to a parallel design: its stiffness is the general "
                     "structure model's");
  }
  const std::string reference(design.legs.size(), '+');
  if (!request.pose.mode.empty() && request.pose.mode != reference) {
    throw UsageError("--mode: a parallel design has only its reference assembly's working mode (" +
                     reference + "), got " + sys::quoted(request.pose.mode));
  }
}

std::string coordinate_list(const parallel::PoseSpecification& pose) {
  std::string names;
  for (parallel::Coordinate c : pose.chosen) {
    names += (names.empty() ? "" : ",") + parallel::to_string(c);
  }
  return names;
}

// A pose as written (m, deg) in SI.
parallel::Pose pose_in_si(const parallel::PoseSpecification& spec, parallel::Pose pose) {
  for (Eigen::Index k = 0; k < pose.size(); ++k) {
    if (parallel::is_angle(spec.chosen[static_cast<std::size_t>(k)])) {
      pose(k) *= kDegree;
    }
  }
  return pose;
}

// --pose C1,C2,...: the chosen coordinates in the file's order, m and deg; the reference
// assembly's when not given.
parallel::Pose parse_parallel_pose(const std::string& text,
                                   const parallel::PoseSpecification& spec) {
  const auto count = static_cast<Eigen::Index>(spec.chosen.size());
  parallel::Pose pose(count);
  if (text.empty()) {
    for (Eigen::Index k = 0; k < count; ++k) {
      pose(k) = spec.reference(static_cast<int>(spec.chosen[static_cast<std::size_t>(k)]));
    }
    return pose;
  }
  const std::vector<double> values =
      parse_number_list(text, static_cast<std::size_t>(count), "--pose",
                        coordinate_list(spec) + " (m for x, y, z; deg for roll, pitch, yaw)", 1e5);
  for (Eigen::Index k = 0; k < count; ++k) {
    const bool angle = parallel::is_angle(spec.chosen[static_cast<std::size_t>(k)]);
    pose(k) = values[static_cast<std::size_t>(k)];
    if (!angle && std::abs(pose(k)) > 1000.0) {
      throw UsageError("--pose: expected lengths within +-1000 m, got " + sys::quoted(text));
    }
  }
  return pose_in_si(spec, pose);
}

struct Loaded {
  parallel::Design design;
  parallel::KinematicModel model;
  parallel::Pose pose;
  double singularity_threshold = 0.0;  ///< --singularity-threshold
  /// The assembled pose's distances to singularity (M53), set by assemble.
  mutable robot::SingularityMeasures measures;
};

Loaded load(const RobotRequest& request) {
  Loaded loaded{io::parse_parallel_design(request.common.design_text(), request.common.design_path),
                {},
                {},
                0.0,
                {}};
  refuse_other_flags(request, loaded.design);
  loaded.model = parallel::kinematic_model(loaded.design);
  loaded.pose = parse_parallel_pose(request.planar_pose, loaded.design.pose);
  loaded.singularity_threshold = request.pose.singularity_threshold;
  return loaded;
}

// The inverse kinematics at the pose and its distances to singularity (M53): a pose nearer a
// singularity than --singularity-threshold is refused (exit status 3), as for the other robots.
parallel::Assembly assemble(const Loaded& loaded) {
  parallel::KinematicsWork work;
  parallel::Assembly assembly;
  try {
    assembly = parallel::inverse_kinematics(loaded.design, loaded.model, loaded.pose, work);
  } catch (const parallel::Unreachable& error) {
    throw PoseError(error.what());
  }
  loaded.measures =
      parallel::singularity_measures(parallel::make_batch_plan(loaded.design), assembly);
  const double threshold = loaded.singularity_threshold;
  if (loaded.measures.serial < threshold || loaded.measures.parallel < threshold) {
    throw PoseError("the pose " + parallel::describe_pose(loaded.design.pose, loaded.pose) +
                    " is singular: singularity measures serial " +
                    io::engineering(loaded.measures.serial) + ", parallel " +
                    io::engineering(loaded.measures.parallel) + " (below --singularity-threshold " +
                    io::engineering(threshold) + ")");
  }
  return assembly;
}

nlohmann::json full_pose_json(const parallel::FullPose& pose) {
  nlohmann::json out = nlohmann::json::object();
  for (int c = 0; c < parallel::kCoordinateCount; ++c) {
    const auto coordinate = static_cast<parallel::Coordinate>(c);
    const bool angle = parallel::is_angle(coordinate);
    out[parallel::to_string(coordinate) + (angle ? "_deg" : "_m")] =
        as_written(pose(c), angle) + 0.0;
  }
  return out;
}

nlohmann::json actuators_json(const parallel::Design& design, const parallel::Assembly& a) {
  nlohmann::json list = nlohmann::json::array();
  for (std::size_t k = 0; k < design.actuators.size(); ++k) {
    const parallel::Actuator& actuator = design.actuators[k];
    const bool angle = !actuator.prismatic;
    list.push_back({{"name", actuator.name},
                    {"leg", design.legs[static_cast<std::size_t>(actuator.leg)].name},
                    {"value", as_written(a.actuators(static_cast<Eigen::Index>(k)), angle) + 0.0},
                    {"unit", unit_of(angle)}});
  }
  return list;
}

// What every report of the robot at a pose starts with: the pose (all six coordinates, the free
// ones found), the working mode and the actuators' values.
StructureReport robot_report(const Loaded& loaded, const parallel::Assembly& assembly) {
  StructureReport report;
  report.kind = "robot";
  report.what = "robot";
  const parallel::Design& design = loaded.design;
  const std::string mode(design.legs.size(), '+');
  report.json = {{"robot", kParallel},
                 {"design", design.name},
                 {"pose", full_pose_json(assembly.pose)},
                 {"coordinates", coordinate_list(design.pose)},
                 {"mode", mode},
                 {"actuators", actuators_json(design, assembly)}};
  std::ostringstream lines;
  lines << "robot parallel, pose " << parallel::describe_pose(design.pose, loaded.pose)
        << ", working mode " << mode << "\nplatform at P (";
  for (int c = 0; c < parallel::kCoordinateCount; ++c) {
    const auto coordinate = static_cast<parallel::Coordinate>(c);
    const bool angle = parallel::is_angle(coordinate);
    lines << (c ? ", " : "") << parallel::to_string(coordinate) << " "
          << io::engineering(angle ? assembly.pose(c) / kDegree : assembly.pose(c) * 1e3, 6)
          << (angle ? " deg" : " mm");
  }
  lines << ")\nactuators:";
  for (std::size_t k = 0; k < design.actuators.size(); ++k) {
    const bool angle = !design.actuators[k].prismatic;
    const double value = assembly.actuators(static_cast<Eigen::Index>(k));
    lines << (k ? "," : "") << " " << design.actuators[k].name << " "
          << io::engineering(angle ? value / kDegree : value * 1e3, 6) << (angle ? " deg" : " mm");
  }
  lines << "\nsingularity measures (1 best, 0 singular): serial " << std::setprecision(3)
        << loaded.measures.serial << ", parallel " << loaded.measures.parallel << "\n";
  report.lines = lines.str();
  report.json["singularity"] = {{"serial", loaded.measures.serial},
                                {"parallel", loaded.measures.parallel}};
  return report;
}

// The robot at the pose as a mechanism (its structure, the design's element names).
io::Mechanism mechanism_at(const Loaded& loaded, const parallel::Assembly& assembly) {
  io::Mechanism mechanism;
  mechanism.name = loaded.design.name;
  mechanism.source = loaded.design.source;
  mechanism.structure = parallel::structure_at(loaded.design, loaded.model, assembly);
  for (const parallel::ElementInfo& info : loaded.design.elements) {
    io::MechanismElement element;
    element.name = info.name;
    element.type = info.type;
    element.description = info.description;
    mechanism.elements.push_back(element);
  }
  mechanism.wrench = loaded.design.wrench;
  return mechanism;
}

int parallel_stiffness(const RobotRequest& request) {
  if (request.nonlinear.enabled || !request.wrench.empty()) {
    throw UsageError(
        "--loaded and --wrench do not apply to stiffness of a parallel design yet; use "
        "deflection --nonlinear");
  }
  const Loaded loaded = load(request);
  const parallel::Assembly assembly = assemble(loaded);
  return report_structure_stiffness(mechanism_at(loaded, assembly), request.common.json,
                                    robot_report(loaded, assembly));
}

int parallel_deflection(const RobotRequest& request) {
  if (!request.curve.empty()) {
    throw UsageError(
        "--curve is not available for a parallel design yet; it applies to "
        "spherical designs");
  }
  const Loaded loaded = load(request);
  const parallel::Assembly assembly = assemble(loaded);
  std::string wrench = request.wrench;
  if (request.wrench_frame == "platform" && !wrench.empty()) {
    // A wrench in the platform's axes turns with the platform (F and M are vectors).
    const parallel::FullPose& p = assembly.pose;
    const Matrix3d Q = parallel::orientation(p(3), p(4), p(5));
    const Vector6d base =
        robot::wrench_in_base(parse_wrench(wrench), robot::WrenchFrame::platform, Q);
    std::ostringstream text;
    text << std::setprecision(17);
    for (int k = 0; k < 6; ++k) {
      text << (k ? "," : "") << base(k);
    }
    wrench = text.str();
  }
  StructureReport report = robot_report(loaded, assembly);
  report.json["wrench_frame"] = request.wrench_frame;
  return report_structure_deflection(mechanism_at(loaded, assembly), wrench, request.common.json,
                                     request.nonlinear, report);
}

int parallel_ik(const RobotRequest& request) {
  const Loaded loaded = load(request);
  const parallel::Assembly assembly = assemble(loaded);
  const StructureReport report = robot_report(loaded, assembly);
  if (request.common.json) {
    nlohmann::json out = report.json;
    out["units"] =
        "pose: x_m, y_m, z_m the point P in m, roll_deg, pitch_deg, yaw_deg the platform's "
        "orientation Rz(yaw) Ry(pitch) Rx(roll) in deg; actuators' values in their unit";
    print_json(out);
    return 0;
  }
  std::cout << "Inverse kinematics of '" << loaded.design.name << "' (parallel)\n" << report.lines;
  return 0;
}

int parallel_fk(const RobotRequest& request) {
  Loaded loaded{io::parse_parallel_design(request.common.design_text(), request.common.design_path),
                {},
                {},
                0.0,
                {}};
  refuse_other_flags(request, loaded.design);
  refuse_flag(request.planar_pose, "--pose", kParallel, "fk finds the pose from --theta");
  loaded.model = parallel::kinematic_model(loaded.design);
  const std::size_t count = loaded.design.actuators.size();
  const std::vector<double> values = parse_number_list(
      request.theta, count, "--theta",
      std::to_string(count) + " actuator values in the file's order (deg, or m for prismatic)",
      1e5);
  VectorXd actuators(static_cast<Eigen::Index>(count));
  for (std::size_t k = 0; k < count; ++k) {
    actuators(static_cast<Eigen::Index>(k)) =
        loaded.design.actuators[k].prismatic ? values[k] : values[k] * kDegree;
  }
  parallel::KinematicsWork work;
  parallel::Assembly assembly;
  try {
    assembly = parallel::forward_kinematics(loaded.design, loaded.model, actuators, work);
  } catch (const parallel::Unreachable& error) {
    throw PoseError(error.what());
  }
  loaded.pose.resize(static_cast<Eigen::Index>(loaded.design.pose.chosen.size()));
  for (std::size_t k = 0; k < loaded.design.pose.chosen.size(); ++k) {
    loaded.pose(static_cast<Eigen::Index>(k)) =
        assembly.pose(static_cast<int>(loaded.design.pose.chosen[k]));
  }
  loaded.measures =
      parallel::singularity_measures(parallel::make_batch_plan(loaded.design), assembly);
  const StructureReport report = robot_report(loaded, assembly);
  if (request.common.json) {
    print_json(report.json);
    return 0;
  }
  std::cout << "Forward kinematics of '" << loaded.design.name
            << "' (parallel): the assembly reached from the reference one\n"
            << report.lines;
  return 0;
}

int parallel_mechanism(const RobotRequest& request) {
  const Loaded loaded = load(request);
  const parallel::Assembly assembly = assemble(loaded);
  const io::Mechanism mechanism = mechanism_at(loaded, assembly);
  std::vector<std::string> names;
  for (const io::MechanismElement& element : mechanism.elements) {
    names.push_back(element.name);
  }
  const std::string text = io::structure_to_mechanism_yaml(
      mechanism.structure, mechanism.name, names, mechanism.wrench,
      "written by msa-stiffness: the parallel robot at pose " +
          parallel::describe_pose(loaded.design.pose, loaded.pose) + " as a mechanism file (SI)");
  if (request.out == "-") {
    std::cout << text;
    return 0;
  }
  sys::OutputFiles outputs;
  outputs.add_input(request.common.design_path, "DESIGN");
  outputs.open(request.out, "--out") << text;
  outputs.commit();
  return 0;
}

// The PoseSpace of a loaded design: poses as the file's coordinates (m, deg), evaluated by
// parallel::evaluate_batch with one plan (the kinematic model) for every call.
PoseSpace parallel_space(const std::shared_ptr<const parallel::BatchPlan>& plan) {
  PoseSpace space;
  space.robot = kParallel;
  space.design_name = plan->design.name;
  space.legs = static_cast<int>(plan->design.actuators.size());
  space.columns = parallel::pose_coordinates(plan->design.pose);
  // Off a grid's axes the pose stays at the reference assembly's (a hexapod's map over x, y keeps
  // its reference height), as written.
  const parallel::PoseSpecification& spec = plan->design.pose;
  space.at_default.resize(static_cast<Eigen::Index>(spec.chosen.size()));
  for (std::size_t k = 0; k < spec.chosen.size(); ++k) {
    const double si = spec.reference(static_cast<int>(spec.chosen[k]));
    space.at_default(static_cast<Eigen::Index>(k)) =
        as_written(si, parallel::is_angle(spec.chosen[k]));
  }
  space.output_point = "the platform point P";
  space.at_description = "the file's pose coordinates, m and deg";
  space.mode = std::string(plan->design.legs.size(), '+');
  space.working_modes = {space.mode};
  // The kind of the actuated joints (the file marks them): "revolute", "prismatic" or "mixed".
  int prismatic = 0;
  for (const parallel::Actuator& actuator : plan->design.actuators) {
    space.actuator_units.push_back(actuator.prismatic ? "m" : "deg");
    prismatic += actuator.prismatic ? 1 : 0;
  }
  const auto count = static_cast<int>(plan->design.actuators.size());
  space.actuation = prismatic == 0 ? "revolute" : prismatic == count ? "prismatic" : "mixed";
  space.evaluate = [plan](const std::vector<robot::Pose>& poses, const robot::BatchRequest& batch,
                          int threads, std::vector<robot::PoseResult>& results,
                          const std::function<void(std::size_t)>& progress) {
    std::vector<robot::Pose> si;
    si.reserve(poses.size());
    for (const robot::Pose& pose : poses) {
      si.push_back(pose_in_si(plan->design.pose, pose));
    }
    parallel::evaluate_batch(*plan, si, batch, threads, results, progress);
  };
  space.variant = [plan](const std::string& mode, const std::string& actuation) {
    if (!actuation.empty()) {
      throw UsageError(
          "--actuations does not apply to a parallel design: the file marks its "
          "actuated joints");
    }
    if (!mode.empty() && mode != std::string(plan->design.legs.size(), '+')) {
      throw UsageError(
          "--modes: a parallel design has only its reference assembly's working "
          "mode");
    }
    return parallel_space(plan);
  };
  return space;
}

PoseSpace parallel_poses(const RobotRequest& request, Vector3d& request_point) {
  parallel::Design design =
      io::parse_parallel_design(request.common.design_text(), request.common.design_path);
  refuse_other_flags(request, design);
  request_point = Vector3d::Zero();
  return parallel_space(
      std::make_shared<const parallel::BatchPlan>(parallel::make_batch_plan(std::move(design))));
}

}  // namespace parallel_handlers

RobotCommands parallel_commands() {
  using namespace parallel_handlers;
  RobotCommands commands;
  commands.stiffness = parallel_stiffness;
  commands.deflection = parallel_deflection;
  commands.ik = parallel_ik;
  commands.fk = parallel_fk;
  commands.mechanism = parallel_mechanism;
  commands.poses = parallel_poses;
  return commands;
}

}  // namespace msa::cli
