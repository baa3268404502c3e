// The nonlinear static solution: Newton-Raphson with load stepping on co-rotational elements,
// limit points by the tangent's positive definiteness (docs/model.md, section 8: M44-M46).
#include "msa/engine/nonlinear.hpp"

#include <Eigen/LU>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>
#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "amd_ordering.hpp"
#include "klu_factorization.hpp"
#include "msa/elements/flexible_link.hpp"
#include "msa/elements/joint_constraints.hpp"
#include "msa/errors.hpp"

namespace msa::engine {

// The solver's work buffers (NonlinearData): what depends only on the Jacobian's pattern is
// computed once per pattern.
namespace nonlinear_work {

using SparseMatrix = Eigen::SparseMatrix<double>;

// The Jacobian's storage: its pattern is the structure's and does not change along the path, so
// it is laid out once (the first assembly's triplets, in the order the assembly emits them) and
// each later assembly adds its entries straight into the values through `slot` (M45a).
struct JacobianStorage {
  std::vector<Eigen::Triplet<double>> triplets;
  std::vector<int> slot;  // where each triplet's value goes in matrix.valuePtr()
  std::vector<std::pair<int, int>> positions;  // each triplet's (row, column) when laid out
  SparseMatrix matrix;
  // Counts the layouts: what was computed from the pattern (orderings) is valid while it stays
  // the same. 0: not laid out.
  int layout = 0;
};

// Is the tangent still positive definite (M46)? Its determinant (LU) keeps the sign it has at
// rest until an eigenvalue crosses zero: a limit point or a bifurcation. With joints the
// Jacobian is the saddle-point matrix [K G^T; G 0], whose determinant changes sign exactly when
// the stiffness on the constraints' null space loses an eigenvalue. When the tangent is symmetric
// (forces only: at equilibrium the elements' moments at each node cancel), an LDL^T also counts
// eigenvalues crossing in pairs (a square column's two buckling modes), which the determinant
// misses: of K itself without joints, and with joints of K + rho G^T G, which is positive
// definite exactly when K is on the constraints' null space once rho is large (Finsler's lemma;
// rho = 1e4 max K_ii / max (G^T G)_ii puts the constrained directions four orders above the
// stiffest element). Under an applied moment the tangent is not symmetric (a fixed moment
// vector is not conservative in 3-D) and its symmetric part may be indefinite on a stable path
// (a cantilever rolled up by a tip moment), so only the determinant is used there.
//
// The Jacobian's LU (M45a): its ordering is analysed once per pattern (JacobianStorage::layout);
// the first factorisation of each solution chooses the row pivots, the later ones keep them
// while they stay good (KluFactorization), so that a solution does not depend on what the work
// buffer solved before.
class PatternedLU {
 public:
  void begin_solution() { pivots_chosen_ = false; }
  bool factorize(const SparseMatrix& matrix, int layout) {
    pivots_chosen_ = lu_.factorize(matrix, layout, !pivots_chosen_);
    return pivots_chosen_;
  }
  KluFactorization& lu() { return lu_; }

 private:
  KluFactorization lu_;
  bool pivots_chosen_ = false;
};

// The symmetric half of the stability test (M46): the LDL^T of S = K + rho G^T G (of K alone
// without joints). S's pattern is the twists' block of the Jacobian's (G^T G couples only the
// bodies a joint joins, whose block is there), so everything that depends only on the pattern is
// laid out once: where each entry of S and its mirror are in the Jacobian, the pairs of entries of
// G whose products make each entry of G^T G, and the LDL^T's ordering. Each test then fills S's
// values from the Jacobian's and refactorises.
class PairedEigenvalueTest {
 public:
  // True unless the symmetric tangent has lost a pair of eigenvalues; an unsymmetric one (under
  // an applied moment) is left to the determinant's sign.
  bool stays_positive_definite(const SparseMatrix& jacobian, int twists, int layout) {
    if (layout != laid_out_for_) {
      lay_out(jacobian, twists);
      laid_out_for_ = layout;
    }
    const double* j = jacobian.valuePtr();
    // Unsymmetric when |J - J^T| > 1e-9 |J| (Frobenius norms; each pair is counted twice in both).
    double difference = 0.0;
    double size = 0.0;
    for (std::size_t p = 0; p < mirror_.size(); ++p) {
      const double d = j[p] - j[mirror_[p]];
      difference += d * d;
      size += j[p] * j[p];
    }
    if (difference > 1e-18 * size) {
      return true;
    }
    double* values = symmetric_.valuePtr();
    double largest_K = 0.0;
    double largest_G = 0.0;
    for (std::size_t q = 0; q < in_jacobian_.size(); ++q) {
      const int p = in_jacobian_[q];
      values[q] = 0.5 * (j[p] + j[mirror_[p]]);
      double gram = 0.0;
      for (int k = gram_begin_[q]; k < gram_begin_[q + 1]; ++k) {
        gram += j[gram_pairs_[k].first] * j[gram_pairs_[k].second];
      }
      gram_[q] = gram;
      if (is_diagonal_[q]) {
        largest_K = std::max(largest_K, std::abs(values[q]));
        largest_G = std::max(largest_G, gram);
      }
    }
    if (largest_G > 0.0) {
      const double rho = 1e4 * largest_K / largest_G;
      for (std::size_t q = 0; q < in_jacobian_.size(); ++q) {
        values[q] += rho * gram_[q];
      }
    }
    ldlt_.factorize(symmetric_);
    return ldlt_.info() == Eigen::Success && (ldlt_.vectorD().array() > 0.0).all();
  }

 private:
  void lay_out(const SparseMatrix& jacobian, int twists) {
    const int* outer = jacobian.outerIndexPtr();
    const int* inner = jacobian.innerIndexPtr();
    const auto position = [&](int row, int col) {
      const int* found = std::lower_bound(inner + outer[col], inner + outer[col + 1], row);
      // The pattern is structurally symmetric (each block is added with its mirror's
      // positions), so the mirror is always there.
      if (found == inner + outer[col + 1] || *found != row) {
        throw std::logic_error("nonlinear: the Jacobian's pattern is not symmetric");
      }
      return static_cast<int>(found - inner);
    };
    mirror_.resize(static_cast<std::size_t>(jacobian.nonZeros()));
    for (int col = 0; col < jacobian.cols(); ++col) {
      for (int p = outer[col]; p < outer[col + 1]; ++p) {
        mirror_[p] = position(col, inner[p]);
      }
    }
    symmetric_ = jacobian.topLeftCorner(twists, twists);
    symmetric_.makeCompressed();
    in_jacobian_.clear();
    is_diagonal_.clear();
    gram_begin_.assign(1, 0);
    gram_pairs_.clear();
    for (int col = 0; col < twists; ++col) {
      for (int p = outer[col]; p < outer[col + 1] && inner[p] < twists; ++p) {
        const int row = inner[p];
        in_jacobian_.push_back(p);
        is_diagonal_.push_back(row == col);
        // (G^T G)(row, col) = sum over constraints k of G(k, row) G(k, col): the multiplier
        // rows present in both columns, merged (each column's rows are sorted).
        auto a = static_cast<int>(
            std::lower_bound(inner + outer[row], inner + outer[row + 1], twists) - inner);
        auto b = static_cast<int>(
            std::lower_bound(inner + outer[col], inner + outer[col + 1], twists) - inner);
        while (a < outer[row + 1] && b < outer[col + 1]) {
          if (inner[a] < inner[b]) {
            ++a;
          } else if (inner[b] < inner[a]) {
            ++b;
          } else {
            gram_pairs_.emplace_back(a++, b++);
          }
        }
        gram_begin_.push_back(static_cast<int>(gram_pairs_.size()));
      }
    }
    gram_.resize(in_jacobian_.size());
    ldlt_.analyzePattern(symmetric_);
  }

  std::vector<int> mirror_;       // the position of each Jacobian entry's mirror
  std::vector<int> in_jacobian_;  // the position in the Jacobian of each entry of S
  std::vector<bool> is_diagonal_;
  std::vector<int> gram_begin_;  // each entry's pairs in gram_pairs_
  std::vector<std::pair<int, int>> gram_pairs_;
  std::vector<double> gram_;
  SparseMatrix symmetric_;
  Eigen::SimplicialLDLT<SparseMatrix, Eigen::Lower, SuiteSparseAmdOrdering> ldlt_;
  int laid_out_for_ = 0;
};

}  // namespace nonlinear_work

struct NonlinearData::Impl {
  nonlinear_work::JacobianStorage storage;  // the Jacobian of the last assembly
  nonlinear_work::PatternedLU lu;           // the tangent's, from one Newton iterate to the next
  nonlinear_work::PairedEigenvalueTest pairs;
  StructureData linear;  // the linear model's, for the mobility test
};

NonlinearData::NonlinearData() : impl_(std::make_unique<Impl>()) {}
NonlinearData::~NonlinearData() = default;
NonlinearData::NonlinearData(NonlinearData&&) noexcept = default;
NonlinearData& NonlinearData::operator=(NonlinearData&&) noexcept = default;

namespace {

using nonlinear_work::JacobianStorage;
using nonlinear_work::PairedEigenvalueTest;
using nonlinear_work::PatternedLU;
using nonlinear_work::SparseMatrix;

// The structure as the solver sees it (M44): six unknowns per free rigid body (its reference
// node's state), the elements' ends on their bodies, the joints' constraint rows after them.
struct LargeMotionElement {
  int first_body = 0;
  int second_body = 0;
  Vector3d first_offset;
  Vector3d second_offset;
  CorotationalElement element;
};

struct LargeMotionJoint {
  int first_body = 0;
  int second_body = 0;
  Vector3d first_offset;
  Vector3d second_offset;
  const Joint* joint = nullptr;
  int first_row = 0;  // of its multipliers
  int count = 0;
};

struct LargeMotionModel {
  std::vector<int> first;      // first unknown of each body, -1 if grounded
  std::vector<Vector3d> rest;  // each body's reference position at rest
  std::vector<LargeMotionElement> elements;
  std::vector<LargeMotionJoint> joints;
  int twists = 0;  // 6 per free body
  int size = 0;    // twists and multipliers
  int output_body = 0;
};

// Two points closer than this times the larger of 1 m and the structure's size are one point, as
// a joint's two nodes are (docs/mechanism-file.md, Conventions).
constexpr double kCoincidentPoints = 1e-9;

// A vector not parallel to the chord, for the element's rest frame: the global axis least
// aligned with it.
Vector3d frame_hint(const Vector3d& chord) {
  Eigen::Index axis = 0;
  chord.cwiseAbs().minCoeff(&axis);
  return Vector3d::Unit(axis);
}

double nonlinear_structure_size(const Structure& s) {
  double size = 0.0;
  for (int n = 0; n < s.node_count(); ++n) {
    size = std::max(size, (s.position(n) - s.position(0)).norm());
  }
  return std::max(size, 1e-3);
}

LargeMotionModel make_large_motion_model(const Structure& s) {
  LargeMotionModel m;
  m.first.assign(s.body_count(), -1);
  for (int b = 0; b < s.body_count(); ++b) {
    m.rest.push_back(s.position(s.body_reference(b)));
    if (!s.body_is_grounded(b)) {
      m.first[b] = m.twists;
      m.twists += 6;
    }
  }
  m.size = m.twists;
  const double size = nonlinear_structure_size(s);
  const auto offset = [&](int node) {
    return Vector3d(s.position(node) - s.position(s.body_reference(s.body_of(node))));
  };
  for (int e = 0; e < s.element_count(); ++e) {
    const StructureElement& element = s.element(e);
    const int i = element.first_node;
    const int j = element.second_node;
    const int bi = s.body_of(i);
    const int bj = s.body_of(j);
    if (bi == bj) {
      continue;  // inside one rigid body: no strain (M30)
    }
    if (const auto* joint = std::get_if<JointElement>(&element.kind)) {
      if (m.first[bi] < 0 && m.first[bj] < 0) {
        continue;  // between grounded bodies: nothing moves
      }
      LargeMotionJoint record{bi, bj, offset(i), offset(j), joint, m.size, 6 - joint->free_count()};
      m.size += record.count;
      m.joints.push_back(record);
      continue;
    }
    Matrix12d K;
    if (const auto* link = std::get_if<FlexibleLink>(&element.kind)) {
      K = flexible_link_stiffness(link->compliance_at_second_node, s.position(j) - s.position(i));
    } else {
      K = std::get<ElementStiffness>(element.kind).stiffness;
    }
    const Vector3d chord = s.position(j) - s.position(i);
    // An element of no length (a compliant mount between two coincident nodes, within the
    // tolerance that makes a joint's two nodes one point) has no chord to follow: a point
    // spring whose frame is its ends' mean rotation (M41a).
    if (chord.norm() <= kCoincidentPoints * std::max(1.0, size)) {
      m.elements.push_back({bi, bj, offset(i), offset(j), make_point_spring_element(K, chord)});
      continue;
    }
    m.elements.push_back(
        {bi, bj, offset(i), offset(j),
         make_corotational_element(K, s.position(i), s.position(j), frame_hint(chord))});
  }
  m.output_body = s.body_of(s.output_nodes().front());
  return m;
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

// Adds the 12 x 12 block M of two bodies' unknowns (rows a, columns b; -1: grounded).
void add_body_block(std::vector<Eigen::Triplet<double>>& triplets, const int (&rows)[2],
                    const int (&cols)[2], const Matrix12d& M) {
  for (int a = 0; a < 2; ++a) {
    for (int b = 0; b < 2; ++b) {
      if (rows[a] < 0 || cols[b] < 0) {
        continue;
      }
      for (int r = 0; r < 6; ++r) {
        for (int c = 0; c < 6; ++c) {
          triplets.emplace_back(rows[a] + r, cols[b] + c, M(6 * a + r, 6 * b + c));
        }
      }
    }
  }
}

void store_jacobian(JacobianStorage& storage, int size) {
  // The assembly emits the same sequence every time for one structure: its triplets follow the
  // model's elements and joints, whatever their values (zeros included). A work buffer reused
  // for another structure keeps the layout when the sequence of positions is the same (another
  // pose of one robot).
  const auto same_positions = [&] {
    if (storage.positions.size() != storage.triplets.size() || storage.matrix.rows() != size) {
      return false;
    }
    for (std::size_t t = 0; t < storage.triplets.size(); ++t) {
      if (storage.positions[t].first != storage.triplets[t].row() ||
          storage.positions[t].second != storage.triplets[t].col()) {
        return false;
      }
    }
    return true;
  };
  if (storage.layout == 0 || !same_positions()) {
    storage.matrix.resize(size, size);
    storage.matrix.setFromTriplets(storage.triplets.begin(), storage.triplets.end());
    storage.matrix.makeCompressed();
    const int* outer = storage.matrix.outerIndexPtr();
    const int* inner = storage.matrix.innerIndexPtr();
    storage.slot.clear();
    storage.slot.reserve(storage.triplets.size());
    for (const Eigen::Triplet<double>& t : storage.triplets) {
      const int* first = inner + outer[t.col()];
      const int* last = inner + outer[t.col() + 1];
      storage.slot.push_back(static_cast<int>(std::lower_bound(first, last, t.row()) - inner));
    }
    storage.positions.clear();
    storage.positions.reserve(storage.triplets.size());
    for (const Eigen::Triplet<double>& t : storage.triplets) {
      storage.positions.emplace_back(t.row(), t.col());
    }
    ++storage.layout;
    return;
  }
  double* values = storage.matrix.valuePtr();
  std::fill(values, values + storage.matrix.nonZeros(), 0.0);
  for (std::size_t t = 0; t < storage.triplets.size(); ++t) {
    values[storage.slot[t]] += storage.triplets[t].value();
  }
}

// The gradient of the Lagrangian U + mu^T g (elements' and springs' forces, constraint forces)
// in the twist rows and the constraints in the multiplier rows, and its Jacobian (M44, M47).
void assemble_large_motion(const LargeMotionModel& m, const std::vector<NodeState>& bodies,
                           const VectorXd& multipliers, VectorXd& gradient,
                           JacobianStorage& storage) {
  gradient.setZero(m.size);
  std::vector<Eigen::Triplet<double>>& triplets = storage.triplets;
  triplets.clear();
  triplets.reserve((m.elements.size() + m.joints.size()) * 144 + m.joints.size() * 144);
  const auto add_forces = [&](const int(&ends)[2], const Vector12d& f) {
    for (int a = 0; a < 2; ++a) {
      if (ends[a] >= 0) {
        gradient.segment<6>(ends[a]) += f.segment<6>(6 * a);
      }
    }
  };
  for (const LargeMotionElement& e : m.elements) {
    const CorotationalResponse r =
        corotational_response(e.element, BodyEnd{bodies[e.first_body], e.first_offset},
                              BodyEnd{bodies[e.second_body], e.second_offset});
    const int ends[2] = {m.first[e.first_body], m.first[e.second_body]};
    add_forces(ends, r.internal_force);
    add_body_block(triplets, ends, ends, r.tangent);
  }
  for (const LargeMotionJoint& joint : m.joints) {
    const JointResponse r =
        joint_response(*joint.joint, BodyEnd{bodies[joint.first_body], joint.first_offset},
                       BodyEnd{bodies[joint.second_body], joint.second_offset});
    const int ends[2] = {m.first[joint.first_body], m.first[joint.second_body]};
    const auto mu = multipliers.segment(joint.first_row - m.twists, joint.count);
    Vector12d force = r.spring_force;
    Matrix12d tangent = r.spring_tangent;
    for (int k = 0; k < joint.count; ++k) {
      force += mu(k) * r.jacobian.row(k).transpose();
      tangent += mu(k) * r.curvature[static_cast<std::size_t>(k)];
      gradient(joint.first_row + k) = r.value(k);
      for (int a = 0; a < 2; ++a) {
        if (ends[a] < 0) {
          continue;
        }
        for (int c = 0; c < 6; ++c) {
          const double entry = r.jacobian(k, 6 * a + c);
          triplets.emplace_back(joint.first_row + k, ends[a] + c, entry);
          triplets.emplace_back(ends[a] + c, joint.first_row + k, entry);
        }
      }
    }
    add_forces(ends, force);
    add_body_block(triplets, ends, ends, tangent);
  }
  store_jacobian(storage, m.size);
}

void apply_increment(const LargeMotionModel& m, const VectorXd& increment,
                     std::vector<NodeState>& bodies) {
  for (std::size_t b = 0; b < bodies.size(); ++b) {
    const int first = m.first[b];
    if (first >= 0) {
      bodies[b].position += increment.segment<3>(first);
      bodies[b].rotation = rotation_matrix(increment.segment<3>(first + 3)) * bodies[b].rotation;
    }
  }
}

// An internal mobility is the linear model's to name (M32), with the free motion and the
// elements involved (StructureSingular). An output held rigidly by a joint is not an error here:
// the tangent compliance is reported, and no stiffness.
void name_any_mobility(const Structure& s, StructureData& linear) {
  try {
    condensed_stiffness(s, linear);
  } catch (const StructureSingular& error) {
    if (error.kind() == StructureSingular::Kind::mobility) {
      throw;
    }
  }
}

// The state of the whole structure: each body's reference node, and the joints' multipliers
// (their constraint wrenches).
struct LargeMotionState {
  std::vector<NodeState> bodies;
  VectorXd multipliers;
};

class NewtonSolver {
 public:
  NewtonSolver(const Structure& s, const Vector6d& wrench, const NonlinearOptions& options,
               NonlinearData::Impl& work)
      : s_(s),
        options_(options),
        model_(make_large_motion_model(s)),
        length_(nonlinear_structure_size(s)),
        storage_(work.storage),
        lu_(work.lu),
        pairs_(work.pairs),
        linear_(work.linear) {
    lu_.begin_solution();
    budget_ = newton_iteration_budget(options_);
    load_.setZero(model_.size);
    if (model_.first[model_.output_body] < 0) {
      throw InvalidInput("structure output", "a node that can move", "a grounded one");
    }
    load_.segment<6>(model_.first[model_.output_body]) = wrench;
    load_norm_ = scaled_norm(load_.head(model_.twists), length_);
  }

  // Newton from `state` to equilibrium at `factor` (M45); false if it does not converge.
  // `predicted` and `largest_correction`: the path control's reference and limit (M45): Newton
  // stops as soon as an iterate has moved further than that from the prediction, with
  // path_rejected_ set (no limit: nullptr).
  bool equilibrate(LargeMotionState& state, double factor, LoadStep& step,
                   const LargeMotionState* predicted = nullptr, double largest_correction = 0.0) {
    VectorXd gradient;
    const int twists = model_.twists;
    for (int iteration = 1; iteration <= options_.max_iterations; ++iteration) {
      if (budget_exhausted()) {
        return false;
      }
      ++iterations_;
      try {
        assemble_large_motion(model_, state.bodies, state.multipliers, gradient, storage_);
      } catch (const InvalidInput& error) {
        // An iterate that turned an element too far (M42): a failed step, to be halved.
        last_failure_ = error.what();
        return false;
      }
      const VectorXd residual = gradient - factor * load_;
      lu_.factorize(storage_.matrix, storage_.layout);
      KluFactorization& lu = lu_.lu();
      if (!lu.succeeded()) {
        return false;
      }
      if (lu.sign_of_determinant() != rest_sign_) {
        // An iterate where the tangent has lost an eigenvalue: the step would cross a limit
        // point or jump to another branch (a snap-through), so it fails and is halved.
        crossed_ = true;
        return false;
      }
      const VectorXd increment = -lu.solve(residual);
      if (!increment.allFinite()) {
        return false;
      }
      apply_increment(model_, increment, state.bodies);
      state.multipliers += increment.tail(model_.size - twists);
      if (predicted != nullptr && distance(*predicted, state) > largest_correction) {
        path_rejected_ = true;
        return false;
      }
      // The residual before this correction and the correction itself are both small: Newton's
      // quadratic convergence makes the state after it better still.
      const double relative = scaled_norm(residual.head(twists), length_) / load_norm_;
      const double violation = residual.tail(model_.size - twists).norm();
      const double moved = scaled_norm(increment.head(twists), 1.0 / length_);
      step.iterations = iteration;
      step.residual = relative;
      // Or the correction is down to the rounding of the positions: the out-of-balance force
      // left is the rounding of the internal forces (eps EA, 1e-8 N for a steel bar of 2 cm^2),
      // which a small load's tolerance can be below.
      constexpr double kRoundingOfPositions = 1e-14;
      if ((relative <= options_.tolerance && violation <= options_.tolerance * length_ &&
           moved <= options_.tolerance * length_) ||
          moved <= kRoundingOfPositions * length_) {
        return true;
      }
    }
    return false;
  }

  // Is the equilibrium equilibrate() has just reached stable (M46)? Tested on the tangent of its
  // last iterate, assembled and factorised there, whose determinant's sign Newton has already
  // checked: the equilibrium is within Newton's tolerance of it, as close as it is to the exact
  // one. When stable, the equilibrium's predictor and loaded tangent come from it.
  bool stable_after_newton() {
    if (!pairs_.stays_positive_definite(storage_.matrix, model_.twists, storage_.layout)) {
      return false;
    }
    record_equilibrium();
    return true;
  }

  // What the next steps need of an accepted equilibrium's tangent, from its factorisation before
  // Newton's next iterates refactorise it: its response to the wrench (the Euler predictor's
  // direction, M45) and its condensed compliance at the output (M46), in one solve.
  void record_equilibrium() {
    const int out = model_.first[model_.output_body];
    MatrixXd rhs = MatrixXd::Zero(model_.size, 7);
    rhs.col(0) = load_;
    rhs.block<6, 6>(out, 1).setIdentity();
    const MatrixXd solved = lu_.lu().solve(rhs);
    load_response_ = solved.col(0);
    compliance_ = solved.block<6, 6>(out, 1);
  }

  // The distance between two states of the structure: positions and rotations (times the
  // structure's size) of every body, root sum of squares.
  double distance(const LargeMotionState& a, const LargeMotionState& b) const {
    double sum = 0.0;
    for (std::size_t k = 0; k < a.bodies.size(); ++k) {
      sum += (a.bodies[k].position - b.bodies[k].position).squaredNorm() +
             length_ * length_ *
                 rotation_vector(a.bodies[k].rotation * b.bodies[k].rotation.transpose())
                     .squaredNorm();
    }
    return std::sqrt(sum);
  }

  // The Euler predictor (M45): from an equilibrium, the tangent's response to the extra load,
  // dq = J^-1 (d lambda W) with J factorised at its last Newton iterate: the step's first Newton
  // iteration without a new assembly and factorisation, and the reference of the path control.
  void predict(LargeMotionState& state, double load_increment) {
    const VectorXd increment = load_increment * load_response_;
    if (increment.allFinite()) {
      apply_increment(model_, increment, state.bodies);
      state.multipliers += increment.tail(model_.size - model_.twists);
    }
  }

  // The condensed tangent compliance at the output, (J^-1)_oo: the inverse of
  // K_oo - K_oi K_ii^-1 K_io with the joints' constraints kept (M46), of the last stable
  // equilibrium.
  Matrix6d output_compliance() const {
    if (!compliance_.allFinite()) {
      throw SingularConfiguration("the structure's tangent compliance at the output is not finite");
    }
    return compliance_;
  }

  // The unloaded structure, checked (a mechanism, an unstable rest) and its tangent recorded.
  LargeMotionState rest_equilibrium() {
    LargeMotionState state;
    state.multipliers.setZero(model_.size - model_.twists);
    for (const Vector3d& p : model_.rest) {
      state.bodies.push_back({p, Matrix3d::Identity()});
    }
    VectorXd gradient;
    assemble_large_motion(model_, state.bodies, state.multipliers, gradient, storage_);
    lu_.factorize(storage_.matrix, storage_.layout);
    KluFactorization& lu = lu_.lu();
    // Without the linear test first (check_mobility off), a mobility still shows here: it
    // makes the unloaded tangent singular (K is positive semidefinite at rest, so a motion
    // without energy is in its null space), its factorisation fails or its smallest pivot is
    // rounding, and the linear model is asked to name it. The two scales differ (rows only
    // here, Ruiz's rows and columns there), so this is a guard, not the linear test: a sound
    // structure's ratio, of stiffnesses and constraint rows on one row scale, stays orders of
    // magnitude above 1e-12 (the default design's is 6.5e-10 to 2e-8).
    constexpr double kSuspectPivotRatio = 1e-12;
    if (!options_.check_mobility && (!lu.succeeded() || lu.pivot_ratio() < kSuspectPivotRatio)) {
      name_any_mobility(s_, linear_);
    }
    if (!lu.succeeded() || lu.sign_of_determinant() == 0.0) {
      throw SingularConfiguration(
          "the unloaded structure is singular: it is a mechanism, or its constraints are "
          "dependent");
    }
    // At rest K is positive definite on the constraints' null space; the saddle-point matrix
    // then has the sign (-1)^(number of constraints).
    rest_sign_ = (model_.size - model_.twists) % 2 == 0 ? 1.0 : -1.0;
    if (lu.sign_of_determinant() != rest_sign_) {
      throw SingularConfiguration(
          "the unloaded structure is not stable: its stiffness is not positive definite");
    }
    record_equilibrium();
    return state;
  }

  // A failed load step, remembered so that a halved step that repeats it exactly (the same
  // target, clipped to the full load, and the same path control) is not solved again.
  struct FailedAttempt {
    bool valid = false;
    double target = 0.0;
    bool controlled = false;
    bool crossed = false;
    bool path_rejected = false;
    std::string reason;
  };

  // One load step from the equilibrium `state` at `factor` to `target` (M45): the Euler
  // prediction, then Newton, with the path control when `controlled` and the prediction moves
  // the structure. The result is in `trial` (a copy of `state` on entry).
  bool attempt(const LargeMotionState& state, LargeMotionState& trial, double factor, double target,
               LoadStep& step, bool controlled) {
    predict(trial, target - factor);
    const LargeMotionState predicted = trial;
    crossed_ = false;
    path_rejected_ = false;
    last_failure_.clear();
    const double predicted_change = distance(state, predicted);
    const bool control = controlled && predicted_change > 0.0;
    return equilibrate(
        trial, target, step, control ? &predicted : nullptr,
        std::max(options_.largest_correction * predicted_change, options_.tolerance * length_));
  }

  // The work budget of one solution (M45): Newton iterations, each one assembly and one
  // factorisation, over every step tried and the limit's bisection.
  bool budget_exhausted() const { return iterations_ >= budget_; }

  std::string budget_message(double factor) const {
    std::ostringstream text;
    text << std::setprecision(6) << "the solution stopped at the load factor " << factor
         << " after its budget of " << budget_ << " Newton iterations, short of the full load";
    return text.str();
  }

  static std::string limit_message(double critical, double factor, const char* what) {
    std::ostringstream text;
    text << std::setprecision(6)
         << "the tangent stiffness stops being positive definite at the load factor " << critical
         << " (" << what
         << "); the state reported is the last stable equilibrium, at the load factor " << factor;
    return text.str();
  }

  // The smallest steps fail: a limit point when they met an unstable tangent, a divergence
  // otherwise.
  void give_up(NonlinearSolution& solution, LargeMotionState& state, double& factor,
               double step_size) {
    if (crossed_) {
      // The smallest steps still meet an unstable tangent: a limit point (a fold, where the
      // load cannot grow) between here and the last step tried. Located by bisection like a
      // limit found after a step (each midpoint whose Newton iterates stay stable and converge
      // raises the lower bound).
      solution.status = NonlinearStatus::limit_point;
      solution.critical_load_factor = locate_limit(state, factor, factor + step_size, solution);
      solution.message = limit_message(*solution.critical_load_factor, factor,
                                       "a limit point: the structure snaps through or buckles");
      return;
    }
    solution.status = NonlinearStatus::diverged;
    std::ostringstream text;
    text << std::setprecision(6) << "Newton's method did not converge beyond the load factor "
         << factor << " even with steps of " << step_size;
    text << (last_failure_.empty()
                 ? std::string(" (more load steps may help)")
                 : "; last failure: " + last_failure_ + " (more segments per link may help)");
    solution.message = text.str();
  }

  NonlinearSolution run() {
    NonlinearSolution solution;
    LargeMotionState state = rest_equilibrium();
    double factor = 0.0;
    const double full_step = 1.0 / options_.load_steps;
    const double smallest_step = std::ldexp(full_step, -options_.max_halvings);
    const double final_factor = options_.final_load_factor;
    double step_size = full_step;
    int halvings = 0;
    FailedAttempt failed;
    while (load_norm_ > 0.0 && factor < final_factor) {
      // The wrench itself is always a step's end; past it (final_load_factor > 1) the path goes
      // on to the final load with steps up to final_load_factor / load_steps. Snapped to the
      // step's end when within rounding of it (ten steps of 0.1 sum to 0.9999999999999999,
      // which would leave a step of 1e-16).
      const double end = factor < 1.0 ? 1.0 : final_factor;
      double target = std::min(end, factor + step_size);
      if (target > end - 1e-9 * full_step) {
        target = end;
      }
      // Path control (M45): Newton's correction of the Euler prediction is second order in the
      // step; when it grows past a quarter of the prediction, the path bends within the step (or
      // Newton is heading for another branch), so the step is halved, down to the smallest one.
      // Its limit has a floor at Newton's own tolerance on the motion, so that rounding (a
      // prediction that moves nothing) does not reject steps. Off at the smallest step.
      const bool controlled = step_size > smallest_step;
      LargeMotionState trial = state;
      LoadStep step;
      step.load_factor = target;
      // A halved step whose target is still clipped to the full load repeats the attempt that
      // has just failed, from the same state to the same load with the same control: it would
      // fail again in the same way, so its outcome is taken without solving it again (M45).
      const bool repeated =
          failed.valid && failed.target == target && failed.controlled == controlled;
      if (repeated) {
        crossed_ = failed.crossed;
        path_rejected_ = failed.path_rejected;
        last_failure_ = failed.reason;
      } else if (attempt(state, trial, factor, target, step, controlled)) {
        failed.valid = false;
        if (!stable_after_newton()) {
          solution.critical_load_factor = locate_limit(state, factor, target, solution);
          solution.status = NonlinearStatus::limit_point;
          solution.message =
              limit_message(*solution.critical_load_factor, factor, "buckling or a limit point");
          break;
        }
        step.output_deflection = output_deflection_of(trial);
        watch_equilibrium(state, factor, target, step.output_deflection, solution);
        state = std::move(trial);
        factor = target;
        solution.steps.push_back(step);
        halvings = 0;
        step_size = std::min(factor < 1.0 ? full_step : full_step * final_factor, 2.0 * step_size);
        continue;
      } else {
        failed = {true, target, controlled, crossed_, path_rejected_, last_failure_};
      }
      if (budget_exhausted()) {
        solution.status = NonlinearStatus::diverged;
        solution.message = budget_message(factor);
        break;
      }
      if (path_rejected_) {
        step_size *= 0.5;
        continue;
      }
      // Halvings count from the last success, but a step never gets smaller than the full
      // step over 2^max_halvings (successes alone double it back only one step at a time).
      if (++halvings > options_.max_halvings || step_size <= smallest_step) {
        give_up(solution, state, factor, step_size);
        break;
      }
      step_size *= 0.5;
    }
    if (solution.status == NonlinearStatus::converged) {
      solution.message = "converged in " + std::to_string(solution.steps.size()) + " load steps";
    }
    solution.tangent_compliance = output_compliance();
    // Invertible unless a joint holds the output: its pivots then fall to rounding, 1e-16 of the
    // largest. Translations are divided by the structure's size first, so that m/N and
    // 1/(N m) meet on one scale; the threshold 1e-12 leaves 1e4 of margin above rounding and
    // takes a stiffness ratio of 1e12 between two directions to reach.
    Matrix6d scale = Matrix6d::Identity();
    scale.topLeftCorner<3, 3>() /= length_;
    Eigen::FullPivLU<Matrix6d> inverse(scale * solution.tangent_compliance * scale);
    inverse.setThreshold(1e-12);
    if (inverse.isInvertible()) {
      solution.tangent_stiffness = Matrix6d(scale * inverse.inverse() * scale);
    }
    solution.load_factor = factor;
    solution.newton_iterations = iterations_;
    for (int n = 0; n < s_.node_count(); ++n) {
      const int b = s_.body_of(n);
      const NodeState& body = state.bodies[b];
      const Vector3d offset = s_.position(n) - model_.rest[b];
      solution.nodes.push_back({body.position + body.rotation * offset, body.rotation});
    }
    solution.output_deflection = output_deflection_of(state);
    return solution;
  }

 private:
  // The output node's (dp; phi) in `state`.
  Vector6d output_deflection_of(const LargeMotionState& state) const {
    const int node = s_.output_nodes().front();
    const int b = s_.body_of(node);
    const NodeState& body = state.bodies[b];
    const Vector3d offset = s_.position(node) - model_.rest[b];
    Vector6d d;
    d << body.position + body.rotation * offset - s_.position(node), rotation_vector(body.rotation);
    return d;
  }

  // NonlinearOptions::watch at a newly accepted equilibrium at `high` whose output moved by
  // `deflection`, the previous accepted one being `below` at `low`: the first crossing is
  // located between them (M51).
  void watch_equilibrium(const LargeMotionState& below, double low, double high,
                         const Vector6d& deflection, NonlinearSolution& solution) {
    if (!options_.watch || solution.watch_crossing || !(options_.watch(high, deflection) > 0.0)) {
      return;
    }
    solution.watch_crossing = locate_crossing(below, low, high);
  }

  // Bisection of the watched quantity's first crossing between `low` (not positive, the state
  // `below`) and `high` (positive), each midpoint solved by Newton from the last one below. The
  // path's own state, predictor and loaded tangent are left as they are (record_equilibrium is
  // not called). A midpoint Newton cannot solve counts as past the crossing, so the load found
  // errs low; when the budget runs out, the bracket reached is kept.
  double locate_crossing(const LargeMotionState& below, double low, double high) {
    LargeMotionState base = below;
    while (high - low > options_.watch_tolerance * high && !budget_exhausted()) {
      const double middle = 0.5 * (low + high);
      if (!(middle > low && middle < high)) {
        break;
      }
      LargeMotionState trial = base;
      LoadStep step;
      const bool solved = equilibrate(trial, middle, step);
      if (!solved && budget_exhausted()) {
        break;
      }
      if (solved && !(options_.watch(middle, output_deflection_of(trial)) > 0.0)) {
        base = std::move(trial);
        low = middle;
      } else {
        high = middle;
      }
    }
    return low;
  }

  // Bisection between a stable equilibrium at `low` (in `state` and `factor`, both updated to
  // the last stable midpoint) and an unstable one at `high`, each midpoint solved from the last
  // stable state.
  double locate_limit(LargeMotionState& state, double& low, double high,
                      NonlinearSolution& solution) {
    // Within the solution's budget: when it runs out, the bracket reached is reported.
    while (high - low > options_.critical_tolerance && !budget_exhausted()) {
      const double middle = 0.5 * (low + high);
      if (!(middle > low && middle < high)) {
        break;  // the interval is down to adjacent doubles
      }
      LargeMotionState trial = state;
      LoadStep step;
      if (equilibrate(trial, middle, step) && stable_after_newton()) {
        watch_equilibrium(state, low, middle, output_deflection_of(trial), solution);
        state = std::move(trial);
        low = middle;
      } else if (!budget_exhausted()) {
        high = middle;
      }
    }
    return 0.5 * (low + high);
  }

  const Structure& s_;
  NonlinearOptions options_;
  LargeMotionModel model_;
  double length_;
  VectorXd load_;
  double load_norm_ = 0.0;
  double rest_sign_ = 1.0;
  // In the work buffer (NonlinearData::Impl): the Jacobian of the last assembly, its
  // factorisation, the symmetric stability test, the linear model's buffers.
  JacobianStorage& storage_;
  PatternedLU& lu_;
  PairedEigenvalueTest& pairs_;
  StructureData& linear_;
  // Of the last stable equilibrium (record_equilibrium).
  VectorXd load_response_;
  Matrix6d compliance_ = Matrix6d::Zero();
  std::string last_failure_;
  bool crossed_ = false;        // the last failed step met a tangent that had lost an eigenvalue
  bool path_rejected_ = false;  // the last failed step moved too far from its prediction
  int iterations_ = 0;          // Newton iterations so far (assemblies and factorisations)
  int budget_ = 0;              // their most (M45)
};

}  // namespace

int newton_iteration_budget(const NonlinearOptions& options) {
  if (options.max_total_iterations > 0) {
    return options.max_total_iterations;
  }
  return 10 * options.load_steps + 400;
}

NonlinearSolution solve_nonlinear(const Structure& structure, const Vector6d& wrench,
                                  const NonlinearOptions& options) {
  NonlinearData work;
  return solve_nonlinear(structure, wrench, options, work);
}

NonlinearSolution solve_nonlinear(const Structure& structure, const Vector6d& wrench,
                                  const NonlinearOptions& options, NonlinearData& work) {
  if (structure.output_nodes().size() != 1) {
    throw InvalidInput("structure outputs", "exactly one output node",
                       std::to_string(structure.output_nodes().size()));
  }
  if (!wrench.allFinite()) {
    throw InvalidInput("wrench", "finite forces (N) and moments (N m)", "non-finite ones");
  }
  if (options.load_steps < 1 || options.load_steps > kMaxLoadSteps || options.max_iterations < 1 ||
      options.max_halvings < 0 || options.max_total_iterations < 0 ||
      !(options.tolerance >= 1e-15) || !(options.critical_tolerance >= 1e-12) ||
      !(options.largest_correction > 0.0) ||
      !(options.final_load_factor >= 1.0 && options.final_load_factor <= 1e6) ||
      !(options.watch_tolerance >= 1e-12 && options.watch_tolerance < 1.0)) {
    throw InvalidInput("nonlinear options",
                       "1 to " + std::to_string(kMaxLoadSteps) +
                           " load steps, at least one iteration, a budget not negative, "
                           "tolerances of at least 1e-15 "
                           "(Newton) and 1e-12 (limit load), a positive largest correction, a "
                           "final load factor in [1, 1e6], a watch tolerance in [1e-12, 1)",
                       "steps " + std::to_string(options.load_steps));
  }
  if (options.check_mobility) {
    name_any_mobility(structure, work.impl().linear);
  }
  return NewtonSolver(structure, wrench, options, work.impl()).run();
}

RelativeDifference relative_difference(const Vector3d& a, const Vector3d& b) {
  const double reference = b.norm();
  if (reference > 0.0) {
    return {(a - b).norm() / reference, std::abs(a.norm() - reference) / reference};
  }
  return a == b ? RelativeDifference{0.0, 0.0} : RelativeDifference{};
}

}  // namespace msa::engine
