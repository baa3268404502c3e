#pragma once
// Internal to msa_fea: the pieces of a CalculiX deck every robot's model is made of (calculix.cpp
// for the spherical robot, planar_calculix.cpp for the planar one): numbered nodes and elements,
// rigid bodies on mesh faces, revolute joints and actuator springs as *EQUATIONs, C3D20R meshes
// of straight bars, and the six unit load cases at the output.

#include <functional>
#include <optional>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include "msa/fea/calculix.hpp"
#include "msa/types.hpp"

namespace msa::fea::detail {

// CalculiX reads each number of a card in at most 20 characters, and tells integers (degrees of
// freedom) from reals by the decimal point: 12 significant digits, always with an exponent.
std::string number(double value);

struct Writer {
  std::ostringstream nodes, elements, sets, constraints;
  int next_node = 1;
  int next_element = 1;
  /// Large rotations (NLGEOM): point ties, written by write_point_ties. Each pair's points
  /// coincide at rest; a first node 0 is the ground.
  std::vector<std::pair<int, int>> point_ties;

  int node(const Vector3d& p);
};

// A rigid body: reference and rotation nodes (at `at`, O by default) tied to the given nodes.
struct Body {
  int ref = 0;
  int rot = 0;
};
Body rigid_body(Writer& w, const std::string& name, const std::vector<int>& face,
                const Vector3d& at = Vector3d::Zero());

// A linear equation sum c_k u(node_k, dof_k) = 0, the first term dependent.
void equation(Writer& w, const std::vector<std::tuple<int, int, double>>& terms);

// Body B rotates relative to A (or to the ground when A.rot == 0) only about the axis a.
void rotation_parallel(Writer& w, const Body& A, const Body& B, const Vector3d& a);

// The reference nodes of A and B translate together (they sit at the same point: the joint's).
void equal_translations(Writer& w, const Body& A, const Body& B);

// A torsional spring of `stiffness` on the rotation of B relative to A (A.rot == 0: the ground)
// about a; `index` names its element set.
void torsion_spring(Writer& w, const Body& A, const Body& B, const Vector3d& a, double stiffness,
                    int index);

// Large rotations (NLGEOM), where the *EQUATIONs on rotation nodes above are linearised: the point
// `b` of one body is tied to the coincident point `a` of another (a == 0: to the ground) by stiff
// springs on each global translation. Translations are linear in the displacements, so the tie
// holds exactly at any rotation; two such pairs of points on a joint's axis (the bodies' reference
// nodes at the joint and one more node each at O) make an exact revolute joint.
void tie_points(Writer& w, int a, int b);

// The ties' elements (SPRING2 between two bodies, SPRING1 to the ground, one set per direction)
// of `stiffness` (N/m).
void write_point_ties(Writer& w, double stiffness);

// Large rotations: a torsional spring of `stiffness` about an axis as a lever, a SPRINGA of
// stiffness / r^2 from `lever_end` (a point of the turning body at distance r from the axis)
// along the tangent to `anchor` (a point of the other body, or a grounded node, `length` away).
// Its moment is k sin(phi) cos(phi) = k phi (1 - 2 phi^2 / 3 + ...): 0.2 % low at 3 deg.
void lever_spring(Writer& w, int lever_end, int anchor, double stiffness, double r, int index);

// A structured mesh of C3D20R hexahedra, ns x ne x nz elements: position(s, e, z) is the point at
// the fraction s in [0, 1] along and the fractions e, z in [-1/2, 1/2] across, with (along, e, z)
// right-handed. Returns the nodes of the start (s = 0) and end (s = 1) faces.
void brick_mesh(Writer& w, int ns, int ne, int nz,
                const std::function<Vector3d(double, double, double)>& position,
                const std::string& elset, std::vector<int>& start_face, std::vector<int>& end_face);

// The solid mesh of a straight bar from p to q with local axes R (columns x, y, z; x along): a
// rectangle radial_side along y by normal_side along z; `elements_along` along it, or when 0
// about one element per largest side (at least 8); mesh.elements_radial and elements_normal
// across.
void bar_mesh(Writer& w, const Vector3d& p, const Vector3d& q, const Matrix3d& R,
              double radial_side, double normal_side, const MeshOptions& mesh, int elements_along,
              const std::string& elset, std::vector<int>& start_face, std::vector<int>& end_face);

// Ties the nodes of `faces` to the existing body's reference and rotation nodes.
void tie_to_body(Writer& w, const std::string& name, const std::vector<int>& faces,
                 const Body& body);

// The sides (radial, normal) of a rectangle from its constants: A = radial normal,
// I_normal = normal radial^3 / 12.
std::pair<double, double> rectangle_sides(const Section& s);

struct DeckMaterial {
  std::string elset;  // the elements' set
  double youngs_modulus = 0.0;
  double poisson_ratio = 0.0;
};

// The whole deck: nodes, elements, sets, materials and solid sections, constraints, then six unit
// load cases at the output body (translations at its reference node, rotations at its rotation
// node) printing its displacements, and a seventh under `shape_wrench` writing the shape.
Deck assemble_deck(const Writer& w, const std::string& title, const Body& output,
                   const std::vector<DeckMaterial>& materials,
                   const std::optional<Vector6d>& shape_wrench);

// The large-deflection deck (NLGEOM, M48): one step ramping `force` (N, base axes) at `load_node`
// from zero, printing the displacements of the set NPOINTS at each load factor (*TIME POINTS).
Deck assemble_large_deflection_deck(const Writer& w, const std::string& title, const Body& output,
                                    const std::vector<DeckMaterial>& materials, int load_node,
                                    const Vector3d& force, const std::vector<double>& load_factors,
                                    const std::vector<int>& printed_nodes);

}  // namespace msa::fea::detail
