// msa-stiffness mechanism DESIGN --orientation Z,Y,X [--mode +++] [--point centre|tool]
//                          [--out FILE.yaml]
// The robot at one pose as a mechanism file (docs/mechanism-file.md): the starting point for a
// model the robot's design file cannot hold (an elastic platform, added parts, other joints).
#include <iostream>
#include <memory>

#include "commands.hpp"
#include "msa/io/design_yaml.hpp"
#include "msa/spm/stiffness.hpp"
#include "msa/sys/output_files.hpp"
#include "spherical_commands.hpp"

namespace msa::cli {

int spherical_mechanism(const RobotRequest& options) {
  const SphericalPose pose = load_spherical_pose(options);
  const std::string text =
      io::mechanism_to_yaml(pose.design, pose.Q, pose.ik.theta, options.point == "tool");
  if (options.out == "-") {
    std::cout << text;
    return 0;
  }
  sys::OutputFiles outputs;
  outputs.add_input(options.common.design_path, "DESIGN");
  outputs.open(options.out, "--out") << text;
  outputs.commit();
  return 0;
}

void add_mechanism_command(CLI::App& app, Runner& runner) {
  auto options = std::make_shared<RobotRequest>();
  CLI::App* command = app.add_subcommand(
      "mechanism",
      "the robot at one pose as a mechanism file (kind: mechanism): named nodes, the legs' "
      "joints, arcs and rigid links, the platform, ground and output O; stiffness, deflection "
      "and link read it, and it can be edited (an elastic platform, added parts)");
  add_common_options(*command, options->common);
  add_robot_pose_options(*command, options->pose, options->planar_pose);
  command->add_option("--out", options->out, "the mechanism file to write (default -: stdout)");
  add_point_option(*command, options->point,
                   "the output node: O, or a node `tool` at the design's tool point (rigid to the "
                   "platform)");
  command->callback([options, &runner] {
    if (options->common.json) {
      // Not ignored: the output is a mechanism file (YAML), which --json would not change.
      throw UsageError("--json: not for mechanism, which writes a mechanism file (YAML)");
    }
    runner = [options] { return run_robot_command(RobotCommand::mechanism, *options); };
  });
}

}  // namespace msa::cli
