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
      {"delta.yaml", 37, 39, 3, 3, Vector3d(0, 0, -0.4651074752429988), {C::x, C::y, C::z}},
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
       "name, beam_theory, materials, sections, pose, platform, legs, wrench"},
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
       "beam_theory, materials, sections, pose, platform, legs, wrench"},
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
       "p.yaml:9:1: key 'x': unknown key; expected one of robot, name, beam_theory, materials, "
       "sections, pose, platform, legs, wrench"},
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
            "p.yaml:33:16: key 'legs[1].chain[3].axis': expected an axis across the rods (not "
            "along the current point -> 'to')");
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
