// The general structure model (docs/model.md, section 6) against the chain solvers, the
// independent frame model (support/frame_fem: constraint elimination, sparse Cholesky) and
// identities: symmetry, frame invariance, Schur consistency of several outputs, equilibrium of the
// recovered state, and the diagnosis of internal mobilities.
#include "msa/engine/structure.hpp"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <random>

#include "msa/elements/straight_beam.hpp"
#include "msa/engine/stiffness.hpp"
#include "msa/errors.hpp"
#include "msa/spatial.hpp"
#include "support/frame_fem.hpp"
#include "support/matchers.hpp"
#include "support/random_chain.hpp"

namespace msa::engine {
namespace {

using test::beam_compliance;
using test::beam_of_length;
using test::random_unit;

double relative_difference(const MatrixXd& A, const MatrixXd& B) {
  return (A - B).norm() / std::max(A.norm(), B.norm());
}

// Any chain: the structure model and the paper's dense solver solve the same equations with
// different unknowns (rigid bodies eliminated, joints by multipliers, a sparse LU of the
// equilibrated system vs. a dense LU of all 12 n unknowns). Both are backward stable on
// equilibrated systems whose condition is at most 1e4..1e5 here, so 1e-10 is a rounding bound
// with margin, and the target.
TEST(Structure, EqualsTheChainSolversOnRandomChains) {
  std::mt19937 rng(20261215);
  int compared = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const Model chain = test::random_chain(rng);
    Data data(chain);
    Matrix6d K_chain;
    try {
      K_chain = cartesian_stiffness(chain, data, Solver::dense);
    } catch (const SingularConfiguration&) {
      // The dense solver refuses it: so must the structure model.
      StructureData structure_data;
      EXPECT_THROW(output_stiffness(chain_structure(chain), structure_data), SingularConfiguration);
      continue;
    }
    StructureData structure_data;
    const Matrix6d K = output_stiffness(chain_structure(chain), structure_data);
    EXPECT_LT(relative_difference(K, K_chain), 1e-10) << "trial " << trial;
    EXPECT_LT(relative_difference(K, cartesian_stiffness_fast(chain)), 1e-10);
    ++compared;
  }
  EXPECT_GT(compared, 250);
}

// The same structure modelled twice: here with the engine (rigid links, hinges as joints), there
// with the frame model (straight beams, hinges and ties by elimination). Straight beams are exact
// in both; the difference is rounding in two different factorisations: 1e-9 relative.
struct Frame {
  StructureBuilder structure;
  test::FrameModel frame;
  std::vector<Vector3d> points;

  int node(const Vector3d& p) {
    points.push_back(p);
    frame.add_node(p);
    return structure.add_node(p);
  }
  void beam(int i, int j, const Vector3d& y_hint) {
    const StraightBeam b = beam_of_length((points[j] - points[i]).norm());
    frame.add_beam(i, j, b, y_hint);
    structure.add_element_stiffness(
        i, j, straight_beam_global_stiffness(b, straight_beam_frame(points[i], points[j], y_hint)));
  }
  // A hinge at point p between `leader` (existing) and a new node.
  int hinge(int leader, const Joint& joint) {
    const int follower = node(points[leader]);
    frame.add_hinge(leader, follower, joint.free_twists, joint.stiffness);
    structure.add_joint(leader, follower, joint);
    return follower;
  }
  void clamp(int n) {
    frame.clamp(n);
    structure.ground(n);
  }
};

// A planar-looking but spatial closed frame: a square of four beams whose corners are hinged
// about axes out of the square's plane, on two columns clamped to the ground; the output is the
// middle of the top beam. Two loops (ground - column - square - column - ground, and the square).
TEST(Structure, ClosedLoopsEqualTheFrameModel) {
  Frame f;
  const double a = 0.3;
  const int g1 = f.node({0, 0, 0});
  const int g2 = f.node({a, 0, 0});
  f.clamp(g1);
  f.clamp(g2);
  const int c1 = f.node({0, 0, a});
  const int c2 = f.node({a, 0, a});
  f.beam(g1, c1, Vector3d::UnitX());
  f.beam(g2, c2, Vector3d::UnitX());
  // The square in the plane z = a, corners c1, c2, c3, c4; hinges at c3 and c4 about z.
  const int c3 = f.node({a, a, a});
  const int c4 = f.node({0, a, a});
  f.beam(c1, c2, Vector3d::UnitZ());
  const int c2b = f.hinge(c2, revolute_joint(Vector3d::UnitZ()));
  f.beam(c2b, c3, Vector3d::UnitZ());
  const int c3b = f.hinge(c3, revolute_joint(Vector3d::UnitZ(), 50.0));
  const int middle = f.node({a / 2, a, a});
  f.beam(c3b, middle, Vector3d::UnitZ());
  f.beam(middle, c4, Vector3d::UnitZ());
  const int c4b = f.hinge(c4, revolute_joint(Vector3d(0.2, 0.1, 1.0).normalized()));
  f.beam(c4b, c1, Vector3d::UnitZ());
  f.structure.add_output(middle);
  StructureData data;
  const Matrix6d K = output_stiffness(f.structure.build(), data);
  const Matrix6d K_frame = f.frame.condensed_stiffness(middle);
  EXPECT_LT(relative_difference(K, K_frame), 1e-9);
  EXPECT_TRUE(K.isApprox(K.transpose(), 1e-12));
  Eigen::SelfAdjointEigenSolver<Matrix6d> eigen(K);
  EXPECT_GT(eigen.eigenvalues().minCoeff(), 0.0);
}

// Rigid links that close a loop (a rigid triangle) are eliminated into one body: the same
// stiffness as the same platform drawn as a star.
TEST(Structure, RigidLoopsAreOneBody) {
  const auto tripod = [](bool triangle) {
    StructureBuilder b;
    const int centre = b.add_node(Vector3d(0, 0, 0.4), "centre");
    std::vector<int> corners;
    for (int k = 0; k < 3; ++k) {
      const double angle = 2.0943951023931953 * k;
      const Vector3d top(0.2 * std::cos(angle), 0.2 * std::sin(angle), 0.4);
      const Vector3d bottom(0.3 * std::cos(angle), 0.3 * std::sin(angle), 0.0);
      const int g = b.add_node(bottom);
      const int t = b.add_node(top);
      b.ground(g);
      b.add_flexible_link(g, t,
                          beam_compliance(beam_of_length((top - bottom).norm()), bottom, top,
                                          Vector3d::UnitZ().cross(top - bottom)));
      corners.push_back(t);
      b.add_rigid_link(t, centre);
    }
    if (triangle) {
      for (int k = 0; k < 3; ++k) {
        b.add_rigid_link(corners[k], corners[(k + 1) % 3]);
      }
    }
    b.add_output(centre);
    StructureData data;
    return output_stiffness(b.build(), data);
  };
  EXPECT_LT(relative_difference(tripod(true), tripod(false)), 1e-13);
}

// Rotating the whole structure rotates its stiffness: K' = diag(R,R) K diag(R,R)^T.
TEST(Structure, FrameInvariance) {
  std::mt19937 rng(7);
  const Matrix3d R = rotation_about(random_unit(rng), 0.7);
  const auto build = [&](const Matrix3d& rotation) {
    StructureBuilder b;
    const Vector3d p0(0, 0, 0), p1(0.2, 0.05, 0.1), p2(0.1, 0.3, 0.0);
    const int n0 = b.add_node(rotation * p0);
    const int n1 = b.add_node(rotation * p1);
    const int n1b = b.add_node(rotation * p1);
    const int n2 = b.add_node(rotation * p2);
    const Vector3d p3(0.3, 0.4, -0.1);
    const int n3 = b.add_node(rotation * p3);
    const int n4 = b.add_node(rotation * p2);
    b.ground(n0).ground(n3);
    b.add_flexible_link(n3, n4,
                        beam_compliance(beam_of_length((p2 - p3).norm()), rotation * p3,
                                        rotation * p2, rotation * Vector3d::UnitZ()));
    b.add_flexible_link(n0, n1,
                        beam_compliance(beam_of_length((p1 - p0).norm()), rotation * p0,
                                        rotation * p1, rotation * Vector3d::UnitZ()));
    b.add_joint(n1, n1b,
                universal_joint(rotation * Vector3d::UnitX(), rotation * Vector3d::UnitY()));
    b.add_flexible_link(n1b, n2,
                        beam_compliance(beam_of_length((p2 - p1).norm()), rotation * p1,
                                        rotation * p2, rotation * Vector3d::UnitZ()));
    b.add_joint(n4, n2, revolute_joint(rotation * Vector3d(1, 1, 0).normalized(), 300.0));
    b.add_output(n2);
    StructureData data;
    return output_stiffness(b.build(), data);
  };
  const Matrix6d K = build(Matrix3d::Identity());
  const Matrix6d K_rotated = build(R);
  // Rotated coordinates round differently: 1.5e-12 measured, 1e-10 allows for the condition
  // (about 1e4) of K.
  EXPECT_LT(relative_difference(K_rotated, rotate_6x6(K, R)), 1e-10);
}

// Several outputs: a cantilever of two beams, ground - a - b, condensed on (a, b) has no interior
// unknowns: it is the assembled stiffness. Condensing that 12x12 further onto b (Schur complement
// of the a block) is the one-output stiffness at b.
TEST(Structure, SeveralOutputsAreConsistent) {
  const Vector3d p0(0, 0, 0), pa(0.2, 0, 0), pb(0.35, 0.1, 0);
  const StraightBeam first = beam_of_length(0.2);
  const StraightBeam second = beam_of_length((pb - pa).norm());
  const Matrix12d K1 =
      straight_beam_global_stiffness(first, straight_beam_frame(p0, pa, Vector3d::UnitY()));
  const Matrix12d K2 = straight_beam_global_stiffness(
      second, straight_beam_frame(pa, pb, Vector3d::UnitZ().cross(pb - pa)));
  const auto build = [&](bool both) {
    StructureBuilder b;
    const int n0 = b.add_node(p0), na = b.add_node(pa), nb = b.add_node(pb);
    b.ground(n0).add_element_stiffness(n0, na, K1).add_element_stiffness(na, nb, K2);
    if (both) {
      b.add_output(na);
    }
    b.add_output(nb);
    return b.build();
  };
  StructureData data;
  const MatrixXd K = condensed_stiffness(build(true), data);
  ASSERT_EQ(K.rows(), 12);
  MatrixXd expected = MatrixXd::Zero(12, 12);
  expected.topLeftCorner(6, 6) = K1.bottomRightCorner<6, 6>() + K2.topLeftCorner<6, 6>();
  expected.topRightCorner(6, 6) = K2.topRightCorner<6, 6>();
  expected.bottomLeftCorner(6, 6) = K2.bottomLeftCorner<6, 6>();
  expected.bottomRightCorner(6, 6) = K2.bottomRightCorner<6, 6>();
  EXPECT_LT(relative_difference(K, expected), 1e-13);
  const MatrixXd schur =
      K.bottomRightCorner(6, 6) -
      K.bottomLeftCorner(6, 6) * K.topLeftCorner(6, 6).ldlt().solve(K.topRightCorner(6, 6));
  StructureData single;
  EXPECT_LT(relative_difference(condensed_stiffness(build(false), single), schur), 1e-12);
}

// The recovered state: every node's deflection equals the chain solver's, and at every free node
// the elements' wrenches balance (the external wrench at the output).
TEST(Structure, StateMatchesTheChainAndIsInEquilibrium) {
  std::mt19937 rng(99);
  for (int trial = 0; trial < 40; ++trial) {
    const Model chain = test::random_chain(rng);
    Data data(chain);
    Matrix6d K_chain;
    try {
      K_chain = cartesian_stiffness_dense(chain, data);
    } catch (const SingularConfiguration&) {
      continue;
    }
    const Structure structure = chain_structure(chain);
    StructureData structure_data;
    const Matrix6d K = output_stiffness(structure, structure_data);
    Vector6d dt_out;
    dt_out << 1e-4, -2e-4, 3e-4, 1e-3, 2e-3, -1e-3;
    const StructureState state = structure_state(structure, structure_data, dt_out);
    const ChainState chain_state = chain_state_for_output_deflection(chain, data, dt_out);
    for (int k = 0; k < chain.node_count(); ++k) {
      EXPECT_LT((state.node_deflections[k] - chain_state.deflections[k]).norm(),
                1e-9 * dt_out.norm())
          << "trial " << trial << " node " << k;
    }
    // The flexible elements' end wrenches: K12 [dt_i; dt_j] from the recovered deflections.
    for (int e = 0; e < structure.element_count(); ++e) {
      if (std::holds_alternative<FlexibleLink>(structure.element(e).kind)) {
        const int j = structure.element(e).second_node;
        // The chain's W_j is the wrench on the element on the far side of node j, i.e. minus
        // the wrench acting on this element at j (eq. 3 with the paper's sign convention).
        EXPECT_LT((state.element_wrenches[e] - chain_state.wrenches[j]).norm(),
                  1e-8 * (K * dt_out).norm())
            << "trial " << trial << " element " << e;
      }
    }
    (void)K_chain;
  }
}

// Internal mobilities are found and named: the free motion and the joints involved.
TEST(Structure, NamesAnInternalMobility) {
  // Two coaxial passive revolute joints with a flexible link between them and a third elastic
  // one: the link between the coaxial joints spins about their common axis.
  StructureBuilder b;
  const Vector3d axis = Vector3d::UnitZ();
  const int g = b.add_node(Vector3d::Zero(), "base");
  const int a = b.add_node(Vector3d::Zero(), "a");
  const int c = b.add_node(Vector3d(0, 0, 0.3), "c");
  const int d = b.add_node(Vector3d(0, 0, 0.3), "d");
  const int out = b.add_node(Vector3d(0.2, 0, 0.3), "out");
  b.ground(g);
  b.add_joint(g, a, revolute_joint(axis), "lower hinge");
  b.add_flexible_link(a, c,
                      beam_compliance(beam_of_length(0.3), Vector3d::Zero(), Vector3d(0, 0, 0.3),
                                      Vector3d::UnitX()),
                      "column");
  b.add_joint(c, d, revolute_joint(axis), "upper hinge");
  b.add_flexible_link(d, out,
                      beam_compliance(beam_of_length(0.2), Vector3d(0, 0, 0.3),
                                      Vector3d(0.2, 0, 0.3), Vector3d::UnitZ()),
                      "arm");
  b.add_output(out);
  StructureData data;
  try {
    output_stiffness(b.build(), data);
    FAIL() << "a mobile structure was condensed";
  } catch (const SingularConfiguration& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find("internal mobility"), std::string::npos) << message;
    EXPECT_NE(message.find("rotation about the axis (0, 0, 1)"), std::string::npos) << message;
    EXPECT_NE(message.find("'lower hinge'"), std::string::npos) << message;
    EXPECT_NE(message.find("'upper hinge'"), std::string::npos) << message;
  }
}

// A pendulum: a link hanging from a spherical joint, free at its other end, beside the loaded
// part; it swings about the joint's centre.
TEST(Structure, NamesTheCentreOfAFreeSwing) {
  StructureBuilder b;
  const Vector3d top(0.1, 0.2, 0.5);
  const int g = b.add_node(Vector3d::Zero(), "ground");
  const int out = b.add_node(top, "out");
  const int hook = b.add_node(top, "hook");
  const int bob = b.add_node(top + Vector3d(0, 0, -0.3), "bob");
  b.ground(g);
  b.add_flexible_link(g, out,
                      beam_compliance(beam_of_length(top.norm()), Vector3d::Zero(), top,
                                      Vector3d::UnitZ().cross(top)));
  b.add_joint(out, hook, spherical_joint(), "ball");
  b.add_flexible_link(
      hook, bob,
      beam_compliance(beam_of_length(0.3), top, top + Vector3d(0, 0, -0.3), Vector3d::UnitX()),
      "pendulum");
  b.add_output(out);
  StructureData data;
  try {
    output_stiffness(b.build(), data);
    FAIL() << "a mobile structure was condensed";
  } catch (const SingularConfiguration& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find("through (0.1, 0.2, 0.5) m"), std::string::npos) << message;
    EXPECT_NE(message.find("'ball'"), std::string::npos) << message;
  }
}

// Without joints A is factorised by LDL^T (M31): a node held by a bar alone (a 12 x 12
// stiffness with only the axial term, joints nowhere) moves freely across it, and the LU behind
// the LDL^T still names the motion; the same data then condenses a sound frame as new data does.
TEST(Structure, NamesAMobilityOfAFrameWithoutJoints) {
  const Vector3d tip(0.3, 0.0, 0.0);
  const Vector3d hanging(0.3, -0.2, 0.0);
  const auto frame = [&](bool with_bar) {
    StructureBuilder b;
    b.add_node(Vector3d::Zero(), "ground");
    b.add_node(tip, "out");
    b.ground(0);
    b.add_flexible_link(
        0, 1, beam_compliance(beam_of_length(0.3), Vector3d::Zero(), tip, Vector3d::UnitZ()),
        "cantilever");
    if (with_bar) {
      b.add_node(hanging, "hanging");
      const Vector3d e = (hanging - tip).normalized();
      Eigen::Matrix<double, 12, 1> axial = Eigen::Matrix<double, 12, 1>::Zero();
      axial.head<3>() = -e;
      axial.segment<3>(6) = e;
      b.add_element_stiffness(1, 2, 1e6 * axial * axial.transpose(), "bar");
    }
    b.add_output(1);
    return b.build();
  };
  StructureData data;
  try {
    output_stiffness(frame(true), data);
    FAIL() << "a mobile structure was condensed";
  } catch (const SingularConfiguration& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find("internal mobility"), std::string::npos) << message;
    EXPECT_NE(message.find("of 'hanging'"), std::string::npos) << message;
  }
  const Structure sound = frame(false);
  StructureData fresh;
  const Matrix6d expected = output_stiffness(sound, fresh);
  EXPECT_EQ(output_stiffness(sound, data), expected);
}

// Dependent constraints (three balls holding one rigid body) are refused with the reason.
TEST(Structure, RefusesDependentConstraints) {
  StructureBuilder b;
  const int out = b.add_node(Vector3d(0, 0, 0.1), "out");
  for (int k = 0; k < 3; ++k) {
    const Vector3d p(std::cos(2.1 * k), std::sin(2.1 * k), 0.0);
    const int g = b.add_node(p);
    const int h = b.add_node(p);
    b.ground(g);
    b.add_joint(g, h, spherical_joint());
    b.add_rigid_link(h, out);
  }
  b.add_output(out);
  StructureData data;
  EXPECT_THROW(output_stiffness(b.build(), data), SingularConfiguration);
}

// Well-posed but very stiff: links 1e8 times stiffer than usual beside joint springs of 1e-2
// N m/rad are not taken for a mobility (the test separates exact mobilities, whose residue is
// rounding, from stiff structures, M32), and the stiffness still agrees with the fast chain
// solver as closely as the two chain solvers agree with each other.
TEST(Structure, StiffStructuresAreNotMobile) {
  std::mt19937 rng(3);
  for (int trial = 0; trial < 50; ++trial) {
    const Vector3d tip = 0.3 * random_unit(rng);
    const Vector3d out = tip + 0.2 * random_unit(rng);
    const Model chain =
        ChainBuilder(Vector3d::Zero())
            .add_joint(revolute_joint(random_unit(rng), 1e-2))
            .add_flexible_link(tip, 1e-8 * beam_compliance(beam_of_length(0.3), Vector3d::Zero(),
                                                           tip, random_unit(rng)))
            .add_joint(revolute_joint(random_unit(rng), 1e-2))
            .add_flexible_link(out, beam_compliance(beam_of_length((out - tip).norm()), tip, out,
                                                    random_unit(rng)))
            .build();
    StructureData data;
    Matrix6d K;
    ASSERT_NO_THROW(K = output_stiffness(chain_structure(chain), data)) << "trial " << trial;
    // Measured: structure vs fast up to 1.2e-6, dense vs fast up to 2.4e-6 (the stiffness ratio
    // 1e10 sets the condition): the structure model is no less accurate than the chain solvers.
    EXPECT_LT(relative_difference(K, cartesian_stiffness_fast(chain)), 1e-5) << "trial " << trial;
  }
}

// Building refuses what cannot be a structure, naming the element or node.
TEST(Structure, BuilderRefusesMalformedStructures) {
  StructureBuilder b;
  const int n0 = b.add_node(Vector3d::Zero(), "base");
  const int n1 = b.add_node(Vector3d(0.1, 0, 0), "tip");
  EXPECT_THROW(b.add_rigid_link(n0, n0, "loop"), InvalidInput);
  EXPECT_THROW(b.add_rigid_link(n0, 7, "dangling"), InvalidInput);
  EXPECT_THROW(b.add_joint(n0, n1, revolute_joint(Vector3d::UnitZ()), "apart"), InvalidInput);
  Matrix12d not_free = Matrix12d::Identity();
  EXPECT_THROW(b.add_element_stiffness(n0, n1, not_free, "spring"), InvalidInput);
  b.add_rigid_link(n0, n1);
  EXPECT_THROW(b.build(), InvalidInput);  // no output
  b.add_output(n1);
  EXPECT_THROW(b.build(), InvalidInput);  // no ground
  b.ground(n0);
  EXPECT_THROW(b.build(), InvalidInput);  // the output is rigidly grounded
  const int lonely = b.add_node(Vector3d(1, 1, 1), "lonely");
  (void)lonely;
  try {
    b.build();
    FAIL();
  } catch (const InvalidInput& error) {
    EXPECT_NE(std::string(error.what()).find("lonely"), std::string::npos) << error.what();
  }
}

}  // namespace
}  // namespace msa::engine
