// `robot: parallel` design files (docs/parallel-robot.md): the examples load and condense, and
// their reference structures give the stiffness of other code paths (the Delta and the wrist as
// mechanism files, the planar robot's leg chains, the hexapod's closed form); copies turn the
// leg; bad files are located one-line errors; the docs' key tables are the reader's keys.
#include "msa/io/parallel_design_yaml.hpp"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>

#include "io/expression.hpp"
#include "msa/constants.hpp"
#include "msa/errors.hpp"
#include "msa/io/mechanism_yaml.hpp"
#include "msa/io/planar_design_yaml.hpp"
#include "msa/planar/stiffness.hpp"
#include "msa/section.hpp"
#include "support/examples.hpp"

namespace msa::io {
namespace {

using msa::test::kExamples;
using msa::test::with;

Matrix6d reference_stiffness(const parallel::Design& design) {
  engine::StructureData data;
  return engine::output_stiffness(design.reference, data);
}

double relative_difference(const Matrix6d& A, const Matrix6d& B) {
  return (A - B).norm() / B.norm();
}

int node_named(const engine::Structure& structure, const std::string& label) {
  for (int node = 0; node < structure.node_count(); ++node) {
    if (structure.node_label(node) == label) {
      return node;
    }
  }
  ADD_FAILURE() << "no node " << label;
  return 0;
}

int element_named(const parallel::Design& design, const std::string& name) {
  for (std::size_t k = 0; k < design.elements.size(); ++k) {
    if (design.elements[k].name == name) {
      return static_cast<int>(k);
    }
  }
  ADD_FAILURE() << "no element " << name;
  return 0;
}

struct ExampleCounts {
  const char* file;
  int nodes;
  int elements;
  int legs;
  int actuators;
  Vector3d point;
  std::vector<parallel::Coordinate> chosen;
};

TEST(ParallelDesignFile, ExamplesLoadWithTheirLegsActuatorsAndP) {
  using C = parallel::Coordinate;
  // Per leg: the Delta's base, motor, arm end and parallelogram (its end and 4 nodes a side),
  // 13 elements (motor, arm, 5 a side of the parallelogram, the link to P); the hexapod's U, P,
  // S with a rigid cylinder and a piston beam (6 nodes, 6 elements); the 3-PRS's P, carriage, R,
  // rod, S; the two 3-RRR's three joints and two links; plus P.
  const std::vector<ExampleCounts> examples = {
      {"delta.yaml", 37, 39, 3, 3, Vector3d(0, 0, -0.46510747524299889), {C::x, C::y, C::z}},
      {"hexapod.yaml",
       37,
       36,
       6,
       6,
       Vector3d(0, 0, 0.5),
       {C::x, C::y, C::z, C::roll, C::pitch, C::yaw}},
      {"3prs.yaml", 19, 18, 3, 3, Vector3d(0, 0, -0.2), {C::z, C::roll, C::pitch}},
      {"spherical-3rrr.yaml", 19, 18, 3, 3, Vector3d::Zero(), {C::yaw, C::pitch, C::roll}},
      {"planar-3rrr.yaml", 19, 18, 3, 3, Vector3d::Zero(), {C::x, C::y, C::yaw}}};
  for (const ExampleCounts& example : examples) {
    SCOPED_TRACE(example.file);
    const parallel::Design design = load_parallel_design(kExamples + "parallel/" + example.file);
    const engine::Structure& structure = design.reference;
    EXPECT_EQ(structure.node_count(), example.nodes);
    EXPECT_EQ(structure.element_count(), example.elements);
    EXPECT_EQ(design.elements.size(), static_cast<std::size_t>(example.elements));
    EXPECT_EQ(design.legs.size(), static_cast<std::size_t>(example.legs));
    EXPECT_EQ(design.actuators.size(), static_cast<std::size_t>(example.actuators));
    ASSERT_EQ(structure.output_nodes().size(), 1u);
    EXPECT_EQ(structure.node_label(structure.output_nodes()[0]), "P");
    EXPECT_EQ(structure.position(structure.output_nodes()[0]), example.point);
    EXPECT_EQ(design.pose.reference.head<3>(), example.point);
    EXPECT_EQ(design.pose.chosen, example.chosen);
    int leg_elements = 0;
    for (const parallel::Leg& leg : design.legs) {
      leg_elements += static_cast<int>(leg.elements.size());
      // Each leg ends with its rigid link to P.
      EXPECT_EQ(design.elements[static_cast<std::size_t>(leg.elements.back())].name,
                leg.name + " platform");
    }
    EXPECT_EQ(leg_elements, example.elements);
    for (const parallel::Actuator& actuator : design.actuators) {
      EXPECT_EQ(design.elements[static_cast<std::size_t>(actuator.element)].name, actuator.name);
      EXPECT_EQ(design.elements[static_cast<std::size_t>(actuator.element)].type, "joint");
    }
    const Matrix6d K = reference_stiffness(design);
    EXPECT_GT(Eigen::SelfAdjointEigenSolver<Matrix6d>(K).eigenvalues()(0), 0.0);
  }
}

TEST(ParallelDesignFile, RolesActuatorsAndTheWrenchAreRead) {
  using R = parallel::CoordinateRole;
  const parallel::Design delta = load_parallel_design(kExamples + "parallel/delta.yaml");
  EXPECT_EQ(delta.name, "Delta robot (parallelograms)");
  EXPECT_EQ(delta.pose.role,
            (std::array<R, 6>{R::chosen, R::chosen, R::chosen, R::kept, R::kept, R::kept}));
  EXPECT_EQ(delta.actuators[1].name, "motor 2");
  EXPECT_EQ(delta.actuators[1].leg, 1);
  EXPECT_FALSE(delta.actuators[1].prismatic);
  EXPECT_DOUBLE_EQ(delta.actuators[1].reference_value, 30.0 * kDegree);
  ASSERT_TRUE(delta.wrench.has_value());
  EXPECT_EQ(*delta.wrench, (Vector6d() << 10, 0, -20, 0, 0, 0).finished());
  const parallel::Design head = load_parallel_design(kExamples + "parallel/3prs.yaml");
  EXPECT_EQ(head.pose.role,
            (std::array<R, 6>{R::free, R::free, R::chosen, R::chosen, R::chosen, R::free}));
  EXPECT_TRUE(head.actuators[0].prismatic);
  EXPECT_EQ(head.legs[2].name, "leg 3");
  const parallel::Design planar = load_parallel_design(kExamples + "parallel/planar-3rrr.yaml");
  EXPECT_DOUBLE_EQ(planar.actuators[1].reference_value, -30.0 * kDegree);
}

// The same Delta as the mechanism file, whose nodes were written by hand: positions agree to
// 1e-17 (0.125 against 0.12499999999999999), the elements are built by the same builders from
// other inputs (the parallelogram's parts from `width` and `axis`, legs 2 and 3 by copies).
// K's condition (1e6) on a geometry rounding of 1e-16: 1e-9 holds with margin.
TEST(ParallelDesignFile, DeltaEqualsTheMechanismFile) {
  const parallel::Design delta = load_parallel_design(kExamples + "parallel/delta.yaml");
  const Mechanism mechanism = load_mechanism(kExamples + "mechanisms/delta.yaml");
  engine::StructureData data;
  EXPECT_LT(relative_difference(reference_stiffness(delta),
                                engine::output_stiffness(mechanism.structure, data)),
            1e-9);
}

// The wrist at home: the mechanism writer's file (examples/mechanisms/wrist-rehab-home.yaml,
// whose K is the spherical family's to 5e-15, docs/mechanism-file.md); legs 2 and 3 here by
// copies (a rotation in double of leg 1: 1e-16 from the writer's points). 1e-9 as above.
TEST(ParallelDesignFile, SphericalRobotEqualsTheWristAtHome) {
  const parallel::Design wrist = load_parallel_design(kExamples + "parallel/spherical-3rrr.yaml");
  const Mechanism home = load_mechanism(kExamples + "mechanisms/wrist-rehab-home.yaml");
  engine::StructureData data;
  EXPECT_LT(relative_difference(reference_stiffness(wrist),
                                engine::output_stiffness(home.structure, data)),
            1e-9);
  EXPECT_EQ(wrist.elements[static_cast<std::size_t>(wrist.actuators[2].element)].name,
            "joint 1-2 leg 3");
  EXPECT_DOUBLE_EQ(wrist.actuators[2].reference_value, -90.0 * kDegree);
}

// The planar robot at home against its own family's model: the legs' serial chains summed at P
// (planar/stiffness.cpp, eq. 10), a different code path and another section orientation (its
// radial side in the plane, here out of it). Points written with 17 digits: 1e-9 as above.
TEST(ParallelDesignFile, PlanarRobotEqualsThePlanarFamilyAtHome) {
  const parallel::Design file = load_parallel_design(kExamples + "parallel/planar-3rrr.yaml");
  const planar::Design design = load_planar_design(kExamples + "planar-3rrr.yaml");
  const planar::RobotStiffness robot =
      planar::robot_stiffness(design, planar::Pose(0.0, 0.0, 0.0), design.working_mode,
                              engine::Solver::dense, 1e-3, planar::LegDetail::none);
  EXPECT_LT(relative_difference(reference_stiffness(file), robot.K), 1e-9);
}

// The hexapod's legs are two-force members (ideal U and S joints): each leg's actuator and
// piston in series along its line, 1/k = 1/k_act + L/(E A), and K = sum k w w^T with the leg's
// unit wrench w = (s; (b - P) x s) (Gosselin 1990). The file's points are exact decimals (the
// cylinder's end half-way up the leg): 1e-9 covers their rounding to doubles.
TEST(ParallelDesignFile, HexapodEqualsTheClosedForm) {
  const parallel::Design hexapod = load_parallel_design(kExamples + "parallel/hexapod.yaml");
  const Section piston = tube_section(0.040, 0.004);
  const double E = 210e9;
  Matrix6d K = Matrix6d::Zero();
  const Vector3d P(0, 0, 0.5);
  for (const parallel::Leg& leg : hexapod.legs) {
    const std::string suffix = leg.name.substr(4);  // "a 2"
    const engine::Structure& s = hexapod.reference;
    const Vector3d base = s.position(node_named(s, leg.name + " base"));
    const Vector3d top = s.position(node_named(s, "piston " + suffix + " end"));
    const Vector3d middle = s.position(node_named(s, "cylinder " + suffix + " end"));
    const Vector3d line = (top - base).normalized();
    const double k = 1.0 / (1.0 / 5e7 + (top - middle).norm() / (E * piston.area));
    Vector6d w;
    w << line, (top - P).cross(line);
    K += k * w * w.transpose();
  }
  EXPECT_LT(relative_difference(reference_stiffness(hexapod), K), 1e-9);
}

// A leg's copies are the leg turned about the copies' axis through the origin: its points, the
// joints' axes and the beams' sections (their stiffness turned).
TEST(ParallelDesignFile, CopiesTurnTheLeg) {
  const parallel::Design hexapod = load_parallel_design(kExamples + "parallel/hexapod.yaml");
  const engine::Structure& s = hexapod.reference;
  for (int k = 1; k <= 3; ++k) {
    const Matrix3d turn =
        Eigen::AngleAxisd((k - 1) * 2.0 * kPi / 3.0, Vector3d::UnitZ()).toRotationMatrix();
    const std::string copy = " " + std::to_string(k);
    EXPECT_LT((s.position(node_named(s, "leg b" + copy + " base")) -
               turn * Vector3d(0.289778, -0.077646, 0))
                  .norm(),
              1e-15);
    EXPECT_LT((s.position(node_named(s, "piston b" + copy + " end")) -
               turn * Vector3d(0.106066, -0.106066, 0.5))
                  .norm(),
              1e-15);
    const auto& joint = std::get<engine::JointElement>(
        s.element(element_named(hexapod, "base joint a" + copy)).kind);
    const auto& first =
        std::get<engine::JointElement>(s.element(element_named(hexapod, "base joint a 1")).kind);
    const Matrix6d turn6 =
        (Matrix6d() << turn, Matrix3d::Zero(), Matrix3d::Zero(), turn).finished();
    EXPECT_LT((joint.free_twists - turn6 * first.free_twists).norm(), 1e-15);
    const auto& beam = std::get<engine::ElementStiffness>(
        s.element(element_named(hexapod, "piston a" + copy)).kind);
    const auto& beam_1 =
        std::get<engine::ElementStiffness>(s.element(element_named(hexapod, "piston a 1")).kind);
    Matrix12d turn12 = Matrix12d::Zero();
    for (int block = 0; block < 4; ++block) {
      turn12.block<3, 3>(3 * block, 3 * block) = turn;
    }
    EXPECT_LT((beam.stiffness - turn12 * beam_1.stiffness * turn12.transpose()).norm(),
              1e-12 * beam_1.stiffness.norm());
  }
  EXPECT_EQ(hexapod.legs[3].name, "leg b 1");
  EXPECT_EQ(hexapod.actuators[5].name, "actuator b 3");
}

std::string error_of(const std::string& text) {
  try {
    parse_parallel_design(text, "p.yaml");
  } catch (const DesignFileError& error) {
    const std::string message = error.what();
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
    return message;
  }
  return "no error";
}

// A one-leg robot: an elastic revolute joint at the base and a beam to P.
const std::string kArm = R"(robot: parallel
name: arm
sections: {bar: {shape: circle, diameter: 10 mm}}
materials: {steel: {E: 210 GPa, nu: 0.3, density: 7850}}
pose:
  coordinates: [yaw]
platform: {point: [1, 0, 0]}
legs:
  - name: arm
    from: [0, 0, 0]
    chain:
      - {joint: revolute, axis: [0, 0, 1], actuated: true, stiffness: 10}
      - {link: beam, to: [1, 0, 0], section: bar, material: steel}
)";

TEST(ParallelDesignFile, TheSmallestRobotReadsWithDefaultNames) {
  const parallel::Design arm = parse_parallel_design(kArm, "p.yaml");
  ASSERT_EQ(arm.elements.size(), 3u);
  EXPECT_EQ(arm.elements[0].name, "arm revolute 1");
  EXPECT_EQ(arm.elements[0].description, "revolute joint, elastic 10 N m/rad");
  EXPECT_EQ(arm.elements[1].name, "arm beam 1");
  EXPECT_EQ(arm.elements[1].description, "straight beam, 1 m");
  EXPECT_EQ(arm.elements[2].name, "arm platform");
  EXPECT_EQ(arm.actuators[0].reference_value, 0.0);
  EXPECT_EQ(parse_parallel_design(with(kArm, "  - name: arm\n", "  -\n"), "p.yaml").legs[0].name,
            "leg 1");
  EXPECT_FALSE(arm.wrench.has_value());
}

TEST(ParallelDesignFile, BadFilesAreLocatedOneLineErrors) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {with(kArm, "platform:", "platfrom:"),
       "p.yaml:7:1: key 'platfrom': unknown key (did you mean 'platform'?); expected one of robot, "
       "name, parameters, beam_theory, materials, sections, pose, platform, legs, wrench"},
      {with(kArm, "{link: beam, to: [1, 0, 0]", "{link: beam"),
       "p.yaml:13:9: key 'legs[1].chain[2].to': missing required key"},
      {with(kArm, "[yaw]", "[yaw, rol]"),
       "p.yaml:6:22: key 'pose.coordinates[2]': expected one of x, y, z, roll, pitch, yaw (did you "
       "mean 'roll'?), got 'rol'"},
      {with(kArm, "[yaw]", "[yaw, yaw]"),
       "p.yaml:6:22: key 'pose.coordinates[2]': expected each coordinate once in pose.coordinates "
       "and pose.kept, got 'yaw' again"},
      {with(kArm, "coordinates: [yaw]", "coordinates: [yaw]\n  kept: [yaw]"),
       "p.yaml:7:10: key 'pose.kept[1]': expected each coordinate once in pose.coordinates and "
       "pose.kept, got 'yaw' again"},
      {with(kArm, "coordinates: [yaw]", "coordinates: []"),
       "p.yaml:6:16: key 'pose.coordinates': expected a list of one to six coordinates among x, y, "
       "z, roll, pitch, yaw"},
      {with(kArm, "    from: [0, 0, 0]\n", "    from: [0, 0, 0]\n    copies: {count: 0}\n"),
       "p.yaml:11:21: key 'legs[1].copies.count': expected an integer in [1, 64], got 0"},
      {with(kArm, "joint: revolute, axis: [0, 0, 1], actuated: true, stiffness: 10",
            "joint: spherical, actuated: true"),
       "p.yaml:12:38: key 'legs[1].chain[1].actuated': expected a revolute or prismatic joint to "
       "actuate, got a spherical joint"},
      {with(kArm, "actuated: true, stiffness: 10", "actuated: true"),
       "p.yaml:12:9: key 'legs[1].chain[1].stiffness': expected the actuator's stiffness (an "
       "actuated joint is elastic), got none"},
      {with(kArm, "stiffness: 10}", "stiffness: 10, reference: 200 deg}"),
       "p.yaml:12:86: key 'legs[1].chain[1].reference': expected an angle in [-180, 180] deg, got "
       "200 deg"},
      {with(kArm, "actuated: true, stiffness: 10", "reference: 10 deg"),
       "p.yaml:12:55: key 'legs[1].chain[1].reference': only an actuated joint has a 'reference' "
       "(its value in the reference assembly)"},
      {with(kArm, "{joint: revolute, axis: [0, 0, 1], actuated: true, stiffness: 10}",
            "{link: rigid, to: [0, 0, 0.5]}"),
       "p.yaml:12:7: key 'legs[1].chain': expected a joint that moves (revolute, prismatic, "
       "universal or spherical): links and welds alone hold the platform rigidly to the base"},
      {with(kArm, "{joint: revolute, axis: [0, 0, 1], actuated: true, stiffness: 10}",
            "{joint: weld}"),
       "p.yaml:12:7: key 'legs[1].chain': expected a joint that moves (revolute, prismatic, "
       "universal or spherical): links and welds alone hold the platform rigidly to the base"},
      {with(kArm, "- {link: beam, to: [1, 0, 0], section: bar, material: steel}",
            "- {joint: spherical}\n      - {link: beam, to: [1, 0, 0], section: bar, material: "
            "steel}\n      - {joint: spherical}"),
       "p.yaml:13:9: key 'legs[1].chain[2]': the structure has an internal mobility (a motion with "
       "the outputs held that nothing resists): a rotation about the axis (1, 0, 0) through (0.5, "
       "0, 0) m of 'arm spherical 1 end', moving 'arm spherical 1 end', 'arm beam 1 end'; joints "
       "involved: 'arm spherical 1', 'arm spherical 2'"},
      {with(kArm, "{link: beam,", "{link: bean,"),
       "p.yaml:13:16: key 'legs[1].chain[2].link': expected rigid, beam, arc or parallelogram, got "
       "'bean'"},
      {with(kArm, "{link: beam,", "{joint: weld, link: beam,"),
       "p.yaml:13:9: key 'legs[1].chain[2]': expected either 'joint' or 'link', got both"},
      {with(kArm, "- {link: beam", "- name: x\n      - {link: beam"),
       "p.yaml:13:9: key 'legs[1].chain[2]': expected a joint {joint: KIND, ...} or a link {link: "
       "KIND, to: [x, y, z], ...}"},
      {with(kArm, "legs:\n", "pose2: 1\nlegs:\n"),
       "p.yaml:8:1: key 'pose2': unknown key (did you mean 'pose'?); expected one of robot, name, "
       "parameters, beam_theory, materials, sections, pose, platform, legs, wrench"},
      {with(kArm, "robot: parallel", "robot: planar-3rrr"),
       "p.yaml:1:8: key 'robot': expected parallel, got 'planar-3rrr'"},
      {with(kArm, "coordinates: [yaw]", "coordinates: [yaw]\n  reference: {x: 2 m}"),
       "p.yaml:7:18: key 'pose.reference.x': expected P's position in the reference assembly "
       "(platform.point's 1 m), got 2 m"},
      {with(kArm, "coordinates: [yaw]", "coordinates: [yaw]\n  reference: {yaw: 20 deg, q: 1}"),
       "p.yaml:7:28: key 'pose.reference.q': unknown key (did you mean 'x'?); expected one of x, "
       "y, z, roll, pitch, yaw"},
      {with(kArm, "coordinates: [yaw]", "coordinates: [yaw]\n  reference: {pitch: 90 deg}"),
       "p.yaml:7:22: key 'pose.reference.pitch': expected an angle in (-90, 90) deg, got 90 deg"},
      {with(kArm, "{joint: revolute, axis: [0, 0, 1], actuated: true, stiffness: 10}",
            "{joint: prismatic, name: slide, axis: [0, 0, 1], actuated: true, stiffness: 10}\n"
            "      - {joint: revolute, axis: [0, 1, 0], stiffness: 10}"),
       "p.yaml:12:9: key 'legs[1].chain[1]': 'slide': expected a prismatic joint whose second "
       "node is joined to links only, got its node 'slide end' also in arm revolute 1"},
      {with(kArm, "{link: beam,", "{link: beam, name: arm platform,"),
       "p.yaml:9:11: key 'legs[1].name': expected a name no other element has, got 'arm platform' "
       "again"},
      {with(kArm, "legs:\n", "legs: []\nx:\n"),
       "p.yaml:9:1: key 'x': unknown key; expected one of robot, name, parameters, beam_theory, "
       "materials, sections, pose, platform, legs, wrench"},
  };
  for (const auto& [text, expected] : cases) {
    EXPECT_EQ(error_of(text), expected) << text;
  }
}

// The parallelogram: its parts, named after it, and its axis across the rods.
TEST(ParallelDesignFile, ParallelogramsAreTwoRodsWithTheirJoints) {
  const parallel::Design delta = load_parallel_design(kExamples + "parallel/delta.yaml");
  const engine::Structure& s = delta.reference;
  const std::vector<std::string> parts = {
      "rods 1 bar a", "rods 1 upper joint a", "rods 1 rod a", "rods 1 ball a", "rods 1 end bar a",
      "rods 1 bar b", "rods 1 upper joint b", "rods 1 rod b", "rods 1 ball b", "rods 1 end bar b"};
  for (std::size_t k = 0; k < parts.size(); ++k) {
    EXPECT_EQ(delta.elements[2 + k].name, parts[k]);
  }
  EXPECT_EQ(delta.elements[4].description, "straight beam, 0.5 m");
  EXPECT_LT(
      (s.position(node_named(s, "rods 1 a rod top")) - Vector3d(-0.03, 0.41650635094610966, -0.125))
          .norm(),
      1e-16);
  const std::string delta_text = [] {
    std::ifstream file(kExamples + "parallel/delta.yaml");
    std::ostringstream text;
    text << file.rdbuf();
    return text.str();
  }();
  EXPECT_EQ(error_of(with(delta_text, "axis: [-1, 0, 0], section: rod",
                          "axis: [0, -0.36650635094610966, -0.3401074752429988], section: rod")),
            "p.yaml:46:16: key 'legs[1].chain[3].axis': expected an axis across the rods (not "
            "along the current point -> 'to')");
}

// The expression evaluator (src/io/expression.cpp) against hand values: precedence, units,
// functions, dimensions and errors. Exact where the operations are (EXPECT_EQ on the same double
// expression), else to 1e-15 relative.
TEST(ParallelExpression, PrecedenceUnitsAndFunctions) {
  using detail::evaluate_expression;
  const std::map<std::string, detail::ExpressionValue> p = {
      {"arm", {0.25, {1, 0, 0, 0}}}, {"tilt", {30.0 * kDegree, {0, 0, 0, 1}}}, {"n", {3.0, {}}}};
  const auto value = [&](const std::string& text) { return evaluate_expression(text, p).value; };
  EXPECT_EQ(value("1 + 2 * 3"), 7.0);
  EXPECT_EQ(value("(1 + 2) * 3"), 9.0);
  EXPECT_EQ(value("2 ^ 3 ^ 2"), 512.0);  // right-associative
  EXPECT_EQ(value("-2 ^ 2"), -4.0);      // unary minus binds looser than ^
  EXPECT_EQ(value("2 ^ -1"), 0.5);
  EXPECT_EQ(value("10 - 4 - 3"), 3.0);  // left-associative
  EXPECT_EQ(value("12 / 4 / 3"), 1.0);
  EXPECT_EQ(value("--n"), 3.0);
  EXPECT_EQ(value("250 mm"), 250 * 1e-3);
  EXPECT_EQ(value("250mm + 0.05 m"), 250 * 1e-3 + 0.05);
  EXPECT_EQ(value("2e4 N m/rad"), 2e4);
  EXPECT_EQ(value("70 GPa"), 70e9);
  EXPECT_EQ(value("2 m*arm"), 2 * 0.25);  // the unit ends where '*' starts a name
  EXPECT_EQ(value("30 deg"), 30 * (kPi / 180.0));
  EXPECT_EQ(value("arm * cos(tilt)"), 0.25 * std::cos(30.0 * kDegree));
  EXPECT_EQ(value("sqrt(arm^2 - (0.2 m)^2)"), std::sqrt(std::pow(0.25, 2.0) - std::pow(0.2, 2.0)));
  EXPECT_NEAR(value("atan2(1 m, 1 m)"), kPi / 4, 1e-15);
  EXPECT_NEAR(value("asin(0.5) + acos(0.5) + atan(1)"), kPi / 2 + kPi / 4, 1e-15);
  EXPECT_NEAR(value("tan(45 deg)") + value("sin(0)"), 1.0, 1e-15);
  // Dimensions: a length times a cosine is a length; an atan2 an angle; N m/rad its own.
  EXPECT_EQ(evaluate_expression("arm * cos(tilt)", p).dimension, (detail::Dimension{1, 0, 0, 0}));
  EXPECT_EQ(evaluate_expression("atan2(1, 2)", p).dimension, (detail::Dimension{0, 0, 0, 1}));
  EXPECT_EQ(detail::kind_of(evaluate_expression("arm^2", p).dimension), QuantityKind::area);
  EXPECT_EQ(detail::kind_of(evaluate_expression("2 N m/rad * n", p).dimension),
            QuantityKind::torsional_stiffness);
  EXPECT_EQ(detail::dimension_text({-1, 1, -2, 0}), "m^-1 kg s^-2");
}

TEST(ParallelExpression, ErrorsAreOneLineMessages) {
  const std::map<std::string, detail::ExpressionValue> p = {{"arm", {0.25, {1, 0, 0, 0}}},
                                                            {"zero", {0.0, {}}}};
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"2 * arn", "unknown parameter 'arn' (did you mean 'arm'?)"},
      {"1 / zero", "division by zero"},
      {"10 ^ 400", "the result is not finite (inf)"},
      {"arm + 5 deg",
       "'+' of quantities of different units (m and rad): give every number its unit"},
      {"arm + 1", "'+' of quantities of different units (m and -): give every number its unit"},
      {"sqrt(-1)", "sqrt of a negative number (-1)"},
      {"sqrt(arm)", "sqrt of a quantity in m (no unit of its root)"},
      {"asin(2)", "asin of 2: expected a number in [-1, 1]"},
      {"cos(arm)", "cos of a quantity in m: expected an angle or a bare number (rad)"},
      {"atan2(1)", "atan2 takes 2 arguments, got 1"},
      {"(1 + 2", "expected ')' at character 7"},
      {"1 +", "the expression ends too early"},
      {"", "an empty expression"},
      {"2 furlongs", "unknown unit 'furlongs' after 2 (or a missing operator)"},
      {"2 $", "unexpected '$' at character 3"},
      {"arm ^ 0.5",
       "a quantity with a unit (m) raised to a power other than an integer up to 12: "
       "0.5"},
  };
  for (const auto& [text, expected] : cases) {
    try {
      detail::evaluate_expression(text, p);
      ADD_FAILURE() << text << ": no error";
    } catch (const detail::ExpressionError& error) {
      EXPECT_EQ(std::string(error.what()), expected) << text;
    }
  }
}

// examples/parallel/delta.yaml written with parameters is the same robot as the explicit file
// it replaced (kExplicitDelta, its numbers as decimals): the expressions evaluate to the doubles
// the decimals were printed from, within an ulp (sin(30 deg) is 0.49999999999999994), so the
// reference structures' K agree to 1e-15.
const char* const kExplicitDelta =
    R"(# A Delta robot (three RUS legs with parallelograms), the robot of examples/mechanisms/delta.yaml
# written as a parallel robot: base radius 0.2 m, platform radius 0.05 m, arms 0.25 m at 30 deg
# below the base plane, rods 0.5 m, parallelogram width 0.06 m; motors of 2e4 N m/rad (a
# servomotor with a harmonic drive under position control), aluminium tube arms, carbon tube rods.
# Sizes of a mid-size pick-and-place Delta (the class of ABB's IRB 360 or Codian's D2, whose arms
# and rods are of this order); the reference assembly is that file's pose. Every key is explained
# in docs/parallel-robot.md.
robot: parallel
name: Delta robot (parallelograms)
beam_theory: timoshenko
materials:
  aluminium: {E: 70 GPa, nu: 0.33, density: 2700}
  carbon: {E: 120 GPa, nu: 0.3, density: 1550}
sections:
  arm: {shape: tube, outer_diameter: 30 mm, wall: 2 mm}
  rod: {shape: tube, outer_diameter: 10 mm, wall: 1 mm}
pose:
  coordinates: [x, y, z]          # --pose x,y,z (m)
  kept: [roll, pitch, yaw]        # the parallelograms keep the platform's orientation
platform:
  point: [0, 0, -0.4651074752429988]   # P, the platform's centre, 0.465 m below the base plane
legs:
  - from: [0, 0.2, 0]             # leg 1's motor on the base circle; legs 2 and 3 at 120, 240 deg
    copies: {count: 3, axis: [0, 0, 1]}
    chain:
      # The motor: its arm turns down about -x (its angle below the base plane, 30 deg here).
      - {joint: revolute, name: motor, axis: [-1, 0, 0], actuated: true, stiffness: 2e4 N m/rad,
         reference: 30 deg}
      - {link: beam, name: arm, to: [0, 0.41650635094610966, -0.125], section: arm,
         material: aluminium, y: [-1, 0, 0]}
      # Two carbon rods, 0.06 m apart along the motor axis, from the elbow to the platform.
      - {link: parallelogram, name: rods, to: [0, 0.05, -0.4651074752429988], width: 0.06 m,
         axis: [-1, 0, 0], section: rod, material: carbon}
# A 10 N push sideways and 20 N down at P (deflection's default load).
wrench: [10, 0, -20, 0, 0, 0]
)";

TEST(ParallelDesignFile, ParametersGiveTheSameDeltaAsTheExplicitFile) {
  const parallel::Design parametric = load_parallel_design(kExamples + "parallel/delta.yaml");
  const parallel::Design explicit_delta = parse_parallel_design(kExplicitDelta, "delta-old.yaml");
  // The same geometry to 1e-15 m; K to 2e-14: a one-ulp change of the elbow's and P's heights
  // (0.49999999999999994 for sin(30 deg) against the file's 0.125 m) is amplified by K's spread
  // (1983 N m/rad against 1e5..1e7 N/m).
  ASSERT_EQ(parametric.reference.node_count(), explicit_delta.reference.node_count());
  for (int node = 0; node < parametric.reference.node_count(); ++node) {
    EXPECT_LT(
        (parametric.reference.position(node) - explicit_delta.reference.position(node)).norm(),
        1e-15);
  }
  EXPECT_LT(
      relative_difference(reference_stiffness(parametric), reference_stiffness(explicit_delta)),
      2e-14);
  // Bit for bit with the explicit file written with the expressions' values (17 digits): the
  // expressions add nothing to the arithmetic they spell.
  const std::string exact =
      with(with(with(kExplicitDelta, "-0.4651074752429988]   #", "-0.46510747524299889]   #"),
                "-0.4651074752429988], width", "-0.46510747524299889], width"),
           "0.41650635094610966, -0.125]", "0.41650635094610966, -0.12499999999999999]");
  EXPECT_EQ(reference_stiffness(parametric),
            reference_stiffness(parse_parallel_design(exact, "delta-exact.yaml")));
  EXPECT_EQ(parametric.actuators[0].reference_value, 30.0 * kDegree);
}

// Parameters: every numeric value may be an expression of them; errors at the value.
TEST(ParallelDesignFile, ParametersAndExpressionsAreReadAndLocated) {
  const std::string arm =
      with(kArm, "sections:", "parameters: {length: 1 m, k: 2 * 5, d: 10 mm}\nsections:");
  const parallel::Design read = parse_parallel_design(
      with(
          with(with(arm, "to: [1, 0, 0],", "to: [length, 0, 0],"), "stiffness: 10", "stiffness: k"),
          "diameter: 10 mm", "diameter: d"),
      "p.yaml");
  const parallel::Design plain = parse_parallel_design(kArm, "p.yaml");
  EXPECT_EQ(reference_stiffness(read), reference_stiffness(plain));
  // An angle parameter into an angle key (rad written back), a bare expression in degrees.
  const std::string angles = with(arm, "stiffness: 10}", "stiffness: 10, reference: tilt}");
  EXPECT_DOUBLE_EQ(
      parse_parallel_design(with(angles, "d: 10 mm}", "d: 10 mm, tilt: 30 deg}"), "p.yaml")
          .actuators[0]
          .reference_value,
      30.0 * kDegree);
  EXPECT_DOUBLE_EQ(parse_parallel_design(with(with(angles, "reference: tilt", "reference: 2 * 15"),
                                              "d: 10 mm}", "d: 10 mm}"),
                                         "p.yaml")
                       .actuators[0]
                       .reference_value,
                   30.0 * kDegree);
  const std::vector<std::pair<std::string, std::string>> cases = {
      {with(arm, "to: [1, 0, 0],", "to: [lenght, 0, 0],"),
       "p.yaml:14:27: key 'legs[1].chain[2].to[1]': unknown parameter 'lenght' (did you mean "
       "'length'?)"},
      {with(arm, "to: [1, 0, 0],", "to: [length / (k - 10), 0, 0],"),
       "p.yaml:14:27: key 'legs[1].chain[2].to[1]': division by zero"},
      {with(arm, "k: 2 * 5", "k: 2 * length2"),
       "p.yaml:3:30: key 'parameters.k': unknown parameter 'length2' (did you mean 'length'?)"},
      {with(arm, "{length: 1 m,", "{cos: 1 m,"),
       "p.yaml:3:14: key 'parameters.cos': expected a name of letters, digits and '_' starting "
       "with a letter (not a function's: sin, cos, tan, asin, acos, atan, atan2, sqrt), got 'cos'"},
      {with(arm, "to: [1, 0, 0],", "to: [length * k^4, 0, 0],"),
       "p.yaml:14:27: key 'legs[1].chain[2].to': expected coordinates within 1000 m of the origin"},
      {with(arm, "diameter: 10 mm", "diameter: d * d"),
       "p.yaml:4:43: key 'sections.bar.diameter': unknown unit 'm^2', expected one of m, cm, mm, "
       "um, µm, in"},
  };
  for (const auto& [text, expected] : cases) {
    EXPECT_EQ(error_of(text), expected) << text;
  }
}

// The corpus of the reader's fuzzer (fuzz/corpus/parallel): every input a design or one
// located line.
TEST(ParallelDesignFile, CorpusInputsEndInADocumentedOutcome) {
  int inputs = 0;
  int read = 0;
  for (const auto& entry : std::filesystem::directory_iterator(
           std::filesystem::path(MSA_SOURCE_DIR) / "fuzz" / "corpus" / "parallel")) {
    ++inputs;
    std::ifstream file(entry.path(), std::ios::binary);
    std::ostringstream text;
    text << file.rdbuf();
    try {
      parse_parallel_design(text.str(), "<corpus>");
      ++read;
    } catch (const DesignFileError& error) {
      const std::string message = error.what();
      EXPECT_EQ(message.rfind("<corpus>", 0), 0u) << message;
      EXPECT_EQ(message.find('\n'), std::string::npos) << message;
    }
  }
  EXPECT_GE(inputs, 8);
  EXPECT_GE(read, 5);
}

// docs/parallel-robot.md: a table per mapping under a heading naming it ("### `pose`"), its
// first column the keys; they are exactly the reader's (parallel_design_keys).
TEST(ParallelDesignFile, TheDocsListEveryKeyTheReaderAccepts) {
  std::ifstream file(std::string(MSA_SOURCE_DIR) + "/docs/parallel-robot.md");
  ASSERT_TRUE(file) << "docs/parallel-robot.md";
  std::map<std::string, std::set<std::string>> documented;
  std::string mapping;
  bool in_table = false;
  const std::regex heading(R"(^#+ .*\(keys of `([^`]*)`\))");
  const std::regex row(R"(^\| `([^`]+)` \|)");
  std::string line;
  std::smatch match;
  while (std::getline(file, line)) {
    if (std::regex_search(line, match, heading)) {
      mapping = match[1] == "top level" ? "" : std::string(match[1]);
      in_table = true;
    } else if (line.rfind("#", 0) == 0) {
      in_table = false;
    } else if (in_table && std::regex_search(line, match, row)) {
      documented[mapping].insert(match[1]);
    }
  }
  std::map<std::string, std::set<std::string>> accepted;
  for (const auto& [name, keys] : parallel_design_keys()) {
    accepted[name].insert(keys.begin(), keys.end());
  }
  EXPECT_EQ(documented, accepted);
}

}  // namespace
}  // namespace msa::io
