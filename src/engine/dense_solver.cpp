// The paper's dense method: the square system of eq. (8) and K = D - C A^-1 B (eq. 9).
#include <cmath>
#include <stdexcept>

#include "msa/elements/flexible_link.hpp"
#include "msa/engine/stiffness.hpp"
#include "msa/errors.hpp"
#include "msa/spatial.hpp"

namespace msa::engine {

namespace {

struct ElementRows {
  const Model& model;
  MatrixXd& M;
  int row;
  int first;   // node index of the element's first node
  int second;  // node index of its second node

  template <class Block>
  void at_wrench(int r, int node, const Block& block) {
    M.block(row + r, wrench_column(model, node), block.rows(), 6) = block;
  }
  template <class Block>
  void at_deflection(int r, int node, const Block& block) {
    M.block(row + r, deflection_column(model, node), block.rows(), 6) = block;
  }

  // Eq. (4): D dt_i - dt_j = 0 ; W_i + D^T W_j = 0.
  void operator()(const RigidLink&) {
    const Matrix6d D = rigid_transfer(model.position(second) - model.position(first));
    at_deflection(0, first, D);
    at_deflection(0, second, -Matrix6d::Identity());
    at_wrench(6, first, Matrix6d::Identity());
    at_wrench(6, second, D.transpose());
  }

  // Eq. (3) with K21 in the second row (the paper prints K12 twice): -W + K dt = 0.
  void operator()(const FlexibleLink& link) {
    const Matrix12d K = flexible_link_stiffness(link.compliance_at_second_node,
                                                model.position(second) - model.position(first));
    at_wrench(0, first, -Matrix6d::Identity());
    at_deflection(0, first, K.topLeftCorner<6, 6>());
    at_deflection(0, second, K.topRightCorner<6, 6>());
    at_wrench(6, second, -Matrix6d::Identity());
    at_deflection(6, first, K.bottomLeftCorner<6, 6>());
    at_deflection(6, second, K.bottomRightCorner<6, 6>());
  }

  // Eqs. (5), (6) in one form (eq. M14): lambda^r (dt_i - dt_j) = 0 (6 - p rows),
  // W_i + W_j = 0 (6 rows), S^T W_i + K_e S^T (dt_i - dt_j) = 0 (p rows; K_e = 0 when passive).
  void operator()(const JointElement& joint) {
    const int p = joint.free_count();
    const auto lambda_r = constrained_selection(joint);
    at_deflection(0, first, lambda_r);
    at_deflection(0, second, -lambda_r);
    at_wrench(6 - p, first, Matrix6d::Identity());
    at_wrench(6 - p, second, Matrix6d::Identity());
    if (p > 0) {
      const MatrixXd lambda_p = joint.free_twists.transpose();
      const MatrixXd elastic = joint.stiffness * lambda_p;
      at_wrench(12 - p, first, lambda_p);
      at_deflection(12 - p, first, elastic);
      at_deflection(12 - p, second, -elastic);
    }
  }
};

}  // namespace

int wrench_column(const Model& /*model*/, int node) {
  return 6 * node;
}

int deflection_column(const Model& model, int node) {
  return 6 * model.node_count() + 6 * node;
}

// The dense buffers are sized by the dense solver when it first runs (assemble_system and the
// assignments below resize them): the fast solver never touches them, and zeroing a 12n x 12n
// matrix it does not use cost more than the fast solution itself (a planar leg: 2 x 56 kB).
Data::Data(const Model& model) {
  (void)model;
}

void assemble_system(const Model& model, Data& data) {
  data.factorised_model = nullptr;
  MatrixXd& M = data.system;
  M.setZero(model.unknown_count(), model.unknown_count());
  // Eq. (2): the base node does not move.
  M.block<6, 6>(0, deflection_column(model, 0)).setIdentity();
  for (int k = 0; k < model.element_count(); ++k) {
    std::visit(ElementRows{model, M, 6 + 12 * k, k, k + 1}, model.element(k).kind);
  }
  // Eq. (7): the external wrench acts at the output node.
  M.block<6, 6>(model.unknown_count() - 6, wrench_column(model, model.output_node())).setIdentity();
}

Matrix6d cartesian_stiffness_dense(const Model& model, Data& data) {
  assemble_system(model, data);
  const int n = model.unknown_count() - 6;
  const auto A = data.system.topLeftCorner(n, n);
  const auto B = data.system.topRightCorner(n, 6);
  const auto C = data.system.bottomLeftCorner(6, n);
  const Matrix6d D = data.system.bottomRightCorner<6, 6>();
  // Row and column equilibration (Higham, Accuracy and Stability of Numerical Algorithms, 2002,
  // 9.8): A mixes identities with stiffnesses of 1e2..1e9 in mixed units, so its condition number
  // says more about units than about the structure. R A S has unit-sized rows and columns, and
  // A^-1 B = S (R A S)^-1 R B is the same solution, with pivots that reflect the structure.
  data.row_scale = A.cwiseAbs().rowwise().maxCoeff();
  if ((data.row_scale.array() == 0.0).any()) {
    throw SingularConfiguration("the MSA system of the chain has an empty equation");
  }
  data.row_scale = data.row_scale.cwiseInverse();
  data.column_scale = (data.row_scale.asDiagonal() * A).cwiseAbs().colwise().maxCoeff().transpose();
  if ((data.column_scale.array() == 0.0).any()) {
    throw SingularConfiguration("the MSA system of the chain has an unconstrained unknown");
  }
  data.column_scale = data.column_scale.cwiseInverse();
  data.lu.compute(data.row_scale.asDiagonal() * A * data.column_scale.asDiagonal());
  // An exactly singular A (an internal mobility, dependent joints) gives an exactly zero pivot of
  // the equilibrated LU (measured: 0 in every such case tested). A well-posed but very stiff
  // structure gives small pivots that are not zero (1.7e-15 of the largest with the links 1e8
  // times stiffer than the actuators) and an accurate K (within 3e-8 of the fast solver there), so
  // rcond is not the test: it falls to 1e-16 on such structures. 1e-20 separates the two
  // (docs/model.md, 5.4). Near-singular poses of a robot are for its kinematics to report.
  const auto pivots = data.lu.matrixLU().diagonal().cwiseAbs();
  if (!(pivots.minCoeff() > 1e-20 * pivots.maxCoeff())) {
    throw SingularConfiguration(
        "the MSA system of the chain is singular (an internal mobility, dependent passive joints "
        "or a direction without compliance)");
  }
  data.a_inverse_b =
      data.column_scale.asDiagonal() * data.lu.solve(data.row_scale.asDiagonal() * B);
  const Matrix6d K = D - C * data.a_inverse_b;
  if (!K.allFinite()) {
    throw SingularConfiguration("the MSA system of the chain is singular");
  }
  data.factorised_model = &model;
  return K;
}

ChainState chain_state_for_output_deflection(const Model& model, const Data& data,
                                             const Vector6d& dt_out) {
  if (data.factorised_model != &model) {
    throw std::logic_error(
        "chain_state_for_output_deflection: data holds no dense factorisation of this model "
        "(call cartesian_stiffness_dense(model, data) first)");
  }
  const VectorXd x = -data.a_inverse_b * dt_out;
  ChainState state;
  for (int k = 0; k < model.node_count(); ++k) {
    state.wrenches.push_back(x.segment<6>(wrench_column(model, k)));
    state.deflections.push_back(
        k == model.output_node() ? dt_out : Vector6d(x.segment<6>(deflection_column(model, k))));
  }
  return state;
}

}  // namespace msa::engine
