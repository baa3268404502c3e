// msa-stiffness ik DESIGN --orientation Z,Y,X [--mode +++] [--json]
#include <iomanip>
#include <iostream>
#include <memory>

#include "commands.hpp"
#include "msa/io/design_yaml.hpp"
#include "msa/spm/stiffness.hpp"
#include "spherical_commands.hpp"

namespace msa::cli {

int spherical_ik(const RobotRequest& options) {
  // IK is defined at a parallel singularity; a serial one leaves theta undetermined.
  const SphericalPose pose = load_spherical_pose(options);
  const spm::Design& design = pose.design;
  const Matrix3d& Q = pose.Q;
  const spm::WorkingMode& mode = pose.mode;
  const spm::InverseKinematics& ik = pose.ik;
  const robot::SingularityMeasures measures = spm::singularity_measures(design, Q, ik.theta);
  const nlohmann::json theta = degrees_json(ik.theta);
  if (options.common.json) {
    nlohmann::json out = pose_json(design, Q, ik.theta, mode);
    out["singularity"] = {{"serial", measures.serial}, {"parallel", measures.parallel}};
    print_json(out);
    return 0;
  }
  std::cout << "Inverse kinematics of '" << design.name << "', working mode "
            << spm::to_string(mode) << "\n";
  for (std::size_t i = 0; i < theta.size(); ++i) {
    std::cout << "  theta_" << i + 1 << " = " << std::setprecision(8) << theta[i].get<double>()
              << " deg\n";
  }
  std::cout << std::setprecision(3) << "singularity measures (1 best, 0 singular): serial "
            << measures.serial << ", parallel " << measures.parallel << "\n";
  return 0;
}

void add_ik_command(CLI::App& app, Runner& runner) {
  auto options = std::make_shared<RobotRequest>();
  CLI::App* command = app.add_subcommand(
      "ik",
      "inverse kinematics: the actuated angles theta_i (deg, wrapped to (-180, 180]) that "
      "place the platform at the orientation in the working mode");
  add_common_options(*command, options->common);
  add_robot_pose_options(*command, options->pose, options->planar_pose);
  command->callback([options, &runner] {
    runner = [options] { return run_robot_command(RobotCommand::ik, *options); };
  });
}

}  // namespace msa::cli
