#include "msa/fea/calculix.hpp"

#include "deck_writer.hpp"
#include "msa/constants.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <map>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "msa/errors.hpp"
#include "msa/spatial.hpp"
#include "msa/spm/stiffness.hpp"
#include "msa/sys/output_files.hpp"
#include "msa/sys/process.hpp"

namespace msa::fea {

namespace {

using detail::brick_mesh;
using detail::Writer;

// The solid mesh of one link placed as the beam model places it (spm::leg_geometry): xi along
// the arc, eta along the arc normal, zeta radial ((tangent, normal, radial) is right-handed).
void link_mesh(Writer& w, const CurvedBeam& beam, const ArcPlacement& arc, double radial_side,
               double normal_side, const MeshOptions& mesh, const std::string& elset,
               std::vector<int>& start_face, std::vector<int>& end_face) {
  // At least one element per 3 deg of arc (docs/validation.md), at least 8; the 1e-9 keeps an
  // arc of a whole number of 3 deg steps (90 deg: 30) from gaining one by rounding.
  const int ns =
      mesh.elements_along > 0
          ? mesh.elements_along
          : std::max(8, static_cast<int>(std::ceil(beam.arc_angle / (3.0 * kDegree) - 1e-9)));
  const Vector3d& start = arc.start_direction;
  const Vector3d& normal = arc.normal;
  const Vector3d tangent_dir = normal.cross(start);
  brick_mesh(
      w, ns, mesh.elements_normal, mesh.elements_radial,
      [&](double s, double e, double z) {
        const double phi = beam.arc_angle * s;
        const Vector3d radial = std::cos(phi) * start + std::sin(phi) * tangent_dir;
        return Vector3d(arc.centre + (beam.radius + z * radial_side) * radial +
                        e * normal_side * normal);
      },
      elset, start_face, end_face);
}

}  // namespace

Deck calculix_deck(const spm::Design& design, const Matrix3d& Q, const spm::WorkingMode& mode,
                   const MeshOptions& mesh, const std::optional<Vector6d>& shape_wrench) {
  using namespace detail;
  for (const spm::LinkDesign* link : {&design.proximal, &design.distal}) {
    if (link->section.shape != SectionShape::rectangle) {
      throw InvalidInput("section.shape", "rectangle for the CalculiX model",
                         to_string(link->section.shape));
    }
  }
  const bool elastic = spm::has_elastic_platform(design);
  if (elastic && design.platform.section.shape != SectionShape::rectangle) {
    throw InvalidInput("platform.section.shape", "rectangle for the CalculiX model",
                       to_string(design.platform.section.shape));
  }
  const spm::InverseKinematics ik = spm::checked_inverse_kinematics(design, Q, mode, 0.0, false);
  Writer w;
  const Body platform{w.node(Vector3d::Zero()), w.node(Vector3d::Zero())};
  // Section sides from the constants (rectangle: A = radial normal, I_normal = normal radial^3/12).
  const auto sides = rectangle_sides;
  const auto [proximal_radial, proximal_normal] = sides(design.proximal.section);
  const auto [distal_radial, distal_normal] = sides(design.distal.section);
  const CurvedBeam proximal = spm::proximal_beam(design);
  const CurvedBeam distal = spm::distal_beam(design);
  const auto [platform_radial, platform_normal] =
      elastic ? sides(design.platform.section) : std::pair<double, double>(0.0, 0.0);
  std::vector<int> hub_face;  // the spokes' inner end faces
  for (int i = 0; i < design.legs; ++i) {
    const spm::LegGeometry g = spm::leg_geometry(design, i, Q, ik.theta[i]);
    const Vector3d& u = g.u;
    const Vector3d& wv = g.w;
    const Vector3d& v = g.v;
    const std::string leg = std::to_string(i + 1);
    std::vector<int> p_start, p_end, d_start, d_end;
    link_mesh(w, proximal, g.proximal_arc, proximal_radial, proximal_normal, mesh, "EPROXIMAL",
              p_start, p_end);
    link_mesh(w, distal, g.distal_arc, distal_radial, distal_normal, mesh, "EDISTAL", d_start,
              d_end);
    const Body b1 = rigid_body(w, "NP" + leg + "A", p_start);
    const Body b2 = rigid_body(w, "NP" + leg + "B", p_end);
    const Body b3 = rigid_body(w, "ND" + leg + "A", d_start);
    const Body b4 = rigid_body(w, "ND" + leg + "B", d_end);
    const bool base = design.actuation[i] == spm::Actuation::base;
    // Joint 1-2 about u: translations fixed, rotation about u only (elastic when base-actuated).
    w.constraints << "*BOUNDARY\n" << b1.ref << ", 1, 3\n";
    rotation_parallel(w, Body{}, b1, u);
    // Joint 3-4 about w (elastic when middle-actuated); the reference nodes at O make the rigid
    // segment R1 w -> R2 w part of the distal body.
    equal_translations(w, b2, b3);
    rotation_parallel(w, b2, b3, wv);
    // Joint 5-6 about v to the platform: its rigid body, or the outer end of the leg's spoke,
    // whose inner end is tied to the platform body (M34: the hub, rigid to O, is that body).
    Body platform_side = platform;
    if (elastic) {
      const Matrix3d R = Q * spm::platform_spoke_frame(design, i);
      std::vector<int> outer, inner;
      bar_mesh(w, design.distal.radius * v, Q * spm::platform_hub(design), R, platform_radial,
               platform_normal, mesh, 0, "EPLATFORM", outer, inner);
      platform_side = rigid_body(w, "NS" + leg + "A", outer);
      hub_face.insert(hub_face.end(), inner.begin(), inner.end());
    }
    equal_translations(w, platform_side, b4);
    rotation_parallel(w, platform_side, b4, v);
    if (base) {
      torsion_spring(w, Body{}, b1, u, design.actuator_stiffness, i + 1);
    } else {
      torsion_spring(w, b2, b3, wv, design.actuator_stiffness, i + 1);
    }
  }
  if (elastic) {
    tie_to_body(w, "NHUB", hub_face, platform);
  }
  std::vector<DeckMaterial> materials{
      {"EPROXIMAL", design.proximal.material.youngs_modulus,
       design.proximal.material.poisson_ratio},
      {"EDISTAL", design.distal.material.youngs_modulus, design.distal.material.poisson_ratio}};
  if (elastic) {
    materials.push_back({"EPLATFORM", design.platform.material.youngs_modulus,
                         design.platform.material.poisson_ratio});
  }
  return assemble_deck(w, "'" + design.name + "'", platform, materials, shape_wrench);
}

Matrix6d compliance_from_dat(const std::string& dat, int platform_node, int rotation_node) {
  Matrix6d C = Matrix6d::Constant(std::nan(""));
  std::istringstream in(dat);
  std::string line;
  int step = -1;
  while (std::getline(in, line)) {
    if (line.find("displacements") != std::string::npos) {
      ++step;
      continue;
    }
    std::istringstream fields(line);
    int node = 0;
    double a = 0, b = 0, c = 0;
    if (step >= 0 && step < 6 && (fields >> node >> a >> b >> c)) {
      const int row = node == platform_node ? 0 : (node == rotation_node ? 3 : -1);
      if (row >= 0) {
        C(row, step) = a;
        C(row + 1, step) = b;
        C(row + 2, step) = c;
      }
    }
  }
  if (!C.allFinite()) {
    throw std::runtime_error("the CalculiX results lack some platform displacements");
  }
  return C;
}

FeaResult run_calculix(const Deck& deck, const std::filesystem::path& directory,
                       const std::string& job) {
  sys::create_output_directory(directory.string(), "--out");
  const std::filesystem::path inp = directory / (job + ".inp");
  {
    sys::OutputFiles outputs;
    outputs.open(inp.string(), "--out") << deck.text;
    outputs.commit();
  }
  // ccx without a shell: an argument vector, the directory as its working directory, a timeout,
  // and killed with this process (sys::run_process).
  sys::ProcessRequest request;
  request.arguments = {"ccx", "-i", job};
  request.working_directory = directory.string();
  request.log_path = (directory / (job + ".log")).string();
  request.environment = {{"OMP_NUM_THREADS", "2"}};
  request.timeout_seconds = 3600.0;
  // Stale results of an earlier run must not be read as this run's.
  std::error_code ignored;
  std::filesystem::remove(directory / (job + ".dat"), ignored);
  const auto start = std::chrono::steady_clock::now();
  const sys::ProcessResult status = sys::run_process(request, "install Debian's calculix-ccx");
  FeaResult result;
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::ifstream dat_file(directory / (job + ".dat"));
  std::stringstream dat;
  dat << dat_file.rdbuf();
  if (!status.succeeded() || dat.str().empty()) {
    throw EnvironmentFailure("ccx failed (see " + (directory / (job + ".log")).string() +
                             "): " + sys::last_line_of(request.log_path));
  }
  result.compliance =
      compliance_from_dat(dat.str(), deck.platform_node, deck.platform_rotation_node);
  result.compliance = 0.5 * (result.compliance + result.compliance.transpose());
  result.K = result.compliance.inverse();
  result.deck = inp;
  result.nodes = deck.nodes;
  result.elements = deck.elements;
  return result;
}

}  // namespace msa::fea
