#pragma once
/// @file
/// The robots a design study can vary (docs/design-studies.md, "Robots"). A study's base design is
/// a RobotDesign, one alternative per robot; what the study layer needs of that robot (its design
/// keys, working modes, pose coordinates, the evaluation of many poses, the links' mass, the
/// design file) is its StudyRobot. Adding a robot to the studies is one alternative of RobotDesign
/// and one StudyRobot (src/study/<robot>_robot.cpp, listed in study_robots()): sweep, optimize,
/// their files and Python then work for it unchanged.

#include <cstddef>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "msa/io/parallel_design_yaml.hpp"
#include "msa/io/quantity.hpp"
#include "msa/parallel/design.hpp"
#include "msa/planar/design.hpp"
#include "msa/robot/pose_grid.hpp"
#include "msa/robot/pose_result.hpp"
#include "msa/spm/design.hpp"

namespace YAML {
class Node;
}

namespace msa::study {

struct DesignKey;

/// A `robot: parallel` design in a study (docs/parallel-robot.md, "Design studies"): the design
/// document is kept (shared, never changed), so that a change of a key re-reads the design from
/// it with the values the study gave, without reading the file again.
struct ParallelStudyDesign {
  std::string name;  ///< the design's `name:`
  std::shared_ptr<const YAML::Node> document;
  std::string source;  ///< the file it was read from, for messages
  /// The values the study gave (SI), in place of the document's.
  io::ParallelDesignValues changed;
  /// Every key a study may vary, with its value in this design (SI).
  std::vector<io::ParallelDesignValue> values;
  std::shared_ptr<const parallel::Design> design;  ///< read with `changed`
  /// The study keys of this design (its parameters'), shared by its copies.
  std::shared_ptr<const std::vector<DesignKey>> keys;
  robot::PoseCoordinates coordinates{};  ///< the file's pose coordinates
};

/// A design of any robot a study can vary; the index of the alternative is the index of its
/// StudyRobot in study_robots().
using RobotDesign = std::variant<spm::Design, planar::Design, ParallelStudyDesign>;

/// A working mode of any robot: one sign (+1 or -1) per leg, written "+-+".
using WorkingMode = std::vector<int>;

/// "+-+" from a mode.
std::string to_string(const WorkingMode& mode);

/// A numeric design-file key (docs/design-file.md, docs/planar-3rrr.md), e.g. "angles.alpha1" or
/// "distal.section.radial", with its kind of quantity and how to read and change it in a design of
/// its robot. Angles are rad inside, degrees in files and tables (io::QuantityKind::angle).
struct DesignKey {
  std::string key;
  io::QuantityKind kind = io::QuantityKind::length;
  /// NaN when the key does not apply to this design (a circle has no `radial`).
  std::function<double(const RobotDesign&)> get;
  /// Sets the value (SI, rad) and rebuilds what depends on it (a section's constants, a
  /// material's shear modulus). Throws InvalidInput naming the key for an invalid value.
  std::function<void(RobotDesign&, double)> set;
};

/// The evaluation of one design at some of the study's poses (SI coordinates; a chunk of the
/// workspace at a time) in a working mode: fills one PoseResult per pose (robot::PoseStatus, the
/// indices asked for).
using PoseEvaluator =
    std::function<void(const WorkingMode& mode, const std::vector<robot::Pose>& poses,
                       std::vector<robot::PoseResult>& results)>;

/// The clearance (m) of a usable pose (its SI coordinates and its result, for the joint angles).
using ClearanceFunction =
    std::function<double(const robot::Pose& pose, const robot::PoseResult& result)>;

/// What a study needs of one robot.
struct StudyRobot {
  std::string name;  ///< the design file's `robot:` value
  /// The pose coordinates of the workspace (grid axes, poses files, worst-pose columns); nullptr
  /// when they are the design's (design_coordinates; read them with pose_coordinates()).
  const robot::PoseCoordinates* coordinates = nullptr;
  std::function<const robot::PoseCoordinates&(const RobotDesign&)> design_coordinates;
  /// Named workspaces for `workspace: {preset: NAME}` (name, grid spec); may be empty.
  std::vector<std::pair<std::string, std::string>> grid_presets;
  /// Every numeric design-file key a study may vary, in the documented order; empty when they are
  /// the design's (design_keys: a parallel robot's parameters; read them with keys_of()).
  std::vector<DesignKey> keys;
  std::function<const std::vector<DesignKey>&(const RobotDesign&)> design_keys;
  /// Whether `point: tool` applies (the design has a tool point) and the `clearance` measure.
  /// Where the indices are given without `point: tool`, for titles ("the centre O").
  std::string output_point = "the centre O";
  bool has_tool_point = false;
  bool has_clearance = false;
  /// Whether the large-displacement indices (loaded-deflection, linear-error; M49) apply.
  bool has_large_displacement = false;
  /// Why not, for the messages refusing them.
  std::string no_tool_point, no_clearance, no_large_displacement;

  /// Reads a base design: the root mapping of a design document (a design file or a study's
  /// inline design, choices applied) as the robot's design-file reader does, located errors in
  /// `source`; `warnings` as io::load_design.
  std::function<RobotDesign(const YAML::Node& root, const std::string& source,
                            std::vector<std::string>* warnings)>
      read;
  /// The design as a design file that `read` reads back to the same design.
  std::function<std::string(const RobotDesign&)> to_yaml;
  /// Throws InvalidInput naming the key unless the design is valid and within the design file's
  /// ranges.
  std::function<void(const RobotDesign&)> check;
  std::function<WorkingMode(const RobotDesign&)> default_mode;
  /// Stores a working mode in the design (its design file's `mode:`, the default of --mode): the
  /// optimum's best.yaml then gives the optimum's K_C.
  std::function<void(RobotDesign&, const WorkingMode&)> set_mode;
  /// Every working mode of the design, the design's order ("+++" first).
  std::function<std::vector<WorkingMode>(const RobotDesign&)> working_modes;
  /// A mode as written for this design; empty when it is not one.
  std::function<std::optional<WorkingMode>(const RobotDesign&, const std::string&)> parse_mode;
  /// The mass of all legs' proximal (true) or distal links, kg (density x area x length).
  std::function<double(const RobotDesign&, bool proximal)> link_mass;
  /// The tool point in the platform frame, m (zero without one).
  std::function<Vector3d(const RobotDesign&)> tool_point;
  /// Prepares the evaluation of poses with `request` on `threads` threads (what can be computed
  /// once per design, e.g. the spherical robot's batch plan).
  std::function<PoseEvaluator(const RobotDesign&, const robot::BatchRequest& request, int threads)>
      prepare;
  /// The clearance of usable poses (has_clearance only).
  std::function<ClearanceFunction(const RobotDesign&)> clearance;
};

/// Every robot a study can vary, in the order of RobotDesign's alternatives.
const std::vector<StudyRobot>& study_robots();
/// The robot of a design.
const StudyRobot& study_robot(const RobotDesign& design);
/// The robot named `name` (a design file's `robot:`), nullptr when none.
const StudyRobot* find_study_robot(const std::string& name);
/// A key of `robot` (of `design` when its keys are the design's), nullptr when unknown.
const DesignKey* find_design_key(const StudyRobot& robot, const std::string& key,
                                 const RobotDesign* design = nullptr);
/// The keys of a design of `robot`.
const std::vector<DesignKey>& keys_of(const StudyRobot& robot, const RobotDesign& design);
/// The pose coordinates of a design of `robot`.
const robot::PoseCoordinates& pose_coordinates(const StudyRobot& robot, const RobotDesign& design);

/// A pose as files write it (deg for the angle coordinates, m for lengths) from SI (rad, m), and
/// back.
robot::Pose pose_as_written(const robot::PoseCoordinates& coordinates, const robot::Pose& si);
robot::Pose pose_in_si(const robot::PoseCoordinates& coordinates, const robot::Pose& written);

/// The design's `name:`.
std::string design_name(const RobotDesign& design);

/// The StudyRobots of each robot (src/study/spherical_robot.cpp, src/study/planar_robot.cpp).
StudyRobot spherical_study_robot();
StudyRobot planar_study_robot();
/// src/study/parallel_robot.cpp.
StudyRobot parallel_study_robot();

}  // namespace msa::study
