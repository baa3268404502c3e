#include "msa/material.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "msa/errors.hpp"

namespace msa {
namespace {

TEST(Material, ShearModulus) {
  EXPECT_DOUBLE_EQ(make_material(2e9, 0.37).shear_modulus(), 2e9 / 2.74);
}

TEST(Material, PresetsHaveDocumentedValues) {
  EXPECT_DOUBLE_EQ(material_preset("aluminium-6061").youngs_modulus, 68.9e9);
  EXPECT_DOUBLE_EQ(material_preset("aluminium-6061").poisson_ratio, 0.33);
  EXPECT_DOUBLE_EQ(material_preset("steel").youngs_modulus, 210e9);
  EXPECT_DOUBLE_EQ(material_preset("pla").youngs_modulus, 3.5e9);
  EXPECT_EQ(material_preset_names().size(), 3u);
  try {
    material_preset("steal");
    FAIL() << "no throw";
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("'steal'"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("aluminium-6061"), std::string::npos);
  }
}

TEST(Material, RejectsNonPhysicalValues) {
  EXPECT_THROW(make_material(0.0, 0.3), InvalidInput);
  EXPECT_THROW(make_material(-1.0, 0.3), InvalidInput);
  EXPECT_THROW(make_material(INFINITY, 0.3), InvalidInput);
  EXPECT_THROW(make_material(1e9, 0.5), InvalidInput);
  EXPECT_THROW(make_material(1e9, -1.0), InvalidInput);
  EXPECT_THROW(make_material(1e9, std::nan("")), InvalidInput);
  EXPECT_NO_THROW(make_material(1e9, -0.99));
  try {
    make_material(1e9, 0.7);
    FAIL() << "nu = 0.7 was accepted";
  } catch (const InvalidInput& e) {
    EXPECT_EQ(e.got(), "0.7");
  }
}

}  // namespace
}  // namespace msa
