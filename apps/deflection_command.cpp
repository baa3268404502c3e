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

int spherical_deflection(const RobotRequest& options) {
  refuse_planar_pose(options);
  require_orientation(options.pose);
  if (options.wrench.empty()) {
    throw UsageError("--wrench is required");
  }
  const spm::Design design = load_design_file(options.common.design_path);
  const Matrix3d Q = parse_orientation(options.pose.orientation);
  const spm::WorkingMode mode = parse_mode(options.pose.mode, design.legs);
  const Vector6d wrench = parse_wrench(options.wrench);
  const std::vector<double> values(wrench.data(), wrench.data() + 6);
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
    nonlinear = solve_or_explain(spm::robot_structure(design, Q, result.theta, structure_options),
                                 wrench, options.nonlinear);
  }
  const Vector6d deflection = nonlinear ? nonlinear->output_deflection : linear;
  if (!deflection.allFinite()) {
    throw std::logic_error("the deflection is not finite");  // bounded inputs: a defect
  }
  if (options.common.json) {
    nlohmann::json out = pose_json(design, Q, result.theta, mode);
    out["wrench"] = std::vector<double>(values.begin(), values.end());
    out["deflection"] = std::vector<double>(deflection.data(), deflection.data() + 6);
    if (nonlinear) {
      add_nonlinear_json(out, *nonlinear, linear, options.nonlinear, true);
    }
    out["point"] = options.point == "tool" ? "tool" : "centre";
    out["point_base_m"] = to_json(point);
    out["units"] =
        "deflection (dp_x, dp_y, dp_z) m of the point, (dphi_x, dphi_y, dphi_z) rad; wrench N, "
        "N m at the point; point_base_m m (base frame)";
    print_json(out);
    return 0;
  }
  std::cout << "Deflection of '" << design.name << "' at "
            << (options.point == "tool" ? "the tool point" : "O") << " (base frame), mode "
            << spm::to_string(mode) << ", wrench applied there\n";
  print_deflection(std::cout, deflection);
  if (nonlinear) {
    print_nonlinear_summary(std::cout, *nonlinear, linear);
  }
  return 0;
}

namespace {

int run_deflection(const RobotRequest& options) {
  if (is_mechanism_file(options.common.design_path)) {
    refuse_pose_flags(options.pose);
    refuse_flag(options.planar_pose, "--pose", "mechanism file", "it describes one configuration");
    return run_mechanism_deflection(options.common.design_path, options.wrench, options.common.json,
                                    options.nonlinear);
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
  add_pose_options(*command, options->pose, true, false);
  add_planar_pose_option(*command, options->planar_pose);
  command->add_option("--wrench", options->wrench,
                      "Fx,Fy,Fz,Mx,My,Mz applied at the point, base frame (N, N m); a mechanism "
                      "file may give it as 'wrench:'");
  add_solver_option(*command, options->solver, true);
  add_point_option(*command, options->point,
                   "where the wrench acts and whose displacement is "
                   "reported");
  add_nonlinear_options(*command, options->nonlinear, true,
                        "large displacements: follow the wrench from zero with Newton's method "
                        "and report the deflected state (docs/model.md, section 8)");
  command->callback([options, command, &runner] {
    runner = [options, command] {
      check_nonlinear_options(*command, options->nonlinear,
                              !is_mechanism_file(options->common.design_path));
      return run_deflection(*options);
    };
  });
}

}  // namespace msa::cli
