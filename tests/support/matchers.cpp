#include "support/matchers.hpp"

#include <cmath>

namespace msa::test {

namespace {
std::string describe(const MatrixXd& actual, const MatrixXd& expected) {
  std::ostringstream out;
  out.precision(10);
  out << "\nactual:\n"
      << actual << "\nexpected:\n"
      << expected << "\ndifference:\n"
      << (actual - expected);
  return out.str();
}
}  // namespace

double diagonal_scaled_error(const MatrixXd& actual, const MatrixXd& expected) {
  double worst = 0.0;
  for (Eigen::Index r = 0; r < expected.rows(); ++r) {
    for (Eigen::Index c = 0; c < expected.cols(); ++c) {
      const double scale = std::sqrt(std::abs(expected(r, r) * expected(c, c)));
      worst = std::max(worst, std::abs(actual(r, c) - expected(r, c)) / scale);
    }
  }
  return worst;
}

::testing::AssertionResult near_diagonal_scaled(const MatrixXd& actual, const MatrixXd& expected,
                                                double tolerance) {
  if (actual.rows() != expected.rows() || actual.cols() != expected.cols()) {
    return ::testing::AssertionFailure() << "size mismatch";
  }
  const double error = diagonal_scaled_error(actual, expected);
  if (error <= tolerance) {
    return ::testing::AssertionSuccess();
  }
  return ::testing::AssertionFailure()
         << "diagonal-scaled error " << error << " > " << tolerance << describe(actual, expected);
}

::testing::AssertionResult near_max_relative(const MatrixXd& actual, const MatrixXd& expected,
                                             double tolerance) {
  if (actual.rows() != expected.rows() || actual.cols() != expected.cols()) {
    return ::testing::AssertionFailure() << "size mismatch";
  }
  const double error = (actual - expected).cwiseAbs().maxCoeff() / expected.cwiseAbs().maxCoeff();
  if (error <= tolerance) {
    return ::testing::AssertionSuccess();
  }
  return ::testing::AssertionFailure()
         << "max-relative error " << error << " > " << tolerance << describe(actual, expected);
}

}  // namespace msa::test
