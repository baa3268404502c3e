// Tests of the design-file reader (msa::io::parse_design, load_design) against the contract of
// docs/design-file.md: SI values, defaults, presets, every section shape, and one-line
// error messages "SOURCE:LINE:COLUMN: key 'a.b': ..." for every kind of bad input.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>

#include "msa/constants.hpp"
#include "msa/io/design_yaml.hpp"
#include "msa/io/quantity.hpp"
#include "msa/material.hpp"
#include "msa/section.hpp"
#include "msa/spm/kinematics.hpp"

namespace design_yaml_test {
namespace {
using msa::kDegree;
using msa::kPi;

// A valid design. The proximal link is written in block style and the distal link in flow style
// with different numbers, so that every line below is unique and a test can change one of them.
const char* const kValid = R"(name: test-design
legs: 3
angles:
  alpha1: 90
  alpha2: 80
  beta1: 54.7356103
  beta2: 50
proximal:
  radius: 0.12
  section:
    shape: rectangle
    radial: 0.008
    normal: 0.020
  material:
    E: 70.0e9
    nu: 0.33
distal:
  radius: 0.10
  section: {shape: rectangle, radial: 0.006, normal: 0.018}
  material: {E: 69.0e9, nu: 0.32}
actuator:
  stiffness: 1.0e4
actuation: base
beam_theory: timoshenko
)";

// kValid with the one occurrence of `from` replaced by `to` (a test failure if `from` is not
// there exactly once).
std::string with(const std::string& text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  if (at == std::string::npos || text.find(from, at + 1) != std::string::npos) {
    ADD_FAILURE() << "'" << from << "' does not occur exactly once in:\n" << text;
    return text;
  }
  std::string changed = text;
  changed.replace(at, from.size(), to);
  return changed;
}
std::string valid_with(const std::string& from, const std::string& to) {
  return with(kValid, from, to);
}
std::string valid_without(const std::string& line) {
  return valid_with(line + "\n", "");
}

// "LINE:COLUMN" (1-based) of the one occurrence of `marked` (with any '|' removed) in `text`: of
// the character after the '|' when there is one ("radius: |0" points at the 0), else of the first.
std::string position_of(const std::string& text, const std::string& marked) {
  const std::size_t bar = marked.find('|');
  std::string needle = marked;
  if (bar != std::string::npos) {
    needle.erase(bar, 1);
  }
  const std::size_t found = text.find(needle);
  const std::size_t at = found + (bar == std::string::npos ? 0 : bar);
  if (found == std::string::npos || text.find(needle, found + 1) != std::string::npos) {
    ADD_FAILURE() << "'" << needle << "' does not occur exactly once in:\n" << text;
    return "?:?";
  }
  std::size_t line = 1;
  std::size_t line_start = 0;
  for (std::size_t i = 0; i < at; ++i) {
    if (text[i] == '\n') {
      ++line;
      line_start = i + 1;
    }
  }
  return std::to_string(line) + ":" + std::to_string(at - line_start + 1);
}

// The message of the DesignFileError that parse_design throws (a test failure if none).
std::string error_of(const std::string& text, const std::string& source = "<string>") {
  try {
    msa::io::parse_design(text, source);
  } catch (const msa::io::DesignFileError& error) {
    return error.what();
  } catch (const std::exception& error) {
    ADD_FAILURE() << "expected a DesignFileError, got another exception: " << error.what();
    return {};
  }
  ADD_FAILURE() << "expected a DesignFileError, the text was accepted:\n" << text;
  return {};
}

bool starts_with(const std::string& text, const std::string& prefix) {
  return text.compare(0, prefix.size(), prefix) == 0;
}

// Checks the one-line form "<string>:LINE:COLUMN: key 'KEY': ..." with the location of the first
// character of `at` in `text`, and that the message contains `fragment`.
void expect_error_at(const std::string& text, const std::string& at, const std::string& key,
                     const std::string& fragment) {
  const std::string message = error_of(text);
  const std::string prefix = "<string>:" + position_of(text, at) + ": key '" + key + "': ";
  EXPECT_TRUE(starts_with(message, prefix))
      << "message: " << message << "\nexpected prefix: " << prefix;
  EXPECT_NE(message.find(fragment), std::string::npos)
      << "message: " << message << "\nexpected to contain: " << fragment;
  EXPECT_EQ(message.find('\n'), std::string::npos) << "multi-line message: " << message;
  EXPECT_EQ(message.find('\r'), std::string::npos) << "multi-line message: " << message;
}

msa::spm::Design parse(const std::string& text) {
  return msa::io::parse_design(text, "<string>");
}

// J of a solid rectangle by the series of spm-convention.md, written out independently here.
double rectangle_j(double side_a, double side_b) {
  const double a = std::max(side_a, side_b);
  const double b = std::min(side_a, side_b);
  double series = 0.0;
  for (int n = 1; n < 2001; n += 2) {
    series += std::tanh(n * kPi * a / (2.0 * b)) / std::pow(n, 5);
  }
  return a * b * b * b / 3.0 * (1.0 - 192.0 / std::pow(kPi, 5) * (b / a) * series);
}

void expect_relative(double actual, double expected, double tolerance = 1e-14) {
  EXPECT_NEAR(actual, expected, tolerance * std::abs(expected))
      << "actual " << actual << ", expected " << expected;
}

// ------------------------------------------------------------------------------------------------
// Valid designs

TEST(DesignYamlTest, ValidTextParses) {
  const msa::spm::Design d = parse(kValid);
  EXPECT_EQ(d.name, "test-design");
  expect_relative(d.alpha2, 80.0 * kDegree);
  expect_relative(d.beta2, 50.0 * kDegree);
  expect_relative(d.distal.radius, 0.10);
  expect_relative(d.distal.section.area, 0.006 * 0.018);
  expect_relative(d.distal.material.youngs_modulus, 69.0e9);
  expect_relative(d.distal.material.poisson_ratio, 0.32);
}

TEST(DesignYamlTest, AgileEyeExampleGivesSiValues) {
  const msa::spm::Design d = msa::io::load_design(MSA_SOURCE_DIR "/examples/agile-eye.yaml");
  EXPECT_EQ(d.name, "agile-eye-like");
  EXPECT_EQ(d.legs, 3);
  expect_relative(d.alpha1, kPi / 2.0);
  expect_relative(d.alpha2, kPi / 2.0);
  expect_relative(d.beta1, 54.7356103 * kDegree);
  expect_relative(d.beta2, 54.7356103 * kDegree);
  // The isotropic tilt acos(1/sqrt(3)) to the 7 decimals of the file.
  EXPECT_NEAR(d.beta1, std::acos(1.0 / std::sqrt(3.0)), 1e-9);
  for (const msa::spm::LinkDesign* link : {&d.proximal, &d.distal}) {
    expect_relative(link->radius, 0.12);
    EXPECT_EQ(link->section.shape, msa::SectionShape::rectangle);
    expect_relative(link->section.area, 0.008 * 0.020);
    // radial = 0.008 (in the arc plane), normal = 0.020 (along the arc-plane normal).
    expect_relative(link->section.inertia_normal, 0.020 * std::pow(0.008, 3) / 12.0);
    expect_relative(link->section.inertia_radial, 0.008 * std::pow(0.020, 3) / 12.0);
    expect_relative(link->section.torsion_constant, rectangle_j(0.008, 0.020), 1e-12);
    expect_relative(link->section.shear_factor, 6.0 / 5.0);
    expect_relative(link->material.youngs_modulus, 70.0e9);
    expect_relative(link->material.poisson_ratio, 0.33);
    expect_relative(link->material.shear_modulus(), 70.0e9 / (2.0 * 1.33));
  }
  expect_relative(d.actuator_stiffness, 1.0e4);
  ASSERT_EQ(d.actuation.size(), 3u);
  for (msa::spm::Actuation a : d.actuation) {
    EXPECT_EQ(a, msa::spm::Actuation::base);
  }
  EXPECT_EQ(d.beam_theory, msa::BeamTheory::timoshenko);
}

TEST(DesignYamlTest, RectangleTorsionConstantOfTheExampleIsTheKnownValue) {
  // b/a = 0.4: J = beta a b^3 with beta = 0.2494 (Timoshenko and Goodier, table for a/b = 2.5
  // gives 0.249), so J ~ 2.55e-10 m^4: a check of the series helper above.
  EXPECT_NEAR(rectangle_j(0.020, 0.008) / (0.020 * std::pow(0.008, 3)), 0.249, 1e-3);
}

TEST(DesignYamlTest, DefaultsWhenOptionalKeysAreAbsent) {
  std::string t = with(kValid, "name: test-design\n", "");
  t = with(t, "legs: 3\n", "");
  t = with(t, "actuation: base\n", "");
  t = with(t, "beam_theory: timoshenko\n", "");
  const msa::spm::Design d = msa::io::parse_design(t, "my-design.yaml");
  EXPECT_EQ(d.legs, 3);
  EXPECT_EQ(d.name, "my-design.yaml");  // the source names an unnamed design
  ASSERT_EQ(d.actuation.size(), 3u);
  for (msa::spm::Actuation a : d.actuation) {
    EXPECT_EQ(a, msa::spm::Actuation::base);
  }
  EXPECT_EQ(d.beam_theory, msa::BeamTheory::timoshenko);
}

TEST(DesignYamlTest, LegsGivesTheDefaultActuationLength) {
  const msa::spm::Design d = parse(valid_with("legs: 3", "legs: 5"));
  EXPECT_EQ(d.legs, 5);
  ASSERT_EQ(d.actuation.size(), 5u);
  for (msa::spm::Actuation a : d.actuation) {
    EXPECT_EQ(a, msa::spm::Actuation::base);
  }
}

TEST(DesignYamlTest, ActuationAsOneWord) {
  const msa::spm::Design d = parse(valid_with("actuation: base", "actuation: middle"));
  ASSERT_EQ(d.actuation.size(), 3u);
  for (msa::spm::Actuation a : d.actuation) {
    EXPECT_EQ(a, msa::spm::Actuation::middle);
  }
}

TEST(DesignYamlTest, ActuationAsAListPerLeg) {
  const msa::spm::Design d =
      parse(valid_with("actuation: base", "actuation: [middle, base, middle]"));
  ASSERT_EQ(d.actuation.size(), 3u);
  EXPECT_EQ(d.actuation[0], msa::spm::Actuation::middle);
  EXPECT_EQ(d.actuation[1], msa::spm::Actuation::base);
  EXPECT_EQ(d.actuation[2], msa::spm::Actuation::middle);

  const msa::spm::Design block =
      parse(valid_with("actuation: base", "actuation:\n  - base\n  - base\n  - middle"));
  ASSERT_EQ(block.actuation.size(), 3u);
  EXPECT_EQ(block.actuation[0], msa::spm::Actuation::base);
  EXPECT_EQ(block.actuation[2], msa::spm::Actuation::middle);
}

TEST(DesignYamlTest, EulerBernoulli) {
  const msa::spm::Design d =
      parse(valid_with("beam_theory: timoshenko", "beam_theory: euler-bernoulli"));
  EXPECT_EQ(d.beam_theory, msa::BeamTheory::euler_bernoulli);
}

TEST(DesignYamlTest, MaterialPresets) {
  const struct {
    const char* name;
    double E;
    double nu;
  } presets[] = {{"aluminium-6061", 68.9e9, 0.33}, {"steel", 210.0e9, 0.30}, {"pla", 3.5e9, 0.36}};
  for (const auto& preset : presets) {
    SCOPED_TRACE(preset.name);
    const msa::spm::Design d = parse(
        valid_with("material: {E: 69.0e9, nu: 0.32}", std::string("material: ") + preset.name));
    expect_relative(d.distal.material.youngs_modulus, preset.E);
    expect_relative(d.distal.material.poisson_ratio, preset.nu);
    // The proximal link keeps its explicit material.
    expect_relative(d.proximal.material.youngs_modulus, 70.0e9);
  }
}

TEST(DesignYamlTest, CircleSection) {
  const msa::spm::Design d = parse(valid_with("{shape: rectangle, radial: 0.006, normal: 0.018}",
                                              "{shape: circle, diameter: 0.01}"));
  const msa::Section& s = d.distal.section;
  EXPECT_EQ(s.shape, msa::SectionShape::circle);
  expect_relative(s.area, kPi * 0.01 * 0.01 / 4.0);
  expect_relative(s.inertia_radial, kPi * std::pow(0.01, 4) / 64.0);
  expect_relative(s.inertia_normal, kPi * std::pow(0.01, 4) / 64.0);
  expect_relative(s.torsion_constant, kPi * std::pow(0.01, 4) / 32.0);
  expect_relative(s.shear_factor, 10.0 / 9.0);
}

TEST(DesignYamlTest, TubeSection) {
  const msa::spm::Design d = parse(valid_with("{shape: rectangle, radial: 0.006, normal: 0.018}",
                                              "{shape: tube, outer_diameter: 0.02, wall: 0.002}"));
  const msa::Section& s = d.distal.section;
  EXPECT_EQ(s.shape, msa::SectionShape::tube);
  const double D = 0.02;
  const double di = 0.016;
  expect_relative(s.area, kPi * (D * D - di * di) / 4.0);
  expect_relative(s.inertia_radial, kPi * (std::pow(D, 4) - std::pow(di, 4)) / 64.0);
  expect_relative(s.inertia_normal, kPi * (std::pow(D, 4) - std::pow(di, 4)) / 64.0);
  expect_relative(s.torsion_constant, kPi * (std::pow(D, 4) - std::pow(di, 4)) / 32.0);
  // The default form factor of a tube lies between the solid circle's 10/9 and the thin tube's 2.
  expect_relative(s.shear_factor, msa::tube_shear_form_factor(0.8));
  EXPECT_GT(s.shear_factor, 10.0 / 9.0);
  EXPECT_LT(s.shear_factor, 2.0);
}

TEST(DesignYamlTest, ShearFactorOverridesTheShapeDefault) {
  const msa::spm::Design d =
      parse(valid_with("    normal: 0.020\n", "    normal: 0.020\n    shear_factor: 1.0\n"));
  expect_relative(d.proximal.section.shear_factor, 1.0);
  const msa::spm::Design tube =
      parse(valid_with("{shape: rectangle, radial: 0.006, normal: 0.018}",
                       "{shape: tube, outer_diameter: 0.02, wall: 0.002, shear_factor: 1.5}"));
  expect_relative(tube.distal.section.shear_factor, 1.5);
}

TEST(DesignYamlTest, CustomSection) {
  const msa::spm::Design d =
      parse(valid_with("{shape: rectangle, radial: 0.006, normal: 0.018}",
                       "{shape: custom, A: 1.5e-4, I_radial: 4.0e-9, I_normal: 1.0e-9, J: 2.5e-9, "
                       "shear_factor: 1.25}"));
  const msa::Section& s = d.distal.section;
  EXPECT_EQ(s.shape, msa::SectionShape::custom);
  expect_relative(s.area, 1.5e-4);
  expect_relative(s.inertia_radial, 4.0e-9);
  expect_relative(s.inertia_normal, 1.0e-9);
  expect_relative(s.torsion_constant, 2.5e-9);
  expect_relative(s.shear_factor, 1.25);
}

TEST(DesignYamlTest, CustomSectionWithoutShearFactorUnderEulerBernoulli) {
  const std::string text =
      with(valid_with("{shape: rectangle, radial: 0.006, normal: 0.018}",
                      "{shape: custom, A: 1.5e-4, I_radial: 4.0e-9, I_normal: 1.0e-9, J: 2.5e-9}"),
           "beam_theory: timoshenko", "beam_theory: euler-bernoulli");
  const msa::spm::Design d = parse(text);
  EXPECT_EQ(d.distal.section.shape, msa::SectionShape::custom);
  expect_relative(d.distal.section.area, 1.5e-4);
  EXPECT_EQ(d.beam_theory, msa::BeamTheory::euler_bernoulli);
}

TEST(DesignYamlTest, ClosedBetaIntervalIsAccepted) {
  // beta in [0, 180]: 0 (coaxial motors) and 180 are valid.
  expect_relative(parse(valid_with("beta1: 54.7356103", "beta1: 180")).beta1, kPi);
  EXPECT_EQ(parse(valid_with("beta1: 54.7356103", "beta1: 0")).beta1, 0.0);
}

TEST(DesignYamlTest, LoadDesignFromAFileNamesItInMessages) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() /
                                    ("msa_design_yaml_test_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string good = (dir / "good.yaml").string();
  const std::string bad = (dir / "bad.yaml").string();
  std::ofstream(good) << kValid;
  const std::string bad_text = valid_with("  radius: 0.10", "  radius: -0.10");
  std::ofstream(bad) << bad_text;

  const msa::spm::Design d = msa::io::load_design(good);
  EXPECT_EQ(d.name, "test-design");
  expect_relative(d.proximal.radius, 0.12);

  try {
    msa::io::load_design(bad);
    ADD_FAILURE() << "a negative radius was accepted";
  } catch (const msa::io::DesignFileError& error) {
    const std::string message = error.what();
    const std::string prefix =
        bad + ":" + position_of(bad_text, "-0.10") + ": key 'distal.radius': ";
    EXPECT_TRUE(starts_with(message, prefix)) << message << "\nexpected prefix: " << prefix;
  }
  std::filesystem::remove_all(dir);
}

// ------------------------------------------------------------------------------------------------
// Bad input: one line, SOURCE:LINE:COLUMN: key '...': ...

TEST(DesignYamlErrorTest, PositionHelperCountsFromOne) {
  EXPECT_EQ(position_of(kValid, "name"), "1:1");
  EXPECT_EQ(position_of(kValid, "alpha1"), "4:3");
  EXPECT_EQ(position_of(kValid, "0.006"), "19:39");
  EXPECT_EQ(position_of(kValid, "radial: |0.006"), "19:39");
}

TEST(DesignYamlErrorTest, UnknownTopLevelKeyWithSuggestion) {
  const std::string text = valid_with("angles:", "angels:");
  const std::string message = error_of(text);
  EXPECT_TRUE(starts_with(message, "<string>:3:1: key 'angels': unknown key")) << message;
  EXPECT_NE(message.find("did you mean 'angles'?"), std::string::npos) << message;
  EXPECT_EQ(message.find('\n'), std::string::npos) << message;
}

TEST(DesignYamlErrorTest, UnknownNestedKeyWithSuggestion) {
  const std::string text = valid_with("alpha1: 90", "alpah1: 90");
  const std::string message = error_of(text);
  EXPECT_TRUE(starts_with(message, "<string>:4:3: key 'angles.alpah1': unknown key")) << message;
  EXPECT_NE(message.find("did you mean 'alpha1'?"), std::string::npos) << message;
  EXPECT_NE(message.find("alpha1, alpha2, beta1, beta2"), std::string::npos) << message;
}

TEST(DesignYamlErrorTest, UnknownKeyWithoutSuggestion) {
  const std::string text = valid_with("actuator:\n", "colour: red\nactuator:\n");
  expect_error_at(text, "colour", "colour", "unknown key; expected one of name, legs");
  EXPECT_EQ(error_of(text).find("did you mean"), std::string::npos);
}

TEST(DesignYamlErrorTest, UnknownKeysInEveryMapping) {
  expect_error_at(valid_with("  radius: 0.12", "  radius: 0.12\n  colour: 1"), "colour",
                  "proximal.colour", "unknown key");
  expect_error_at(valid_with("    shape: rectangle", "    shape: rectangle\n    depth: 1"), "depth",
                  "proximal.section.depth", "unknown key");
  expect_error_at(valid_with("{E: 69.0e9, nu: 0.32}", "{E: 69.0e9, nu: 0.32, rho: 2700}"), "rho",
                  "distal.material.rho", "unknown key");
  expect_error_at(valid_with("  stiffness: 1.0e4", "  stiffness: 1.0e4\n  damping: 1"), "damping",
                  "actuator.damping", "unknown key");
  // A key of another shape is unknown for this one.
  expect_error_at(valid_with("radial: 0.006, normal: 0.018}",
                             "radial: 0.006, normal: 0.018, "
                             "diameter: 0.01}"),
                  "diameter", "distal.section.diameter", "unknown key");
  // A misspelt optional key is an error, not a silently ignored one.
  expect_error_at(valid_with("beam_theory: timoshenko", "beam_thoery: timoshenko"), "beam_thoery",
                  "beam_thoery", "did you mean 'beam_theory'?");
  expect_error_at(valid_with("    normal: 0.020\n", "    normal: 0.020\n    shear_factr: 1.1\n"),
                  "shear_factr", "proximal.section.shear_factr", "did you mean 'shear_factor'?");
}

TEST(DesignYamlErrorTest, DuplicatedKey) {
  const std::string text = valid_with("  beta2: 50\n", "  beta2: 50\n  alpha1: 45\n");
  const std::string message = error_of(text);
  EXPECT_TRUE(starts_with(message, "<string>:8:3: key 'angles.alpha1': duplicated key")) << message;
  const std::string top = valid_with("beam_theory: timoshenko", "beam_theory: timoshenko\nlegs: 4");
  expect_error_at(top, "legs: 4", "legs", "duplicated key");
  expect_error_at(valid_with("{E: 69.0e9, nu: 0.32}", "{E: 69.0e9, nu: 0.32, E: 1}"), "E: 1}",
                  "distal.material.E", "duplicated key");
}

TEST(DesignYamlErrorTest, MissingRequiredKeys) {
  // Reported at the mapping that lacks the key (its first key).
  expect_error_at(valid_without("  beta2: 50"), "alpha1", "angles.beta2", "missing required key");
  expect_error_at(valid_without("  radius: 0.12"), "section:\n    shape", "proximal.radius",
                  "missing required key");
  expect_error_at(valid_with("radial: 0.006, ", ""), "{shape: rectangle", "distal.section.radial",
                  "missing required key");
  expect_error_at(valid_with("    shape: rectangle\n", ""), "radial: 0.008",
                  "proximal.section.shape", "missing required key");
  expect_error_at(valid_with("{E: 69.0e9, nu: 0.32}", "{E: 69.0e9}"), "{E: 69.0e9}",
                  "distal.material.nu", "missing required key");
  // A missing top-level key is reported at the root (line 1, column 1).
  for (const char* key : {"angles", "proximal", "distal", "actuator"}) {
    SCOPED_TRACE(key);
    std::string text = kValid;
    const std::size_t begin = text.find(std::string("\n") + key + ":") + 1;
    std::size_t end = begin;
    do {
      end = text.find('\n', end) + 1;
    } while (text[end] == ' ');
    text.erase(begin, end - begin);
    const std::string message = error_of(text);
    EXPECT_EQ(message, std::string("<string>:1:1: key '") + key + "': missing required key");
  }
}

TEST(DesignYamlErrorTest, WrongTypes) {
  expect_error_at(
      valid_with("  radius: 0.12", "  radius: abc"), "abc", "proximal.radius",
      "expected a number (m) or a number with a unit (m, cm, mm, um, µm, in), got 'abc'");
  expect_error_at(valid_with("alpha2: 80", "alpha2: eighty"), "eighty", "angles.alpha2",
                  "expected a number (deg) or a number with a unit (deg, °, rad), got 'eighty'");
  expect_error_at(valid_with("alpha2: 80", "alpha2: [80]"), "[80]", "angles.alpha2",
                  "expected a number (deg) or a number with a unit (deg, °, rad), got a list");
  expect_error_at(valid_with("alpha2: 80", "alpha2: {value: 80}"), "{value", "angles.alpha2",
                  "expected a number (deg) or a number with a unit (deg, °, rad), got a mapping");
  expect_error_at(valid_with("alpha2: 80", "alpha2:"), "alpha2:", "angles.alpha2",
                  "expected a number (deg) or a number with a unit (deg, °, rad), got nothing");
  // An empty value is reported at its key (yaml-cpp marks it at the next token), also at the end.
  expect_error_at(valid_with("beam_theory: timoshenko", "beam_theory:"),
                  "beam_theory:", "beam_theory",
                  "expected euler-bernoulli or timoshenko, got nothing");
  expect_error_at(
      valid_with("  section: {shape: rectangle, radial: 0.006, normal: 0.018}", "  section:"),
      "section:\n  material: {", "distal.section", "expected a mapping");
  expect_error_at(valid_with("  radius: 0.10", "  radius:"), "radius:\n  section: {",
                  "distal.radius", "got nothing");
  // A quoted number is a string.
  expect_error_at(valid_with("  stiffness: 1.0e4", "  stiffness: \"1.0e4\""), "\"1.0e4\"",
                  "actuator.stiffness", "expected a number (N m/rad)");
  // true / false are not numbers.
  expect_error_at(valid_with("nu: 0.32}", "nu: true}"), "nu: |true", "distal.material.nu",
                  "expected a number (-), got 'true'");
  expect_error_at(valid_with("legs: 3", "legs: false"), "false", "legs", "got 'false'");
  // A list where a mapping is expected.
  expect_error_at(
      valid_with("angles:\n  alpha1: 90\n  alpha2: 80\n  beta1: 54.7356103\n  beta2: 50",
                 "angles: [90, 80, 54.7356103, 50]"),
      "[90", "angles", "expected a mapping of keys (alpha1, alpha2, beta1, beta2), got a list");
  expect_error_at(valid_with("{shape: rectangle, radial: 0.006, normal: 0.018}", "[0.006, 0.018]"),
                  "[0.006", "distal.section", "got a list");
  expect_error_at(valid_with("  stiffness: 1.0e4", "  - 1.0e4"), "- 1.0e4", "actuator",
                  "expected a mapping");
  expect_error_at(valid_with("{E: 69.0e9, nu: 0.32}", "[69.0e9, 0.32]"), "[69.0e9",
                  "distal.material", "got a list");
  expect_error_at(valid_with("name: test-design", "name: [a, b]"), "[a, b]", "name", "got a list");
  expect_error_at(valid_with("actuation: base", "actuation: {leg1: base}"), "{leg1", "actuation",
                  "expected base or middle, got a mapping");
  expect_error_at(valid_with("    shape: rectangle", "    shape: [rectangle]"), "[rectangle]",
                  "proximal.section.shape", "got a list");
}

TEST(DesignYamlErrorTest, NonFiniteValues) {
  expect_error_at(valid_with("  radius: 0.12", "  radius: .inf"), ".inf", "proximal.radius",
                  "expected a finite number (m), got '.inf'");
  expect_error_at(valid_with("alpha1: 90", "alpha1: -.inf"), "-.inf", "angles.alpha1",
                  "expected a finite number (deg)");
  expect_error_at(valid_with("E: 70.0e9", "E: .nan"), ".nan", "proximal.material.E",
                  "expected a finite number (Pa), got '.nan'");
  expect_error_at(valid_with("  stiffness: 1.0e4", "  stiffness: .NaN"), ".NaN",
                  "actuator.stiffness", "finite");
  // Overflowing literals are not finite either.
  expect_error_at(valid_with("E: 70.0e9", "E: 1e999"), "1e999", "proximal.material.E", "1e999");
}

TEST(DesignYamlErrorTest, AnglesOutOfRange) {
  expect_error_at(valid_with("alpha1: 90", "alpha1: 0"), "alpha1: |0", "angles.alpha1",
                  "expected an angle in (0, 180) deg, got 0");
  expect_error_at(valid_with("alpha1: 90", "alpha1: 180"), "alpha1: |180", "angles.alpha1",
                  "expected an angle in (0, 180) deg, got 180");
  expect_error_at(valid_with("alpha1: 90", "alpha1: -5"), "-5", "angles.alpha1",
                  "expected an angle in (0, 180) deg, got -5");
  expect_error_at(valid_with("alpha2: 80", "alpha2: 200"), "200", "angles.alpha2",
                  "expected an angle in (0, 180) deg, got 200");
  expect_error_at(valid_with("beta1: 54.7356103", "beta1: 190"), "190", "angles.beta1",
                  "expected an angle in [0, 180] deg, got 190");
  expect_error_at(valid_with("beta2: 50", "beta2: -1"), "beta2: |-1", "angles.beta2",
                  "expected an angle in [0, 180] deg, got -1");
}

TEST(DesignYamlErrorTest, LinkValuesOutOfRange) {
  expect_error_at(valid_with("  radius: 0.12", "  radius: -0.12"), "-0.12", "proximal.radius",
                  "expected a value in [0.0001, 1000] m, got -0.12");
  expect_error_at(valid_with("  radius: 0.10", "  radius: 0"), "radius: |0\n", "distal.radius",
                  "expected a value in [0.0001, 1000] m, got 0");
  expect_error_at(valid_with("nu: 0.33", "nu: 0.5"), "nu: |0.5", "proximal.material.nu",
                  "expected a finite value in the open interval (-1, 0.5), got 0.5");
  expect_error_at(valid_with("nu: 0.32}", "nu: -1}"), "-1}", "distal.material.nu",
                  "(-1, 0.5), got -1");
  expect_error_at(valid_with("E: 70.0e9", "E: 0"), "E: |0\n", "proximal.material.E",
                  "expected a value in [1, 1e+13] Pa, got 0");
  expect_error_at(valid_with("{E: 69.0e9,", "{E: -69.0e9,"), "-69.0e9", "distal.material.E",
                  "[1, 1e+13] Pa, got -69.0e9");
  expect_error_at(valid_with("  stiffness: 1.0e4", "  stiffness: 0"), "stiffness: |0",
                  "actuator.stiffness", "expected a value in [1e-06, 1e+12] N m/rad, got 0");
}

TEST(DesignYamlErrorTest, SectionValuesOutOfRange) {
  expect_error_at(valid_with("    radial: 0.008", "    radial: -0.008"), "-0.008",
                  "proximal.section.radial", "expected a value in [1e-06, 10] m, got -0.008");
  expect_error_at(valid_with("normal: 0.018}", "normal: 0}"), "normal: |0}",
                  "distal.section.normal", "expected a value in [1e-06, 10] m, got 0");
  const std::string circle = "{shape: rectangle, radial: 0.006, normal: 0.018}";
  expect_error_at(valid_with(circle, "{shape: circle, diameter: -0.01}"), "-0.01",
                  "distal.section.diameter", "[1e-06, 10] m, got -0.01");
  expect_error_at(valid_with(circle, "{shape: tube, outer_diameter: 0.02, wall: 0.01}"),
                  "wall: |0.01", "distal.section.wall",
                  "expected a thickness < outer_diameter / 2 = 0.01 m, got 0.01");
  expect_error_at(valid_with(circle, "{shape: tube, outer_diameter: 0.02, wall: 0.015}"), "0.015",
                  "distal.section.wall", "outer_diameter / 2");
  expect_error_at(valid_with(circle, "{shape: tube, outer_diameter: 0.02, wall: 0}"), "wall: |0}",
                  "distal.section.wall", "[1e-06, 10] m, got 0");
  expect_error_at(valid_with(circle, "{shape: tube, outer_diameter: -0.02, wall: 0.001}"), "-0.02",
                  "distal.section.outer_diameter", "[1e-06, 10] m, got -0.02");
  expect_error_at(valid_with(circle,
                             "{shape: custom, A: 1e-4, I_radial: 1e-9, I_normal: -1e-9, "
                             "J: 1e-9, shear_factor: 1.2}"),
                  "-1e-9", "distal.section.I_normal", "[1e-24, 10000] m^4, got -1");
  expect_error_at(valid_with("    normal: 0.020\n", "    normal: 0.020\n    shear_factor: 0.9\n"),
                  "0.9", "proximal.section.shear_factor", "expected a value in [1, 100], got 0.9");
  expect_error_at(valid_with(circle, "{shape: circle, diameter: 0.01, shear_factor: 0.5}"),
                  "shear_factor: |0.5", "distal.section.shear_factor", "[1, 100], got 0.5");
}

TEST(DesignYamlErrorTest, CustomSectionNeedsShearFactorUnderTimoshenko) {
  const std::string text =
      valid_with("{shape: rectangle, radial: 0.006, normal: 0.018}",
                 "{shape: custom, A: 1.5e-4, I_radial: 4.0e-9, I_normal: 1.0e-9, J: 2.5e-9}");
  // Reported at the section, which lacks the key.
  expect_error_at(text, "{shape: custom", "distal.section.shear_factor", "timoshenko");
}

TEST(DesignYamlErrorTest, UnknownShapeAndPresetAndWords) {
  expect_error_at(valid_with("    shape: rectangle", "    shape: square"), "square",
                  "proximal.section.shape",
                  "expected one of rectangle, circle, tube, custom, got 'square'");
  expect_error_at(
      valid_with("{E: 69.0e9, nu: 0.32}", "titanium"), "titanium", "distal.material",
      "expected one of aluminium-6061, steel, pla or {E, nu[, density]}, got 'titanium'");
  expect_error_at(valid_with("actuation: base", "actuation: top"), "top", "actuation",
                  "expected base or middle, got 'top'");
  expect_error_at(valid_with("beam_theory: timoshenko", "beam_theory: timoshenk"), "timoshenk",
                  "beam_theory", "expected euler-bernoulli or timoshenko, got 'timoshenk'");
}

TEST(DesignYamlErrorTest, ActuationList) {
  expect_error_at(valid_with("actuation: base", "actuation: [base, middle]"), "[base", "actuation",
                  "a list of 3 of them (one per leg), got a list of 2");
  expect_error_at(valid_with("actuation: base", "actuation: [base, base, base, base]"), "[base",
                  "actuation", "got a list of 4");
  expect_error_at(valid_with("actuation: base", "actuation: [base, side, base]"), "side",
                  "actuation[2]", "expected base or middle, got 'side'");
  // With legs: 4, four entries are needed.
  expect_error_at(
      with(valid_with("legs: 3", "legs: 4"), "actuation: base", "actuation: [base, base, base]"),
      "[base", "actuation", "a list of 4 of them");
}

// `mode:` (issue 27, item 7): the design's working mode, the default of --mode; one sign per leg.
TEST(DesignYamlTest, ModeIsTheDesignsWorkingMode) {
  EXPECT_TRUE(parse(kValid).working_mode.empty());
  EXPECT_EQ(msa::spm::default_mode(parse(kValid)), (msa::spm::WorkingMode{1, 1, 1}));
  const msa::spm::Design d = parse(std::string(kValid) + "mode: \"+--\"\n");
  EXPECT_EQ(d.working_mode, (msa::spm::WorkingMode{1, -1, -1}));
  EXPECT_EQ(msa::spm::default_mode(d), d.working_mode);
  EXPECT_NE(msa::io::design_to_yaml(d).find("mode: \"+--\""), std::string::npos);
  const msa::spm::Design four = parse(with(valid_with("legs: 3", "legs: 4"), "actuation: base",
                                           "actuation: [base, base, base, middle]") +
                                      "mode: \"-++-\"\n");
  EXPECT_EQ(four.working_mode, (msa::spm::WorkingMode{-1, 1, 1, -1}));
}

TEST(DesignYamlErrorTest, ModeIsOneSignPerLeg) {
  expect_error_at(std::string(kValid) + "mode: \"+-\"\n", "\"+-\"", "mode",
                  "expected one + or - per leg (3 characters, e.g. +++), got '+-'");
  expect_error_at(std::string(kValid) + "mode: +0+\n", "+0+", "mode", "got '+0+'");
  expect_error_at(std::string(kValid) + "mode: [1, 1, 1]\n", "[1", "mode",
                  "expected a working mode such as +-+");
}

TEST(DesignYamlErrorTest, LegsMustBeAnIntegerInRange) {
  expect_error_at(valid_with("legs: 3", "legs: 2.5"), "2.5", "legs",
                  "expected an integer in [1, 64], got '2.5'");
  expect_error_at(valid_with("legs: 3", "legs: 0"), "legs: |0", "legs", "got '0'");
  expect_error_at(valid_with("legs: 3", "legs: -3"), "-3", "legs", "got '-3'");
  expect_error_at(valid_with("legs: 3", "legs: 65"), "65", "legs", "got '65'");
  expect_error_at(valid_with("legs: 3", "legs: three"), "three", "legs", "expected a number");
}

TEST(DesignYamlErrorTest, EmptyFile) {
  for (const std::string text : {"", "\n\n", "# only a comment\n", "---\n"}) {
    const std::string message = error_of(text);
    EXPECT_TRUE(starts_with(message, "<string>:1:1: the design file is empty")) << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  }
}

TEST(DesignYamlErrorTest, NotAMapping) {
  const std::string message = error_of("just some words\n");
  EXPECT_TRUE(starts_with(message, "<string>:1:1: expected a mapping of keys (name, legs"))
      << message;
  EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  const std::string list = error_of("- 1\n- 2\n");
  EXPECT_TRUE(starts_with(list, "<string>:1:1: expected a mapping")) << list;
}

TEST(DesignYamlErrorTest, MalformedYaml) {
  // An unclosed flow mapping.
  const std::string unclosed = valid_with("nu: 0.32}", "nu: 0.32");
  const std::string message = error_of(unclosed);
  EXPECT_TRUE(starts_with(message, "<string>:")) << message;
  EXPECT_NE(message.find("malformed YAML"), std::string::npos) << message;
  EXPECT_EQ(message.find('\n'), std::string::npos) << message;

  // A bad indentation, at a known place: "  alpha2" after "alpha1" at a deeper level.
  const std::string indented = valid_with("  alpha2: 80", "     alpha2: 80");
  const std::string indent_message = error_of(indented);
  EXPECT_TRUE(starts_with(indent_message, "<string>:5:")) << indent_message;
  EXPECT_NE(indent_message.find("malformed YAML"), std::string::npos) << indent_message;
  EXPECT_EQ(indent_message.find('\n'), std::string::npos) << indent_message;

  // A tab, which YAML forbids in indentation.
  const std::string tab = valid_with("  beta2: 50", "\tbeta2: 50");
  const std::string tab_message = error_of(tab);
  EXPECT_TRUE(starts_with(tab_message, "<string>:")) << tab_message;
  EXPECT_EQ(tab_message.find('\n'), std::string::npos) << tab_message;
}

TEST(DesignYamlErrorTest, FileNotFound) {
  const std::string path = "/nonexistent/dir/no-such-design.yaml";
  try {
    msa::io::load_design(path);
    ADD_FAILURE() << "a missing file was read";
  } catch (const msa::io::DesignFileError& error) {
    const std::string message = error.what();
    EXPECT_TRUE(starts_with(message, path + ": cannot open")) << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  }
}

TEST(DesignYamlErrorTest, SourceNameIsUsed) {
  const std::string message = error_of(valid_with("angles:", "angels:"), "my/file.yaml");
  EXPECT_TRUE(starts_with(message, "my/file.yaml:3:1: key 'angels': ")) << message;
}

}  // namespace

// ------------------------------------------------------------------------------------------------
// Quantities with units (include/msa/io/quantity.hpp) and the tool point

// The same design written with units gives the SI values of the bare-number design. Conversions
// are one multiplication by a factor that is itself rounded (1e-3 is not a double), so the
// values agree to a few ulp: 4e-16 relative.
TEST(DesignYamlUnitsTest, UnitsGiveTheSiValuesOfBareNumbers) {
  std::string text = valid_with("radius: 0.12", "radius: 120 mm");
  text = with(text, "radial: 0.008", "radial: 8mm");
  text = with(text, "normal: 0.020", "normal: 2 cm");
  text = with(text, "E: 70.0e9", "E: 70 GPa");
  text = with(text, "stiffness: 1.0e4", "stiffness: 10 kN m/rad");
  text = with(text, "alpha2: 80", "alpha2: 1.3962634015954636 rad");
  text = with(text, "beta2: 50", "beta2: 50 deg");
  const msa::spm::Design a = parse(kValid);
  const msa::spm::Design b = parse(text);
  expect_relative(b.proximal.radius, a.proximal.radius, 4e-16);
  expect_relative(b.proximal.section.area, a.proximal.section.area, 1e-15);
  expect_relative(b.proximal.material.youngs_modulus, a.proximal.material.youngs_modulus, 4e-16);
  expect_relative(b.actuator_stiffness, a.actuator_stiffness, 4e-16);
  expect_relative(b.alpha2, a.alpha2, 4e-16);
  expect_relative(b.beta2, a.beta2, 4e-16);
}

TEST(DesignYamlUnitsTest, EveryKindConvertsAndSpellingsOfProductsAgree) {
  using msa::io::QuantityKind;
  using msa::io::unit_factor;
  EXPECT_EQ(unit_factor(QuantityKind::length, "mm"), 1e-3);
  EXPECT_EQ(unit_factor(QuantityKind::length, "in"), 0.0254);
  EXPECT_EQ(unit_factor(QuantityKind::length, "µm"), 1e-6);
  EXPECT_EQ(unit_factor(QuantityKind::area, "mm^2"), 1e-6);
  EXPECT_EQ(unit_factor(QuantityKind::second_moment, "mm^4"), 1e-12);
  EXPECT_EQ(unit_factor(QuantityKind::modulus, "N/mm^2"), 1e6);
  EXPECT_EQ(unit_factor(QuantityKind::density, "g/cm^3"), 1e3);
  EXPECT_EQ(unit_factor(QuantityKind::angle, "rad"), 1.0);
  EXPECT_EQ(unit_factor(QuantityKind::angle, "deg"), kDegree);
  // One N m/deg is 180/pi N m/rad.
  expect_relative(unit_factor(QuantityKind::torsional_stiffness, "N m/deg"), 180.0 / kPi);
  for (const char* spelling : {"N m/rad", "N*m/rad", "Nm/rad", "N\xc2\xb7m/rad", " N  m / rad "}) {
    EXPECT_EQ(unit_factor(QuantityKind::torsional_stiffness, spelling), 1.0) << spelling;
  }
  // A unit of another kind, or any unit for a dimensionless key, is unknown.
  EXPECT_EQ(unit_factor(QuantityKind::length, "GPa"), 0.0);
  EXPECT_EQ(unit_factor(QuantityKind::torsional_stiffness, "N m"), 0.0);
  EXPECT_EQ(unit_factor(QuantityKind::dimensionless, "m"), 0.0);
}

TEST(DesignYamlUnitsTest, BadUnitsAreOneLineErrorsAtTheValue) {
  expect_error_at(valid_with("radius: 0.12", "radius: 12 furlong"), "12 furlong", "proximal.radius",
                  "unknown unit 'furlong', expected one of m, cm, mm, um, µm, in");
  expect_error_at(valid_with("stiffness: 1.0e4", "stiffness: 50 N m"), "50 N m",
                  "actuator.stiffness", "expected one of N m/rad");
  expect_error_at(valid_with("nu: 0.33", "nu: 0.33 m"), "0.33 m", "proximal.material.nu",
                  "expected a number (-)");
  expect_error_at(valid_with("alpha1: 90", "alpha1: rad"), "alpha1: |rad", "angles.alpha1",
                  "or a number with a unit (deg, °, rad)");
  // A converted value out of range is reported as written.
  expect_error_at(valid_with("radius: 0.12", "radius: 0.01 mm"), "0.01 mm", "proximal.radius",
                  "got 0.01 mm");
}

TEST(DesignYamlUnitsTest, DensityAndPresetDensities) {
  const msa::spm::Design d =
      parse(valid_with("E: 69.0e9, nu: 0.32}", "E: 69.0e9, nu: 0.32, density: 2.7 g/cm^3}"));
  expect_relative(d.distal.material.density, 2700.0);
  EXPECT_EQ(d.proximal.material.density, 0.0);  // not given
  EXPECT_EQ(msa::material_preset("steel").density, 7850.0);
  expect_error_at(valid_with("nu: 0.32}", "nu: 0.32, density: -5}"), "-5",
                  "distal.material.density", "[1, 100000] kg/m^3");
}

TEST(DesignYamlUnitsTest, ToolPointInThePlatformFrame) {
  const msa::spm::Design d = parse(std::string(kValid) + "tool: {point: [0, 10 mm, 0.08]}\n");
  EXPECT_EQ(d.tool_point.x(), 0.0);
  expect_relative(d.tool_point.y(), 0.01, 4e-16);
  EXPECT_EQ(d.tool_point.z(), 0.08);
  EXPECT_TRUE(parse(kValid).tool_point.isZero());
  const std::string two = std::string(kValid) + "tool: {point: [0, 1]}\n";
  expect_error_at(two, "[0, 1]", "tool.point", "expected a list [x, y, z] of three lengths");
  const std::string far = std::string(kValid) + "tool: {point: [0, 0, 2 km]}\n";
  expect_error_at(far, "2 km", "tool.point[3]", "unknown unit 'km'");
  const std::string huge = std::string(kValid) + "tool: {point: [0, 0, 1e4]}\n";
  expect_error_at(huge, "1e4", "tool.point[3]", "expected a length within +-1000 m");
  const std::string key = std::string(kValid) + "tool: {pont: [0, 0, 0]}\n";
  expect_error_at(key, "pont", "tool.pont", "did you mean 'point'?");
}

// Warnings are located at their own key even after an earlier warning looked a key up (the
// lookup must not rebind yaml-cpp nodes, which would rewrite the tree).
TEST(DesignYamlUnitsTest, EveryWarningIsAtItsOwnKey) {
  std::string text = valid_with("radius: 0.12", "radius: 3.0");
  text = with(text, "E: 69.0e9", "E: 5.0e4");
  std::vector<std::string> warnings;
  msa::io::parse_design(text, "<string>", &warnings);
  ASSERT_GE(warnings.size(), 2u);
  bool radius = false, modulus = false;
  for (const std::string& w : warnings) {
    if (w.find("key 'proximal.radius'") != std::string::npos) {
      radius = true;
      EXPECT_TRUE(starts_with(w, "<string>:" + position_of(text, "radius: |3.0"))) << w;
    }
    if (w.find("key 'distal.material.E'") != std::string::npos) {
      modulus = true;
      EXPECT_TRUE(starts_with(w, "<string>:" + position_of(text, "E: |5.0e4"))) << w;
    }
  }
  EXPECT_TRUE(radius && modulus) << warnings.size();
}

TEST(DesignYamlUnitsTest, EngineeringFormIsShortAndRoundingNoiseIsZero) {
  using msa::io::engineering;
  EXPECT_EQ(engineering(0.15000000000000002), "0.15");
  EXPECT_EQ(engineering(16.107574534418060, 4), "16.11");
  EXPECT_EQ(engineering(2.7e-14, 6, 1.0), "0");
  EXPECT_EQ(engineering(2.7e-14), "2.7e-14");  // no scale: a real small value
  EXPECT_EQ(engineering(-0.0), "0");
}

// ------------------------------------------------------------------------------------------------
// Writing a design back (design_to_yaml): the reader gives back the same values, bit for bit.

void expect_same_design(const msa::spm::Design& a, const msa::spm::Design& b) {
  EXPECT_EQ(a.name, b.name);
  EXPECT_EQ(a.legs, b.legs);
  EXPECT_EQ(a.alpha1, b.alpha1);
  EXPECT_EQ(a.alpha2, b.alpha2);
  EXPECT_EQ(a.beta1, b.beta1);
  EXPECT_EQ(a.beta2, b.beta2);
  for (const auto* pair : {&a.proximal, &a.distal}) {
    const msa::spm::LinkDesign& x = *pair;
    const msa::spm::LinkDesign& y = pair == &a.proximal ? b.proximal : b.distal;
    EXPECT_EQ(x.radius, y.radius);
    EXPECT_EQ(x.section.shape, y.section.shape);
    EXPECT_EQ(x.section.area, y.section.area);
    EXPECT_EQ(x.section.inertia_radial, y.section.inertia_radial);
    EXPECT_EQ(x.section.inertia_normal, y.section.inertia_normal);
    EXPECT_EQ(x.section.torsion_constant, y.section.torsion_constant);
    EXPECT_EQ(x.section.shear_factor, y.section.shear_factor);
    EXPECT_EQ(x.material.youngs_modulus, y.material.youngs_modulus);
    EXPECT_EQ(x.material.poisson_ratio, y.material.poisson_ratio);
    EXPECT_EQ(x.material.density, y.material.density);
  }
  EXPECT_EQ(a.actuator_stiffness, b.actuator_stiffness);
  EXPECT_EQ(a.actuation, b.actuation);
  EXPECT_EQ(a.beam_theory, b.beam_theory);
  EXPECT_EQ(a.tool_point, b.tool_point);
  EXPECT_EQ(a.working_mode, b.working_mode);
}

TEST(DesignWriterTest, EveryExampleReadsBackExactly) {
  const std::string examples = std::string(MSA_SOURCE_DIR) + "/examples/";
  for (const char* name :
       {"wrist-rehab.yaml", "agile-eye.yaml", "middle-actuated.yaml", "non-symmetric.yaml"}) {
    const msa::spm::Design design = msa::io::load_design(examples + name);
    const std::string yaml = msa::io::design_to_yaml(design);
    expect_same_design(design, parse(yaml));
  }
}

// Random values of every kind (angles that are not whole degrees, units, every section shape,
// explicit shear factors, mixed actuation, a tool point): the written file reads back exactly.
TEST(DesignWriterTest, RandomDesignsReadBackExactly) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const auto number = [&](double low, double high) {
    char buffer[64];
    std::snprintf(buffer, sizeof(buffer), "%.17g", low + (high - low) * unit(rng));
    return std::string(buffer);
  };
  for (int trial = 0; trial < 200; ++trial) {
    const char* shapes[] = {"{shape: rectangle, radial: R mm, normal: N mm}",
                            "{shape: circle, diameter: R mm, shear_factor: 1.15}",
                            "{shape: tube, outer_diameter: N mm, wall: 1 mm}",
                            ("{shape: custom, A: 1e-4, I_radial: 2e-9, I_normal: 1e-9, J: 3e-9, "
                             "shear_factor: 1.3}")};
    std::string section = shapes[trial % 4];
    if (section.find("R mm") != std::string::npos) {
      section = with(section, "R mm", number(4, 9) + " mm");
    }
    if (section.find("N mm") != std::string::npos) {
      section = with(section, "N mm", number(10, 20) + " mm");
    }
    const std::string text =
        "name: random\nangles: {alpha1: " + number(30, 80) + ", alpha2: " + number(60, 100) +
        " deg, beta1: " + number(0.1, 1.0) + " rad, beta2: " + number(40, 90) +
        "}\nproximal:\n  radius: " + number(100, 200) + " mm\n  section: " + section +
        "\n  material: {E: " + number(1, 200) + " GPa, nu: 0.3, density: " + number(1, 8) +
        " g/cm^3}\ndistal:\n  radius: 0.12\n  section: {shape: rectangle, radial: 0.008, "
        "normal: 0.02}\n  material: steel\nactuator: {stiffness: " +
        number(10, 1000) + " N m/deg}\nactuation: [base, middle, base]\nbeam_theory: " +
        (trial % 2 ? "timoshenko" : "euler-bernoulli") + "\ntool: {point: [" + number(-0.1, 0.1) +
        ", 0, " + number(0, 100) + " mm]}\n" +
        (trial % 3 == 0   ? ""
         : trial % 3 == 1 ? "mode: \"---\"\n"
                          : "mode: +-+\n");
    const msa::spm::Design design = parse(text);
    const std::string yaml = msa::io::design_to_yaml(design);
    SCOPED_TRACE(text + "\n---\n" + yaml);
    expect_same_design(design, parse(yaml));
    if (HasFailure()) {
      return;
    }
  }
}

}  // namespace design_yaml_test
