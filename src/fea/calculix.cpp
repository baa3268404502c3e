#include "msa/fea/calculix.hpp"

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

// CalculiX reads each number of a card in at most 20 characters, and tells integers (degrees of
// freedom) from reals by the decimal point: 12 significant digits, always with an exponent.
std::string number(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%.11e", value);
  return buffer;
}

struct Writer {
  std::ostringstream nodes, elements, sets, constraints;
  int next_node = 1;
  int next_element = 1;

  int node(const Vector3d& p) {
    nodes << next_node << ", " << number(p.x()) << ", " << number(p.y()) << ", " << number(p.z())
          << "\n";
    return next_node++;
  }
};

// A rigid body: reference and rotation nodes at O tied to the nodes of one link end face.
struct Body {
  int ref = 0;
  int rot = 0;
};

Body rigid_body(Writer& w, const std::string& name, const std::vector<int>& face) {
  Body body{w.node(Vector3d::Zero()), w.node(Vector3d::Zero())};
  w.sets << "*NSET, NSET=" << name << "\n";
  for (std::size_t k = 0; k < face.size(); ++k) {
    w.sets << face[k] << (k + 1 == face.size() || k % 12 == 11 ? "\n" : ", ");
  }
  w.constraints << "*RIGID BODY, NSET=" << name << ", REF NODE=" << body.ref
                << ", ROT NODE=" << body.rot << "\n";
  return body;
}

// A linear equation sum c_k u(node_k, dof_k) = 0, the first term dependent.
void equation(Writer& w, const std::vector<std::tuple<int, int, double>>& terms) {
  w.constraints << "*EQUATION\n" << terms.size() << "\n";
  for (std::size_t k = 0; k < terms.size(); ++k) {
    const auto& [node, dof, coefficient] = terms[k];
    w.constraints << node << ", " << dof << ", " << number(coefficient)
                  << (k + 1 == terms.size() || k % 4 == 3 ? "\n" : ", ");
  }
}

// Indices of the largest component of a (k) and of the other two (j1, j2).
void axis_indices(const Vector3d& a, int& k, int& j1, int& j2) {
  a.cwiseAbs().maxCoeff(&k);
  j1 = (k + 1) % 3;
  j2 = (k + 2) % 3;
}

// Body B rotates relative to A (or to the ground when A.rot == 0) only about the axis a:
// delta_j = (a_j / a_k) delta_k for j != k, delta = rot_B - rot_A, dependent rot_B's j.
void rotation_parallel(Writer& w, const Body& A, const Body& B, const Vector3d& a) {
  int k, j1, j2;
  axis_indices(a, k, j1, j2);
  for (int j : {j1, j2}) {
    std::vector<std::tuple<int, int, double>> terms{{B.rot, j + 1, 1.0},
                                                    {B.rot, k + 1, -a(j) / a(k)}};
    if (A.rot != 0) {
      terms.emplace_back(A.rot, j + 1, -1.0);
      terms.emplace_back(A.rot, k + 1, a(j) / a(k));
    }
    equation(w, terms);
  }
}

void equal_translations(Writer& w, const Body& A, const Body& B) {
  for (int d = 1; d <= 3; ++d) {
    equation(w, {{B.ref, d, 1.0}, {A.ref, d, -1.0}});
  }
}

// A torsional spring on the rotation of B relative to A (A.rot == 0: the ground) about a: a node
// whose first degree of freedom is (delta_k / a_k), delta parallel to a.
void torsion_spring(Writer& w, const Body& A, const Body& B, const Vector3d& a, double stiffness,
                    int index) {
  int k, j1, j2;
  axis_indices(a, k, j1, j2);
  // A SPRINGA (axial spring) from that node to a fixed node one metre away along x: its energy is
  // (k/2) (rotation about a)^2.
  const int spring = w.node(Vector3d::Zero());
  const int ground = w.node(Vector3d::UnitX());
  std::vector<std::tuple<int, int, double>> terms{{spring, 1, 1.0}, {B.rot, k + 1, -1.0 / a(k)}};
  if (A.rot != 0) {
    terms.emplace_back(A.rot, k + 1, 1.0 / a(k));
  }
  equation(w, terms);
  w.constraints << "*BOUNDARY\n" << spring << ", 2, 3\n" << ground << ", 1, 3\n";
  std::ostringstream element;
  element << "*ELEMENT, TYPE=SPRINGA, ELSET=ESPRING" << index << "\n"
          << w.next_element++ << ", " << spring << ", " << ground << "\n"
          << "*SPRING, ELSET=ESPRING" << index << "\n"
          << number(stiffness) << "\n";
  w.constraints << element.str();
}

// A structured mesh of C3D20R hexahedra, ns x ne x nz elements: position(s, e, z) is the point at
// the fraction s in [0, 1] along and the fractions e, z in [-1/2, 1/2] across, with (along, e, z)
// right-handed. Returns the nodes of the start (s = 0) and end (s = 1) faces.
void brick_mesh(Writer& w, int ns, int ne, int nz,
                const std::function<Vector3d(double, double, double)>& position,
                const std::string& elset, std::vector<int>& start_face,
                std::vector<int>& end_face) {
  std::map<std::tuple<int, int, int>, int> id;
  for (int i = 0; i <= 2 * ns; ++i) {
    for (int j = 0; j <= 2 * ne; ++j) {
      for (int k = 0; k <= 2 * nz; ++k) {
        if ((i % 2) + (j % 2) + (k % 2) > 1) {
          continue;  // no face or volume centres in a 20-node hexahedron
        }
        const int n = w.node(position(static_cast<double>(i) / (2 * ns),
                                      static_cast<double>(j) / (2 * ne) - 0.5,
                                      static_cast<double>(k) / (2 * nz) - 0.5));
        id[{i, j, k}] = n;
        if (i == 0) {
          start_face.push_back(n);
        }
        if (i == 2 * ns) {
          end_face.push_back(n);
        }
      }
    }
  }
  w.elements << "*ELEMENT, TYPE=C3D20R, ELSET=" << elset << "\n";
  // Node order of a 20-node brick in natural coordinates (xi, eta, zeta) in {-1, 0, 1}.
  const int order[20][3] = {{-1, -1, -1}, {1, -1, -1}, {1, 1, -1}, {-1, 1, -1}, {-1, -1, 1},
                            {1, -1, 1},   {1, 1, 1},   {-1, 1, 1}, {0, -1, -1}, {1, 0, -1},
                            {0, 1, -1},   {-1, 0, -1}, {0, -1, 1}, {1, 0, 1},   {0, 1, 1},
                            {-1, 0, 1},   {-1, -1, 0}, {1, -1, 0}, {1, 1, 0},   {-1, 1, 0}};
  for (int a = 0; a < ns; ++a) {
    for (int b = 0; b < ne; ++b) {
      for (int c = 0; c < nz; ++c) {
        w.elements << w.next_element++;
        for (int q = 0; q < 20; ++q) {
          const int i = 2 * a + 1 + order[q][0];
          const int j = 2 * b + 1 + order[q][1];
          const int k = 2 * c + 1 + order[q][2];
          // The element number and 15 nodes on the first line, the other 5 on the next.
          w.elements << (q == 15 ? ",\n" : ", ") << id.at({i, j, k});
        }
        w.elements << "\n";
      }
    }
  }
}

// The solid mesh of one link: xi along the arc, eta along the arc normal, zeta radial
// ((tangent, normal, radial) is right-handed).
void link_mesh(Writer& w, const CurvedBeam& beam, const Vector3d& start, const Vector3d& normal,
               double radial_side, double normal_side, const MeshOptions& mesh,
               const std::string& elset, std::vector<int>& start_face, std::vector<int>& end_face) {
  const int ns =
      mesh.elements_along > 0
          ? mesh.elements_along
          : std::max(
                8, static_cast<int>(std::ceil(beam.arc_angle / (3.0 * 3.14159265358979 / 180.0))));
  const Vector3d tangent_dir = normal.cross(start);
  brick_mesh(
      w, ns, mesh.elements_normal, mesh.elements_radial,
      [&](double s, double e, double z) {
        const double phi = beam.arc_angle * s;
        const Vector3d radial = std::cos(phi) * start + std::sin(phi) * tangent_dir;
        return Vector3d((beam.radius + z * radial_side) * radial + e * normal_side * normal);
      },
      elset, start_face, end_face);
}

// The solid mesh of a straight spoke from p to q with local axes R (columns x, y, z; x along):
// eta along y (the rectangle's radial side), zeta along z. About one element per largest side
// along (at least 8).
void spoke_mesh(Writer& w, const Vector3d& p, const Vector3d& q, const Matrix3d& R,
                double radial_side, double normal_side, const MeshOptions& mesh,
                std::vector<int>& start_face, std::vector<int>& end_face) {
  const double length = (q - p).norm();
  const int ns =
      std::max(8, static_cast<int>(std::ceil(length / std::max(radial_side, normal_side))));
  brick_mesh(
      w, ns, mesh.elements_radial, mesh.elements_normal,
      [&](double s, double e, double z) {
        return Vector3d(p + s * (q - p) + e * radial_side * R.col(1) + z * normal_side * R.col(2));
      },
      "EPLATFORM", start_face, end_face);
}

// Ties the nodes of `faces` to the existing body's reference and rotation nodes.
void tie_to_body(Writer& w, const std::string& name, const std::vector<int>& faces,
                 const Body& body) {
  w.sets << "*NSET, NSET=" << name << "\n";
  for (std::size_t k = 0; k < faces.size(); ++k) {
    w.sets << faces[k] << (k + 1 == faces.size() || k % 12 == 11 ? "\n" : ", ");
  }
  w.constraints << "*RIGID BODY, NSET=" << name << ", REF NODE=" << body.ref
                << ", ROT NODE=" << body.rot << "\n";
}

}  // namespace

Deck calculix_deck(const spm::Design& design, const Matrix3d& Q, const spm::WorkingMode& mode,
                   const MeshOptions& mesh, const std::optional<Vector6d>& shape_wrench) {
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
  const auto sides = [](const Section& s) {
    const double radial = std::sqrt(12.0 * s.inertia_normal / s.area);
    return std::pair<double, double>(radial, s.area / radial);
  };
  const auto [proximal_radial, proximal_normal] = sides(design.proximal.section);
  const auto [distal_radial, distal_normal] = sides(design.distal.section);
  const CurvedBeam proximal = spm::proximal_beam(design);
  const CurvedBeam distal = spm::distal_beam(design);
  const auto [platform_radial, platform_normal] =
      elastic ? sides(design.platform.section) : std::pair<double, double>(0.0, 0.0);
  std::vector<int> hub_face;  // the spokes' inner end faces
  for (int i = 0; i < design.legs; ++i) {
    const spm::LegAxes axes = spm::leg_axes(design, i);
    const Vector3d u = axes.u;
    const Vector3d wv = spm::intermediate_axis(design, i, ik.theta[i]);
    const Vector3d v = Q * axes.v_platform;
    const std::string leg = std::to_string(i + 1);
    std::vector<int> p_start, p_end, d_start, d_end;
    link_mesh(w, proximal, u, u.cross(wv).normalized(), proximal_radial, proximal_normal, mesh,
              "EPROXIMAL", p_start, p_end);
    link_mesh(w, distal, wv, wv.cross(v).normalized(), distal_radial, distal_normal, mesh,
              "EDISTAL", d_start, d_end);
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
      spoke_mesh(w, design.distal.radius * v, Q * spm::platform_hub(design), R, platform_radial,
                 platform_normal, mesh, outer, inner);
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
  std::ostringstream deck;
  deck << "** msa-stiffness: CalculiX model of '" << design.name << "' (SI units)\n"
       << "*NODE, NSET=NALL\n"
       << w.nodes.str() << w.elements.str() << w.sets.str() << "*NSET, NSET=NPLATFORM\n"
       << platform.ref << ", " << platform.rot << "\n";
  const auto material = [&](const std::string& name, const spm::LinkDesign& link) {
    deck << "*MATERIAL, NAME=" << name << "\n*ELASTIC\n"
         << number(link.material.youngs_modulus) << ", " << number(link.material.poisson_ratio)
         << "\n";
  };
  material("MPROXIMAL", design.proximal);
  material("MDISTAL", design.distal);
  deck << "*SOLID SECTION, ELSET=EPROXIMAL, MATERIAL=MPROXIMAL\n"
       << "*SOLID SECTION, ELSET=EDISTAL, MATERIAL=MDISTAL\n";
  if (elastic) {
    deck << "*MATERIAL, NAME=MPLATFORM\n*ELASTIC\n"
         << number(design.platform.material.youngs_modulus) << ", "
         << number(design.platform.material.poisson_ratio) << "\n"
         << "*SOLID SECTION, ELSET=EPLATFORM, MATERIAL=MPLATFORM\n";
  }
  deck << w.constraints.str();
  for (int load = 0; load < 6; ++load) {
    deck << "*STEP\n*STATIC\n*CLOAD, OP=NEW\n"
         << (load < 3 ? platform.ref : platform.rot) << ", " << load % 3 + 1 << ", 1.0\n"
         << "*NODE PRINT, NSET=NPLATFORM\nU\n"
         << (load == 0 && !shape_wrench ? "*NODE FILE\nU\n" : "") << "*END STEP\n";
  }
  if (shape_wrench) {
    deck << "*STEP\n*STATIC\n*CLOAD, OP=NEW\n";
    for (int k = 0; k < 6; ++k) {
      deck << (k < 3 ? platform.ref : platform.rot) << ", " << k % 3 + 1 << ", "
           << number((*shape_wrench)(k)) << "\n";
    }
    deck << "*NODE FILE\nU\n*END STEP\n";
  }
  Deck result;
  result.text = deck.str();
  result.platform_node = platform.ref;
  result.platform_rotation_node = platform.rot;
  result.nodes = w.next_node - 1;
  result.elements = w.next_element - 1;
  return result;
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
