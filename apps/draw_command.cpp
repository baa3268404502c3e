// msa-stiffness draw DESIGN --orientation Z,Y,X [--mode] [--force-scale S] [--moment-scale S]
//                   --out FILE.png|.svg|.pdf
// The manipulator at a pose with its compliance ellipsoids (drawn by the Python package), true to
// a stated scale so that designs can be compared by eye.
#include <cmath>
#include <iostream>
#include <memory>

#include "commands.hpp"
#include "msa/errors.hpp"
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
  // Deflection per unit load drawn as 1 mm; when not given, a round 1-2-5 value chosen by the
  // drawing for this design alone.
  double force_scale = 0.0;   // m/N
  double moment_scale = 0.0;  // deg/(N m)
  bool force_scale_given = false, moment_scale_given = false;
};

void check_scale(bool given, double value, const std::string& flag, const std::string& unit) {
  if (given && !(std::isfinite(value) && value > 0.0)) {
    throw UsageError(flag + ": expected a positive " + unit + " value drawn as 1 mm, got " +
                     format_value(value));
  }
}

int run_draw(const DrawOptions& options) {
  // Validate here, with the command line's messages and exit statuses, before drawing. The
  // drawing script reads the design file again: a FIFO would block it.
  options.common.file->refuse_streams();
  const spm::Design design = load_design_file(options.common);
  const Matrix3d Q = parse_orientation(options.pose.orientation);
  const spm::WorkingMode mode = parse_mode(options.pose.mode, design);
  check_scale(options.force_scale_given, options.force_scale, "--force-scale", "m/N");
  check_scale(options.moment_scale_given, options.moment_scale, "--moment-scale", "deg/(N m)");
  spm::robot_stiffness(design, Q, mode, engine::Solver::fast, options.pose.singularity_threshold);
  // Drawn into a temporary file beside the target, renamed when complete (sys::OutputFiles); the
  // temporary keeps the extension, which tells matplotlib the format.
  sys::OutputFiles outputs;
  outputs.add_input(options.common.design_path, "DESIGN");
  const std::string temporary = outputs.reserve(options.out, "--out");
  std::vector<std::string> arguments{options.common.design_path, options.pose.orientation,
                                     options.pose.mode.empty() ? "default" : options.pose.mode,
                                     temporary};
  if (options.force_scale_given) {
    arguments.push_back("--force-scale=" + format_value(options.force_scale));
  }
  if (options.moment_scale_given) {
    arguments.push_back("--moment-scale=" + format_value(options.moment_scale));
  }
  run_python_module("msa_stiffness.draw", arguments);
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
      "a picture of the manipulator at a pose: legs as arcs on their spheres, joint axes (base u "
      "dashed, middle w dotted, platform v dash-dotted), the platform, the tool point, and the "
      "compliance ellipsoids at O true to scale: translational {C_tt f : |f| = 1 N}, rotational "
      "{C_rr m : |m| = 1 N m}; drawing in mm");
  add_common_options(*command, options->common);
  add_pose_options(*command, options->pose, true);
  command->add_option("--force-scale", options->force_scale,
                      "translational ellipsoid scale: the displacement per unit force (m/N) "
                      "drawn as 1 mm, e.g. 1e-5 (1 mm = 10 um/N); default: the round 1-2-5 value "
                      "drawing the largest semi-axis nearest to R1/3. Fix it to compare designs");
  command->add_option("--moment-scale", options->moment_scale,
                      "rotational ellipsoid scale: the rotation per unit moment (deg/(N m)) "
                      "drawn as 1 mm, e.g. 0.1; default: the round 1-2-5 value drawing the "
                      "largest semi-axis nearest to R1/4");
  command
      ->add_option("--out", options->out,
                   "output picture; the format follows the extension: .png, .svg or .pdf "
                   "(any other: PNG)")
      ->required();
  command->callback([options, &runner, command] {
    options->force_scale_given = command->count("--force-scale") > 0;
    options->moment_scale_given = command->count("--moment-scale") > 0;
    runner = [options] { return run_draw(*options); };
  });
}

}  // namespace msa::cli
