// msa-stiffness fk DESIGN --theta T1,T2,T3 [--json]
#include <iomanip>
#include <iostream>
#include <memory>

#include "commands.hpp"
#include "msa/constants.hpp"
#include "msa/io/design_yaml.hpp"
#include "msa/io/poses_csv.hpp"
#include "msa/spm/stiffness.hpp"
#include "spherical_commands.hpp"

namespace msa::cli {

int spherical_fk(const RobotRequest& options) {
  const spm::Design design = load_design_file(options.common);
  if (design.legs != 3) {
    throw UsageError("fk: forward kinematics needs a 3-leg design, '" + design.name + "' has " +
                     std::to_string(design.legs));
  }
  const std::vector<double> degrees =
      parse_number_list(options.theta, 3, "--theta", "three actuated angles T1,T2,T3 in degrees",
                        io::kMaxAngleDegrees);
  std::vector<double> theta;
  for (double d : degrees) {
    theta.push_back(d * kDegree);
  }
  const std::vector<spm::AssemblyMode> solutions = spm::forward_kinematics(design, theta);
  if (solutions.empty()) {
    throw PoseError("no assembly of the platform exists for theta = " + options.theta + " deg");
  }
  if (options.common.json) {
    nlohmann::json list = nlohmann::json::array();
    for (const spm::AssemblyMode& s : solutions) {
      const robot::SingularityMeasures m = spm::singularity_measures(design, s.Q, theta);
      list.push_back({{"orientation_zyx_deg", orientation_json(s.Q)},
                      {"mode", spm::to_string(s.mode)},
                      {"singularity", {{"serial", m.serial}, {"parallel", m.parallel}}}});
    }
    nlohmann::json out;
    out["design"] = design.name;
    out["theta_deg"] = degrees_json(theta);
    out["solutions"] = list;
    print_json(out);
    return 0;
  }
  std::cout << "Forward kinematics of '" << design.name << "': " << solutions.size()
            << " assembly mode(s)\n"
            << "      Z (deg)      Y (deg)      X (deg)   mode   serial  parallel\n";
  for (const spm::AssemblyMode& s : solutions) {
    const nlohmann::json zyx = orientation_json(s.Q);
    const robot::SingularityMeasures m = spm::singularity_measures(design, s.Q, theta);
    std::cout << std::fixed << std::setprecision(6);
    for (int k = 0; k < 3; ++k) {
      std::cout << std::setw(13) << zyx[k].get<double>();
    }
    std::cout << "    " << spm::to_string(s.mode) << std::setprecision(3) << std::setw(9)
              << m.serial << std::setw(10) << m.parallel << "\n";
  }
  return 0;
}

void add_fk_command(CLI::App& app, Runner& runner) {
  auto options = std::make_shared<RobotRequest>();
  CLI::App* command = app.add_subcommand(
      "fk",
      "forward kinematics: every platform orientation (assembly mode, up to 8) for the "
      "actuated angles, as Z, Y, X Euler angles in deg with each leg's working mode");
  add_common_options(*command, options->common);
  command->add_option("--theta", options->theta, "actuated angles T1,T2,T3 in degrees")->required();
  command->callback([options, &runner] {
    runner = [options] { return run_robot_command(RobotCommand::fk, *options); };
  });
}

}  // namespace msa::cli
