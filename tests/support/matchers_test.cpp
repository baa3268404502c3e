// The test matchers themselves: a NaN or an infinity in a result must never pass (issue 9, 13).
#include <gtest/gtest.h>

#include <limits>

#include "support/matchers.hpp"

namespace msa::test {
namespace {

TEST(Matchers, NonFiniteResultsNeverPass) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  const Matrix6d expected = Matrix6d::Identity() * 2.0;
  for (const double bad : {nan, inf, -inf}) {
    for (const auto& [r, c] : {std::pair<int, int>{0, 0}, {2, 5}, {5, 5}}) {
      Matrix6d actual = expected;
      actual(r, c) = bad;
      EXPECT_FALSE(near_diagonal_scaled(actual, expected, 1e300)) << bad << " at " << r << c;
      EXPECT_FALSE(near_max_relative(actual, expected, 1e300)) << bad << " at " << r << c;
      EXPECT_FALSE(diagonal_scaled_error(actual, expected) <= 1e300);
    }
  }
  EXPECT_TRUE(near_diagonal_scaled(expected, expected, 0.0));
  EXPECT_TRUE(near_max_relative(expected, expected, 0.0));
}

}  // namespace
}  // namespace msa::test
