// msa-stiffness fea DESIGN --orientation Z,Y,X | --pose X,Y,PHI [--mode] [--out DIR] [--json]
// The same pose as a CalculiX model (solid links), compared with the MSA model.
#include <Eigen/Eigenvalues>
#include <array>
#include <functional>
#include <iomanip>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>
#include <vector>

#include "commands.hpp"
#include "msa/constants.hpp"
#include "msa/fea/calculix.hpp"
#include "msa/io/design_yaml.hpp"
#include "msa/io/planar_design_yaml.hpp"
#include "msa/planar/stiffness.hpp"
#include "msa/spatial.hpp"
#include "msa/spm/robot_structure.hpp"
#include "msa/spm/stiffness.hpp"
#include "nonlinear_report.hpp"
#include "planar_commands.hpp"
#include "robots.hpp"

namespace msa::cli {

namespace {

// The finest mesh `fea` accepts, a bound of CalculiX's time and memory: 200 elements along and
// 4 across each side make about 19,000 C3D20R elements for the wrist design, 200 s and 2.9 GB
// of ccx on this project's 2-core machine (docs/reliability.md, "Bounds"); 1000 x 8 would take
// hours and tens of GB.
constexpr int kMaxElementsAlong = 200;
constexpr int kMaxElementsAcross = 4;

struct FeaOptions {
  CommonOptions common;
  PoseOptions pose;
  std::string planar_pose;  // --pose, planar designs
  std::string out = "fea-out";
  int elements_along = 0;  // 0: the default
  int elements_across = 2;
  std::string wrench;
  std::string wrench_frame = "base";  // --wrench-frame: the axes of --wrench
  std::string point = "centre";
  NonlinearRequest nonlinear;
  std::string load_factors = "0.25,0.5,0.75,1";
};

// What both robots' runs hand to the report: the two stiffnesses, the deck's size and files, and
// the two 3x3 blocks whose eigenvalues are compared (the spherical robot's translational and
// rotational ones at O, the planar robot's in-plane and out-of-plane ones at P).
struct FeaComparison {
  std::string title;   // "'NAME'" or "'NAME' (planar-3rrr)"
  std::string centre;  // "O" or "P"
  std::string beam_theory;
  nlohmann::json header;
  std::optional<Vector6d> shape_wrench;  // --wrench in base axes: the deformed shape's load
  fea::FeaResult fea;
  Matrix6d K_msa;
  std::array<std::string, 2> block_names;      // for the table
  std::array<std::string, 2> block_json_keys;  // for the JSON
  std::function<Matrix3d(const Matrix6d&, int)> block;
};

Vector3d block_eigenvalues(const Matrix3d& block) {
  return Eigen::SelfAdjointEigenSolver<Matrix3d>(block, Eigen::EigenvaluesOnly).eigenvalues();
}

// The run's files replace the previous run's only here, once every result is known to be
// reportable (fea::RunDirectory): any failure before leaves --out as it was.
int report_fea(const FeaOptions& options, const FeaComparison& c, fea::RunDirectory& directory) {
  const fea::FeaResult& fea = c.fea;
  const double max_difference =
      (fea.K - c.K_msa).cwiseAbs().maxCoeff() / c.K_msa.cwiseAbs().maxCoeff();
  Vector3d eig[2][2];  // [block][fea, msa]
  for (int b = 0; b < 2; ++b) {
    eig[b][0] = block_eigenvalues(c.block(fea.K, b));
    eig[b][1] = block_eigenvalues(c.block(c.K_msa, b));
  }
  const auto relative = [&](int b) {
    return Vector3d((eig[b][0] - eig[b][1]).array() / eig[b][1].array());
  };
  const std::string shape = (fea.deck.parent_path() / (fea.deck.stem().string() + ".frd")).string();
  if (options.common.json) {
    nlohmann::json out = c.header;
    out["K_fea"] = to_json(fea.K);
    out["K_msa"] = to_json(c.K_msa);
    out["difference"] = {{"max_abs_entry_over_max_abs_entry", max_difference},
                         {c.block_json_keys[0] + "_eigenvalues", to_json(relative(0))},
                         {c.block_json_keys[1] + "_eigenvalues", to_json(relative(1))}};
    out["eigenvalues"] = {{c.block_json_keys[0] + "_fea", to_json(eig[0][0])},
                          {c.block_json_keys[0] + "_msa", to_json(eig[0][1])},
                          {c.block_json_keys[1] + "_fea", to_json(eig[1][0])},
                          {c.block_json_keys[1] + "_msa", to_json(eig[1][1])}};
    out["deck"] = fea.deck.string();
    out["deformed_shape"] = shape;
    if (c.shape_wrench) {
      out["wrench"] = to_json(parse_wrench(options.wrench));
      out["wrench_frame"] = options.wrench_frame;
      out["wrench_base"] = to_json(*c.shape_wrench);
    }
    out["mesh"] = {{"nodes", fea.nodes}, {"elements", fea.elements}, {"type", "C3D20R"}};
    out["ccx_seconds"] = fea.seconds;
    out["msa_beam_theory"] = c.beam_theory;
    require_finite(out);
    directory.commit();
    print_json(out);
    return 0;
  }
  directory.commit();
  std::cout << "CalculiX model of " << c.title << ": " << fea.elements << " C3D20R elements, "
            << fea.nodes << " nodes, ccx " << std::setprecision(3) << fea.seconds << " s\n"
            << "deck: " << fea.deck.string() << "\ndeformed shape ("
            << (options.wrench.empty() ? "unit F_x" : "--wrench") << "), CalculiX .frd: " << shape
            << "\n\nK_fea at " << c.centre << " (N/m, N/rad, N m/rad):\n";
  const std::vector<std::string> rows{"dp_x", "dp_y", "dp_z", "dphi_x", "dphi_y", "dphi_z"};
  const std::vector<std::string> cols{"F_x", "F_y", "F_z", "M_x", "M_y", "M_z"};
  print_matrix(std::cout, fea.K, rows, cols);
  std::cout << "\nK_msa (" << c.beam_theory << "):\n";
  print_matrix(std::cout, c.K_msa, rows, cols);
  std::cout << "\nmax |K_fea - K_msa| / max |K_msa| = " << std::setprecision(3) << max_difference
            << "\n";
  for (int b = 0; b < 2; ++b) {
    std::cout << c.block_names[b] << " eigenvalues:\n";
    for (int k = 0; k < 3; ++k) {
      std::cout << "  fea " << std::setw(12) << std::setprecision(6) << eig[b][0](k) << "  msa "
                << std::setw(12) << eig[b][1](k) << "  difference " << std::setprecision(3)
                << std::showpos << 100.0 * relative(b)(k) << std::noshowpos << " %\n";
    }
  }
  return 0;
}

fea::MeshOptions mesh_of(const FeaOptions& options) {
  fea::MeshOptions mesh;
  mesh.elements_along = options.elements_along;
  mesh.elements_radial = mesh.elements_normal = options.elements_across;
  return mesh;
}

// --wrench in base axes at a pose whose platform has the orientation `platform_rotation`.
std::optional<Vector6d> shape_wrench_of(const FeaOptions& options,
                                        const Matrix3d& platform_rotation) {
  if (options.wrench.empty()) {
    return std::nullopt;
  }
  return robot::wrench_in_base(parse_wrench(options.wrench),
                               parse_wrench_frame(options.wrench_frame), platform_rotation);
}

int run_planar_fea(const FeaOptions& options) {
  if (options.nonlinear.enabled) {
    throw UsageError(
        "--nonlinear applies to spherical designs only: the planar robot has no "
        "large-displacement model yet");
  }
  refuse_flag(options.pose.orientation, "--orientation", "planar-3rrr",
              "give the platform pose with --pose X,Y,PHI (m, m, deg)");
  const planar::Design design = planar_design_of(options.common);
  const planar::Pose pose = parse_planar_pose(options.planar_pose);
  const planar::WorkingMode mode = parse_planar_mode(options.pose.mode, design);
  // The deck first: what CalculiX cannot model (a section shape) is bad input (exit 2), reported
  // before the pose's verdict (exit 3).
  const std::optional<Vector6d> shape_wrench =
      shape_wrench_of(options, planar::platform_rotation(pose));
  const fea::Deck deck = fea::calculix_deck(design, pose, mode, mesh_of(options), shape_wrench);
  const planar::RobotStiffness msa = planar::robot_stiffness(
      design, pose, mode, engine::Solver::dense, options.pose.singularity_threshold);
  FeaComparison c;
  c.title = "'" + design.name + "' (planar-3rrr)";
  c.centre = "P";
  c.beam_theory = to_string(design.beam_theory);
  c.header = planar_header_json(design, pose, mode, msa.actuated);
  c.shape_wrench = shape_wrench;
  fea::RunDirectory directory(options.out);
  c.fea = fea::run_calculix(deck, directory, "planar");
  c.K_msa = msa.K;
  c.block_names = {"in-plane (x, y, phi_z)", "out-of-plane (z, phi_x, phi_y)"};
  c.block_json_keys = {"in_plane", "out_of_plane"};
  c.block = [](const Matrix6d& K, int b) {
    return b == 0 ? planar::in_plane_block(K) : planar::out_of_plane_block(K);
  };
  return report_fea(options, c, directory);
}

std::vector<double> parse_load_factors(const std::string& text) {
  std::vector<double> factors;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    const std::vector<double> one =
        parse_number_list(item, 1, "--load-factors", "fractions of the wrench in [1e-4, 1]", 1.0);
    // CalculiX prints times with 7 digits: factors from 1e-4, 1e-4 apart, stay distinct.
    if (!(one[0] >= 1e-4) || (!factors.empty() && !(one[0] >= factors.back() + 1e-4))) {
      throw UsageError(
          "--load-factors: expected increasing fractions of the wrench in [1e-4, 1], at least "
          "1e-4 apart, got '" +
          text + "'");
    }
    factors.push_back(one[0]);
  }
  if (factors.empty() || factors.size() > 100) {
    throw UsageError("--load-factors: expected 1 to 100 fractions of the wrench, got '" + text +
                     "'");
  }
  return factors;
}

// fea --nonlinear (M48): CalculiX with NLGEOM beside the large-displacement MSA model and the
// linear one, at each load factor of a force at the point.
int run_nonlinear_fea(const FeaOptions& options, const spm::Design& design, const Matrix3d& Q,
                      const spm::WorkingMode& mode) {
  if (options.wrench.empty()) {
    throw UsageError("--nonlinear needs --wrench (the load followed from zero)");
  }
  const Vector6d wrench = *shape_wrench_of(options, Q);
  if (wrench.tail<3>().norm() != 0.0 || wrench.head<3>().norm() == 0.0) {
    throw UsageError(
        "--wrench: with --nonlinear a nonzero force and no moment (Fx,Fy,Fz,0,0,0): CalculiX "
        "turns a moment on a rotation node with its rotation vector, not as the fixed moment of "
        "the MSA model; apply the force at the tool point (--point tool) for a moment about O");
  }
  fea::LargeDeflectionLoad load;
  load.force = wrench.head<3>();
  load.point = point_in_platform(design, options.point);
  load.load_factors = parse_load_factors(options.load_factors);
  const fea::Deck deck =
      fea::calculix_large_deflection_deck(design, Q, mode, mesh_of(options), load);
  const spm::RobotStiffness msa = spm::robot_stiffness(design, Q, mode, engine::Solver::dense,
                                                       options.pose.singularity_threshold);
  const Vector3d point = Q * load.point;
  const Matrix6d K_point = transport_stiffness(msa.K, point);
  spm::RobotStructureOptions structure_options;
  structure_options.link_segments = options.nonlinear.link_segments;
  structure_options.output_point = load.point;
  const engine::Structure structure = spm::robot_structure(design, Q, msa.theta, structure_options);
  fea::RunDirectory directory(options.out);
  const fea::FeaLargeDeflection fea = fea::run_calculix_large_deflection(deck, directory);
  struct Row {
    double factor;
    Vector6d fea, nonlinear, linear;
  };
  std::vector<Row> rows;
  for (const fea::FeaLoadLevel& level : fea.levels) {
    const Vector6d applied = level.load_factor * wrench;
    const engine::NonlinearSolution solution =
        solve_or_explain(structure, applied, options.nonlinear);
    rows.push_back({level.load_factor, level.deflection, solution.output_deflection,
                    spm::platform_deflection(K_point, applied)});
    if (!rows.back().fea.allFinite() || !rows.back().nonlinear.allFinite() ||
        !rows.back().linear.allFinite()) {
      throw std::logic_error("a deflection is not finite");  // bounded inputs: a defect
    }
  }
  if (!fea.complete) {
    throw PoseError("CalculiX stops short of the whole wrench: " + fea.message);
  }
  if (options.common.json) {
    nlohmann::json out = pose_json(design, Q, msa.theta, mode);
    out["model"] = "nonlinear";
    out["wrench"] = to_json(parse_wrench(options.wrench));
    out["wrench_frame"] = options.wrench_frame;
    out["wrench_base"] = to_json(wrench);
    out["point"] = options.point == "tool" ? "tool" : "centre";
    out["point_base_m"] = to_json(point);
    nlohmann::json levels = nlohmann::json::array();
    for (const Row& row : rows) {
      levels.push_back({{"load_factor", row.factor},
                        {"fea", to_json(row.fea)},
                        {"msa_nonlinear", to_json(row.nonlinear)},
                        {"msa_linear", to_json(row.linear)},
                        {"nonlinear_difference", difference_json(row.nonlinear, row.fea)},
                        {"linear_difference", difference_json(row.linear, row.fea)}});
    }
    out["levels"] = levels;
    out["link_segments"] = options.nonlinear.link_segments;
    out["load_steps"] = options.nonlinear.load_steps;
    out["deck"] = fea.deck.string();
    out["mesh"] = {{"nodes", fea.nodes}, {"elements", fea.elements}, {"type", "C3D20R"}};
    out["ccx_seconds"] = fea.seconds;
    out["units"] =
        "deflections (dp_x, dp_y, dp_z) m of the point, (phi_x, phi_y, phi_z) rad (rotation "
        "vector), base frame; differences |model - fea| / |fea| (direction and size) and "
        "||model| - |fea|| / |fea| (size)";
    require_finite(out);
    directory.commit();  // only a complete, reportable run replaces the previous one
    print_json(out);
    return 0;
  }
  directory.commit();
  std::cout << "CalculiX large-deflection model (NLGEOM) of '" << design.name
            << "': " << fea.elements << " elements, " << fea.nodes << " nodes, ccx "
            << std::setprecision(3) << fea.seconds << " s\ndeck: " << fea.deck.string()
            << "\nforce (N, base frame) " << wrench.head<3>().transpose() << " at "
            << (options.point == "tool" ? "the tool point" : "O")
            << "; |dp| (mm) of the point and |phi| (deg) of the platform; differences from "
               "CalculiX, each 'direction and size / size': |model - fea| / |fea| of the "
               "vectors / ||model| - |fea|| / |fea| of their magnitudes\n\n";
  std::cout << "  load  CalculiX |dp|  |phi|  MSA nonlinear |dp|  |phi|    diff dp         phi  "
               "   MSA linear |dp|  |phi|    diff dp         phi\n";
  for (const Row& row : rows) {
    const auto mm = [](const Vector6d& d) { return 1e3 * d.head<3>().norm(); };
    const auto deg = [](const Vector6d& d) { return d.tail<3>().norm() / kDegree; };
    // "1.05/0.31 %": direction and size, then size.
    const auto pair = [](const Vector3d& model, const Vector3d& reference) {
      const RelativeDifference d = relative_difference(model, reference);
      std::string text = percent_text(d.direction_and_size, 2);
      return text.substr(0, text.size() - 2) + "/" + percent_text(d.size, 2);
    };
    std::cout << std::fixed << std::setprecision(2) << std::setw(6) << row.factor << std::setw(15)
              << mm(row.fea) << std::setw(7) << deg(row.fea) << std::setw(20) << mm(row.nonlinear)
              << std::setw(7) << deg(row.nonlinear) << std::setw(13)
              << pair(row.nonlinear.head<3>(), row.fea.head<3>()) << std::setw(13)
              << pair(row.nonlinear.tail<3>(), row.fea.tail<3>()) << std::setw(19) << mm(row.linear)
              << std::setw(7) << deg(row.linear) << std::setw(13)
              << pair(row.linear.head<3>(), row.fea.head<3>()) << std::setw(13)
              << pair(row.linear.tail<3>(), row.fea.tail<3>()) << "\n"
              << std::defaultfloat;
  }
  return 0;
}

int run_fea(const FeaOptions& options) {
  if (robot_family(options.common).name == "planar-3rrr") {
    return run_planar_fea(options);
  }
  refuse_flag(options.planar_pose, "--pose", kDefaultRobot,
              "give the platform orientation with --orientation Z,Y,X (deg)");
  require_orientation(options.pose);
  const spm::Design design = load_design_file(options.common);
  const Matrix3d Q = parse_orientation(options.pose.orientation);
  const spm::WorkingMode mode = parse_mode(options.pose.mode, design);
  if (options.nonlinear.enabled) {
    return run_nonlinear_fea(options, design, Q, mode);
  }
  // The deck first: what CalculiX cannot model (a section shape) is bad input (exit 2), reported
  // before the pose's verdict (exit 3).
  const std::optional<Vector6d> shape_wrench = shape_wrench_of(options, Q);
  const fea::Deck deck = fea::calculix_deck(design, Q, mode, mesh_of(options), shape_wrench);
  const spm::RobotStiffness msa = spm::robot_stiffness(design, Q, mode, engine::Solver::dense,
                                                       options.pose.singularity_threshold);
  FeaComparison c;
  c.title = "'" + design.name + "'";
  c.centre = "O";
  c.beam_theory = to_string(design.beam_theory);
  c.header = pose_json(design, Q, msa.theta, mode);
  c.shape_wrench = shape_wrench;
  fea::RunDirectory directory(options.out);
  c.fea = fea::run_calculix(deck, directory);
  c.K_msa = msa.K;
  c.block_names = {"translational (N/m)", "rotational (N m/rad)"};
  c.block_json_keys = {"translational", "rotational"};
  c.block = [](const Matrix6d& K, int b) {
    return b == 0 ? Matrix3d(K.topLeftCorner<3, 3>()) : Matrix3d(K.bottomRightCorner<3, 3>());
  };
  return report_fea(options, c, directory);
}

}  // namespace

void add_fea_command(CLI::App& app, Runner& runner) {
  auto options = std::make_shared<FeaOptions>();
  CLI::App* command = app.add_subcommand(
      "fea",
      "the pose as a CalculiX model (links as C3D20R solids, rigid-body joints, torsion-spring "
      "actuators), run with ccx; K_fea at O (at P for a planar design, --pose) beside K_msa "
      "(N/m, N/rad, N m/rad) and their differences");
  add_common_options(*command, options->common);
  add_robot_pose_options(*command, options->pose, options->planar_pose);
  command->add_option("--out", options->out,
                      "directory for the deck and ccx's files (default fea-out)");
  add_load_options(*command, options->wrench, options->wrench_frame,
                   "at O (at P for a planar design): the load of the deformed shape written to "
                   "the .frd (default: a unit F_x); with --nonlinear the force followed");
  command
      ->add_option(
          "--elements-along", options->elements_along,
          "elements along each link (default: one per 3 deg of arc for curved links, about "
          "one per largest section side for straight ones; at least 8)")
      ->check(CLI::Range(4, kMaxElementsAlong));
  command
      ->add_option("--elements-across", options->elements_across,
                   "elements across each side of the section (default 2)")
      ->check(CLI::Range(1, kMaxElementsAcross));
  add_point_option(*command, options->point,
                   "with --nonlinear: where the force acts and whose displacement is compared");
  add_nonlinear_options(*command, options->nonlinear, true,
                        "large displacements: CalculiX with NLGEOM (exact joints, the force "
                        "ramped from zero) beside the large-displacement and the linear MSA "
                        "models at each --load-factors (docs/model.md, M48)");
  command->add_option("--load-factors", options->load_factors,
                      "with --nonlinear: the fractions of --wrench compared, increasing, in (0, "
                      "1] (default 0.25,0.5,0.75,1)");
  command->callback([options, command, &runner] {
    runner = [options, command] {
      check_nonlinear_options(*command, options->nonlinear, true);
      for (const char* flag : {"--load-factors", "--point"}) {
        if (!options->nonlinear.enabled && command->get_option(flag)->count() > 0) {
          throw UsageError(std::string(flag) + " applies only with --nonlinear");
        }
      }
      return run_fea(*options);
    };
  });
}

}  // namespace msa::cli
