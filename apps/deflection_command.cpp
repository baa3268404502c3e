// msa-stiffness deflection DESIGN --orientation Z,Y,X --wrench Fx,Fy,Fz,Mx,My,Mz [--mode] [--json]
#include <iomanip>
#include <iostream>
#include <memory>
#include <optional>

#include "commands.hpp"
#include "mechanism_commands.hpp"
#include "msa/constants.hpp"
#include "msa/io/design_yaml.hpp"
#include "msa/io/quantity.hpp"
#include "msa/spatial.hpp"
#include "msa/spm/robot_structure.hpp"
#include "msa/spm/stiffness.hpp"
#include "nonlinear_report.hpp"
#include "spherical_commands.hpp"

namespace msa::cli {

namespace {

// The picture's title: the design, the pose, the load and its axes, where it acts.
std::string curve_title(const spm::Design& design, const Matrix3d& Q, const spm::WorkingMode& mode,
                        const RobotRequest& options) {
  const Vector6d w = parse_wrench(options.wrench);
  const auto triple = [](const Vector3d& v) {
    return io::engineering(v(0), 4) + ", " + io::engineering(v(1), 4) + ", " +
           io::engineering(v(2), 4);
  };
  const nlohmann::json zyx = orientation_json(Q);
  return design.name + ": working mode " + spm::to_string(mode) + ", Z, Y, X = " +
         triple(Vector3d(zyx[0].get<double>(), zyx[1].get<double>(), zyx[2].get<double>())) +
         " deg\nload F = (" + triple(w.head<3>()) + ") N, M = (" + triple(w.tail<3>()) + ") N m, " +
         options.wrench_frame + " frame, at " +
         (options.point == "tool" ? "the tool point" : "the centre O");
}

}  // namespace

int spherical_deflection(const RobotRequest& options) {
  refuse_planar_pose(options);
  require_orientation(options.pose);
  if (options.wrench.empty()) {
    throw UsageError("--wrench is required");
  }
  const spm::Design design = load_design_file(options.common);
  const Matrix3d Q = parse_orientation(options.pose.orientation);
  const spm::WorkingMode mode = parse_mode(options.pose.mode, design);
  const Vector6d given = parse_wrench(options.wrench);
  const std::vector<double> values(given.data(), given.data() + 6);
  // In the platform's axes the wrench turns with the pose: (Q F; Q M) in the base's.
  const Vector6d wrench = robot::wrench_in_base(given, parse_wrench_frame(options.wrench_frame), Q);
  const spm::RobotStiffness result =
      stiffness_by(options.solver, design, Q, mode, options.pose.singularity_threshold);
  // The wrench acts at the chosen point and that point's displacement is reported: K
  // transported there (M3); the rotation is the platform's, the same everywhere.
  const Vector3d point = Q * point_in_platform(design, options.point);
  const Vector6d linear = spm::platform_deflection(transport_stiffness(result.K, point), wrench);
  std::optional<engine::NonlinearSolution> nonlinear;
  if (options.nonlinear.enabled) {
    if (options.solver == "vjm") {
      throw UsageError(
          "--solver vjm does not apply with --nonlinear: the large-displacement model is the MSA "
          "structure");
    }
    // The wrench is a dead load at the point, which moves with the platform: the structure's
    // output is that point (M44), each curved link in --link-segments arcs.
    spm::RobotStructureOptions structure_options;
    structure_options.link_segments = options.nonlinear.link_segments;
    structure_options.output_point = point_in_platform(design, options.point);
    const engine::Structure structure =
        spm::robot_structure(design, Q, result.theta, structure_options);
    if (options.curve.empty()) {
      nonlinear = solve_or_explain(structure, wrench, options.nonlinear);
    } else {
      // The path is written whether or not the whole wrench is carried: up to a limit point it
      // is the answer (the exit status stays 3 then, nothing on stdout).
      nonlinear = solve_path(structure, wrench, options.nonlinear);
      write_load_curve(options.curve, *nonlinear, wrench, linear, options.common.design_path,
                       curve_title(design, Q, mode, options));
      if (nonlinear->status != engine::NonlinearStatus::converged) {
        throw_uncarried(*nonlinear, wrench, "the path up to there is in " + options.curve);
      }
    }
  }
  const Vector6d deflection = nonlinear ? nonlinear->output_deflection : linear;
  if (!deflection.allFinite()) {
    throw std::logic_error("the deflection is not finite");  // bounded inputs: a defect
  }
  if (options.common.json) {
    nlohmann::json out = pose_json(design, Q, result.theta, mode);
    out["wrench"] = std::vector<double>(values.begin(), values.end());
    out["wrench_frame"] = options.wrench_frame;
    out["wrench_base"] = to_json(wrench);
    if (!options.curve.empty()) {
      out["curve"] = options.curve;
    }
    out["deflection"] = std::vector<double>(deflection.data(), deflection.data() + 6);
    if (nonlinear) {
      add_nonlinear_json(out, *nonlinear, linear, options.nonlinear, true);
    }
    out["point"] = options.point == "tool" ? "tool" : "centre";
    out["point_base_m"] = to_json(point);
    out["units"] =
        "deflection (dp_x, dp_y, dp_z) m of the point, (dphi_x, dphi_y, dphi_z) rad, base frame; "
        "wrench N, N m at the point, in the axes of wrench_frame (wrench_base: in the base's); "
        "point_base_m m (base frame)";
    print_json(out);
    return 0;
  }
  std::cout << "Deflection of '" << design.name << "' at "
            << (options.point == "tool" ? "the tool point" : "O") << " (base frame), mode "
            << spm::to_string(mode) << ", wrench applied there"
            << (options.wrench_frame == "platform" ? " (given in the platform frame)" : "") << "\n";
  print_deflection(std::cout, deflection);
  if (nonlinear) {
    print_nonlinear_summary(std::cout, *nonlinear, linear);
  }
  if (!options.curve.empty()) {
    std::cout << "load-deflection path (" << nonlinear->steps.size() + 1
              << " points): " << options.curve << "\n";
  }
  return 0;
}

namespace {

int run_deflection(const RobotRequest& options) {
  if (!options.curve.empty()) {
    if (!options.nonlinear.enabled) {
      throw UsageError("--curve applies only with --nonlinear (the load-deflection path)");
    }
    check_curve_path(options.curve);
  }
  if (is_mechanism_file(options.common)) {
    refuse_flag(options.curve, "--curve", "mechanism file", "it applies to robot designs");
    refuse_flag(options.wrench_frame == "base" ? "" : options.wrench_frame, "--wrench-frame",
                "mechanism file", "its wrench is in global axes");
    refuse_pose_flags(options.pose);
    refuse_flag(options.planar_pose, "--pose", "mechanism file", "it describes one configuration");
    return run_mechanism_deflection(options.common, options.wrench, options.nonlinear);
  }
  return run_robot_command(RobotCommand::deflection, options);
}

}  // namespace

void add_deflection_command(CLI::App& app, Runner& runner) {
  auto options = std::make_shared<RobotRequest>();
  CLI::App* command = app.add_subcommand(
      "deflection",
      "platform deflection under a wrench applied at O (or at the tool point, --point tool): "
      "the point's translation (dp_x, dp_y, dp_z) and the platform's rotation (dphi_x, dphi_y, "
      "dphi_z), base frame; the table prints mm and deg, --json m and rad");
  add_common_options(*command, options->common);
  add_robot_pose_options(*command, options->pose, options->planar_pose);
  add_load_options(*command, options->wrench, options->wrench_frame, "applied at the point",
                   "a mechanism file may give it as 'wrench:'");
  command->add_option("--curve", options->curve,
                      "with --nonlinear: write the load-deflection path to FILE.csv (numbers, SI) "
                      "or FILE.png, .svg, .pdf (its picture), up to a limit point if there is one");
  add_solver_option(*command, options->solver, true);
  add_point_option(*command, options->point,
                   "where the wrench acts and whose displacement is "
                   "reported");
  add_nonlinear_options(*command, options->nonlinear, true,
                        "large displacements: follow the wrench from zero with Newton's method "
                        "and report the deflected state (docs/model.md, section 8)");
  command->callback([options, command, &runner] {
    runner = [options, command] {
      check_nonlinear_options(*command, options->nonlinear, !is_mechanism_file(options->common));
      // A curve's points are the path's steps: more of them by default (bounded by --steps').
      if (!options->curve.empty() && command->get_option("--steps")->count() == 0) {
        options->nonlinear.load_steps = kCurveLoadSteps;
      }
      return run_deflection(*options);
    };
  });
}

}  // namespace msa::cli
