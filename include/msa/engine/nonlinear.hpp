#pragma once
/// @file
/// The geometrically nonlinear static solution of a structure of co-rotational elements under a
/// wrench at its output node: large displacements and rotations, small strains
/// (docs/model.md, section 8: M44-M46).
///
/// This first form holds flexible elements between nodes, clamped nodes and one loaded output
/// node (no joints or rigid links yet: those of the general structure model are the next step).
/// Newton-Raphson with load stepping follows the load from zero; along the path the tangent is
/// watched, and where it stops being positive definite (buckling, a limit point) the solver stops
/// and reports the critical load factor instead of iterating through it.

#include <optional>
#include <string>
#include <vector>

#include "msa/elements/corotational.hpp"
#include "msa/types.hpp"

namespace msa::engine {

struct NonlinearElement {
  int first_node = 0;
  int second_node = 0;
  CorotationalElement element;
  std::string label;  ///< for messages
};

struct NonlinearStructure {
  std::vector<Vector3d> positions;  ///< the nodes at rest, m
  std::vector<NonlinearElement> elements;
  std::vector<int> clamped;  ///< nodes held in place and orientation
  int output = -1;           ///< the node where the wrench acts and the stiffness is reported
};

/// Checks indices, that the output is a free node, that every node has an element, and that
/// some node is clamped. Throws InvalidInput naming the element or node.
void check_nonlinear_structure(const NonlinearStructure& structure);

struct NonlinearOptions {
  int load_steps = 10;      ///< equal load increments from 0 to the full wrench
  int max_iterations = 30;  ///< Newton iterations per step before the step is halved
  int max_halvings = 8;     ///< halvings of a step that does not converge
  /// Converged when the residual (out-of-balance forces, moments divided by the structure's
  /// size) is below tolerance times the applied load, and the last correction moved no node by
  /// more than tolerance times the structure's size.
  double tolerance = 1e-10;
  /// Locate a limit point to this fraction of the load (bisection of the load factor).
  double critical_tolerance = 1e-6;
};

struct LoadStep {
  double load_factor = 0.0;  ///< fraction of the wrench applied
  int iterations = 0;        ///< Newton iterations to converge
  double residual = 0.0;     ///< final relative residual
};

enum class NonlinearStatus {
  converged,    ///< the whole wrench is carried
  limit_point,  ///< the tangent lost positive definiteness at critical_load_factor
  diverged,     ///< Newton failed even with the smallest step
};

struct NonlinearSolution {
  NonlinearStatus status = NonlinearStatus::converged;
  /// Every node at the last equilibrium reached (the full load when converged).
  std::vector<NodeState> nodes;
  double load_factor = 0.0;  ///< the load factor of that equilibrium
  /// The output node's displacement and rotation vector there, (dp; phi), m and rad.
  Vector6d output_deflection = Vector6d::Zero();
  /// The tangent stiffness at the output there (material plus geometric parts, every other node
  /// free to follow): dW = K dt for a small extra twist dt (dp; dphi, spatial). At zero load it is
  /// the linear condensed stiffness.
  Matrix6d tangent_stiffness = Matrix6d::Zero();
  std::vector<LoadStep> steps;
  /// Where the tangent stopped being positive definite, as a fraction of the wrench.
  std::optional<double> critical_load_factor;
  std::string message;  ///< what happened, for a report
};

/// Follows `wrench` (F; M at the output node, global axes, N and N m) from zero. Throws
/// InvalidInput for a bad structure or options, SingularConfiguration when the unloaded structure
/// is a mechanism.
NonlinearSolution solve_nonlinear(const NonlinearStructure& structure, const Vector6d& wrench,
                                  const NonlinearOptions& options = {});

}  // namespace msa::engine
