// msa-stiffness stiffness DESIGN --orientation Z,Y,X [--mode +++] [--solver dense|fast] [--json]
// K_C at O in the base frame, with its eigen-structure and worst-case deflections.
#include <cmath>
#include <iomanip>
#include <iostream>
#include <memory>

#include "commands.hpp"
#include "msa/io/design_yaml.hpp"
#include "msa/spm/stiffness.hpp"

namespace msa::cli {

namespace {

constexpr double kDegree = 3.14159265358979323846 / 180.0;

struct StiffnessOptions {
  CommonOptions common;
  PoseOptions pose;
  std::string solver = "dense";
};

nlohmann::json vector_json(const Vector3d& v) {
  return to_json(v);
}

std::string direction_text(const Vector3d& d) {
  std::ostringstream out;
  const auto clean = [](double x) { return std::abs(x) < 5e-4 ? 0.0 : x; };
  out << std::fixed << std::setprecision(3) << "(" << clean(d.x()) << ", " << clean(d.y()) << ", "
      << clean(d.z()) << ")";
  return out.str();
}

int run_stiffness(const StiffnessOptions& options) {
  const spm::Design design = load_design_file(options.common.design_path);
  const Matrix3d Q = parse_orientation(options.pose.orientation);
  const spm::WorkingMode mode = parse_mode(options.pose.mode, design.legs);
  const spm::RobotStiffness result =
      stiffness_by(options.solver, design, Q, mode, options.pose.singularity_threshold);
  const spm::StiffnessIndices indices = spm::stiffness_indices(result.K);
  const spm::SingularityMeasures measures = spm::singularity_measures(design, Q, result.theta);

  if (options.common.json) {
    nlohmann::json out = pose_json(design, Q, result.theta, mode);
    out["solver"] = options.solver;
    out["K"] = to_json(result.K);
    nlohmann::json legs = nlohmann::json::array();
    for (const spm::LegStiffness& leg : result.legs) {
      nlohmann::json null_space = nlohmann::json::array();
      for (Eigen::Index k = 0; k < leg.null_space.cols(); ++k) {
        null_space.push_back(
            std::vector<double>(leg.null_space.col(k).data(), leg.null_space.col(k).data() + 6));
      }
      legs.push_back({{"K", to_json(leg.K)}, {"rank", leg.rank}, {"null_space", null_space}});
    }
    out["legs"] = legs;
    out["translational_eigenvalues"] = vector_json(indices.translational_eigenvalues);
    out["rotational_eigenvalues"] = vector_json(indices.rotational_eigenvalues);
    out["worst_force_deflection"] = indices.worst_force_deflection;
    out["worst_moment_deflection"] = indices.worst_moment_deflection;
    out["singularity"] = {{"serial", measures.serial}, {"parallel", measures.parallel}};
    out["units"] =
        "K: N/m, N/rad, N m/rad; rows (dp_x, dp_y, dp_z, dphi_x, dphi_y, dphi_z), "
        "columns (F_x, F_y, F_z, M_x, M_y, M_z); eigenvalues N/m and N m/rad; worst "
        "deflections m/N and rad/(N m)";
    print_json(out);
    return 0;
  }
  std::ostream& out = std::cout;
  const nlohmann::json zyx = orientation_json(Q);
  const nlohmann::json theta = degrees_json(result.theta);
  out << "Cartesian stiffness K_C of '" << design.name << "' at O, base frame\n"
      << "orientation (Z, Y, X) = (" << zyx[0].get<double>() << ", " << zyx[1].get<double>() << ", "
      << zyx[2].get<double>() << ") deg, working mode " << spm::to_string(mode) << ", solver "
      << options.solver << ", " << to_string(design.beam_theory) << "\n"
      << "actuated angles theta = (";
  for (std::size_t i = 0; i < theta.size(); ++i) {
    out << (i ? ", " : "") << std::setprecision(6) << theta[i].get<double>();
  }
  out << ") deg\nsingularity measures (1 best, 0 singular): serial " << std::setprecision(3)
      << measures.serial << ", parallel " << measures.parallel << "\n\n";
  out << "K_C (N/m, N/rad, N m/rad):\n";
  print_matrix(out, result.K, {"dp_x", "dp_y", "dp_z", "dphi_x", "dphi_y", "dphi_z"},
               {"F_x", "F_y", "F_z", "M_x", "M_y", "M_z"});
  out << "\nTranslational block, eigenvalues and directions in B:\n";
  for (int k = 0; k < 3; ++k) {
    out << "  " << std::setw(12) << std::setprecision(5) << std::scientific
        << indices.translational_eigenvalues(k) << " N/m      along "
        << direction_text(indices.translational_directions.col(k)) << "\n";
  }
  out << "Rotational block, eigenvalues and axes in B:\n";
  for (int k = 0; k < 3; ++k) {
    out << "  " << std::setw(12) << std::setprecision(5) << std::scientific
        << indices.rotational_eigenvalues(k) << " N m/rad  about "
        << direction_text(indices.rotational_directions.col(k)) << "\n";
  }
  out << std::defaultfloat << std::setprecision(4)
      << "Worst-case deflection: " << indices.worst_force_deflection * 1e6 << " um per N of force, "
      << indices.worst_moment_deflection / kDegree << " deg per N m of moment\n";
  out << "Legs (rank of K_Ci, 4 expected):";
  for (const spm::LegStiffness& leg : result.legs) {
    out << " " << leg.rank;
  }
  out << "\n";
  return 0;
}

}  // namespace

void add_stiffness_command(CLI::App& app, Runner& runner) {
  auto options = std::make_shared<StiffnessOptions>();
  CLI::App* command = app.add_subcommand(
      "stiffness",
      "Cartesian stiffness K_C (6x6) of the platform at the centre O in the base frame, rows "
      "(dp_x, dp_y, dp_z, dphi_x, dphi_y, dphi_z), columns (F_x, F_y, F_z, M_x, M_y, M_z), "
      "units N/m, N/rad, N m/rad; with the legs' K_Ci and ranks, block eigenvalues and the "
      "worst-case deflections under a unit force and a unit moment");
  add_common_options(*command, options->common);
  add_pose_options(*command, options->pose, true);
  add_solver_option(*command, options->solver, true);
  command->callback([options, &runner] { runner = [options] { return run_stiffness(*options); }; });
}

}  // namespace msa::cli
