// msa-stiffness deflection DESIGN --orientation Z,Y,X --wrench Fx,Fy,Fz,Mx,My,Mz [--mode] [--json]
#include <iomanip>
#include <iostream>
#include <memory>

#include "commands.hpp"
#include "msa/io/design_yaml.hpp"
#include "msa/spm/stiffness.hpp"

namespace msa::cli {

namespace {

struct DeflectionOptions {
  CommonOptions common;
  PoseOptions pose;
  std::string wrench;
  std::string solver = "dense";
};

int run_deflection(const DeflectionOptions& options) {
  const spm::Design design = load_design_file(options.common.design_path);
  const Matrix3d Q = parse_orientation(options.pose.orientation);
  const spm::WorkingMode mode = parse_mode(options.pose.mode, design.legs);
  const Vector6d wrench = parse_wrench(options.wrench);
  const std::vector<double> values(wrench.data(), wrench.data() + 6);
  const spm::RobotStiffness result =
      stiffness_by(options.solver, design, Q, mode, options.pose.singularity_threshold);
  const Vector6d deflection = spm::platform_deflection(result.K, wrench);
  if (!deflection.allFinite()) {
    throw std::logic_error("the deflection is not finite");  // bounded inputs: a defect
  }
  if (options.common.json) {
    nlohmann::json out = pose_json(design, Q, result.theta, mode);
    out["wrench"] = std::vector<double>(values.begin(), values.end());
    out["deflection"] = std::vector<double>(deflection.data(), deflection.data() + 6);
    out["units"] = "deflection (dp_x, dp_y, dp_z) m, (dphi_x, dphi_y, dphi_z) rad; wrench N, N m";
    print_json(out);
    return 0;
  }
  std::cout << "Platform deflection of '" << design.name << "' at O (base frame), mode "
            << spm::to_string(mode) << "\n"
            << std::setprecision(6) << "translation (dp_x, dp_y, dp_z) = (" << deflection(0) * 1e3
            << ", " << deflection(1) * 1e3 << ", " << deflection(2) * 1e3
            << ") mm, |dp| = " << deflection.head<3>().norm() * 1e3 << " mm\n"
            << "rotation (dphi_x, dphi_y, dphi_z) = (" << deflection(3) * 180 / 3.14159265358979
            << ", " << deflection(4) * 180 / 3.14159265358979 << ", "
            << deflection(5) * 180 / 3.14159265358979
            << ") deg, |dphi| = " << deflection.tail<3>().norm() * 180 / 3.14159265358979
            << " deg\n";
  return 0;
}

}  // namespace

void add_deflection_command(CLI::App& app, Runner& runner) {
  auto options = std::make_shared<DeflectionOptions>();
  CLI::App* command = app.add_subcommand(
      "deflection",
      "platform deflection at O under a wrench at O, dt = K_C^-1 W: (dp_x, dp_y, dp_z) in m and "
      "(dphi_x, dphi_y, dphi_z) in rad, base frame");
  add_common_options(*command, options->common);
  add_pose_options(*command, options->pose, true);
  command
      ->add_option("--wrench", options->wrench,
                   "Fx,Fy,Fz,Mx,My,Mz applied at O, base frame (N, N m)")
      ->required();
  add_solver_option(*command, options->solver, true);
  command->callback(
      [options, &runner] { runner = [options] { return run_deflection(*options); }; });
}

}  // namespace msa::cli
