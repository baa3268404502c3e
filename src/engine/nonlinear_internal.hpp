#pragma once
// The nonlinear solver's pieces shared by its three files (internal to the engine, not
// installed; docs/model.md, section 8):
//   nonlinear_model.cpp      the large-motion model of a structure: its bodies' unknowns, the
//                            co-rotational elements, the joints' exact constraints, and the
//                            assembly of the Lagrangian's gradient and Jacobian (M44, M47);
//   nonlinear_newton.cpp     the load path: Euler prediction, Newton, path control, halvings and
//                            the iteration budget (M45), the solution reported;
//   nonlinear_stability.cpp  whether the tangent stays positive definite (the determinant's sign
//                            and the LDL^T's inertia), the bisection of a limit point's load and
//                            of a watched quantity's crossing (M46, M51).
#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>
#include <string>
#include <utility>
#include <vector>

#include "amd_ordering.hpp"
#include "klu_factorization.hpp"
#include "msa/elements/joint_constraints.hpp"
#include "msa/engine/nonlinear.hpp"

namespace msa::engine {
namespace nonlinear_detail {

// The solver's work buffers (NonlinearData::Impl, at the end) and what its three files share:
// what depends only on the Jacobian's pattern is computed once per pattern.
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

// The symmetric half of the stability test (M46, nonlinear_stability.cpp): the LDL^T of
// S = K + rho G^T G (of K alone without joints). S's pattern is the twists' block of the
// Jacobian's (G^T G couples only the bodies a joint joins, whose block is there), so everything
// that depends only on the pattern is laid out once: where each entry of S and its mirror are in
// the Jacobian, the pairs of entries of G whose products make each entry of G^T G, and the
// LDL^T's ordering. Each test then fills S's values from the Jacobian's and refactorises.
class PairedEigenvalueTest {
 public:
  // True unless the symmetric tangent has lost a pair of eigenvalues; an unsymmetric one (under
  // an applied moment) is left to the determinant's sign.
  bool stays_positive_definite(const SparseMatrix& jacobian, int twists, int layout);

 private:
  void lay_out(const SparseMatrix& jacobian, int twists);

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

// The structure's size (its nodes' farthest distance from the first, at least 1 mm): the scale
// of moments against forces and of rotations against translations (M45).
double nonlinear_structure_size(const Structure& s);

// The large-motion model of a structure (M44).
LargeMotionModel make_large_motion_model(const Structure& s);

// The gradient of the Lagrangian U + mu^T g in the twist rows and the constraints in the
// multiplier rows, and its Jacobian into `storage` (M44, M47).
void assemble_large_motion(const LargeMotionModel& m, const std::vector<NodeState>& bodies,
                           const VectorXd& multipliers, VectorXd& gradient,
                           JacobianStorage& storage);

// Each free body moved by its six unknowns' increment (translation, then rotation vector applied
// on the left).
void apply_increment(const LargeMotionModel& m, const VectorXd& increment,
                     std::vector<NodeState>& bodies);

// The state of the whole structure: each body's reference node, and the joints' multipliers
// (their constraint wrenches).
struct LargeMotionState {
  std::vector<NodeState> bodies;
  VectorXd multipliers;
};

// One solution's load path (M45; nonlinear_newton.cpp) and its stability tests and bisections
// (M46, M51; nonlinear_stability.cpp).
class NewtonSolver {
 public:
  NewtonSolver(const Structure& s, const Vector6d& wrench, const NonlinearOptions& options,
               NonlinearData::Impl& work);
  NonlinearSolution run();

 private:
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

  // The load path (nonlinear_newton.cpp).
  bool equilibrate(LargeMotionState& state, double factor, LoadStep& step,
                   const LargeMotionState* predicted = nullptr, double largest_correction = 0.0);
  void record_equilibrium();
  double distance(const LargeMotionState& a, const LargeMotionState& b) const;
  void predict(LargeMotionState& state, double load_increment);
  Matrix6d output_compliance() const;
  LargeMotionState rest_equilibrium();
  bool attempt(const LargeMotionState& state, LargeMotionState& trial, double factor, double target,
               LoadStep& step, bool controlled);
  // The work budget of one solution (M45): Newton iterations, each one assembly and one
  // factorisation, over every step tried and the limit's bisection.
  bool budget_exhausted() const { return iterations_ >= budget_; }
  std::string budget_message(double factor) const;
  Vector6d output_deflection_of(const LargeMotionState& state) const;

  // Stability, limit points, watched crossings (nonlinear_stability.cpp).
  bool stable_after_newton();
  static std::string limit_message(double critical, double factor, const char* what);
  void give_up(NonlinearSolution& solution, LargeMotionState& state, double& factor,
               double step_size);
  void watch_equilibrium(const LargeMotionState& below, double low, double high,
                         const Vector6d& deflection, NonlinearSolution& solution);
  double locate_crossing(const LargeMotionState& below, double low, double high);
  double locate_limit(LargeMotionState& state, double& low, double high,
                      NonlinearSolution& solution);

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

}  // namespace nonlinear_detail

struct NonlinearData::Impl {
  nonlinear_detail::JacobianStorage storage;  // the Jacobian of the last assembly
  nonlinear_detail::PatternedLU lu;           // the tangent's, from one Newton iterate to the next
  nonlinear_detail::PairedEigenvalueTest pairs;
  StructureData linear;  // the linear model's, for the mobility test
};

}  // namespace msa::engine
