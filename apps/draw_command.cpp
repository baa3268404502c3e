// msa-stiffness draw DESIGN --orientation Z,Y,X [--mode] --out FILE.png
// The manipulator at a pose with its compliance ellipsoids (drawn by the Python package).
#include <iostream>
#include <memory>

#include "commands.hpp"
#include "msa/io/design_yaml.hpp"
#include "msa/spm/stiffness.hpp"
#include "msa/sys/output_files.hpp"
#include "msa/sys/text.hpp"

namespace msa::cli {

namespace {

struct DrawOptions {
  CommonOptions common;
  PoseOptions pose;
  std::string out;
};

int run_draw(const DrawOptions& options) {
  // Validate here, with the command line's messages and exit statuses, before drawing.
  const spm::Design design = load_design_file(options.common.design_path);
  const Matrix3d Q = parse_orientation(options.pose.orientation);
  const spm::WorkingMode mode = parse_mode(options.pose.mode, design.legs);
  spm::robot_stiffness(design, Q, mode, engine::Solver::fast, options.pose.singularity_threshold);
  // Drawn into a temporary file beside the target, renamed when complete (sys::OutputFiles).
  sys::OutputFiles outputs;
  outputs.add_input(options.common.design_path, "DESIGN");
  const std::string temporary = outputs.reserve(options.out, "--out");
  run_python_module("msa_stiffness.draw",
                    {options.common.design_path, options.pose.orientation,
                     options.pose.mode.empty() ? "default" : options.pose.mode, temporary});
  outputs.commit();
  if (options.common.json) {
    print_json({{"design", design.name}, {"file", options.out}});
  }
  std::cerr << "draw: wrote " << sys::escaped(options.out, 200) << "\n";
  return 0;
}

}  // namespace

void add_draw_command(CLI::App& app, Runner& runner) {
  auto options = std::make_shared<DrawOptions>();
  CLI::App* command = app.add_subcommand(
      "draw",
      "a picture of the manipulator at a pose: legs as arcs on their spheres (radii in m), joint "
      "axes, the platform, and the translational and rotational compliance ellipsoids at O");
  add_common_options(*command, options->common);
  add_pose_options(*command, options->pose, true);
  command->add_option("--out", options->out, "output PNG file")->required();
  command->callback([options, &runner] { runner = [options] { return run_draw(*options); }; });
}

}  // namespace msa::cli
