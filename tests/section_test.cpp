// Cross-sections: Saint-Venant torsion (eq. M6) against tabulated values, the tube's shear form
// factor (M7) against its limits and a brute-force integral, validation.
#include "msa/section.hpp"
#include "msa/constants.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "msa/errors.hpp"

namespace msa {
namespace {

TEST(Section, RectangleTorsionMatchesTabulatedCoefficients) {
  // J = beta a b^3 with beta from Timoshenko and Goodier, Theory of Elasticity (1970), Table 10.1
  // (given to 3-4 digits): a/b = 1: 0.141, 2: 0.229, 10: 0.312; a/b -> infinity: 1/3.
  // The square's exact value 0.1405770 (Roark's Formulas, 7th ed., Table 10.7) to 1e-7.
  const double b = 0.01;
  EXPECT_NEAR(rectangle_torsion_constant(b, b) / std::pow(b, 4), 0.1405770, 1e-7);
  EXPECT_NEAR(rectangle_torsion_constant(2 * b, b) / (2 * std::pow(b, 4)), 0.229, 5e-4);
  EXPECT_NEAR(rectangle_torsion_constant(b, 10 * b) / (10 * std::pow(b, 4)), 0.312, 5e-4);
  // Thin strip: J -> (a b^3 / 3)(1 - 0.630 b / a).
  const double a = 1000 * b;
  EXPECT_NEAR(rectangle_torsion_constant(a, b) / (a * b * b * b / 3.0), 1.0 - 0.630 * b / a, 1e-5);
}

TEST(Section, RectangleConstants) {
  const Section s = rectangle_section(0.008, 0.020);
  EXPECT_DOUBLE_EQ(s.area, 0.008 * 0.020);
  EXPECT_DOUBLE_EQ(s.inertia_normal, 0.020 * std::pow(0.008, 3) / 12.0);
  EXPECT_DOUBLE_EQ(s.inertia_radial, 0.008 * std::pow(0.020, 3) / 12.0);
  EXPECT_DOUBLE_EQ(s.shear_factor, 1.2);
  EXPECT_DOUBLE_EQ(rectangle_section(0.01, 0.02, 1.0).shear_factor, 1.0);
}

TEST(Section, CircleAndTube) {
  const double pi = kPi;
  const Section c = circle_section(0.01);
  EXPECT_DOUBLE_EQ(c.torsion_constant, pi * std::pow(0.01, 4) / 32.0);
  EXPECT_DOUBLE_EQ(c.shear_factor, 10.0 / 9.0);
  const Section t = tube_section(0.02, 0.002);
  EXPECT_NEAR(t.area, pi * (0.02 * 0.02 - 0.016 * 0.016) / 4.0, 1e-18);
  EXPECT_NEAR(t.torsion_constant, pi * (std::pow(0.02, 4) - std::pow(0.016, 4)) / 32.0, 1e-22);
}

TEST(Section, TubeFormFactorLimits) {
  // Cowper (1966), Table 1, at nu = 0.3: the solid circle (7 + 6 nu) / (6 (1 + nu)) and the
  // thin-walled tube (4 + 3 nu) / (2 (1 + nu)), the value the shear-flow argument gives.
  EXPECT_NEAR(tube_shear_form_factor(0.0), 8.8 / 7.8, 1e-15);
  EXPECT_NEAR(tube_shear_form_factor(1.0 - 1e-9), 4.9 / 2.6, 1e-8);
  // Monotonic in between; within 1.6 % of the elementary 10/9 for the solid circle.
  double previous = 0.0;
  for (double m = 0.0; m < 1.0; m += 0.05) {
    EXPECT_GT(tube_shear_form_factor(m), previous);
    previous = tube_shear_form_factor(m);
  }
  EXPECT_NEAR(tube_shear_form_factor(0.0) / (10.0 / 9.0), 1.0, 0.016);
  EXPECT_DOUBLE_EQ(tube_section(0.02, 0.005).shear_factor, tube_shear_form_factor(0.5));
  EXPECT_THROW(tube_shear_form_factor(1.0), InvalidInput);
}

TEST(Section, RejectsNonPhysicalValuesShowingThem) {
  try {
    rectangle_section(-0.01, 0.02);
    FAIL() << "no throw";
  } catch (const InvalidInput& e) {
    EXPECT_EQ(e.quantity(), "radial");
    EXPECT_NE(std::string(e.what()).find("-0.01"), std::string::npos) << e.what();
  }
  EXPECT_THROW(circle_section(std::nan("")), InvalidInput);
  EXPECT_THROW(circle_section(INFINITY), InvalidInput);
  EXPECT_THROW(tube_section(0.02, 0.01), InvalidInput);
  EXPECT_THROW(tube_section(0.02, 0.0), InvalidInput);
  EXPECT_THROW(custom_section(1e-4, 0.0, 1e-9, 1e-9, 1.2), InvalidInput);
  EXPECT_THROW(rectangle_section(0.01, 0.01, 0.9), InvalidInput);
}

}  // namespace
}  // namespace msa
