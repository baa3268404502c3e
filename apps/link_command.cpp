// msa-stiffness link DESIGN --link proximal|distal [--json]
// The 6x6 compliance of one curved link in the paper's tip frame (interface.md).
#include <iostream>
#include <memory>

#include "commands.hpp"
#include "mechanism_commands.hpp"
#include "msa/constants.hpp"
#include "msa/elements/curved_beam.hpp"
#include "msa/io/design_yaml.hpp"
#include "msa/spm/kinematics.hpp"

namespace msa::cli {

namespace {

struct LinkOptions {
  CommonOptions common;
  std::string link;
};

int run_link(const LinkOptions& options) {
  if (is_mechanism_file(options.common)) {
    return run_mechanism_link(options.common, options.link);
  }
  if (options.link != "proximal" && options.link != "distal") {
    throw UsageError(options.link.empty()
                         ? std::string("--link is required")
                         : "--link: " + options.link + " not in {proximal,distal}");
  }
  const spm::Design design = load_design_file(options.common);
  const bool proximal = options.link == "proximal";
  // Leg 1 at the home orientation, working mode '+', places the link (spm-convention.md).
  const std::optional<double> theta =
      spm::leg_inverse_kinematics(design, 0, Matrix3d::Identity(), +1);
  if (!theta) {
    throw PoseError(
        "leg 1 cannot reach the home orientation in working mode '+', so the link's "
        "frame is undefined");
  }
  const spm::LegGeometry g = spm::leg_geometry(design, 0, Matrix3d::Identity(), *theta);
  const Vector3d end = proximal ? g.w : g.v;
  const CurvedBeam beam = proximal ? spm::proximal_beam(design) : spm::distal_beam(design);
  const ArcPlacement& placement = proximal ? g.proximal_arc : g.distal_arc;
  const Matrix6d C = curved_beam_tip_compliance(beam);
  const Matrix3d frame = arc_tip_frame(beam, placement);
  if (!C.allFinite()) {
    throw std::logic_error("the link compliance is not finite");  // validated design: a defect
  }

  if (options.common.json) {
    nlohmann::json out;
    out["design"] = design.name;
    out["link"] = options.link;
    out["beam_theory"] = to_string(design.beam_theory);
    out["compliance"] = to_json(C);
    out["frame"] = {{"e1", to_json(Vector3d(frame.col(0)))},
                    {"e2", to_json(Vector3d(frame.col(1)))},
                    {"e3", to_json(Vector3d(frame.col(2)))}};
    out["tip_point"] = to_json(Vector3d(beam.radius * end));
    out["ordering"] = "rows (u1, u2, u3, theta1, theta2, theta3), columns (F1, F2, F3, M1, M2, M3)";
    out["units"] = "m/N, 1/N (= m/(N m) = rad/N), rad/(N m)";
    print_json(out);
    return 0;
  }
  std::cout << "Compliance of the " << options.link << " link of '" << design.name << "' ("
            << to_string(design.beam_theory) << "), clamped at R " << (proximal ? "u_1" : "w_1")
            << ", loaded at R " << (proximal ? "w_1" : "v_1") << "\nleg 1 at home, mode +; radius "
            << beam.radius << " m, arc " << beam.arc_angle / kDegree << " deg\n\n";
  // Components below 1e-15 are rounding residue of exact zeros.
  const Matrix3d shown = frame.unaryExpr([](double x) { return std::abs(x) < 1e-15 ? 0.0 : x; });
  std::cout << "Tip frame in B:  e1 (tangent, into the link) = " << shown.col(0).transpose()
            << "\n                 e2 (outward radial)         = " << shown.col(1).transpose()
            << "\n                 e3 = e1 x e2 (arc normal)   = " << shown.col(2).transpose()
            << "\n\n";
  std::cout << "C (translation first; m/N, 1/N, rad/(N m)):\n";
  print_matrix(std::cout, C, {"u1", "u2", "u3", "theta1", "theta2", "theta3"},
               {"F1", "F2", "F3", "M1", "M2", "M3"});
  return 0;
}

}  // namespace

void add_link_command(CLI::App& app, Runner& runner) {
  auto options = std::make_shared<LinkOptions>();
  CLI::App* command = app.add_subcommand(
      "link",
      "6x6 compliance of one curved link, clamped at its base-side end (u_1 for proximal, w_1 "
      "for distal) and loaded at the other, at leg 1's home pose, in the paper's tip frame "
      "(e1 tangent into the link, e2 outward radial, e3 = e1 x e2), translation first; "
      "units m/N, 1/N, rad/(N m)");
  add_common_options(*command, options->common);
  command->add_option("--link", options->link,
                      "which link: proximal or distal (a mechanism file: an element's name; "
                      "none lists them)");
  command->callback([options, &runner] { runner = [options] { return run_link(*options); }; });
}

}  // namespace msa::cli
