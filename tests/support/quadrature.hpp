#pragma once
// Numerical integration for the tests, independent of the library's code: Gauss-Legendre nodes by
// the Golub-Welsch eigenvalue method, applied on equal panels.

#include <functional>

#include "msa/types.hpp"

namespace msa::test {

/// Integral of a matrix-valued f over [from, to] with `panels` panels of an `order`-point rule.
MatrixXd integrate_matrix(const std::function<MatrixXd(double)>& f, double from, double to,
                          int panels, int order);

}  // namespace msa::test
