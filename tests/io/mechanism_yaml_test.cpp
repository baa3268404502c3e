// Mechanism files (docs/mechanism-file.md): the robot at a pose written as a mechanism file gives
// the robot's K_C (the chain solvers); the Delta robot against the independent frame model; the
// elastic platform's rigid limit; and bad files are located one-line errors.
#include "msa/io/mechanism_yaml.hpp"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <random>
#include <regex>

#include "msa/errors.hpp"
#include "msa/io/design_yaml.hpp"
#include "msa/spm/stiffness.hpp"
#include "msa/sys/text.hpp"
#include "support/examples.hpp"
#include "support/frame_fem.hpp"
#include "support/random.hpp"

namespace msa::io {
namespace {

using msa::test::kExamples;

double relative_difference(const MatrixXd& A, const MatrixXd& B) {
  return (A - B).norm() / B.norm();
}

Matrix6d mechanism_stiffness(const Mechanism& mechanism) {
  engine::StructureData data;
  return engine::output_stiffness(mechanism.structure, data);
}

// Written by mechanism_to_yaml, read back by the mechanism reader, condensed by the structure
// model; compared with the chain solvers' sum of legs. Node coordinates and axes go through
// their shortest exact decimals, arcs' angles are recomputed from the points (atan2): rounding
// of 1e-16 relative in the geometry, amplified by K's condition (1e4): 1e-10 holds with margin.
TEST(MechanismFile, RobotAtAPoseGivesTheRobotsStiffness) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> angle(-0.5, 0.5);
  int compared = 0;
  for (const spm::Design& design : test::example_designs()) {
    for (int trial = 0; trial < 4; ++trial) {
      const Matrix3d Q = trial == 0 ? Matrix3d::Identity() : test::random_orientation(angle, rng);
      spm::RobotStiffness robot;
      try {
        robot =
            spm::robot_stiffness(design, Q, spm::default_mode(design), engine::Solver::dense, 1e-3);
      } catch (const std::exception&) {
        continue;
      }
      const Mechanism mechanism =
          parse_mechanism(mechanism_to_yaml(design, Q, robot.theta), "robot.yaml");
      EXPECT_LT(relative_difference(mechanism_stiffness(mechanism), robot.K), 1e-10)
          << design.name << " trial " << trial;
      ++compared;
    }
  }
  EXPECT_GT(compared, 10);
}

// The Delta robot's parallelogram loops, condensed by the engine's structure model and by the
// test frame model (constraint elimination: ties and hinges as follower nodes, a sparse Cholesky
// of the reduced stiffness), from the same parsed elements. Straight beams are exact in both;
// the difference is rounding in two factorisations of a system of condition about 1e6: 1e-9.
TEST(MechanismFile, DeltaRobotEqualsTheFrameModel) {
  const Mechanism delta = load_mechanism(kExamples + "mechanisms/delta.yaml");
  const engine::Structure& s = delta.structure;
  test::FrameModel frame;
  for (int k = 0; k < s.node_count(); ++k) {
    frame.add_node(s.position(k));
  }
  std::vector<bool> constrained(static_cast<std::size_t>(s.node_count()), false);
  for (int k = 0; k < s.node_count(); ++k) {
    if (s.is_grounded(k)) {
      frame.clamp(k);
      constrained[static_cast<std::size_t>(k)] = true;
    }
  }
  const int output = s.output_nodes().front();
  constrained[static_cast<std::size_t>(output)] = true;  // must stay a free node
  const auto follower_of = [&](const engine::StructureElement& element) {
    const int pick = !constrained[static_cast<std::size_t>(element.second_node)]
                         ? element.second_node
                         : element.first_node;
    EXPECT_FALSE(constrained[static_cast<std::size_t>(pick)]) << element.label;
    constrained[static_cast<std::size_t>(pick)] = true;
    return pick;
  };
  // Rigid ties first (their followers are the hands and feet), then the hinges.
  for (int pass = 0; pass < 2; ++pass) {
    for (int e = 0; e < s.element_count(); ++e) {
      const engine::StructureElement& element = s.element(e);
      if (pass == 0 && std::holds_alternative<engine::RigidLink>(element.kind)) {
        const int follower = follower_of(element);
        frame.add_rigid_tie(
            follower == element.second_node ? element.first_node : element.second_node, follower);
      } else if (pass == 1) {
        if (const auto* joint = std::get_if<engine::JointElement>(&element.kind)) {
          const int follower = follower_of(element);
          frame.add_hinge(
              follower == element.second_node ? element.first_node : element.second_node, follower,
              joint->free_twists, joint->stiffness);
        } else if (const auto* k = std::get_if<engine::ElementStiffness>(&element.kind)) {
          if (pass == 1) {
            frame.add_element(element.first_node, element.second_node, k->stiffness);
          }
        }
      }
    }
  }
  const Matrix6d K = mechanism_stiffness(delta);
  EXPECT_LT(relative_difference(K, frame.condensed_stiffness(output)), 1e-9);
  // A Delta is stiff in every direction at a regular pose.
  Eigen::SelfAdjointEigenSolver<Matrix6d> eigen(K);
  EXPECT_GT(eigen.eigenvalues().minCoeff(), 0.0);
}

// The elastic platform: spokes from each leg's platform joint to O. As their modulus grows the
// stiffness tends to the rigid platform's (the exported file), the gap falling like 1/E.
TEST(MechanismFile, StiffeningTheElasticPlatformGivesTheRigidOne) {
  const Mechanism rigid = load_mechanism(kExamples + "mechanisms/wrist-rehab-home.yaml");
  const Matrix6d K_rigid = mechanism_stiffness(rigid);
  const std::string elastic =
      read_text_file(kExamples + "mechanisms/wrist-rehab-elastic-platform.yaml", "the example");
  double previous = 10.0;
  std::vector<double> gaps;
  for (const double E : {2e9, 1e11, 1e12, 1e13}) {
    std::string text = elastic;
    text = std::regex_replace(text, std::regex("material: distal, y"),
                              "material: {E: " + format_value(E) + ", nu: 0.37}, y");
    const double gap =
        relative_difference(mechanism_stiffness(parse_mechanism(text, "elastic.yaml")), K_rigid);
    EXPECT_LT(gap, previous) << "E = " << E;
    gaps.push_back(gap);
    previous = gap;
  }
  // Ten times stiffer spokes, a ten times smaller gap once the platform is much stiffer than
  // the links (0.1 in the limit; 0.15 allows for the next order).
  EXPECT_LT(gaps[3] / gaps[2], 0.15);
  EXPECT_LT(gaps[3], 1e-3);
}

std::string error_of(const std::string& text) {
  try {
    parse_mechanism(text, "m.yaml");
  } catch (const DesignFileError& error) {
    return error.what();
  }
  return "no error";
}

// The expectations of a bad file's message: one line, at `where` (FILE:LINE:), saying `what`.
void expect_error(const std::string& text, const std::string& where, const std::string& what) {
  const std::string message = error_of(text);
  EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  EXPECT_EQ(message.rfind(where, 0), 0u) << message << " for\n" << text;
  EXPECT_NE(message.find(what), std::string::npos) << message;
}

const std::string kHead = R"(kind: mechanism
materials:
  steel: {E: 200 GPa, nu: 0.3}
sections:
  bar: {shape: circle, diameter: 10 mm}
nodes:
  g: [0, 0, 0]
  a: [0, 0, 0]
  b: [0.3, 0, 0]
ground: g
output: b
elements:
)";

TEST(MechanismFile, BadFilesAreLocatedOneLineErrors) {
  const std::string good = kHead +
                           "  - {type: joint, joint: revolute, from: g, to: a, axis: [0, 0, 1], "
                           "stiffness: 100}\n"
                           "  - {type: beam, from: a, to: b, section: bar, material: steel}\n";
  EXPECT_EQ(error_of(good), "no error");
  // A dangling node name.
  expect_error(kHead +
                   "  - {type: joint, joint: revolute, from: g, to: a, axis: [0, 0, 1]}\n"
                   "  - {type: beam, from: a, to: c, section: bar, material: steel}\n",
               "m.yaml:14:", "no node named 'c'");
  // An element from a node to itself.
  expect_error(kHead + "  - {type: beam, from: a, to: a, section: bar, material: steel}\n",
               "m.yaml:13:", "expected a node other than 'from'");
  // A joint without its axis.
  expect_error(kHead +
                   "  - {type: joint, joint: revolute, from: g, to: a}\n"
                   "  - {type: beam, from: a, to: b, section: bar, material: steel}\n",
               "m.yaml:13:", "key 'elements[1].axis': missing required key");
  // A mobile structure: a pendulum hung from the output by a ball.
  std::string pendulum = kHead;
  pendulum.replace(pendulum.find("ground:"), 0, "  c: [0.3, 0, 0]\n  d: [0.3, 0, -0.2]\n");
  expect_error(pendulum +
                   "  - {type: joint, joint: revolute, from: g, to: a, axis: [0, 0, 1], "
                   "stiffness: 100}\n"
                   "  - {type: beam, from: a, to: b, section: bar, material: steel}\n"
                   "  - {type: joint, name: hook, joint: spherical, from: b, to: c}\n"
                   "  - {type: beam, name: pendulum, from: c, to: d, section: bar, material: "
                   "steel}\n",
               "m.yaml:17:", "key 'elements[3]': the structure has an internal mobility");
  // An unknown key, with a suggestion.
  expect_error(kHead + "  - {type: beam, from: a, too: b, section: bar, material: steel}\n",
               "m.yaml:13:", "did you mean 'to'?");
  // Joint nodes apart.
  expect_error(kHead + "  - {type: joint, joint: spherical, from: a, to: b}\n",
               "m.yaml:13:", "its two nodes at the same point");
  // A node no element uses.
  expect_error(kHead +
                   "  - {type: joint, joint: revolute, from: g, to: a, axis: [0, 0, 1], "
                   "stiffness: 10}\n",
               "m.yaml:9:", "a node at an end of at least one element");
}

const std::string kBeam = "  - {type: beam, from: a, to: b, section: bar, material: steel}\n";
const std::string kSpring =
    "  - {type: joint, joint: revolute, from: g, to: a, axis: [0, 0, 1], stiffness: 100}\n";

// A material or section named twice is refused at the second (YAML keeps one silently), as a
// node or an element named twice is.
TEST(MechanismFile, MaterialsAndSectionsNamedTwiceAreRefused) {
  std::string materials = kHead;
  materials.replace(materials.find("sections:"), 0, "  steel: {E: 2 GPa, nu: 0.3}\n");
  expect_error(materials + kSpring + kBeam, "m.yaml:4:3:", "key 'materials.steel': duplicated key");
  std::string sections = kHead;
  sections.replace(sections.find("nodes:"), 0, "  bar: {shape: circle, diameter: 20 mm}\n");
  expect_error(sections + kSpring + kBeam, "m.yaml:6:3:", "key 'sections.bar': duplicated key");
  // In flow style too, and for nodes as before.
  std::string flow = kHead;
  flow.replace(flow.find("  bar: {shape"), 0, "  rod: {shape: circle, diameter: 1 mm}\n");
  flow.replace(flow.find("  bar: {shape"), 0, "  rod: {shape: circle, diameter: 2 mm}\n");
  expect_error(flow + kSpring + kBeam, "m.yaml:6:3:", "key 'sections.rod': duplicated key");
  std::string nodes = kHead;
  nodes.replace(nodes.find("ground:"), 0, "  a: [1, 0, 0]\n");
  expect_error(nodes + kSpring + kBeam, "m.yaml:10:3:", "key 'nodes.a': duplicated key");
}

std::string diagonal_rows(const std::string& indent, int size, const std::string& diagonal) {
  std::string rows;
  for (int r = 0; r < size; ++r) {
    rows += indent + "- [";
    for (int c = 0; c < size; ++c) {
      rows += (c > 0 ? ", " : "") + (r == c ? diagonal : std::string("0"));
    }
    rows += "]\n";
  }
  return rows;
}

// A compliance element from g to b (at the same point: a zero-length mount) of diagonal entries
// `diagonal`, under the file's wrench.
std::string mount(const std::string& diagonal, const std::string& wrench) {
  return "kind: mechanism\nnodes:\n  g: [0, 0, 0]\n  b: [0, 0, 0]\nground: g\noutput: b\n"
         "wrench: " +
         wrench + "\nelements:\n  - type: compliance\n    from: g\n    to: b\n    matrix:\n" +
         diagonal_rows("      ", 6, diagonal);
}

// Values a double cannot carry through the model are refused at their place (exit 2 in the
// commands), so that every result is finite: the wrench within +-1e9 as --wrench, a
// compliance's entries within 1e12 and its stiffness C^-1 at most 1e15, a stiffness element's
// entries within 1e22 and its largest at least 1e-6, a spring 0 or in [1e-6, 1e15], beams and
// arcs of at least 1e-6 m.
TEST(MechanismFile, ValuesBeyondTheRangesAreRefusedAtTheirPlace) {
  const std::string good = mount("1e-3", "[1, 0, 0, 0, 0, 0]");
  ASSERT_EQ(error_of(good), "no error");
  engine::StructureData data;
  const Matrix6d K = engine::output_stiffness(parse_mechanism(good, "m.yaml").structure, data);
  EXPECT_NEAR(K(0, 0), 1e3, 1e-9);
  // At the bounds: still read.
  EXPECT_EQ(error_of(mount("1e-15", "[1e9, -1e9, 0, 0, 0, 1e9]")), "no error");
  EXPECT_EQ(error_of(mount("1e12", "[1, 0, 0, 0, 0, 0]")), "no error");
  expect_error(mount("1e-3", "[1e308, 0, 0, 0, 0, 0]"),
               "m.yaml:7:10:", "key 'wrench[1]': expected a number within +-1e9 (N), got 1e308");
  expect_error(mount("1e-3", "[0, 0, 0, 0, 0, -1.5e9]"),
               "m.yaml:7:", "key 'wrench[6]': expected a number within +-1e9 (N m), got -1.5e9");
  expect_error(mount("1e300", "[1, 0, 0, 0, 0, 0]"), "m.yaml:13:",
               "key 'elements[1].matrix[1][1]': expected a number within [1e-15, 1e12] (SI), got "
               "1e300");
  expect_error(mount("1e-320", "[1, 0, 0, 0, 0, 0]"), "m.yaml:13:",
               "key 'elements[1].matrix[1][1]': expected a number within [1e-15, 1e12]");
  // Off the diagonal.
  std::string coupled = mount("1e-3", "[1, 0, 0, 0, 0, 0]");
  coupled.replace(coupled.rfind("0]"), 1, "2e12");
  expect_error(coupled, "m.yaml:17:",
               "key 'elements[1].matrix[5][6]': expected a number within [-1e12, 1e12]");
  // Positive definite, diagonal within the range, but nearly singular: C^-1 would pass 1e15.
  std::string nearly = mount("1", "[1, 0, 0, 0, 0, 0]");
  nearly.replace(nearly.find("[1, 0,", nearly.find("matrix")), 6, "[1, 0.9999999999999999,");
  nearly.replace(nearly.find("[0, 1,"), 6, "[0.9999999999999999, 1,");
  expect_error(
      nearly, "m.yaml:13:",
      "key 'elements[1].matrix': expected a compliance whose stiffness C^-1 is at most 1e15");
  // A spring of 1e-320: neither passive nor a stiffness.
  expect_error(kHead +
                   "  - {type: joint, joint: revolute, from: g, to: a, axis: [0, 0, 1], "
                   "stiffness: 1e-320}\n" +
                   kBeam,
               "m.yaml:13:",
               "key 'elements[1].stiffness': expected 0 (passive) or a stiffness in [1e-6, 1e15], "
               "got 1e-320");
  for (const char* stiffness : {"0", "1e-6", "1e15", "2e4 N m/rad"}) {
    EXPECT_EQ(error_of(kHead +
                       "  - {type: joint, joint: revolute, from: g, to: a, axis: [0, 0, 1], "
                       "stiffness: " +
                       stiffness + "}\n" + kBeam),
              "no error")
        << stiffness;
  }
  // A beam 1e-90 m long (12 E I / L^3 would overflow) and an arc of radius 1e-90 m.
  std::string tiny = kHead;
  tiny.replace(tiny.find("[0.3, 0, 0]"), 11, "[1e-90, 0, 0]");
  expect_error(tiny + kSpring + kBeam,
               "m.yaml:14:", "key 'elements[2]': expected a beam of at least 1e-6 m");
  expect_error(tiny + kSpring +
                   "  - {type: arc, from: a, to: b, centre: [5e-91, 1e-90, 0], section: bar, "
                   "material: steel}\n",
               "m.yaml:14:", "key 'elements[2].centre': expected an arc of radius at least 1e-6 m");
}

// A stiffness element: entries within +-1e22 at their place, the largest at least 1e-6 (a
// structure of 1e-300 springs would pass every relative check and its deflection overflow).
TEST(MechanismFile, StiffnessElementEntriesAreBounded) {
  const auto element = [](const std::string& k) {
    // An axial spring of stiffness k along x between g and b, 1 m apart: [k -k; -k k] on dp_x.
    std::string rows;
    for (int r = 0; r < 12; ++r) {
      rows += "      - [";
      for (int c = 0; c < 12; ++c) {
        const bool axial = (r == 0 || r == 6) && (c == 0 || c == 6);
        rows += (c > 0 ? ", " : "") + (axial ? (r == c ? k : "-" + k) : std::string("0"));
      }
      rows += "]\n";
    }
    return "kind: mechanism\nnodes:\n  g: [0, 0, 0]\n  b: [1, 0, 0]\nground: g\noutput: b\n"
           "elements:\n  - type: stiffness\n    from: g\n    to: b\n    matrix:\n" +
           rows;
  };
  EXPECT_EQ(error_of(element("1e3")), "no error");
  expect_error(
      element("1e300"), "m.yaml:12:",
      "key 'elements[1].matrix[1][1]': expected a number within [-1e22, 1e22] (SI), got 1e300");
  expect_error(element("1e-300"), "m.yaml:12:",
               "key 'elements[1].matrix': expected a stiffness whose largest entry is at least "
               "1e-6 (SI), got 1e-300");
}

// The name of a robot written at one pose stays within the reader's 200 bytes, cut at a
// character boundary (here 2- and 4-byte characters, cut at every offset), so that the file the
// mechanism command writes is always read back.
TEST(MechanismFile, NamesAtOnePoseStayWithinTheLimit) {
  EXPECT_EQ(mechanism_name_at_pose("wrist"), "wrist at one pose");
  const std::string fits(kMaxMechanismNameBytes - 12, 'a');
  EXPECT_EQ(mechanism_name_at_pose(fits), fits + " at one pose");
  for (const std::string& character :
       {std::string("a"), std::string("\xc3\xa9"), std::string("\xf0\x9f\xa6\xbe")}) {
    for (std::size_t lead = 0; lead < 4; ++lead) {
      std::string name(lead, 'x');
      while (name.size() + character.size() <= kMaxMechanismNameBytes) {
        name += character;
      }
      const std::string written = mechanism_name_at_pose(name);
      EXPECT_LE(written.size(), kMaxMechanismNameBytes) << written;
      EXPECT_TRUE(sys::is_printable_text(written)) << written;
      EXPECT_EQ(written.substr(written.size() - 15), "... at one pose");
      EXPECT_EQ(name.rfind(written.substr(0, written.size() - 15), 0), 0u);
    }
  }
}

// An internal mobility is reported at the first joint that moves: a Delta whose rods have balls
// at both ends lets every rod spin about itself.
TEST(MechanismFile, AMobilityIsReportedAtAJointThatMoves) {
  std::string text = read_text_file(kExamples + "mechanisms/delta.yaml", "the example");
  text = std::regex_replace(text,
                            std::regex("joint: universal, (from: [^,]*, to: [^,]*), axes: "
                                       "\\[\\[[^\\]]*\\], \\[[^\\]]*\\]\\]"),
                            "joint: spherical, $1");
  const std::string message = error_of(text);
  EXPECT_NE(message.find("internal mobility"), std::string::npos) << message;
  EXPECT_NE(message.find("key 'elements["), std::string::npos) << message;
  EXPECT_NE(message.find("rotation about the axis"), std::string::npos) << message;
}

}  // namespace
}  // namespace msa::io
