#include "support/matchers.hpp"

#include <cmath>
#include <limits>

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
  // NaN must not vanish in a maximum (std::max(worst, NaN) is worst): any non-finite term makes
  // the error infinite, so a NaN result can never pass.
  double worst = 0.0;
  for (Eigen::Index r = 0; r < expected.rows(); ++r) {
    for (Eigen::Index c = 0; c < expected.cols(); ++c) {
      const double scale = std::sqrt(std::abs(expected(r, r) * expected(c, c)));
      const double term = std::abs(actual(r, c) - expected(r, c)) / scale;
      if (!std::isfinite(term) && !(actual(r, c) == expected(r, c))) {
        return std::numeric_limits<double>::infinity();
      }
      worst = term > worst ? term : worst;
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
  if (!actual.allFinite() || !expected.allFinite()) {
    return ::testing::AssertionFailure() << "non-finite entries" << describe(actual, expected);
  }
  const double error = (actual - expected).cwiseAbs().maxCoeff() / expected.cwiseAbs().maxCoeff();
  if (error <= tolerance) {
    return ::testing::AssertionSuccess();
  }
  return ::testing::AssertionFailure()
         << "max-relative error " << error << " > " << tolerance << describe(actual, expected);
}

}  // namespace msa::test
