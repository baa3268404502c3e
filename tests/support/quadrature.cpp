#include "support/quadrature.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>

namespace msa::test {

MatrixXd integrate_matrix(const std::function<MatrixXd(double)>& f, double from, double to,
                          int panels, int order) {
  // Golub-Welsch: the nodes are the eigenvalues of the Jacobi matrix of the Legendre recurrence,
  // the weights 2 (first component of the eigenvector)^2.
  MatrixXd jacobi = MatrixXd::Zero(order, order);
  for (int k = 1; k < order; ++k) {
    const double beta = k / std::sqrt(4.0 * k * k - 1.0);
    jacobi(k, k - 1) = jacobi(k - 1, k) = beta;
  }
  Eigen::SelfAdjointEigenSolver<MatrixXd> eigen(jacobi);
  const VectorXd nodes = eigen.eigenvalues();
  const VectorXd weights = 2.0 * eigen.eigenvectors().row(0).transpose().array().square();
  const double width = (to - from) / panels;
  MatrixXd sum;
  for (int panel = 0; panel < panels; ++panel) {
    const double middle = from + (panel + 0.5) * width;
    for (int i = 0; i < order; ++i) {
      const MatrixXd value = f(middle + 0.5 * width * nodes(i)) * (weights(i) * 0.5 * width);
      sum = sum.size() == 0 ? value : MatrixXd(sum + value);
    }
  }
  return sum;
}

}  // namespace msa::test
