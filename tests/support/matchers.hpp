#pragma once
// Near-equality of matrices that prints both matrices and their difference on failure, and that
// works when entries are near zero (scaled comparisons rather than isApprox).

#include <gtest/gtest.h>

#include <sstream>

#include "msa/types.hpp"

namespace msa::test {

/// |A_ij - B_ij| <= tol sqrt(|B_ii B_jj|) for every entry: each entry judged against the diagonal
/// entries of its row and column, so that a small difference of two large terms (e.g. C12 of a
/// curved link) is not judged against itself. B must have a positive diagonal.
::testing::AssertionResult near_diagonal_scaled(const MatrixXd& actual, const MatrixXd& expected,
                                                double tolerance);

/// max |A - B| <= tol max |B|.
::testing::AssertionResult near_max_relative(const MatrixXd& actual, const MatrixXd& expected,
                                             double tolerance);

/// The largest of |A_ij - B_ij| / sqrt(|B_ii B_jj|).
double diagonal_scaled_error(const MatrixXd& actual, const MatrixXd& expected);

}  // namespace msa::test
