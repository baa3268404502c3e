#pragma once
/// @file
/// Cartesian stiffness of a chain at its output node (the paper's eqs. (8)-(10); docs/model.md,
/// section 5), by two solvers behind one interface.
///
///  - Solver::dense: the paper's method exactly. Assembles the full square system of eq. (8),
///    [A B; C D] [x; dt_out] = [0; W_ext], 12 n unknowns (84 for the paper's leg), and returns
///    K = D - C A^-1 B (eq. 9) through a dense LU of the (row and column equilibrated) A.
///    The reference.
///  - Solver::fast: element by element with 6x6 arithmetic (eq. M17). Sums the compliances of the
///    flexible links and elastic joints transported to the output node, inverts once, and removes
///    the free twists of the passive joints by a rank-p update,
///    K = K0 - K0 S (S^T K0 S)^-1 S^T K0.
///
/// K is in global axes at the output node's position, ordering (dp; dphi) x (F; M):
/// W_ext = K dt_out, units N/m, N/rad, N m/rad. Both throw SingularConfiguration when the chain
/// cannot be condensed (an internal mobility, dependent passive joints, a direction without any
/// compliance).

#include <vector>

#include <Eigen/LU>

#include "msa/engine/model.hpp"

namespace msa::engine {

enum class Solver { dense, fast };

std::string to_string(Solver solver);

/// Work buffers for one model, sized once (Pinocchio-style Model/Data split).
struct Data {
  /// Empty buffers: the dense solver sizes them for `model` when it runs (the fast one needs none).
  explicit Data(const Model& model);

  MatrixXd system;                   ///< the square matrix of eq. (8), 12 n x 12 n
  Eigen::PartialPivLU<MatrixXd> lu;  ///< dense LU of A
  MatrixXd a_inverse_b;              ///< A^-1 B, (12 n - 6) x 6
  VectorXd row_scale;                ///< equilibration of A: rows
  VectorXd column_scale;             ///< equilibration of A: columns
  /// The model whose dense factorisation the buffers hold (set by cartesian_stiffness_dense,
  /// cleared by assemble_system): chain_state_for_output_deflection refuses any other state, so
  /// the buffers are never read before they are written.
  const Model* factorised_model = nullptr;
};

/// Column of W_k in the unknown vector of eq. (8): all wrenches first (nodes in order), then the
/// deflections, the output node's deflection last.
int wrench_column(const Model& model, int node);
/// Column of dt_k in the unknown vector of eq. (8).
int deflection_column(const Model& model, int node);

/// Writes the square matrix of eq. (8) into data.system. Rows: the base (eq. 2), the elements in
/// order (12 rows each: eqs. 3-6), the external load last (eq. 7).
void assemble_system(const Model& model, Data& data);

/// Below this fraction of the largest diagonal entry, a pivot of the unit-balanced stiffness is
/// taken as zero: far above the rounding of an exactly singular K (1e-16..1e-13 relative,
/// whichever solver) and below the stiffness of the poses the singularity measures let through
/// (docs/model.md, M27).
constexpr double kSingularPivot = 1e-10;

/// Whether a symmetric 6x6 stiffness fails to resist some motion: an entry that is not finite, or
/// a pivot of the diagonally pivoted Cholesky factorisation of A = T K T below kSingularPivot
/// times A's largest diagonal entry, where T = diag(1, 1, 1, 1/L, 1/L, 1/L) and
/// L^2 = tr K_rr / tr K_tt balances translations and rotations (the verdict does not depend on
/// the length unit; the pivots follow A's eigenvalues, which a rotation of the frame keeps). The
/// one test of every solver and caller, so that the verdict on a pose never depends on how its K
/// was computed (M27).
bool is_singular_stiffness(const Matrix6d& K);

/// Stiffness at the output node by the chosen solver.
Matrix6d cartesian_stiffness(const Model& model, Data& data, Solver solver);

/// The paper's dense method (eqs. 8, 9).
Matrix6d cartesian_stiffness_dense(const Model& model, Data& data);

/// The structured method (eq. M17); needs no buffers.
Matrix6d cartesian_stiffness_fast(const Model& model);

/// Deflections of every node (global axes, m and rad) and wrenches (N, N m) when the output node
/// deflects by dt_out, from the last dense factorisation in data (call cartesian_stiffness_dense
/// first): x = -A^-1 B dt_out.
struct ChainState {
  std::vector<Vector6d> deflections;
  std::vector<Vector6d> wrenches;
};
ChainState chain_state_for_output_deflection(const Model& model, const Data& data,
                                             const Vector6d& dt_out);

/// Eq. (10): chains sharing one rigid platform at a common output point. Throws InvalidInput when
/// the output nodes are not at the same position (1e-12 m).
Matrix6d parallel_stiffness(const std::vector<Model>& chains, std::vector<Data>& data,
                            Solver solver);

}  // namespace msa::engine
