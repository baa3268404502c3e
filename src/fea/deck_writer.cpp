#include "deck_writer.hpp"

#include <cmath>
#include <cstdio>
#include <map>
#include <utility>

#include "msa/section.hpp"

namespace msa::fea::detail {

std::string number(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%.11e", value);
  return buffer;
}

int Writer::node(const Vector3d& p) {
  nodes << next_node << ", " << number(p.x()) << ", " << number(p.y()) << ", " << number(p.z())
        << "\n";
  return next_node++;
}

namespace {
// The nodes of a set's data lines, at most 12 per line (CalculiX reads 16 entries a line).
void write_node_list(std::ostream& out, const std::vector<int>& nodes) {
  for (std::size_t k = 0; k < nodes.size(); ++k) {
    out << nodes[k] << (k + 1 == nodes.size() || k % 12 == 11 ? "\n" : ", ");
  }
}
}  // namespace

Body rigid_body(Writer& w, const std::string& name, const std::vector<int>& face,
                const Vector3d& at) {
  Body body{w.node(at), w.node(at)};
  w.sets << "*NSET, NSET=" << name << "\n";
  write_node_list(w.sets, face);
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

namespace {
// Indices of the largest component of a (k) and of the other two (j1, j2).
void axis_indices(const Vector3d& a, int& k, int& j1, int& j2) {
  a.cwiseAbs().maxCoeff(&k);
  j1 = (k + 1) % 3;
  j2 = (k + 2) % 3;
}
}  // namespace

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

void tie_points(Writer& w, int a, int b) {
  w.point_ties.emplace_back(a, b);
}

void write_point_ties(Writer& w, double stiffness) {
  for (int d = 1; d <= 3; ++d) {
    std::ostringstream between;   // SPRING2: the two nodes
    std::ostringstream grounded;  // SPRING1: the node
    for (const auto& [a, b] : w.point_ties) {
      if (a == 0) {
        grounded << w.next_element++ << ", " << b << "\n";
      } else {
        between << w.next_element++ << ", " << b << ", " << a << "\n";
      }
    }
    const std::string tag = std::to_string(d);
    // Under *SPRING the degrees of freedom (integers) come first, then the stiffness (a real).
    if (!between.str().empty()) {
      w.constraints << "*ELEMENT, TYPE=SPRING2, ELSET=ETIE" << tag << "\n"
                    << between.str() << "*SPRING, ELSET=ETIE" << tag << "\n"
                    << d << ", " << d << "\n"
                    << number(stiffness) << "\n";
    }
    if (!grounded.str().empty()) {
      w.constraints << "*ELEMENT, TYPE=SPRING1, ELSET=EGROUND" << tag << "\n"
                    << grounded.str() << "*SPRING, ELSET=EGROUND" << tag << "\n"
                    << d << "\n"
                    << number(stiffness) << "\n";
    }
  }
}

void lever_spring(Writer& w, int lever_end, int anchor, double stiffness, double r, int index) {
  w.constraints << "*ELEMENT, TYPE=SPRINGA, ELSET=ESPRING" << index << "\n"
                << w.next_element++ << ", " << lever_end << ", " << anchor << "\n"
                << "*SPRING, ELSET=ESPRING" << index << "\n"
                << number(stiffness / (r * r)) << "\n";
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

// eta along y (the rectangle's radial side), zeta along z.
void bar_mesh(Writer& w, const Vector3d& p, const Vector3d& q, const Matrix3d& R,
              double radial_side, double normal_side, const MeshOptions& mesh, int elements_along,
              const std::string& elset, std::vector<int>& start_face, std::vector<int>& end_face) {
  const double length = (q - p).norm();
  const int ns =
      elements_along > 0
          ? elements_along
          : std::max(8, static_cast<int>(std::ceil(length / std::max(radial_side, normal_side))));
  brick_mesh(
      w, ns, mesh.elements_radial, mesh.elements_normal,
      [&](double s, double e, double z) {
        return Vector3d(p + s * (q - p) + e * radial_side * R.col(1) + z * normal_side * R.col(2));
      },
      elset, start_face, end_face);
}

// Ties the nodes of `faces` to the existing body's reference and rotation nodes.
void tie_to_body(Writer& w, const std::string& name, const std::vector<int>& faces,
                 const Body& body) {
  w.sets << "*NSET, NSET=" << name << "\n";
  write_node_list(w.sets, faces);
  w.constraints << "*RIGID BODY, NSET=" << name << ", REF NODE=" << body.ref
                << ", ROT NODE=" << body.rot << "\n";
}

std::pair<double, double> rectangle_sides(const Section& s) {
  const double radial = std::sqrt(12.0 * s.inertia_normal / s.area);
  return {radial, s.area / radial};
}

namespace {
// What every deck starts with: nodes, elements, sets, materials and sections, constraints.
void write_model(std::ostream& deck, const Writer& w, const std::string& title, const Body& output,
                 const std::vector<DeckMaterial>& materials) {
  deck << "** msa-stiffness: CalculiX model of " << title << " (SI units)\n"
       << "*NODE, NSET=NALL\n"
       << w.nodes.str() << w.elements.str() << w.sets.str() << "*NSET, NSET=NPLATFORM\n"
       << output.ref << ", " << output.rot << "\n";
  for (const DeckMaterial& m : materials) {
    deck << "*MATERIAL, NAME=M" << m.elset << "\n*ELASTIC\n"
         << number(m.youngs_modulus) << ", " << number(m.poisson_ratio) << "\n"
         << "*SOLID SECTION, ELSET=" << m.elset << ", MATERIAL=M" << m.elset << "\n";
  }
  deck << w.constraints.str();
}
// The deck's text with what its readers need: the output body's nodes and the model's size.
Deck finished_deck(std::string text, const Writer& w, const Body& output) {
  Deck result;
  result.text = std::move(text);
  result.platform_node = output.ref;
  result.platform_rotation_node = output.rot;
  result.nodes = w.next_node - 1;
  result.elements = w.next_element - 1;
  return result;
}
}  // namespace

Deck assemble_deck(const Writer& w, const std::string& title, const Body& output,
                   const std::vector<DeckMaterial>& materials,
                   const std::optional<Vector6d>& shape_wrench) {
  std::ostringstream deck;
  write_model(deck, w, title, output, materials);
  for (int load = 0; load < 6; ++load) {
    deck << "*STEP\n*STATIC\n*CLOAD, OP=NEW\n"
         << (load < 3 ? output.ref : output.rot) << ", " << load % 3 + 1 << ", 1.0\n"
         << "*NODE PRINT, NSET=NPLATFORM\nU\n"
         << (load == 0 && !shape_wrench ? "*NODE FILE\nU\n" : "") << "*END STEP\n";
  }
  if (shape_wrench) {
    deck << "*STEP\n*STATIC\n*CLOAD, OP=NEW\n";
    for (int k = 0; k < 6; ++k) {
      deck << (k < 3 ? output.ref : output.rot) << ", " << k % 3 + 1 << ", "
           << number((*shape_wrench)(k)) << "\n";
    }
    deck << "*NODE FILE\nU\n*END STEP\n";
  }
  return finished_deck(deck.str(), w, output);
}

Deck assemble_large_deflection_deck(const Writer& w, const std::string& title, const Body& output,
                                    const std::vector<DeckMaterial>& materials, int load_node,
                                    const Vector3d& force, const std::vector<double>& load_factors,
                                    const std::vector<int>& printed_nodes) {
  std::ostringstream deck;
  write_model(deck, w, title, output, materials);
  deck << "*NSET, NSET=NPOINTS\n";
  write_node_list(deck, printed_nodes);
  deck << "*TIME POINTS, NAME=TLEVELS\n";
  for (std::size_t k = 0; k < load_factors.size(); ++k) {
    deck << number(load_factors[k]) << (k + 1 == load_factors.size() || k % 6 == 5 ? "\n" : ", ");
  }
  // One step, the load ramped over its unit time (the load factor), at most 1/20 of it per
  // increment so that every increment starts close to its equilibrium.
  deck << "*STEP, NLGEOM, INC=10000\n*STATIC\n"
       << number(0.05) << ", " << number(1.0) << ", " << number(1e-6) << ", " << number(0.05)
       << "\n*CLOAD\n";
  for (int k = 0; k < 3; ++k) {
    deck << load_node << ", " << k + 1 << ", " << number(force(k)) << "\n";
  }
  deck << "*NODE PRINT, NSET=NPOINTS, TIME POINTS=TLEVELS\nU\n*NODE FILE\nU\n*END STEP\n";
  return finished_deck(deck.str(), w, output);
}

}  // namespace msa::fea::detail
