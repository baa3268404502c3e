// The MSA engine: dense (the paper's eqs. 8-9) against fast (eq. M17), and both against
// independent closed forms and identities.
#include "msa/engine/stiffness.hpp"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <Eigen/QR>
#include <Eigen/SVD>
#include <limits>
#include <random>
#include <sstream>
#include <stdexcept>

#include "msa/elements/straight_beam.hpp"
#include "msa/errors.hpp"
#include "msa/spatial.hpp"
#include "support/matchers.hpp"
#include "support/random.hpp"
#include "support/random_chain.hpp"

namespace msa::engine {
namespace {

using test::beam_compliance;
using test::beam_of_length;
using test::random_chain;
using test::random_unit;

Matrix6d dense(const Model& model) {
  Data data(model);
  return cartesian_stiffness(model, data, Solver::dense);
}

int numerical_rank(const Matrix6d& K) {
  // Unit-free: judge singular values of the diagonally scaled matrix.
  Vector6d scale;
  for (int i = 0; i < 6; ++i) {
    scale(i) = K(i, i) > 0.0 ? 1.0 / std::sqrt(K(i, i)) : 1.0;
  }
  const Matrix6d scaled = scale.asDiagonal() * K * scale.asDiagonal();
  Eigen::JacobiSVD<Matrix6d> svd(scaled);
  int rank = 0;
  for (int i = 0; i < 6; ++i) {
    rank += svd.singularValues()(i) > 1e-9 * svd.singularValues()(0) ? 1 : 0;
  }
  return rank;
}

TEST(Engine, PaperLegLayoutHas84Unknowns) {
  // Base, elastic joint 1-2, link 2-3, passive 3-4, link 4-5, passive 5-6, rigid 6-e.
  const Vector3d p2(0.1, 0.0, -0.1), p4(0.0, 0.1, 0.1), pe(0.0, 0.0, 0.0);
  const Model model =
      ChainBuilder(p2)
          .add_joint(revolute_joint(p2, 1e4))
          .add_flexible_link(
              p4, beam_compliance(beam_of_length((p4 - p2).norm()), p2, p4, Vector3d::UnitZ()))
          .add_joint(revolute_joint(p4))
          .add_flexible_link(Vector3d(0.05, 0.05, 0.12),
                             beam_compliance(beam_of_length(0.1), p4, Vector3d(0.05, 0.05, 0.12),
                                             Vector3d::UnitZ()))
          .add_joint(revolute_joint(Vector3d(0.3, 0.3, 1.0)))
          .add_rigid_link(pe)
          .build();
  EXPECT_EQ(model.node_count(), 7);
  EXPECT_EQ(model.unknown_count(), 84);
  Data data(model);
  assemble_system(model, data);
  EXPECT_EQ(data.system.rows(), 84);
  // D = 0 and C selects W_e (eqs. 8, 9).
  EXPECT_EQ((data.system.bottomRightCorner<6, 6>().cwiseAbs().maxCoeff()), 0.0);
  EXPECT_EQ(Matrix6d(data.system.block<6, 6>(78, wrench_column(model, 6))), Matrix6d::Identity());
  const Matrix6d K_dense = cartesian_stiffness(model, data, Solver::dense);
  EXPECT_TRUE(test::near_max_relative(cartesian_stiffness_fast(model), K_dense, 1e-10));
  EXPECT_EQ(numerical_rank(K_dense), 4);
}

TEST(Engine, DenseAndFastAgreeOnRandomChains) {
  std::mt19937 rng(20261215);
  double worst = 0.0;
  for (int trial = 0; trial < 300; ++trial) {
    const Model model = random_chain(rng);
    const Matrix6d K_fast = cartesian_stiffness_fast(model);
    const Matrix6d K_dense = dense(model);
    const double error = (K_fast - K_dense).cwiseAbs().maxCoeff() / K_dense.cwiseAbs().maxCoeff();
    worst = std::max(worst, error);
    // The bar; observed ~1e-13 (the dense LU of a system mixing 1 and 1e7 entries).
    // (The matcher also fails on any non-finite entry, which a maxCoeff ratio may drop.)
    ASSERT_TRUE(test::near_max_relative(K_fast, K_dense, 1e-10)) << "trial " << trial;
    // Symmetric positive semi-definite.
    EXPECT_LT((K_dense - K_dense.transpose()).cwiseAbs().maxCoeff(),
              1e-9 * K_dense.cwiseAbs().maxCoeff());
    Eigen::SelfAdjointEigenSolver<Matrix6d> eigen(K_fast);
    EXPECT_GT(eigen.eigenvalues().minCoeff(), -1e-9 * eigen.eigenvalues().maxCoeff());
  }
  std::ostringstream text;
  text << worst;
  RecordProperty("worst_relative_difference", text.str());
}

TEST(Engine, SerialFlexibleLinksGiveInverseOfSummedCompliance) {
  const Vector3d p0(0, 0, 0), p1(0.4, 0, 0), p2(0.4, 0.3, 0), p3(0.4, 0.3, 0.5);
  const Matrix6d C1 = beam_compliance(beam_of_length(0.4), p0, p1, Vector3d::UnitZ());
  const Matrix6d C2 = beam_compliance(beam_of_length(0.3), p1, p2, Vector3d::UnitZ());
  const Matrix6d C3 = beam_compliance(beam_of_length(0.5), p2, p3, Vector3d::UnitX());
  const Model model = ChainBuilder(p0)
                          .add_flexible_link(p1, C1)
                          .add_flexible_link(p2, C2)
                          .add_flexible_link(p3, C3)
                          .build();
  const Matrix6d expected =
      (transport_compliance(C1, p3 - p1) + transport_compliance(C2, p3 - p2) + C3).inverse();
  EXPECT_TRUE(test::near_max_relative(dense(model), expected, 1e-10));
  EXPECT_TRUE(test::near_max_relative(cartesian_stiffness_fast(model), expected, 1e-12));
}

TEST(Engine, SingleCantileverReproduces12EIOverL3) {
  const StraightBeam beam = beam_of_length(0.6, BeamTheory::euler_bernoulli);
  const Model model =
      ChainBuilder(Vector3d::Zero())
          .add_flexible_link(
              Vector3d(0.6, 0, 0),
              beam_compliance(beam, Vector3d::Zero(), Vector3d(0.6, 0, 0), Vector3d::UnitY()))
          .build();
  const double EI = 70e9 * beam.section.inertia_normal;
  const Matrix6d K = dense(model);
  EXPECT_NEAR(K(1, 1) / (12.0 * EI / std::pow(0.6, 3)), 1.0, 1e-10);
  EXPECT_NEAR(K(1, 5) / (-6.0 * EI / std::pow(0.6, 2)), 1.0, 1e-10);
  EXPECT_NEAR(K(5, 5) / (4.0 * EI / 0.6), 1.0, 1e-10);
}

TEST(Engine, PassiveJointsRemoveOneRankEach) {
  std::mt19937 rng(7);
  const StraightBeam beam = beam_of_length(0.3);
  for (int k = 1; k <= 5; ++k) {
    Vector3d point = Vector3d::Zero();
    ChainBuilder builder(point);
    Matrix6Xd expected_null(6, 0);
    std::vector<std::pair<Vector3d, Joint>> joints;
    for (int j = 0; j < k; ++j) {
      const Vector3d next = point + 0.3 * random_unit(rng);
      builder.add_flexible_link(next, beam_compliance(beam, point, next, random_unit(rng)));
      point = next;
      const Joint joint =
          j % 2 == 0 ? revolute_joint(random_unit(rng)) : prismatic_joint(random_unit(rng));
      builder.add_joint(joint);
      joints.emplace_back(point, joint);
    }
    const Vector3d end = point + 0.3 * random_unit(rng);
    builder.add_flexible_link(end, beam_compliance(beam, point, end, random_unit(rng)));
    const Model model = builder.build();
    for (Solver solver : {Solver::dense, Solver::fast}) {
      Data data(model);
      const Matrix6d K = cartesian_stiffness(model, data, solver);
      EXPECT_EQ(numerical_rank(K), 6 - k) << k << " joints, " << to_string(solver);
      // Null space: every joint's free twist seen at the output node.
      for (const auto& [at, joint] : joints) {
        const Vector6d twist = rigid_transfer(end - at) * joint.free_twists.col(0);
        const Vector6d wrench = K * twist;
        EXPECT_LT(wrench.norm(), 1e-8 * K.norm() * twist.norm()) << k << " joints";
      }
    }
  }
}

TEST(Engine, InvariantUnderARigidMotionOfTheStructure) {
  std::mt19937 rng(11);
  const Matrix3d R = rotation_about(Vector3d(0.2, 0.9, -0.4), 0.8);
  const Vector3d shift(0.5, -0.2, 1.0);
  const auto build = [&](bool moved) {
    const auto place = [&](const Vector3d& p) -> Vector3d { return moved ? R * p + shift : p; };
    const auto axis = [&](const Vector3d& a) -> Vector3d { return moved ? R * a : a; };
    const Vector3d p0(0, 0, 0), p1(0.3, 0.1, 0), p2(0.3, 0.4, 0.2), p3(0.0, 0.2, 0.4);
    const auto link = [&](const Vector3d& p, const Vector3d& q) {
      return beam_compliance(beam_of_length((q - p).norm()), place(p), place(q),
                             axis(Vector3d(0.1, 0.2, 1.0)));
    };
    return ChainBuilder(place(p0))
        .add_joint(revolute_joint(axis(Vector3d(0, 0, 1)), 5e3))
        .add_flexible_link(place(p1), link(p0, p1))
        .add_joint(revolute_joint(axis(Vector3d(1, 1, 0))))
        .add_flexible_link(place(p2), link(p1, p2))
        .add_joint(universal_joint(axis(Vector3d(0, 1, 0)), axis(Vector3d(1, 0, 1))))
        .add_flexible_link(place(p3), link(p2, p3))
        .build();
  };
  (void)rng;
  const Model original = build(false);
  const Model moved = build(true);
  for (Solver solver : {Solver::dense, Solver::fast}) {
    Data d1(original);
    Data d2(moved);
    const Matrix6d K = cartesian_stiffness(original, d1, solver);
    const Matrix6d K_moved = cartesian_stiffness(moved, d2, solver);
    EXPECT_TRUE(test::near_max_relative(K_moved, rotate_6x6(K, R), 1e-10)) << to_string(solver);
  }
}

TEST(Engine, ElasticJointStiffensBetweenPassiveAndWelded) {
  const Vector3d p1(0.5, 0, 0), p2(0.5, 0.4, 0);
  const StraightBeam beam = beam_of_length(0.5);
  const auto chain = [&](const Joint& joint) {
    return ChainBuilder(Vector3d::Zero())
        .add_joint(joint)
        .add_flexible_link(p1, beam_compliance(beam, Vector3d::Zero(), p1, Vector3d::UnitZ()))
        .add_flexible_link(p2, beam_compliance(beam_of_length(0.4), p1, p2, Vector3d::UnitZ()))
        .build();
  };
  const Matrix6d passive = cartesian_stiffness_fast(chain(revolute_joint(Vector3d::UnitZ())));
  const Matrix6d welded = cartesian_stiffness_fast(chain(rigid_joint()));
  const Matrix6d elastic = dense(chain(revolute_joint(Vector3d::UnitZ(), 2e3)));
  // Loewner order: passive <= elastic <= welded.
  Eigen::SelfAdjointEigenSolver<Matrix6d> more(elastic - passive), less(welded - elastic);
  EXPECT_GT(more.eigenvalues().minCoeff(), -1e-9 * elastic.norm());
  EXPECT_GT(more.eigenvalues().maxCoeff(), 1e-3 * elastic.norm() * 1e-3);
  EXPECT_GT(less.eigenvalues().minCoeff(), -1e-9 * welded.norm());
  // Limits of the spring.
  EXPECT_TRUE(test::near_max_relative(dense(chain(revolute_joint(Vector3d::UnitZ(), 1e-6))),
                                      passive, 1e-6));
  EXPECT_TRUE(
      test::near_max_relative(dense(chain(revolute_joint(Vector3d::UnitZ(), 1e14))), welded, 1e-6));
}

TEST(Engine, PlanarLFrameTextbookCase) {
  // An L-shaped planar frame, clamped at the foot of a column of height h, with a beam of length L
  // at its top; a vertical load P at the beam's tip. Unit-load (virtual work) method, e.g.
  // R. C. Hibbeler, Structural Analysis, 8th ed., Pearson 2012, section 9.5 (frames):
  //   vertical tip deflection  = P L^3 / (3 E I) + P L^2 h / (E I) + P h / (E A),
  //   horizontal tip deflection = P L h^2 / (2 E I) (toward +x, the column bent by M = P L),
  //   tip rotation             = P L^2 / (2 E I) + P L h / (E I).
  // Steel (E = 200 GPa, nu = 0.3), 100 x 100 mm solid square, h = 3 m, L = 2 m, P = 10 kN; SI.
  const double E = 200e9, h = 3.0, L = 2.0, P = 1e4;
  const Section section = rectangle_section(0.1, 0.1);
  const Material steel = make_material(E, 0.3);
  const StraightBeam column = make_straight_beam(h, section, steel, BeamTheory::euler_bernoulli);
  const StraightBeam beam = make_straight_beam(L, section, steel, BeamTheory::euler_bernoulli);
  const Vector3d foot(0, 0, 0), knee(0, 0, h), tip(L, 0, h);
  const Model model =
      ChainBuilder(foot)
          .add_flexible_link(knee, beam_compliance(column, foot, knee, Vector3d::UnitX()))
          .add_flexible_link(tip, beam_compliance(beam, knee, tip, Vector3d::UnitZ()))
          .build();
  Vector6d load = Vector6d::Zero();
  load(2) = -P;
  const double I = section.inertia_normal;
  for (Solver solver : {Solver::dense, Solver::fast}) {
    Data data(model);
    const Vector6d dt = cartesian_stiffness(model, data, solver).ldlt().solve(load);
    EXPECT_NEAR(-dt(2) / (P * L * L * L / (3 * E * I) + P * L * L * h / (E * I) +
                          P * h / (E * section.area)),
                1.0, 1e-9);
    EXPECT_NEAR(dt(0) / (P * L * h * h / (2 * E * I)), 1.0, 1e-9);
    EXPECT_NEAR(dt(4) / (P * L * L / (2 * E * I) + P * L * h / (E * I)), 1.0, 1e-9);
  }
}

TEST(Engine, ParallelChainsSumAtTheCommonPlatform) {
  // Two equal cantilevers meeting at the platform: twice one of them (eq. 10).
  const StraightBeam beam = beam_of_length(0.4);
  const Vector3d platform(0, 0, 0.4);
  const auto leg = [&](const Vector3d& foot) {
    return ChainBuilder(foot)
        .add_flexible_link(platform, beam_compliance(beam, foot, platform, Vector3d::UnitX()))
        .build();
  };
  std::vector<Model> legs{leg(Vector3d(0, 0, 0)), leg(Vector3d(0, 0, 0))};
  std::vector<Data> data{Data(legs[0]), Data(legs[1])};
  EXPECT_TRUE(test::near_max_relative(parallel_stiffness(legs, data, Solver::dense),
                                      2.0 * cartesian_stiffness_fast(legs[0]), 1e-10));
  legs.push_back(leg(Vector3d(0.1, 0, 0)));
  legs.back() = ChainBuilder(Vector3d(0.1, 0, 0))
                    .add_flexible_link(Vector3d(0.1, 0, 0.4),
                                       beam_compliance(beam, Vector3d(0.1, 0, 0),
                                                       Vector3d(0.1, 0, 0.4), Vector3d::UnitX()))
                    .build();
  data.emplace_back(legs.back());
  EXPECT_THROW(parallel_stiffness(legs, data, Solver::fast), InvalidInput);
}

TEST(Engine, ChainStateSatisfiesTheConstraints) {
  const Vector3d p1(0.3, 0, 0), p2(0.3, 0.3, 0.1);
  const Vector3d axis = Vector3d(0, 0.3, 1).normalized();
  const Model model =
      ChainBuilder(Vector3d::Zero())
          .add_joint(revolute_joint(Vector3d::UnitZ(), 3e3))
          .add_flexible_link(
              p1, beam_compliance(beam_of_length(0.3), Vector3d::Zero(), p1, Vector3d::UnitZ()))
          .add_joint(revolute_joint(axis))
          .add_flexible_link(
              p2, beam_compliance(beam_of_length((p2 - p1).norm()), p1, p2, Vector3d::UnitZ()))
          .add_rigid_link(Vector3d::Zero())
          .build();
  Data data(model);
  const Matrix6d K = cartesian_stiffness_dense(model, data);
  Vector6d dt_out;
  dt_out << 1e-4, -2e-4, 3e-4, 1e-3, 2e-3, -1e-3;
  const ChainState state = chain_state_for_output_deflection(model, data, dt_out);
  EXPECT_LT(state.deflections[0].norm(), 1e-12 * dt_out.norm());  // base, eq. (2)
  // Output wrench, eq. (7).
  EXPECT_TRUE(test::near_max_relative(state.wrenches.back(), K * dt_out, 1e-12));
  // No moment about the passive axis (between nodes 2 and 3).
  EXPECT_LT(std::abs(state.wrenches[2].tail<3>().dot(axis)), 1e-9 * state.wrenches[2].norm());
  // Equal translations across the passive joint.
  EXPECT_LT((state.deflections[2] - state.deflections[3]).head<3>().norm(), 1e-12 * dt_out.norm());
}

TEST(Engine, SingularChainsAreReportedByBothSolvers) {
  // No compliance at all: rigid link and elastic joint only.
  const Model rigid = ChainBuilder(Vector3d::Zero())
                          .add_joint(revolute_joint(Vector3d::UnitZ(), 1e3))
                          .add_rigid_link(Vector3d(0.2, 0, 0))
                          .build();
  EXPECT_THROW(cartesian_stiffness_fast(rigid), SingularConfiguration);
  EXPECT_THROW(dense(rigid), SingularConfiguration);
  // Two coaxial passive joints: an internal mobility.
  const StraightBeam beam = beam_of_length(0.2);
  const Vector3d a(0.2, 0, 0), b(0.4, 0, 0), c(0.4, 0.2, 0);
  const Model coaxial =
      ChainBuilder(Vector3d::Zero())
          .add_flexible_link(a, beam_compliance(beam, Vector3d::Zero(), a, Vector3d::UnitZ()))
          .add_joint(revolute_joint(Vector3d::UnitX()))
          .add_flexible_link(b, beam_compliance(beam, a, b, Vector3d::UnitZ()))
          .add_joint(revolute_joint(Vector3d::UnitX()))
          .add_flexible_link(c, beam_compliance(beam, b, c, Vector3d::UnitZ()))
          .build();
  EXPECT_THROW(cartesian_stiffness_fast(coaxial), SingularConfiguration);
  EXPECT_THROW(dense(coaxial), SingularConfiguration);
  // A revolute at the centre of a spherical joint adds nothing the spherical does not allow.
  const Model redundant =
      ChainBuilder(Vector3d::Zero())
          .add_flexible_link(a, beam_compliance(beam, Vector3d::Zero(), a, Vector3d::UnitZ()))
          .add_joint(spherical_joint())
          .add_joint(revolute_joint(Vector3d(0.3, 0.4, 0.5)))
          .add_flexible_link(b, beam_compliance(beam, a, b, Vector3d::UnitZ()))
          .build();
  EXPECT_THROW(cartesian_stiffness_fast(redundant), SingularConfiguration);
  EXPECT_THROW(dense(redundant), SingularConfiguration);
}

TEST(Engine, BuilderInsertsWeldsAndValidates) {
  const StraightBeam beam = beam_of_length(0.2);
  const Model model =
      ChainBuilder(Vector3d::Zero())
          .add_flexible_link(
              Vector3d(0.2, 0, 0),
              beam_compliance(beam, Vector3d::Zero(), Vector3d(0.2, 0, 0), Vector3d::UnitZ()))
          .add_rigid_link(Vector3d(0.3, 0, 0))
          .add_joint(spherical_joint())
          .build();
  // link, weld, link, joint, zero-length link.
  ASSERT_EQ(model.element_count(), 5);
  EXPECT_TRUE(std::holds_alternative<JointElement>(model.element(1).kind));
  EXPECT_EQ(std::get<JointElement>(model.element(1).kind).kind, JointKind::rigid);
  EXPECT_TRUE(std::holds_alternative<RigidLink>(model.element(4).kind));
  EXPECT_THROW(ChainBuilder(Vector3d::Zero()).build(), InvalidInput);
  EXPECT_THROW(
      ChainBuilder(Vector3d::Zero()).add_flexible_link(Vector3d::UnitX(), -Matrix6d::Identity()),
      InvalidInput);
}

}  // namespace
}  // namespace msa::engine

namespace msa::engine {
namespace {

// The chain state can only be read from a dense factorisation of the same model (issue 9, 14).
TEST(Engine, ChainStateRefusesDataThatWasNotSolved) {
  const Model model = ChainBuilder(Vector3d::Zero())
                          .add_joint(revolute_joint(Vector3d::UnitZ(), 3e3))
                          .add_flexible_link(Vector3d(0.3, 0, 0), Matrix6d::Identity() * 1e-6)
                          .build();
  const Model other = ChainBuilder(Vector3d::Zero())
                          .add_joint(revolute_joint(Vector3d::UnitZ(), 3e3))
                          .add_flexible_link(Vector3d(0.3, 0, 0), Matrix6d::Identity() * 1e-6)
                          .build();
  Data data(model);
  const Vector6d dt = Vector6d::Constant(1e-4);
  EXPECT_THROW(chain_state_for_output_deflection(model, data, dt), std::logic_error);
  cartesian_stiffness_fast(model);  // needs no buffers: still nothing to read
  EXPECT_THROW(chain_state_for_output_deflection(model, data, dt), std::logic_error);
  cartesian_stiffness_dense(model, data);
  EXPECT_NO_THROW(chain_state_for_output_deflection(model, data, dt));
  EXPECT_THROW(chain_state_for_output_deflection(other, data, dt), std::logic_error);
  assemble_system(model, data);  // overwrites the factorisation's input
  EXPECT_THROW(chain_state_for_output_deflection(model, data, dt), std::logic_error);
}

// The singularity verdict (M27): exact rank deficiencies of any dimension are found whatever the
// units, the frame and the scale; a well-conditioned K is not; non-finite entries are singular.
TEST(Engine, SingularStiffnessTestIsUnitAndFrameInvariant) {
  std::mt19937 rng(5);
  std::normal_distribution<double> normal;
  int singular_found = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const int rank = 1 + trial % 6;            // 1..6
    const int columns = rank < 6 ? rank : 12;  // full rank: 12 columns keep it well conditioned
    Eigen::Matrix<double, 6, Eigen::Dynamic> G(6, columns);
    for (int k = 0; k < 6 * columns; ++k) {
      G.data()[k] = normal(rng);
    }
    // Mixed units: translations in N/m ~ 1e5, rotations in N m/rad ~ 10.
    const Vector6d units = (Vector6d() << 300, 300, 300, 3, 3, 3).finished();
    Matrix6d K = units.asDiagonal() * (G * G.transpose()) * units.asDiagonal();
    K = 0.5 * (K + K.transpose());
    const bool expected_singular = rank < 6;
    ASSERT_EQ(is_singular_stiffness(K), expected_singular) << "rank " << rank;
    // Another length unit: T K T with T = diag(1e-3 I, I) scales K_tt, K_tr, not K_rr.
    Vector6d mm;
    mm << 1e-3, 1e-3, 1e-3, 1, 1, 1;
    EXPECT_EQ(is_singular_stiffness(mm.asDiagonal() * K * mm.asDiagonal()), expected_singular);
    // A rotated frame: K' = Ad K Ad^T with the block rotation.
    // (The axis drawn before the angle, in sequence: the order GCC evaluated them in.)
    const Vector3d axis = test::draw_three(normal, rng).normalized();
    const double turn = normal(rng);
    const Matrix3d R = Eigen::AngleAxisd(turn, axis).toRotationMatrix();
    Matrix6d T = Matrix6d::Zero();
    T.topLeftCorner<3, 3>() = R;
    T.bottomRightCorner<3, 3>() = R;
    EXPECT_EQ(is_singular_stiffness(T * K * T.transpose()), expected_singular);
    EXPECT_EQ(is_singular_stiffness(1e-200 * K), expected_singular);
    singular_found += expected_singular ? 1 : 0;
  }
  EXPECT_EQ(singular_found, 250);
  Matrix6d K = Matrix6d::Identity();
  K(3, 3) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_TRUE(is_singular_stiffness(K));
  K(3, 3) = std::numeric_limits<double>::infinity();
  EXPECT_TRUE(is_singular_stiffness(K));
  // The case that fooled an equilibration by the diagonal: a stiffness of rounding size (1e-31
  // beside 1e3) in one direction (examples/middle-actuated.yaml at home).
  K = Matrix6d::Identity() * 1e5;
  K.bottomRightCorner<3, 3>() = Matrix3d::Identity() * 1.5e3;
  K(5, 5) = 8.6e-31;
  EXPECT_TRUE(is_singular_stiffness(K));
  // A null vector whose last entry is small (1e-4): an unpivoted factorisation inflates its last
  // pivot by 1 / 1e-8 and would miss the singularity (found in review).
  for (int trial = 0; trial < 50; ++trial) {
    Vector6d null;
    null << normal(rng), normal(rng), normal(rng), normal(rng), 1.0, 1e-4;
    null.normalize();
    // K = Q diag(0, 1..) Q^T with the first column of Q along `null`.
    Eigen::HouseholderQR<Matrix6d> qr(
        (Matrix6d() << null, Matrix6d::Random().rightCols<5>()).finished());
    const Matrix6d Q = qr.householderQ();
    Vector6d eigenvalues;
    eigenvalues << 1e-16, 1, 2, 3, 4, 5;
    const Matrix6d S = Q * eigenvalues.asDiagonal() * Q.transpose();
    EXPECT_TRUE(is_singular_stiffness(0.5 * (S + S.transpose()))) << trial;
    eigenvalues(0) = 1e-3;  // well inside: not singular
    const Matrix6d W = Q * eigenvalues.asDiagonal() * Q.transpose();
    EXPECT_FALSE(is_singular_stiffness(0.5 * (W + W.transpose()))) << trial;
  }
}

}  // namespace
}  // namespace msa::engine
