#include <gtest/gtest.h>
#include "msa/spatial.hpp"
TEST(Spatial, Skew) { EXPECT_EQ(msa::skew(msa::Vector3d(1,2,3))(0,1), -3.0); }
