// The nonlinear static solution: Newton-Raphson with load stepping on co-rotational elements,
// limit points by the tangent's positive definiteness (docs/model.md, section 8: M44-M46).
#include "msa/engine/nonlinear.hpp"

#include <Eigen/LU>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>
#include <Eigen/SparseLU>
#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

#include "msa/errors.hpp"

namespace msa::engine {

namespace {

using SparseMatrix = Eigen::SparseMatrix<double>;

// The unknowns: six per free node, (dp; dphi) in global axes.
struct Numbering {
  std::vector<int> first;  // first unknown of each node, -1 if clamped
  int size = 0;
};

Numbering number_nodes(const NonlinearStructure& s) {
  Numbering numbering;
  numbering.first.assign(s.positions.size(), 0);
  for (const int node : s.clamped) {
    numbering.first[node] = -1;
  }
  for (int& first : numbering.first) {
    if (first == 0) {
      first = numbering.size;
      numbering.size += 6;
    }
  }
  return numbering;
}

double nonlinear_structure_size(const NonlinearStructure& s) {
  double size = 0.0;
  for (const Vector3d& p : s.positions) {
    size = std::max(size, (p - s.positions.front()).norm());
  }
  return std::max(size, 1e-3);
}

// Forces and moments on one scale: moments divided by the structure's size (M45).
double scaled_norm(const VectorXd& v, double length) {
  double sum = 0.0;
  for (Eigen::Index k = 0; k < v.size(); ++k) {
    const double x = (k % 6) < 3 ? v(k) : v(k) / length;
    sum += x * x;
  }
  return std::sqrt(sum);
}

// The internal forces and the tangent of every element, assembled over the free unknowns (M44).
void assemble(const NonlinearStructure& s, const Numbering& numbering,
              const std::vector<NodeState>& nodes, VectorXd& internal, SparseMatrix& tangent) {
  internal.setZero(numbering.size);
  std::vector<Eigen::Triplet<double>> triplets;
  triplets.reserve(s.elements.size() * 144);
  for (const NonlinearElement& e : s.elements) {
    const CorotationalResponse r =
        corotational_response(e.element, nodes[e.first_node], nodes[e.second_node]);
    const int ends[2] = {numbering.first[e.first_node], numbering.first[e.second_node]};
    for (int a = 0; a < 2; ++a) {
      if (ends[a] < 0) {
        continue;
      }
      internal.segment<6>(ends[a]) += r.internal_force.segment<6>(6 * a);
      for (int b = 0; b < 2; ++b) {
        if (ends[b] < 0) {
          continue;
        }
        for (int row = 0; row < 6; ++row) {
          for (int col = 0; col < 6; ++col) {
            triplets.emplace_back(ends[a] + row, ends[b] + col,
                                  r.tangent(6 * a + row, 6 * b + col));
          }
        }
      }
    }
  }
  tangent.resize(numbering.size, numbering.size);
  tangent.setFromTriplets(triplets.begin(), triplets.end());
}

void apply_increment(const Numbering& numbering, const VectorXd& increment,
                     std::vector<NodeState>& nodes) {
  for (std::size_t n = 0; n < nodes.size(); ++n) {
    const int first = numbering.first[n];
    if (first >= 0) {
      nodes[n].position += increment.segment<3>(first);
      nodes[n].rotation = rotation_matrix(increment.segment<3>(first + 3)) * nodes[n].rotation;
    }
  }
}

// Is the tangent still positive definite (M46)? Its determinant keeps the sign it has at rest
// (+1) until an eigenvalue crosses zero: a limit point or a bifurcation (LU, any tangent). When the
// tangent is symmetric (forces only: at equilibrium the elements' moments at each node cancel), an
// LDL^T also counts eigenvalues crossing in pairs (a square column's two buckling modes). Under an
// applied moment the tangent is not symmetric (a fixed moment vector is not conservative in 3-D)
// and its symmetric part may be indefinite on a stable path (a cantilever rolled up by a tip
// moment), so only the determinant is used there.
bool positive_definite(const SparseMatrix& tangent,
                       Eigen::SparseLU<SparseMatrix, Eigen::COLAMDOrdering<int>>& lu) {
  lu.compute(tangent);
  if (lu.info() != Eigen::Success || lu.signDeterminant() <= 0.0) {
    return false;
  }
  const SparseMatrix transpose = tangent.transpose();
  const double asymmetry = (tangent - transpose).norm();
  if (asymmetry > 1e-9 * tangent.norm()) {
    return true;
  }
  const SparseMatrix symmetric = 0.5 * (tangent + transpose);
  Eigen::SimplicialLDLT<SparseMatrix> ldlt(symmetric);
  return ldlt.info() == Eigen::Success && (ldlt.vectorD().array() > 0.0).all();
}

class NewtonSolver {
 public:
  NewtonSolver(const NonlinearStructure& s, const Vector6d& wrench, const NonlinearOptions& options)
      : s_(s),
        options_(options),
        numbering_(number_nodes(s)),
        length_(nonlinear_structure_size(s)) {
    load_.setZero(numbering_.size);
    load_.segment<6>(numbering_.first[s.output]) = wrench;
    load_norm_ = scaled_norm(load_, length_);
  }

  // Newton from `nodes` to equilibrium at `factor` (M45); false if it does not converge.
  bool equilibrate(std::vector<NodeState>& nodes, double factor, LoadStep& step) {
    VectorXd internal;
    SparseMatrix tangent;
    for (int iteration = 1; iteration <= options_.max_iterations; ++iteration) {
      assemble(s_, numbering_, nodes, internal, tangent);
      const VectorXd residual = factor * load_ - internal;
      lu_.compute(tangent);
      if (lu_.info() != Eigen::Success) {
        return false;
      }
      const VectorXd increment = lu_.solve(residual);
      if (!increment.allFinite()) {
        return false;
      }
      apply_increment(numbering_, increment, nodes);
      // The residual before this correction and the correction itself are both small: Newton's
      // quadratic convergence makes the state after it better still.
      const double relative = scaled_norm(residual, length_) / load_norm_;
      const double moved = scaled_norm(increment, 1.0 / length_);
      step.iterations = iteration;
      step.residual = relative;
      // Or the correction is down to the rounding of the positions: the out-of-balance force
      // left is the rounding of the internal forces (eps EA, 1e-8 N for a steel bar of 2 cm^2),
      // which a small load's tolerance can be below.
      constexpr double kRoundingOfPositions = 1e-14;
      if ((relative <= options_.tolerance && moved <= options_.tolerance * length_) ||
          moved <= kRoundingOfPositions * length_) {
        return true;
      }
    }
    return false;
  }

  // The tangent at `nodes`, its positive definiteness, and the condensed stiffness at the output
  // through (K^-1)_oo = (K_oo - K_oi K_ii^-1 K_io)^-1 (M46).
  bool stable(const std::vector<NodeState>& nodes) {
    VectorXd internal;
    SparseMatrix tangent;
    assemble(s_, numbering_, nodes, internal, tangent);
    last_tangent_ = tangent;
    return positive_definite(tangent, lu_);
  }

  Matrix6d output_stiffness() {
    lu_.compute(last_tangent_);
    if (lu_.info() != Eigen::Success) {
      throw SingularConfiguration(
          "the structure's tangent stiffness is singular: it is a mechanism or at a limit point");
    }
    MatrixXd unit = MatrixXd::Zero(numbering_.size, 6);
    unit.block<6, 6>(numbering_.first[s_.output], 0).setIdentity();
    const MatrixXd solved = lu_.solve(unit);
    const Matrix6d compliance = solved.block<6, 6>(numbering_.first[s_.output], 0);
    const Matrix6d K = compliance.inverse();
    if (!K.allFinite()) {
      throw SingularConfiguration("the structure's tangent stiffness at the output is not finite");
    }
    return K;
  }

  NonlinearSolution run() {
    NonlinearSolution solution;
    std::vector<NodeState> nodes(s_.positions.size());
    for (std::size_t n = 0; n < nodes.size(); ++n) {
      nodes[n].position = s_.positions[n];
    }
    if (!stable(nodes)) {
      throw SingularConfiguration(
          "the unloaded structure is not stable: its stiffness is not positive definite (a "
          "mechanism, or an element with a non-positive stiffness)");
    }
    double factor = 0.0;
    const double full_step = 1.0 / options_.load_steps;
    double step_size = full_step;
    int halvings = 0;
    while (load_norm_ > 0.0 && factor < 1.0) {
      const double target = std::min(1.0, factor + step_size);
      std::vector<NodeState> trial = nodes;
      LoadStep step;
      step.load_factor = target;
      if (!equilibrate(trial, target, step)) {
        if (++halvings > options_.max_halvings) {
          solution.status = NonlinearStatus::diverged;
          solution.message = "Newton's method did not converge beyond the load factor " +
                             std::to_string(factor) + " even with steps of " +
                             std::to_string(step_size) + " (more load steps may help)";
          break;
        }
        step_size *= 0.5;
        continue;
      }
      if (!stable(trial)) {
        solution.critical_load_factor = locate_limit(nodes, factor, target);
        solution.status = NonlinearStatus::limit_point;
        std::ostringstream text;
        text << "the tangent stiffness stops being positive definite at " << std::setprecision(6)
             << *solution.critical_load_factor
             << " of the load (buckling or a limit point); the state reported is the last "
                "stable equilibrium";
        solution.message = text.str();
        break;
      }
      nodes = std::move(trial);
      factor = target;
      solution.steps.push_back(step);
      halvings = 0;
      step_size = std::min(full_step, 2.0 * step_size);
    }
    if (solution.status == NonlinearStatus::converged) {
      solution.message = "converged in " + std::to_string(solution.steps.size()) + " load steps";
    }
    stable(nodes);
    solution.tangent_stiffness = output_stiffness();
    solution.load_factor = factor;
    const NodeState& out = nodes[s_.output];
    solution.output_deflection << out.position - s_.positions[s_.output],
        rotation_vector(out.rotation);
    solution.nodes = std::move(nodes);
    return solution;
  }

 private:
  // Bisection between a stable equilibrium at `low` (in `nodes`, updated) and an unstable one at
  // `high`, each midpoint solved from the last stable state.
  double locate_limit(std::vector<NodeState>& nodes, double low, double high) {
    while (high - low > options_.critical_tolerance) {
      const double middle = 0.5 * (low + high);
      std::vector<NodeState> trial = nodes;
      LoadStep step;
      if (equilibrate(trial, middle, step) && stable(trial)) {
        nodes = std::move(trial);
        low = middle;
      } else {
        high = middle;
      }
    }
    return 0.5 * (low + high);
  }

  const NonlinearStructure& s_;
  NonlinearOptions options_;
  Numbering numbering_;
  double length_;
  VectorXd load_;
  double load_norm_ = 0.0;
  Eigen::SparseLU<SparseMatrix, Eigen::COLAMDOrdering<int>> lu_;
  SparseMatrix last_tangent_;
};

}  // namespace

void check_nonlinear_structure(const NonlinearStructure& s) {
  const int nodes = static_cast<int>(s.positions.size());
  const auto check_node = [&](int node, const std::string& what) {
    if (node < 0 || node >= nodes) {
      throw InvalidInput(what, "one of the " + std::to_string(nodes) + " nodes",
                         std::to_string(node));
    }
  };
  std::vector<bool> used(s.positions.size(), false);
  for (const NonlinearElement& e : s.elements) {
    check_node(e.first_node, "element '" + e.label + "' first node");
    check_node(e.second_node, "element '" + e.label + "' second node");
    if (e.first_node == e.second_node) {
      throw InvalidInput("element '" + e.label + "'", "two different nodes",
                         "node " + std::to_string(e.first_node) + " twice");
    }
    used[e.first_node] = used[e.second_node] = true;
  }
  for (int n = 0; n < nodes; ++n) {
    if (!used[n]) {
      throw InvalidInput("node " + std::to_string(n), "a node joined by an element",
                         "a node without elements");
    }
  }
  if (s.clamped.empty()) {
    throw InvalidInput("clamped nodes", "at least one", "none");
  }
  for (const int node : s.clamped) {
    check_node(node, "clamped node");
  }
  check_node(s.output, "output node");
  if (std::find(s.clamped.begin(), s.clamped.end(), s.output) != s.clamped.end()) {
    throw InvalidInput("output node", "a free node", "a clamped one");
  }
}

NonlinearSolution solve_nonlinear(const NonlinearStructure& structure, const Vector6d& wrench,
                                  const NonlinearOptions& options) {
  check_nonlinear_structure(structure);
  if (!wrench.allFinite()) {
    throw InvalidInput("wrench", "finite forces (N) and moments (N m)", "non-finite ones");
  }
  if (options.load_steps < 1 || options.max_iterations < 1 || options.max_halvings < 0 ||
      !(options.tolerance > 0.0) || !(options.critical_tolerance > 0.0)) {
    throw InvalidInput("nonlinear options",
                       "at least one load step and iteration, positive tolerances",
                       "steps " + std::to_string(options.load_steps));
  }
  return NewtonSolver(structure, wrench, options).run();
}

}  // namespace msa::engine
