// The planar design-file reader (msa::io::parse_planar_design, load_planar_design;
// docs/planar-3rrr.md section 8): SI values, units, defaults, and one-line located errors.
#include "msa/constants.hpp"
#include "msa/io/planar_design_yaml.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "msa/planar/stiffness.hpp"
#include "support/matchers.hpp"

namespace planar_design_yaml_test {
namespace {
using msa::kDegree;

using msa::io::DesignFileError;
using msa::io::parse_planar_design;
namespace planar = msa::planar;
const char* const kValid = R"(robot: planar-3rrr
name: test
base_radius: 0.6
platform_radius: 120 mm
base_angles: [80, 200, 320]
proximal:
  length: 0.45
  section:
    shape: rectangle
    width: 0.03
    height: 0.05
  material: steel
distal:
  length: 350 mm
  section: {shape: tube, outer_diameter: 40 mm, wall: 4 mm}
  material: {E: 70 GPa, nu: 0.33}
actuator_stiffness: 2e5
passive_stiffness: 10 N m/rad
actuation: [base, middle, base]
mode: "+-+"
beam_theory: euler-bernoulli
)";

// kValid with the first occurrence of `from` replaced by `to`.
std::string with(const std::string& from, const std::string& to) {
  std::string text = kValid;
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return text.replace(at, from.size(), to);
}

std::string error_of(const std::string& text) {
  try {
    parse_planar_design(text, "d.yaml");
  } catch (const DesignFileError& error) {
    return error.what();
  }
  return "no error";
}

TEST(PlanarDesignYaml, ReadsEveryKeyInSi) {
  const planar::Design d = parse_planar_design(kValid, "d.yaml");
  EXPECT_EQ(d.name, "test");
  EXPECT_DOUBLE_EQ(d.base_radius, 0.6);
  EXPECT_DOUBLE_EQ(d.platform_radius, 0.12);
  EXPECT_NEAR(d.base_angles[1], 200 * kDegree, 1e-15);
  EXPECT_NEAR(d.platform_angles[2], 330 * kDegree, 1e-15);  // the default
  EXPECT_DOUBLE_EQ(d.proximal.length, 0.45);
  EXPECT_DOUBLE_EQ(d.distal.length, 0.35);
  // Width in the plane (the section's radial side), height out of it.
  EXPECT_DOUBLE_EQ(d.proximal.section.inertia_normal, 0.05 * std::pow(0.03, 3) / 12.0);
  EXPECT_DOUBLE_EQ(d.proximal.section.inertia_radial, 0.03 * std::pow(0.05, 3) / 12.0);
  EXPECT_DOUBLE_EQ(d.proximal.material.youngs_modulus, 210e9);
  EXPECT_DOUBLE_EQ(d.distal.material.youngs_modulus, 70e9);
  EXPECT_DOUBLE_EQ(d.actuator_stiffness, 2e5);
  EXPECT_DOUBLE_EQ(d.passive_joint_stiffness, 10.0);
  EXPECT_EQ(d.actuation[0], planar::Actuation::base);
  EXPECT_EQ(d.actuation[1], planar::Actuation::middle);
  EXPECT_EQ(planar::to_string(d.working_mode), "+-+");
  EXPECT_EQ(d.beam_theory, msa::BeamTheory::euler_bernoulli);
}

TEST(PlanarDesignYaml, ExampleFileIsTheDefaultDesign) {
  const planar::Design d =
      msa::io::load_planar_design(std::string(MSA_SOURCE_DIR) + "/examples/planar-3rrr.yaml");
  const planar::Design reference = planar::default_design();
  EXPECT_DOUBLE_EQ(d.base_radius, reference.base_radius);
  EXPECT_DOUBLE_EQ(d.platform_radius, reference.platform_radius);
  EXPECT_DOUBLE_EQ(d.proximal.length, reference.proximal.length);
  EXPECT_DOUBLE_EQ(d.distal.section.area, reference.distal.section.area);
  EXPECT_DOUBLE_EQ(d.actuator_stiffness, reference.actuator_stiffness);
  // The same stiffness at a pose, to the last digits.
  const planar::Pose pose(0.05, -0.03, 0.2);
  const auto K = [&](const planar::Design& design) {
    return planar::robot_stiffness(design, pose, design.working_mode, msa::engine::Solver::fast).K;
  };
  EXPECT_TRUE(msa::test::near_diagonal_scaled(K(d), K(reference), 1e-12));
}

TEST(PlanarDesignYaml, BadFilesGiveOneLocatedLine) {
  EXPECT_EQ(error_of(with("robot: planar-3rrr", "robot: spherical")),
            "d.yaml:1:8: key 'robot': expected planar-3rrr, got 'spherical'");
  EXPECT_EQ(error_of(with("base_radius: 0.6", "base_radius: -0.6")),
            "d.yaml:3:14: key 'base_radius': expected a value in [0.0001, 1000] m, got -0.6");
  EXPECT_EQ(
      error_of(with("mode: \"+-+\"", "mode: \"+0+\"")),
      "d.yaml:20:7: key 'mode': expected three signs + or -, one per leg (e.g. +-+), got +0+");
  EXPECT_EQ(error_of(with("    width: 0.03", "    widht: 0.03")),
            "d.yaml:10:5: key 'proximal.section.widht': unknown key (did you mean 'width'?); "
            "expected one of shape, width, height, shear_factor");
  EXPECT_EQ(error_of(with("actuation: [base, middle, base]", "actuation: [base, middle]")),
            "d.yaml:19:12: key 'actuation': expected base, middle or a list of 3 of them (one per "
            "leg), got a list of 2");
  // Without a name the design is named after its source.
  EXPECT_EQ(parse_planar_design(with("name: test\n", ""), "d.yaml").name, "d.yaml");
  // Missing required key, reported at its parent mapping.
  const std::string missing = error_of(with("  length: 0.45\n", ""));
  EXPECT_NE(missing.find("key 'proximal.length': missing required key"), std::string::npos)
      << missing;
  const std::string bad_width = error_of(with("width: 0.03", "width: -3 mm"));
  EXPECT_NE(bad_width.find("d.yaml:10:12: key 'proximal.section.width': expected"),
            std::string::npos)
      << bad_width;
  // A whole-design check (Timoshenko needs a shear factor), located at the section.
  std::string custom_text =
      with("  section: {shape: tube, outer_diameter: 40 mm, wall: 4 mm}",
           "  section: {shape: custom, A: 1e-4, I_in_plane: 1e-9, I_out_of_plane: 2e-9, J: 1e-9}");
  custom_text.replace(custom_text.find("euler-bernoulli"), 15, "timoshenko");
  const std::string custom = error_of(custom_text);
  EXPECT_NE(custom.find("d.yaml:15:12: key 'distal.section.shear_factor'"), std::string::npos)
      << custom;
  EXPECT_EQ(
      parse_planar_design(with("beam_theory: euler-bernoulli", "beam_theory: timoshenko"), "d.yaml")
          .beam_theory,
      msa::BeamTheory::timoshenko);
  const std::string unknown = error_of(std::string(kValid) + "legs: 4\n");
  EXPECT_NE(unknown.find("d.yaml:22:1: key 'legs': unknown key"), std::string::npos) << unknown;
}

}  // namespace

}  // namespace planar_design_yaml_test

namespace planar_design_yaml_test {
namespace {

// Every field of two designs, bit for bit.
void expect_same_design(const planar::Design& a, const planar::Design& b) {
  EXPECT_EQ(a.name, b.name);
  EXPECT_EQ(a.base_radius, b.base_radius);
  EXPECT_EQ(a.platform_radius, b.platform_radius);
  EXPECT_EQ(a.base_angles, b.base_angles);
  EXPECT_EQ(a.platform_angles, b.platform_angles);
  for (const auto& [x, y] : {std::pair{&a.proximal, &b.proximal}, {&a.distal, &b.distal}}) {
    EXPECT_EQ(x->length, y->length);
    EXPECT_EQ(x->section.shape, y->section.shape);
    EXPECT_EQ(x->section.area, y->section.area);
    EXPECT_EQ(x->section.inertia_radial, y->section.inertia_radial);
    EXPECT_EQ(x->section.inertia_normal, y->section.inertia_normal);
    EXPECT_EQ(x->section.torsion_constant, y->section.torsion_constant);
    EXPECT_EQ(x->section.shear_factor, y->section.shear_factor);
    EXPECT_EQ(x->section.shear_factor_given, y->section.shear_factor_given);
    EXPECT_EQ(x->section.dimensions[0], y->section.dimensions[0]);
    EXPECT_EQ(x->section.dimensions[1], y->section.dimensions[1]);
    EXPECT_EQ(x->material.youngs_modulus, y->material.youngs_modulus);
    EXPECT_EQ(x->material.poisson_ratio, y->material.poisson_ratio);
    EXPECT_EQ(x->material.density, y->material.density);
  }
  EXPECT_EQ(a.actuator_stiffness, b.actuator_stiffness);
  EXPECT_EQ(a.passive_joint_stiffness, b.passive_joint_stiffness);
  EXPECT_EQ(a.actuation, b.actuation);
  EXPECT_EQ(a.working_mode, b.working_mode);
  EXPECT_EQ(a.beam_theory, b.beam_theory);
}

// planar_design_to_yaml (the design file of a study's optimum): read back, every field is the
// same double, and writing again gives the same text. Cases: the file above (rectangle and tube,
// per-link materials, passive stiffness, mixed actuation, mode, Euler-Bernoulli), a custom section
// with a given shear factor, and angles and lengths that are not round in degrees or mm (written
// in rad, or as the shortest exact decimal).
TEST(PlanarDesignYaml, WrittenDesignReadsBackBitForBit) {
  std::vector<std::string> texts{kValid};
  texts.push_back(with("  section: {shape: tube, outer_diameter: 40 mm, wall: 4 mm}",
                       "  section: {shape: custom, A: 1.7e-4, I_in_plane: 3.1e-9, "
                       "I_out_of_plane: 5.3e-9, J: 4e-9, shear_factor: 1.4}"));
  texts.push_back(with("base_angles: [80, 200, 320]",
                       "base_angles: [1.2345678 rad, 200.1, 0.1]\n"
                       "platform_angles: [91.123456789, 211, 333.3]"));
  texts.push_back(with("length: 0.45", "length: 0.4512345678901234"));
  for (const std::string& text : texts) {
    const planar::Design design = parse_planar_design(text, "d.yaml");
    const std::string written = msa::io::planar_design_to_yaml(design);
    const planar::Design back = parse_planar_design(written, "best.yaml");
    SCOPED_TRACE(written);
    expect_same_design(back, design);
    EXPECT_EQ(msa::io::planar_design_to_yaml(back), written);
  }
}

}  // namespace
}  // namespace planar_design_yaml_test
