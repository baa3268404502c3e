// The planar 3-RRR's handlers of the pose commands (docs/planar-3rrr.md, "The command line"):
// stiffness, deflection, ik, fk and mechanism on a design file with `robot: planar-3rrr`. The
// pose is --pose X,Y,PHI (m, m, deg); the mechanics are msa::planar's.
#include <cmath>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <stdexcept>

#include "msa/constants.hpp"
#include "msa/errors.hpp"
#include "msa/io/planar_design_yaml.hpp"
#include "msa/io/quantity.hpp"
#include "msa/planar/batch.hpp"
#include "msa/planar/stiffness.hpp"
#include "msa/spm/stiffness.hpp"
#include "msa/sys/output_files.hpp"
#include "msa/sys/text.hpp"
#include "planar_commands.hpp"
#include "robots.hpp"

namespace msa::cli {

namespace {
constexpr const char* kRobot = "planar-3rrr";

const std::vector<std::string> kTwistLabels = {"dp_x",   "dp_y",   "dp_z",
                                               "dphi_x", "dphi_y", "dphi_z"};
const std::vector<std::string> kWrenchLabels = {"F_x", "F_y", "F_z", "M_x", "M_y", "M_z"};

// The flags of the spherical robot, refused by name with the one that applies here.
void refuse_spherical_flags(const RobotRequest& request) {
  refuse_flag(request.pose.orientation, "--orientation", kRobot,
              "give the platform pose with --pose X,Y,PHI (m, m, deg)");
}

engine::Solver planar_solver(const std::string& solver) {
  if (solver == "vjm") {
    throw UsageError("--solver vjm is not available for robot planar-3rrr; use fast or dense");
  }
  return parse_solver(solver);
}

nlohmann::json degrees(double radians) {
  return planar::wrap_angle(radians) / kDegree + 0.0;  // + 0.0: no "-0"
}

nlohmann::json pose_json(const planar::Pose& pose) {
  return {{"x_m", pose.x() + 0.0}, {"y_m", pose.y() + 0.0}, {"phi_deg", degrees(pose.z())}};
}

nlohmann::json matrix3_json(const Matrix3d& M) {
  nlohmann::json rows = nlohmann::json::array();
  for (int r = 0; r < 3; ++r) {
    rows.push_back({M(r, 0), M(r, 1), M(r, 2)});
  }
  return rows;
}

nlohmann::json actuated_json(const Vector3d& actuated) {
  return {degrees(actuated(0)), degrees(actuated(1)), degrees(actuated(2))};
}

struct Loaded {
  planar::Design design;
  planar::Pose pose = planar::Pose::Zero();
  planar::WorkingMode mode{};
};

Loaded load(const RobotRequest& request) {
  refuse_spherical_flags(request);
  Loaded loaded;
  loaded.design = planar_design_of(request.common);
  loaded.pose = parse_planar_pose(request.planar_pose);
  loaded.mode = parse_planar_mode(request.pose.mode, loaded.design);
  return loaded;
}

void refuse_tool_point(const RobotRequest& request) {
  if (request.point != "centre") {
    throw UsageError("--point tool: a planar-3rrr design has no tool point; loads act at P");
  }
}

planar::RobotStiffness stiffness_of(const RobotRequest& request, const Loaded& loaded) {
  refuse_tool_point(request);
  const engine::Solver solver = planar_solver(request.solver);
  return planar::robot_stiffness(loaded.design, loaded.pose, loaded.mode, solver,
                                 request.pose.singularity_threshold);
}

void print_matrix3(std::ostream& out, const Matrix3d& M, const std::vector<std::string>& rows,
                   const std::vector<std::string>& columns) {
  out << std::setw(10) << "";
  for (const std::string& c : columns) {
    out << std::setw(14) << c;
  }
  out << "\n";
  for (int r = 0; r < 3; ++r) {
    out << std::setw(10) << rows[static_cast<std::size_t>(r)];
    for (int c = 0; c < 3; ++c) {
      out << std::setw(14) << std::setprecision(5) << std::scientific << M(r, c);
    }
    out << "\n";
  }
  out << std::defaultfloat;
}

int planar_stiffness(const RobotRequest& request) {
  if (request.nonlinear.enabled || !request.wrench.empty()) {
    throw UsageError(
        "--loaded and --wrench do not apply to stiffness of a planar-3rrr design yet; they apply "
        "to spherical designs");
  }
  const Loaded loaded = load(request);
  const planar::RobotStiffness result = stiffness_of(request, loaded);
  const engine::StiffnessIndices indices = engine::stiffness_indices(result.K);
  const Matrix3d in_plane = planar::in_plane_block(result.K);
  const Matrix3d out_of_plane = planar::out_of_plane_block(result.K);
  if (request.common.json) {
    nlohmann::json out =
        planar_header_json(loaded.design, loaded.pose, loaded.mode, result.actuated);
    out["solver"] = request.solver;
    out["K"] = to_json(result.K);
    out["K_in_plane"] = matrix3_json(in_plane);
    out["K_out_of_plane"] = matrix3_json(out_of_plane);
    nlohmann::json legs = nlohmann::json::array();
    for (const planar::LegStiffness& leg : result.legs) {
      legs.push_back({{"K", to_json(leg.K)}, {"rank", leg.rank}});
    }
    out["legs"] = legs;
    out["translational_eigenvalues"] = to_json(indices.translational_eigenvalues);
    out["rotational_eigenvalues"] = to_json(indices.rotational_eigenvalues);
    out["worst_force_deflection"] = indices.worst_force_deflection;
    out["worst_moment_deflection"] = indices.worst_moment_deflection;
    out["singularity"] = {{"serial", result.measures.serial},
                          {"parallel", result.measures.parallel}};
    out["indices"] = indices_json(result.K);
    out["units"] =
        "K: N/m, N/rad, N m/rad at the platform centre P, base frame; rows (dp_x, dp_y, dp_z, "
        "dphi_x, dphi_y, dphi_z), columns (F_x, F_y, F_z, M_x, M_y, M_z); K_in_plane rows "
        "(dp_x, dp_y, dphi_z) x columns (F_x, F_y, M_z); K_out_of_plane (dp_z, dphi_x, dphi_y) x "
        "(F_z, M_x, M_y); eigenvalues N/m and N m/rad; worst deflections m/N and rad/(N m); "
        "pose x_m, y_m m and phi_deg deg; theta_deg the actuated angles, deg";
    require_finite(out);
    print_json(out);
    return 0;
  }
  std::ostream& out = std::cout;
  out << "Cartesian stiffness K_C of '" << loaded.design.name
      << "' (planar-3rrr) at P, base frame\n"
      << "pose " << planar::describe_pose(loaded.pose) << ", working mode "
      << planar::to_string(loaded.mode) << ", solver " << request.solver << ", "
      << to_string(loaded.design.beam_theory) << "\n"
      << "actuated angles theta = (";
  for (int i = 0; i < 3; ++i) {
    out << (i ? ", " : "") << std::setprecision(6) << degrees(result.actuated(i)).get<double>();
  }
  out << ") deg\nsingularity measures (1 best, 0 singular): serial " << std::setprecision(3)
      << result.measures.serial << ", parallel " << result.measures.parallel << "\n\n"
      << "Felt at P (weakest direction):\n"
      << "  effective rotational stiffness    " << std::setw(10)
      << io::engineering(1.0 / indices.worst_moment_deflection, 4) << " N m/rad  (under a pure "
      << "moment: " << io::engineering(indices.worst_moment_deflection / kDegree, 4)
      << " deg per N m)\n"
      << "  effective translational stiffness " << std::setw(10)
      << io::engineering(1.0 / indices.worst_force_deflection, 4)
      << " N/m      (under a pure force "
      << "there: " << io::engineering(indices.worst_force_deflection * 1e3, 4) << " mm per N)\n"
      << "\nK_C at P (N/m, N/rad, N m/rad):\n";
  print_matrix(out, result.K, kTwistLabels, kWrenchLabels);
  out << "\nIn-plane block (x, y, phi_z):\n";
  print_matrix3(out, in_plane, {"dp_x", "dp_y", "dphi_z"}, {"F_x", "F_y", "M_z"});
  out << "Out-of-plane block (z, phi_x, phi_y):\n";
  print_matrix3(out, out_of_plane, {"dp_z", "dphi_x", "dphi_y"}, {"F_z", "M_x", "M_y"});
  out << "Legs (rank of K_Ci, 4 expected with free passive joints):";
  for (const planar::LegStiffness& leg : result.legs) {
    out << " " << leg.rank;
  }
  out << "\n";
  return 0;
}

int planar_deflection(const RobotRequest& request) {
  if (request.nonlinear.enabled) {
    throw UsageError(
        "--nonlinear does not apply to a planar-3rrr design yet; it applies to spherical designs "
        "and mechanism files");
  }
  if (request.wrench.empty()) {
    throw UsageError("--wrench is required");
  }
  const Loaded loaded = load(request);
  const Vector6d given = parse_wrench(request.wrench);
  // The platform turns by phi about z: a wrench in its axes is (Rz F; Rz M) in the base's.
  const Vector6d wrench = robot::wrench_in_base(given, parse_wrench_frame(request.wrench_frame),
                                                planar::platform_rotation(loaded.pose));
  const planar::RobotStiffness result = stiffness_of(request, loaded);
  const Vector6d deflection = spm::platform_deflection(result.K, wrench);
  if (!deflection.allFinite()) {
    throw std::logic_error("the deflection is not finite");  // bounded inputs: a defect
  }
  if (request.common.json) {
    nlohmann::json out =
        planar_header_json(loaded.design, loaded.pose, loaded.mode, result.actuated);
    out["wrench"] = std::vector<double>(given.data(), given.data() + 6);
    out["wrench_frame"] = request.wrench_frame;
    out["wrench_base"] = to_json(wrench);
    out["deflection"] = std::vector<double>(deflection.data(), deflection.data() + 6);
    out["point"] = "centre";
    out["point_base_m"] = to_json(Vector3d(loaded.pose.x(), loaded.pose.y(), 0.0));
    out["units"] =
        "deflection (dp_x, dp_y, dp_z) m of P, (dphi_x, dphi_y, dphi_z) rad; wrench N, N m at P; "
        "point_base_m m (base frame)";
    print_json(out);
    return 0;
  }
  std::cout << "Deflection of '" << loaded.design.name << "' (planar-3rrr) at P (base frame), pose "
            << planar::describe_pose(loaded.pose) << ", mode " << planar::to_string(loaded.mode)
            << ", wrench applied there"
            << (request.wrench_frame == "platform" ? " (given in the platform frame)" : "") << "\n";
  print_deflection(std::cout, deflection);
  return 0;
}

int planar_ik(const RobotRequest& request) {
  const Loaded loaded = load(request);
  const planar::InverseKinematics ik =
      planar::checked_inverse_kinematics(loaded.design, loaded.pose, loaded.mode);
  const robot::SingularityMeasures measures =
      planar::singularity_measures(loaded.design, loaded.pose, ik);
  // As for the spherical robot: defined at a parallel singularity, not at a serial one (a
  // stretched or folded leg, where the working mode is undetermined).
  if (measures.serial < request.pose.singularity_threshold) {
    throw PoseError("serial singularity at " + planar::describe_pose(loaded.pose) + " (measure " +
                    io::engineering(measures.serial) + " below --singularity-threshold)");
  }
  const Vector3d actuated = planar::actuated_angles(loaded.design, ik);
  if (request.common.json) {
    nlohmann::json out = planar_header_json(loaded.design, loaded.pose, loaded.mode, actuated);
    nlohmann::json legs = nlohmann::json::array();
    for (int leg = 0; leg < planar::kLegs; ++leg) {
      const planar::LegConfiguration& c = ik.legs[static_cast<std::size_t>(leg)];
      legs.push_back(
          {{"actuation", planar::to_string(loaded.design.actuation[static_cast<std::size_t>(leg)])},
           {"joint_A_deg", degrees(c.theta)},
           {"joint_B_deg", degrees(c.middle_angle)},
           {"joint_C_deg", degrees(c.platform_angle)},
           {"A_m", to_json(c.A)},
           {"B_m", to_json(c.B)},
           {"C_m", to_json(c.C)}});
    }
    out["legs"] = legs;
    out["singularity"] = {{"serial", measures.serial}, {"parallel", measures.parallel}};
    out["units"] =
        "theta_deg: the actuated angles (joint A with base actuation, joint B with middle), deg; "
        "joint_A_deg the proximal link's absolute angle, joint_B_deg the distal link's relative "
        "to it, joint_C_deg the platform's relative to the distal link, deg; points m";
    print_json(out);
    return 0;
  }
  std::cout << "Inverse kinematics of '" << loaded.design.name << "' (planar-3rrr), pose "
            << planar::describe_pose(loaded.pose) << ", working mode "
            << planar::to_string(loaded.mode) << "\n";
  for (int leg = 0; leg < planar::kLegs; ++leg) {
    const planar::LegConfiguration& c = ik.legs[static_cast<std::size_t>(leg)];
    std::cout << std::setprecision(8) << "  leg " << leg + 1 << " ("
              << planar::to_string(loaded.design.actuation[static_cast<std::size_t>(leg)])
              << " actuated): theta = " << degrees(actuated(leg)).get<double>()
              << " deg; joints A, B, C = " << degrees(c.theta).get<double>() << ", "
              << degrees(c.middle_angle).get<double>() << ", "
              << degrees(c.platform_angle).get<double>() << " deg\n";
  }
  std::cout << std::setprecision(3) << "singularity measures (1 best, 0 singular): serial "
            << measures.serial << ", parallel " << measures.parallel << "\n";
  return 0;
}

int planar_fk(const RobotRequest& request) {
  refuse_spherical_flags(request);
  const planar::Design design = planar_design_of(request.common);
  const std::vector<double> values = parse_number_list(
      request.theta, 3, "--theta", "three actuated angles T1,T2,T3 in degrees", 1e5);
  const Vector3d actuated(values[0] * kDegree, values[1] * kDegree, values[2] * kDegree);
  const std::vector<planar::AssemblyMode> solutions = planar::forward_kinematics(design, actuated);
  if (solutions.empty()) {
    throw PoseError("no assembly of the platform exists for theta = " + request.theta + " deg");
  }
  if (request.common.json) {
    nlohmann::json list = nlohmann::json::array();
    for (const planar::AssemblyMode& s : solutions) {
      const robot::SingularityMeasures m = planar::singularity_measures(design, s.pose, s.ik);
      list.push_back({{"pose", pose_json(s.pose)},
                      {"mode", planar::to_string(s.mode)},
                      {"parallel_sign", s.parallel_sign},
                      {"singularity", {{"serial", m.serial}, {"parallel", m.parallel}}}});
    }
    nlohmann::json out;
    out["design"] = design.name;
    out["robot"] = kRobot;
    out["theta_deg"] = actuated_json(actuated);
    out["solutions"] = list;
    out["units"] = "pose x_m, y_m m, phi_deg deg; theta_deg deg";
    print_json(out);
    return 0;
  }
  std::cout << "Forward kinematics of '" << design.name << "' (planar-3rrr): " << solutions.size()
            << " assembly mode(s)\n"
            << "       x (mm)       y (mm)    phi (deg)   mode   serial  parallel\n";
  for (const planar::AssemblyMode& s : solutions) {
    const robot::SingularityMeasures m = planar::singularity_measures(design, s.pose, s.ik);
    std::cout << std::fixed << std::setprecision(6) << std::setw(13) << s.pose.x() * 1e3
              << std::setw(13) << s.pose.y() * 1e3 << std::setw(13)
              << degrees(s.pose.z()).get<double>() << "    " << planar::to_string(s.mode)
              << std::setprecision(3) << std::setw(9) << m.serial << std::setw(10) << m.parallel
              << "\n";
  }
  std::cout << std::defaultfloat;
  return 0;
}

int planar_mechanism(const RobotRequest& request) {
  refuse_tool_point(request);
  const Loaded loaded = load(request);
  const planar::InverseKinematics ik =
      planar::checked_inverse_kinematics(loaded.design, loaded.pose, loaded.mode);
  const std::string text = io::planar_mechanism_to_yaml(loaded.design, loaded.pose, ik);
  if (request.out == "-") {
    std::cout << text;
    return 0;
  }
  sys::OutputFiles outputs;
  outputs.add_input(request.common.design_path, "DESIGN");
  outputs.open(request.out, "--out") << text;
  outputs.commit();
  return 0;
}

}  // namespace

planar::Design planar_design_of(const CommonOptions& common) {
  return io::parse_planar_design(common.design_text(), common.design_path);
}

planar::Pose parse_planar_pose(const std::string& text) {
  if (text.empty()) {
    throw UsageError("--pose is required for a planar-3rrr design (X,Y,PHI in m, m, deg)");
  }
  const std::vector<double> values = parse_number_list(
      text, 3, "--pose", "X,Y,PHI: the platform centre in m and its rotation in deg", 1e300);
  if (std::abs(values[0]) > planar::kMaxLength || std::abs(values[1]) > planar::kMaxLength) {
    throw UsageError("--pose: expected X and Y within +-1000 m, got " + sys::quoted(text));
  }
  if (std::abs(values[2]) > 1e5) {
    throw UsageError("--pose: expected PHI within +-1e5 deg, got " + sys::quoted(text));
  }
  return planar::Pose(values[0], values[1], values[2] * kDegree);
}

planar::WorkingMode parse_planar_mode(const std::string& text, const planar::Design& design) {
  if (text.empty()) {
    return design.working_mode;
  }
  try {
    return planar::parse_working_mode(text);
  } catch (const InvalidInput&) {
    throw UsageError("--mode: expected one + or - per leg (3 characters, e.g. +++), got " +
                     sys::quoted(text));
  }
}

// The header every pose command's JSON shares.
nlohmann::json planar_header_json(const planar::Design& design, const planar::Pose& pose,
                                  const planar::WorkingMode& mode, const Vector3d& actuated) {
  nlohmann::json out;
  out["design"] = design.name;
  out["robot"] = kRobot;
  out["pose"] = pose_json(pose);
  out["mode"] = planar::to_string(mode);
  out["theta_deg"] = actuated_json(actuated);
  return out;
}

namespace {

// The PoseSpace of a loaded design (as spherical_space): poses as x, y (m) and phi (deg),
// evaluated by planar::evaluate_batch.
PoseSpace planar_space(planar::Design design, const std::string& mode_text,
                       const std::string& actuation) {
  if (!actuation.empty()) {
    design.actuation.fill(actuation == "middle" ? planar::Actuation::middle
                                                : planar::Actuation::base);
  }
  const planar::WorkingMode mode = parse_planar_mode(mode_text, design);
  PoseSpace space;
  space.robot = kRobot;
  space.design_name = design.name;
  space.legs = planar::kLegs;
  space.columns = planar::pose_coordinates();
  space.output_point = "the platform centre P";
  space.at_description = "X,Y,PHI: the platform centre in m and its rotation in deg";
  space.mode = planar::to_string(mode);
  for (const planar::WorkingMode& m : planar::all_working_modes()) {
    space.working_modes.push_back(planar::to_string(m));
  }
  space.actuation = actuation_text(design.actuation);
  space.evaluate = [design, mode](const std::vector<robot::Pose>& poses,
                                  const robot::BatchRequest& batch, int threads,
                                  std::vector<robot::PoseResult>& results,
                                  const std::function<void(std::size_t)>& progress) {
    std::vector<planar::Pose> si(poses.size());
    for (std::size_t k = 0; k < si.size(); ++k) {
      si[k] = planar::Pose(poses[k](0), poses[k](1), poses[k](2) * kDegree);
    }
    planar::evaluate_batch(design, si, mode, batch, threads, results, progress);
  };
  space.variant = [design](const std::string& variant_mode, const std::string& variant_actuation) {
    return planar_space(design, variant_mode, variant_actuation);
  };
  return space;
}

PoseSpace planar_poses(const RobotRequest& request, Vector3d& request_point) {
  refuse_spherical_flags(request);
  refuse_tool_point(request);
  request_point = Vector3d::Zero();
  return planar_space(planar_design_of(request.common), request.pose.mode, request.actuation);
}

}  // namespace

RobotCommands planar_commands() {
  RobotCommands commands;
  commands.stiffness = planar_stiffness;
  commands.deflection = planar_deflection;
  commands.ik = planar_ik;
  commands.fk = planar_fk;
  commands.mechanism = planar_mechanism;
  commands.poses = planar_poses;
  return commands;
}

}  // namespace msa::cli
