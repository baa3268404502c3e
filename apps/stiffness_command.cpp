// msa-stiffness stiffness DESIGN --orientation Z,Y,X [--mode +++] [--solver fast|dense|vjm]
// [--json] K_C at O in the base frame (and at the tool point), headlined by the effective
// stiffnesses a user feels, with the block eigen-structure.
#include <Eigen/Cholesky>
#include <cmath>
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

}  // namespace

int spherical_stiffness(const RobotRequest& options) {
  refuse_planar_pose(options);
  require_orientation(options.pose);
  const spm::Design design = load_design_file(options.common);
  const Matrix3d Q = parse_orientation(options.pose.orientation);
  const spm::WorkingMode mode = parse_mode(options.pose.mode, design);
  const spm::RobotStiffness result =
      stiffness_by(options.solver, design, Q, mode, options.pose.singularity_threshold);
  const engine::StiffnessIndices indices = engine::stiffness_indices(result.K);
  const robot::SingularityMeasures measures = spm::singularity_measures(design, Q, result.theta);
  // The tool point in the base frame, and K transported there (M3).
  const Vector3d tool = Q * design.tool_point;
  const Matrix6d K_tool = transport_stiffness(result.K, tool);
  const engine::StiffnessIndices tool_indices = engine::stiffness_indices(K_tool);
  // --loaded: the tangent stiffness at the point (O, or the tool point with --point tool) of the
  // robot deflected by the wrench there (M46), the wrench in the axes of --wrench-frame.
  std::optional<engine::NonlinearSolution> loaded;
  Vector6d given = Vector6d::Zero(), wrench = Vector6d::Zero(), linear = Vector6d::Zero();
  const Vector3d point = point_in_platform(design, options.point);
  const bool at_tool = options.point == "tool";
  if (options.nonlinear.enabled) {
    if (options.wrench.empty()) {
      throw UsageError("--loaded needs --wrench (the load the robot is under)");
    }
    if (options.solver == "vjm") {
      throw UsageError(
          "--solver vjm does not apply with --loaded: the large-displacement model is the MSA "
          "structure");
    }
    given = parse_wrench(options.wrench);
    wrench = robot::wrench_in_base(given, parse_wrench_frame(options.wrench_frame), Q);
    linear = transport_stiffness(result.K, Q * point).ldlt().solve(wrench);
    spm::RobotStructureOptions structure_options;
    structure_options.link_segments = options.nonlinear.link_segments;
    structure_options.output_point = point;
    loaded = solve_or_explain(spm::robot_structure(design, Q, result.theta, structure_options),
                              wrench, options.nonlinear);
    if (!loaded->tangent_stiffness) {
      throw PoseError("the loaded robot's stiffness at the point is infinite in some direction");
    }
  } else if (!options.wrench.empty()) {
    throw UsageError("--wrench applies to stiffness only with --loaded");
  }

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
    out["indices"] = indices_json(result.K);
    out["tool_point"] = to_json(Vector3d(design.tool_point));
    out["tool_point_base"] = to_json(tool);
    out["K_tool"] = to_json(K_tool);
    out["indices_tool"] = indices_json(K_tool);
    if (loaded) {
      nlohmann::json part;
      part["wrench"] = std::vector<double>(given.data(), given.data() + 6);
      part["wrench_frame"] = options.wrench_frame;
      part["wrench_base"] = to_json(wrench);
      part["point"] = at_tool ? "tool" : "centre";
      part["point_base_m"] = to_json(Vector3d(Q * point));
      part["K"] = to_json(*loaded->tangent_stiffness);
      part["deflection"] = std::vector<double>(loaded->output_deflection.data(),
                                               loaded->output_deflection.data() + 6);
      add_nonlinear_json(part, *loaded, linear, options.nonlinear, true);
      part.erase("tangent_stiffness");  // it is K
      out["loaded"] = part;
    }
    out["units"] =
        "K, K_tool: N/m, N/rad, N m/rad; rows (dp_x, dp_y, dp_z, dphi_x, dphi_y, dphi_z), "
        "columns (F_x, F_y, F_z, M_x, M_y, M_z); eigenvalues N/m and N m/rad; worst "
        "deflections m/N and rad/(N m); indices in the units of map --index; tool_point m "
        "(platform frame), tool_point_base m (base frame)";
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
  // The headline: what a user feels under a pure moment or a pure force (M22); the block
  // eigenvalues below hold the other motions fixed and are only upper bounds of these.
  const auto felt = [&](const char* where, const engine::StiffnessIndices& at) {
    out << "Felt at " << where << " (weakest direction):\n"
        << "  effective rotational stiffness    " << std::setw(10)
        << io::engineering(1.0 / at.worst_moment_deflection, 4) << " N m/rad  (under a pure "
        << "moment: " << io::engineering(at.worst_moment_deflection / kDegree, 4)
        << " deg per N m)\n"
        << "  effective translational stiffness " << std::setw(10)
        << io::engineering(1.0 / at.worst_force_deflection, 4) << " N/m      (under a pure force "
        << "there: " << io::engineering(at.worst_force_deflection * 1e3, 4) << " mm per N)\n";
  };
  felt("O", indices);
  if (!design.tool_point.isZero()) {
    const Vector3d& p = design.tool_point;
    felt(("the tool point (" + io::engineering(p.x() * 1e3, 4) + ", " +
          io::engineering(p.y() * 1e3, 4) + ", " + io::engineering(p.z() * 1e3, 4) +
          ") mm, platform frame")
             .c_str(),
         tool_indices);
  }
  out << "\nK_C at O (N/m, N/rad, N m/rad):\n";
  print_matrix(out, result.K, {"dp_x", "dp_y", "dp_z", "dphi_x", "dphi_y", "dphi_z"},
               {"F_x", "F_y", "F_z", "M_x", "M_y", "M_z"});
  if (!design.tool_point.isZero()) {
    out << "\nK at the tool point (N/m, N/rad, N m/rad):\n";
    print_matrix(out, K_tool, {"dp_x", "dp_y", "dp_z", "dphi_x", "dphi_y", "dphi_z"},
                 {"F_x", "F_y", "F_z", "M_x", "M_y", "M_z"});
  }
  out << "\nTranslational block at O (rotations blocked), eigenvalues and directions in B:\n";
  for (int k = 0; k < 3; ++k) {
    out << "  " << std::setw(12) << std::setprecision(5) << std::scientific
        << indices.translational_eigenvalues(k) << " N/m      along "
        << direction_text(indices.translational_directions.col(k)) << "\n";
  }
  out << "Rotational block (translations blocked), eigenvalues and axes in B:\n";
  for (int k = 0; k < 3; ++k) {
    out << "  " << std::setw(12) << std::setprecision(5) << std::scientific
        << indices.rotational_eigenvalues(k) << " N m/rad  about "
        << direction_text(indices.rotational_directions.col(k)) << "\n";
  }
  out << std::defaultfloat;
  out << "Legs (rank of K_Ci, 4 expected):";
  for (const spm::LegStiffness& leg : result.legs) {
    out << " " << leg.rank;
  }
  out << "\n";
  if (loaded) {
    const char* where = at_tool ? "the tool point" : "O";
    out << "\nLoaded by the wrench at " << where
        << (options.wrench_frame == "platform" ? " (given in the platform frame)" : "")
        << ": deflection\n";
    print_deflection(out, loaded->output_deflection);
    print_nonlinear_summary(out, *loaded, linear);
    out << "tangent stiffness of the loaded robot at " << where
        << " (N/m, N/rad, N m/rad; material and geometric parts):\n";
    print_matrix(out, *loaded->tangent_stiffness,
                 {"dp_x", "dp_y", "dp_z", "dphi_x", "dphi_y", "dphi_z"},
                 {"F_x", "F_y", "F_z", "M_x", "M_y", "M_z"});
  }
  return 0;
}

namespace {

int run_stiffness(const RobotRequest& options) {
  // Whatever the design: the flags of the loaded robot, not silently ignored without it.
  if (!options.nonlinear.enabled && (options.point == "tool" || options.wrench_frame != "base")) {
    throw UsageError(std::string(options.point == "tool" ? "--point" : "--wrench-frame") +
                     " applies to stiffness only with --loaded (K at the tool point, K_tool, is "
                     "always reported)");
  }
  if (is_mechanism_file(options.common)) {
    refuse_pose_flags(options.pose);
    refuse_flag(options.planar_pose, "--pose", "mechanism file", "it describes one configuration");
    if (options.nonlinear.enabled || !options.wrench.empty()) {
      throw UsageError(
          "--loaded and --wrench do not apply to stiffness of a mechanism file yet: use "
          "deflection --nonlinear, whose JSON has the loaded tangent_stiffness");
    }
    return run_mechanism_stiffness(options.common);
  }
  return run_robot_command(RobotCommand::stiffness, options);
}

}  // namespace

void add_stiffness_command(CLI::App& app, Runner& runner) {
  auto options = std::make_shared<RobotRequest>();
  CLI::App* command = app.add_subcommand(
      "stiffness",
      "Cartesian stiffness K_C (6x6) of the platform at the centre O in the base frame, rows "
      "(dp_x, dp_y, dp_z, dphi_x, dphi_y, dphi_z), columns (F_x, F_y, F_z, M_x, M_y, M_z), "
      "units N/m, N/rad, N m/rad, and K at the design's tool point; headlined by the effective "
      "stiffnesses felt under a pure moment and a pure force, then the block eigenvalues (the "
      "other motions blocked) and the legs' ranks");
  add_common_options(*command, options->common);
  add_robot_pose_options(*command, options->pose, options->planar_pose);
  add_solver_option(*command, options->solver, true);
  add_load_options(*command, options->wrench, options->wrench_frame,
                   "with --loaded: the load at the point");
  add_point_option(*command, options->point,
                   "with --loaded: where the wrench acts and the loaded stiffness is given");
  options->nonlinear.flag = "--loaded";
  add_nonlinear_options(*command, options->nonlinear, true,
                        "also the tangent stiffness of the robot deflected by --wrench (large "
                        "displacements, docs/model.md, section 8)");
  command->callback([options, command, &runner] {
    runner = [options, command] {
      check_nonlinear_options(*command, options->nonlinear, !is_mechanism_file(options->common));
      return run_stiffness(*options);
    };
  });
}

}  // namespace msa::cli
