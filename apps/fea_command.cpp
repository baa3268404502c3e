// msa-stiffness fea DESIGN --orientation Z,Y,X [--mode] [--out DIR] [--json]
// The same pose as a CalculiX model (solid links), compared with the MSA model.
#include <Eigen/Eigenvalues>
#include <iomanip>
#include <iostream>
#include <memory>

#include "commands.hpp"
#include "msa/fea/calculix.hpp"
#include "msa/io/design_yaml.hpp"
#include "msa/spm/stiffness.hpp"

namespace msa::cli {

namespace {

struct FeaOptions {
  CommonOptions common;
  PoseOptions pose;
  std::string out = "fea-out";
  int elements_along = 0;
  int elements_across = 2;
  std::string wrench;
};

Vector3d block_eigenvalues(const Matrix6d& K, bool rotational) {
  const Matrix3d block =
      rotational ? Matrix3d(K.bottomRightCorner<3, 3>()) : Matrix3d(K.topLeftCorner<3, 3>());
  return Eigen::SelfAdjointEigenSolver<Matrix3d>(block, Eigen::EigenvaluesOnly).eigenvalues();
}

int run_fea(const FeaOptions& options) {
  const spm::Design design = load_design_file(options.common.design_path);
  const Matrix3d Q = parse_orientation(options.pose.orientation);
  const spm::WorkingMode mode = parse_mode(options.pose.mode, design.legs);
  fea::MeshOptions mesh;
  mesh.elements_along = options.elements_along;
  mesh.elements_radial = mesh.elements_normal = options.elements_across;
  std::optional<Vector6d> shape_wrench;
  if (!options.wrench.empty()) {
    shape_wrench = parse_wrench(options.wrench);
  }
  // The deck first: what CalculiX cannot model (a section shape) is bad input (exit 2), reported
  // before the pose's verdict (exit 3).
  const fea::Deck deck = fea::calculix_deck(design, Q, mode, mesh, shape_wrench);
  const spm::RobotStiffness msa = spm::robot_stiffness(design, Q, mode, engine::Solver::dense,
                                                       options.pose.singularity_threshold);
  const fea::FeaResult fea = fea::run_calculix(deck, options.out);
  const double max_difference = (fea.K - msa.K).cwiseAbs().maxCoeff() / msa.K.cwiseAbs().maxCoeff();
  Vector3d eig[2][2];  // [block][fea, msa]
  for (int b = 0; b < 2; ++b) {
    eig[b][0] = block_eigenvalues(fea.K, b == 1);
    eig[b][1] = block_eigenvalues(msa.K, b == 1);
  }
  const auto relative = [&](int b) {
    return Vector3d((eig[b][0] - eig[b][1]).array() / eig[b][1].array());
  };
  if (options.common.json) {
    nlohmann::json out = pose_json(design, Q, msa.theta, mode);
    out["K_fea"] = to_json(fea.K);
    out["K_msa"] = to_json(msa.K);
    out["difference"] = {{"max_abs_entry_over_max_abs_entry", max_difference},
                         {"translational_eigenvalues", to_json(relative(0))},
                         {"rotational_eigenvalues", to_json(relative(1))}};
    out["eigenvalues"] = {{"translational_fea", to_json(eig[0][0])},
                          {"translational_msa", to_json(eig[0][1])},
                          {"rotational_fea", to_json(eig[1][0])},
                          {"rotational_msa", to_json(eig[1][1])}};
    out["deck"] = fea.deck.string();
    out["deformed_shape"] = (fea.deck.parent_path() / "spm.frd").string();
    out["mesh"] = {{"nodes", fea.nodes}, {"elements", fea.elements}, {"type", "C3D20R"}};
    out["ccx_seconds"] = fea.seconds;
    out["msa_beam_theory"] = to_string(design.beam_theory);
    print_json(out);
    return 0;
  }
  std::cout << "CalculiX model of '" << design.name << "': " << fea.elements << " C3D20R elements, "
            << fea.nodes << " nodes, ccx " << std::setprecision(3) << fea.seconds << " s\n"
            << "deck: " << fea.deck.string() << "\ndeformed shape ("
            << (options.wrench.empty() ? "unit F_x" : "--wrench")
            << "), CalculiX .frd: " << (fea.deck.parent_path() / "spm.frd").string()
            << "\n\nK_fea (N/m, N/rad, N m/rad):\n";
  const std::vector<std::string> rows{"dp_x", "dp_y", "dp_z", "dphi_x", "dphi_y", "dphi_z"};
  const std::vector<std::string> cols{"F_x", "F_y", "F_z", "M_x", "M_y", "M_z"};
  print_matrix(std::cout, fea.K, rows, cols);
  std::cout << "\nK_msa (" << to_string(design.beam_theory) << "):\n";
  print_matrix(std::cout, msa.K, rows, cols);
  std::cout << "\nmax |K_fea - K_msa| / max |K_msa| = " << std::setprecision(3) << max_difference
            << "\n";
  const char* names[2] = {"translational (N/m)", "rotational (N m/rad)"};
  for (int b = 0; b < 2; ++b) {
    std::cout << names[b] << " eigenvalues:\n";
    for (int k = 0; k < 3; ++k) {
      std::cout << "  fea " << std::setw(12) << std::setprecision(6) << eig[b][0](k) << "  msa "
                << std::setw(12) << eig[b][1](k) << "  difference " << std::setprecision(3)
                << std::showpos << 100.0 * relative(b)(k) << std::noshowpos << " %\n";
    }
  }
  return 0;
}

}  // namespace

void add_fea_command(CLI::App& app, Runner& runner) {
  auto options = std::make_shared<FeaOptions>();
  CLI::App* command = app.add_subcommand(
      "fea",
      "the pose as a CalculiX model (links as C3D20R solids, rigid-body joints, torsion-spring "
      "actuators), run with ccx; K_fea at O beside K_msa (N/m, N/rad, N m/rad) and their "
      "differences");
  add_common_options(*command, options->common);
  add_pose_options(*command, options->pose, true);
  command->add_option("--out", options->out,
                      "directory for the deck and ccx's files (default fea-out)");
  command->add_option("--wrench", options->wrench,
                      "Fx,Fy,Fz,Mx,My,Mz at O (N, N m): the load of the deformed shape written to "
                      "the .frd (default: a unit F_x)");
  command
      ->add_option("--elements-along", options->elements_along,
                   "elements along each link (default: one per 3 deg of arc, at least 8)")
      ->check(CLI::Range(4, 1000));
  command
      ->add_option("--elements-across", options->elements_across,
                   "elements across each side of the section (default 2)")
      ->check(CLI::Range(1, 8));
  command->callback([options, &runner] { runner = [options] { return run_fea(*options); }; });
}

}  // namespace msa::cli
