// The CalculiX model (M25): deck structure, the .dat reader, and a real ccx run against MSA.
#include "msa/fea/calculix.hpp"
#include "msa/constants.hpp"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <map>
#include <sstream>

#include <nlohmann/json.hpp>

#include "msa/engine/nonlinear.hpp"
#include "msa/io/design_yaml.hpp"
#include "msa/io/planar_design_yaml.hpp"
#include "msa/planar/stiffness.hpp"
#include "msa/spatial.hpp"
#include "msa/spm/robot_structure.hpp"
#include "msa/spm/stiffness.hpp"
#include "support/cli_runner.hpp"

namespace msa::fea {
namespace {
spm::Design example(const std::string& name) {
  return io::load_design(std::string(MSA_SOURCE_DIR) + "/examples/" + name + ".yaml");
}

TEST(Calculix, DeckHasTheExpectedStructure) {
  const spm::Design design = example("agile-eye");
  MeshOptions mesh;
  mesh.elements_along = 10;
  const Deck deck = calculix_deck(design, Matrix3d::Identity(), {1, 1, 1}, mesh);
  // 6 links x 10 x 2 x 2 solids + 3 springs.
  EXPECT_EQ(deck.elements, 6 * 40 + 3);
  // Per link: corner and mid-edge nodes of a 20 x 4 x 4 grid with at most one odd index.
  int per_link = 0;
  for (int i = 0; i <= 20; ++i) {
    for (int j = 0; j <= 4; ++j) {
      for (int k = 0; k <= 4; ++k) {
        per_link += (i % 2) + (j % 2) + (k % 2) <= 1 ? 1 : 0;
      }
    }
  }
  // + platform 2, per leg 4 rigid bodies x 2 and 2 spring nodes.
  EXPECT_EQ(deck.nodes, 6 * per_link + 2 + 3 * (8 + 2));
  for (const char* keyword : {"*RIGID BODY", "*EQUATION", "TYPE=C3D20R", "TYPE=SPRINGA", "*STEP"}) {
    EXPECT_NE(deck.text.find(keyword), std::string::npos) << keyword;
  }
  std::size_t steps = 0;
  for (std::size_t at = deck.text.find("*STEP"); at != std::string::npos;
       at = deck.text.find("*STEP", at + 1)) {
    ++steps;
  }
  EXPECT_EQ(steps, 6u);
  spm::Design tube = example("middle-actuated");
  EXPECT_THROW(calculix_deck(tube, Matrix3d::Identity(), {1, 1, 1}, mesh), InvalidInput);
}

// The default mesh: one element per 3 deg of arc along each link (at least 8), 2 x 2 across.
// The Agile Eye's arcs are 90 deg: exactly 30 each (a rounding in the step, e.g. a truncated pi,
// would make it 31); non-symmetric's 50 and 75 deg arcs: ceil(16.7) = 17 and exactly 25.
TEST(Calculix, DefaultMeshHasOneElementPerThreeDegrees) {
  EXPECT_EQ(
      calculix_deck(example("agile-eye"), Matrix3d::Identity(), {1, 1, 1}, MeshOptions{}).elements,
      6 * 30 * 4 + 3);
  const spm::Design design = example("non-symmetric");
  const auto along = [](double arc) {
    return static_cast<int>(std::ceil(arc / (3 * kDegree) - 1e-9));
  };
  EXPECT_EQ(calculix_deck(design, Matrix3d::Identity(), {1, 1, 1}, MeshOptions{}).elements,
            3 * 4 * (along(design.alpha1) + along(design.alpha2)) + 3);
}

TEST(Calculix, ReadsTheSixLoadCases) {
  std::string dat;
  for (int step = 0; step < 6; ++step) {
    dat += " displacements (vx,vy,vz) for set NPLATFORM and time  0.1000000E+01\n\n";
    dat += "         1  " + std::to_string(step + 1) + ".0E-03  2.0E-03  3.0E-03\n";
    dat += "         2  4.0E-03  5.0E-03  " + std::to_string(step + 6) + ".0E-03\n";
  }
  const Matrix6d C = compliance_from_dat(dat, 1, 2);
  EXPECT_DOUBLE_EQ(C(0, 3), 4.0e-3);
  EXPECT_DOUBLE_EQ(C(5, 5), 11.0e-3);
  EXPECT_DOUBLE_EQ(C(4, 0), 5.0e-3);
  EXPECT_THROW(compliance_from_dat(dat.substr(0, dat.size() / 2), 1, 2), std::runtime_error);
}

TEST(Calculix, SolidModelAgreesWithMsaWithinFivePercent) {
  // The bar: block eigenvalues within 5 % of MSA (timoshenko). Measured at the default
  // mesh: Agile Eye +3.2 to +4.7 %, the non-symmetric design +2.7 to +3.6 %; the solid model is
  // stiffer, as expected: its link end faces are rigid (no warping, no section deformation at the
  // joints) where the beam theory has free warping along the whole arc.
  for (const char* name : {"agile-eye", "non-symmetric"}) {
    const spm::Design design = example(name);
    const Matrix3d Q = spm::orientation_from_zyx(10 * kDegree, 5 * kDegree, -5 * kDegree);
    const Matrix6d msa = spm::robot_stiffness(design, Q, {1, 1, 1}, engine::Solver::dense).K;
    const FeaResult fea =
        run_calculix(calculix_deck(design, Q, {1, 1, 1}, MeshOptions{}), test::scratch_directory());
    for (bool rotational : {false, true}) {
      const auto block = [&](const Matrix6d& K) {
        return Eigen::SelfAdjointEigenSolver<Matrix3d>(rotational
                                                           ? Matrix3d(K.bottomRightCorner<3, 3>())
                                                           : Matrix3d(K.topLeftCorner<3, 3>()),
                                                       Eigen::EigenvaluesOnly)
            .eigenvalues();
      };
      const Vector3d difference = (block(fea.K) - block(msa)).array() / block(msa).array();
      for (int k = 0; k < 3; ++k) {
        EXPECT_LT(std::abs(difference(k)), 0.05) << name << (rotational ? " rot " : " trans ") << k;
        EXPECT_GT(difference(k), 0.0) << name;
      }
    }
  }
}

TEST(Calculix, ElasticPlatformAgreesWithMsaWithinFivePercent) {
  // The spokes as solids (M34) against MSA's Timoshenko spokes, the bar of the rigid platform
  // (docs/validation.md: wrist-rehab +1 %). The elastic platform must be modelled, not merely
  // tolerated: the gap to the rigid platform's K_C is well above the agreement.
  const spm::Design design = example("wrist-rehab-elastic-platform");
  const spm::Design rigid = example("wrist-rehab");
  const Matrix3d Q = spm::orientation_from_zyx(10 * kDegree, 5 * kDegree, -5 * kDegree);
  const spm::WorkingMode mode = spm::default_mode(design);
  const Matrix6d msa = spm::robot_stiffness(design, Q, mode, engine::Solver::dense).K;
  const Matrix6d msa_rigid = spm::robot_stiffness(rigid, Q, mode, engine::Solver::dense).K;
  const Deck deck = calculix_deck(design, Q, mode, MeshOptions{});
  EXPECT_NE(deck.text.find("ELSET=EPLATFORM"), std::string::npos);
  const FeaResult fea = run_calculix(deck, test::scratch_directory());
  const auto block = [](const Matrix6d& K, bool rotational) {
    return Eigen::SelfAdjointEigenSolver<Matrix3d>(rotational
                                                       ? Matrix3d(K.bottomRightCorner<3, 3>())
                                                       : Matrix3d(K.topLeftCorner<3, 3>()),
                                                   Eigen::EigenvaluesOnly)
        .eigenvalues();
  };
  double platform_effect = 0.0;
  for (bool rotational : {false, true}) {
    const Vector3d difference = (block(fea.K, rotational) - block(msa, rotational)).array() /
                                block(msa, rotational).array();
    const Vector3d effect = (block(msa_rigid, rotational) - block(msa, rotational)).array() /
                            block(msa, rotational).array();
    platform_effect = std::max(platform_effect, effect.cwiseAbs().maxCoeff());
    for (int k = 0; k < 3; ++k) {
      EXPECT_LT(std::abs(difference(k)), 0.05) << (rotational ? " rot " : " trans ") << k;
    }
  }
  EXPECT_GT(platform_effect, 0.10);
}

// The planar 3-RRR robot (issue: "CalculiX for one pose"): straight solid bars between the
// joints against MSA's Timoshenko beams, on the bar of the spherical robot (block eigenvalues
// within 5 %). Its stocky links (400 mm long, 40 x 60 mm) make the end faces' rigidity and the
// shear matter more than on the spherical links. The check must see the links: with rigid links
// the in-plane stiffness would be the actuators' alone (J^T k J), far above K_C.
TEST(Calculix, PlanarRobotAgreesWithMsaWithinFivePercent) {
  const planar::Design design =
      io::load_planar_design(std::string(MSA_SOURCE_DIR) + "/examples/planar-3rrr.yaml");
  const planar::Pose pose(0.01, -0.005, 5.0 * kDegree);
  const planar::RobotStiffness msa =
      planar::robot_stiffness(design, pose, design.working_mode, engine::Solver::dense);
  const Deck deck = calculix_deck(design, pose, design.working_mode, MeshOptions{});
  const FeaResult fea = run_calculix(deck, test::scratch_directory(), "planar");
  RecordProperty("elements", deck.elements);
  const auto eigenvalues = [](const Matrix3d& K) {
    return Eigen::SelfAdjointEigenSolver<Matrix3d>(K, Eigen::EigenvaluesOnly).eigenvalues();
  };
  for (bool in_plane : {true, false}) {
    const auto block = [&](const Matrix6d& K) {
      return eigenvalues(in_plane ? planar::in_plane_block(K) : planar::out_of_plane_block(K));
    };
    const Vector3d difference = (block(fea.K) - block(msa.K)).array() / block(msa.K).array();
    std::ostringstream text;
    text << difference.transpose();
    RecordProperty(in_plane ? "in_plane_differences" : "out_of_plane_differences", text.str());
    for (int k = 0; k < 3; ++k) {
      EXPECT_LT(std::abs(difference(k)), 0.05)
          << (in_plane ? "in plane " : "out of plane ") << k << ": " << difference.transpose();
    }
  }
  const Vector3d rigid_links = eigenvalues(planar::actuator_only_stiffness(design, pose, msa.ik));
  const Vector3d links_effect =
      (rigid_links - eigenvalues(planar::in_plane_block(msa.K))).array() / rigid_links.array();
  RecordProperty("links_effect_percent",
                 static_cast<int>(100 * links_effect.cwiseAbs().maxCoeff()));
  EXPECT_GT(links_effect.cwiseAbs().maxCoeff(), 0.10);
}

TEST(Calculix, CommandLine) {
  const auto dir = test::scratch_directory();
  const test::RunResult r = test::run_program(
      MSA_CLI_PATH,
      "fea " + test::quoted(std::string(MSA_SOURCE_DIR) + "/examples/agile-eye.yaml") +
          " --orientation 0,0,0 --elements-along 8 --elements-across 1 --json --out " +
          test::quoted((dir / "run").string()),
      dir);
  ASSERT_EQ(r.status, 0) << r.err;
  for (const char* key : {"\"K_fea\"", "\"K_msa\"", "\"difference\"", "\"deck\""}) {
    EXPECT_NE(r.out.find(key), std::string::npos) << key;
  }
  EXPECT_TRUE(std::filesystem::exists(dir / "run" / "spm.inp"));
  // The deformed shape under a user wrench: a seventh step writing the .frd.
  const test::RunResult shaped = test::run_program(
      MSA_CLI_PATH,
      "fea " + test::quoted(std::string(MSA_SOURCE_DIR) + "/examples/wrist-rehab.yaml") +
          " --orientation 0,0,0 --elements-along 8 --elements-across 1 --wrench 0,0,-10,0,0,0 "
          "--out " +
          test::quoted((dir / "shape").string()),
      dir);
  ASSERT_EQ(shaped.status, 0) << shaped.err;
  const std::string inp = test::read_text(dir / "shape" / "spm.inp");
  EXPECT_NE(inp.find("-1.00000000000e+01"), std::string::npos);
  EXPECT_GT(std::filesystem::file_size(dir / "shape" / "spm.frd"), 10000u);
  const std::string line = test::expect_one_line_error(
      test::run_program(
          MSA_CLI_PATH,
          "fea " + test::quoted(std::string(MSA_SOURCE_DIR) + "/examples/middle-actuated.yaml") +
              " --orientation 0,0,0 --out " + test::quoted((dir / "x").string()),
          dir),
      2);
  EXPECT_NE(line.find("rectangle"), std::string::npos) << line;
}

// The last step's displacements of a .frd (CalculiX's ASCII results: "-1" records of a node
// number, I10, and three E12.5 values after the DISP header), by node.
std::map<int, Vector3d> last_displacements(const std::filesystem::path& frd) {
  std::istringstream in(test::read_text(frd));
  std::map<int, Vector3d> out;
  bool disp = false;
  for (std::string line; std::getline(in, line);) {
    if (line.rfind(" -4  DISP", 0) == 0) {
      disp = true;
      out.clear();
    } else if (line.rfind(" -4", 0) == 0 || line.rfind(" -3", 0) == 0) {
      disp = false;
    } else if (disp && line.rfind(" -1", 0) == 0 && line.size() >= 49) {
      out[std::stoi(line.substr(3, 10))] =
          Vector3d(std::stod(line.substr(13, 12)), std::stod(line.substr(25, 12)),
                   std::stod(line.substr(37, 12)));
    }
  }
  return out;
}

// fea --wrench-frame platform at a turned pose: the deformed shape under the wrench in platform
// axes is CalculiX's shape under the base-frame wrench (Q F; Q M) computed here, and the JSON
// says both. A coarse mesh (4 elements along, 1 across: 0.6 s of ccx a run).
TEST(Calculix, APlatformFrameWrenchIsTheBaseFrameWrenchRotated) {
  const auto dir = test::scratch_directory();
  const Matrix3d Q = spm::orientation_from_zyx(20 * kDegree, -15 * kDegree, 10 * kDegree);
  const Vector3d F(1.0, -2.0, -10.0), M(0.3, 0.5, -0.2);
  Vector6d platform, base;
  platform << F, M;
  base << Q * F, Q * M;
  const auto text = [](const Vector6d& w) {
    std::ostringstream out;
    out << std::setprecision(17);
    for (int k = 0; k < 6; ++k) {
      out << (k > 0 ? "," : "") << w(k);
    }
    return out.str();
  };
  const auto command = [&](const std::string& name, const std::string& load) {
    return test::run_program(
        MSA_CLI_PATH,
        "fea " + test::quoted(std::string(MSA_SOURCE_DIR) + "/examples/wrist-rehab.yaml") +
            " --orientation 20,-15,10 --elements-along 4 --elements-across 1 --json --out " +
            test::quoted((dir / name).string()) + " " + load,
        dir);
  };
  const test::RunResult first =
      command("platform", "--wrench-frame platform --wrench " + text(platform));
  if (first.status == 4 && first.err.find("ccx") != std::string::npos) {
    GTEST_SKIP() << "CalculiX (ccx) is not installed: " << first.err;
  }
  ASSERT_EQ(first.status, 0) << first.err;
  const test::RunResult second = command("base", "--wrench " + text(base));
  ASSERT_EQ(second.status, 0) << second.err;
  const nlohmann::json p = nlohmann::json::parse(first.out), b = nlohmann::json::parse(second.out);
  EXPECT_EQ(p.at("wrench_frame"), "platform");
  EXPECT_EQ(b.at("wrench_frame"), "base");
  Vector6d applied;
  for (int k = 0; k < 6; ++k) {
    applied(k) = p.at("wrench_base").at(k).get<double>();
  }
  EXPECT_LT((applied - base).norm(), 1e-14 * base.norm());
  const std::map<int, Vector3d> up = last_displacements(dir / "platform" / "spm.frd");
  const std::map<int, Vector3d> ub = last_displacements(dir / "base" / "spm.frd");
  ASSERT_EQ(up.size(), ub.size());
  ASSERT_GT(up.size(), 100u);
  double largest = 0.0, difference = 0.0;
  for (const auto& [node, u] : ub) {
    largest = std::max(largest, u.cwiseAbs().maxCoeff());
    difference = std::max(difference, (up.at(node) - u).cwiseAbs().maxCoeff());
  }
  // The .frd prints 6 significant digits (half a unit of the 6th: 5e-6 of the largest value);
  // the two decks' loads agree to their 12 printed digits, the direct solves to rounding.
  EXPECT_GT(largest, 1e-3);  // a shape, not zeros (its largest component is 21 mm here)
  EXPECT_LE(difference, 1e-5 * largest) << difference << " m of " << largest << " m";
  // The frame matters: the unrotated numbers in base axes are another load (38 % of it away).
  EXPECT_GT((platform - base).norm(), 0.3 * base.norm());
  std::filesystem::remove_all(dir);
}

// The output directory as one transaction: the staging directory is inside it, removed with its
// files when not committed (and the directory with it when the run created it); commit() moves
// every staged file over the previous ones.
TEST(Calculix, RunDirectoryIsOneTransaction) {
  const auto dir = test::scratch_directory();
  const auto write = [](const std::filesystem::path& path, const std::string& text) {
    std::ofstream(path, std::ios::binary) << text;
  };
  {
    const RunDirectory run(dir / "new" / "out");
    EXPECT_EQ(run.staging().parent_path(), dir / "new" / "out");
    write(run.staging() / "spm.dat", "staged");
  }
  EXPECT_FALSE(std::filesystem::exists(dir / "new"));
  write(dir / "spm.dat", "old");
  write(dir / "spm.inp", "old deck");
  write(dir / "notes.txt", "kept");
  {
    RunDirectory run(dir);
    write(run.staging() / "spm.dat", "new");
    write(run.staging() / "spm.inp", "new deck");
    write(run.staging() / "spooles.out", "new solver log");
    EXPECT_EQ(test::read_text(dir / "spm.dat"), "old");
    run.commit();
  }
  EXPECT_EQ(test::read_text(dir / "spm.dat"), "new");
  EXPECT_EQ(test::read_text(dir / "spm.inp"), "new deck");
  EXPECT_EQ(test::read_text(dir / "spooles.out"), "new solver log");
  EXPECT_EQ(test::read_text(dir / "notes.txt"), "kept");
  std::size_t entries = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    EXPECT_FALSE(entry.is_directory()) << entry.path() << " left";
    ++entries;
  }
  EXPECT_EQ(entries, 4u);
  std::filesystem::remove_all(dir);
}

// The large-deflection deck (M48): exact joints as tied points (no *EQUATION on rotation nodes,
// whose rotation vectors do not compose linearly), a lever spring per actuator, one NLGEOM step.
TEST(CalculixLargeDeflection, DeckKeepsTheJointsExact) {
  const spm::Design design = example("wrist-rehab");
  MeshOptions mesh;
  mesh.elements_along = 10;
  LargeDeflectionLoad load;
  load.force = Vector3d(8.0, 0.0, 0.0);
  load.point = design.tool_point;
  load.load_factors = {0.25, 1.0};
  const Deck deck =
      calculix_large_deflection_deck(design, Matrix3d::Identity(), {1, 1, 1}, mesh, load);
  // Equations only for the translations of joint 3-4's reference nodes (3 per leg; the other
  // joints' points are tied by springs): none on rotation nodes.
  std::size_t equations = 0;
  for (std::size_t at = deck.text.find("*EQUATION"); at != std::string::npos;
       at = deck.text.find("*EQUATION", at + 1)) {
    ++equations;
  }
  EXPECT_EQ(equations, 3u * 3u);
  for (const char* keyword : {"*STEP, NLGEOM", "TYPE=SPRING2", "TYPE=SPRING1", "TYPE=SPRINGA",
                              "TIME POINTS=TLEVELS", "NSET=NPLATFORMBODY"}) {
    EXPECT_NE(deck.text.find(keyword), std::string::npos) << keyword;
  }
  // The load point, O and three frame points are printed; the load point is the handle.
  ASSERT_EQ(deck.point_nodes.size(), 5u);
  EXPECT_LT((deck.load_point - design.tool_point).norm(), 1e-15);
  load.load_factors = {1.0, 0.5};
  EXPECT_THROW(calculix_large_deflection_deck(design, Matrix3d::Identity(), {1, 1, 1}, mesh, load),
               InvalidInput);
}

// The reader: a known rigid motion of the platform (30 deg about a skew axis and a translation)
// printed with CalculiX's seven digits gives back the load point's displacement and the rotation
// vector to that precision.
TEST(CalculixLargeDeflection, ReadsThePlatformsRotationFromItsPoints) {
  Deck deck;
  deck.point_nodes = {7, 1, 20, 21, 22};
  deck.load_point = Vector3d(0.01, 0.02, 0.08);
  deck.frame_axes = spm::orientation_from_zyx(0.3, -0.2, 0.1);
  deck.frame_radius = 0.15;
  deck.load_factors = {0.5, 1.0};
  const Vector3d phi = (kPi / 6.0) * Vector3d(1.0, -2.0, 0.5).normalized();
  const Matrix3d R = Eigen::AngleAxisd(phi.norm(), phi.normalized()).toRotationMatrix();
  const Vector3d shift(1e-3, -2e-3, 0.5e-3);
  std::vector<Vector3d> rest{deck.load_point, Vector3d::Zero()};
  for (int k = 0; k < 3; ++k) {
    rest.push_back(deck.frame_radius * deck.frame_axes.col(k));
  }
  std::string dat;
  for (const double time : {0.25, 1.0}) {  // 0.25 is not a printed factor: skipped
    char line[160];
    std::snprintf(line, sizeof(line),
                  " displacements (vx,vy,vz) for set NPOINTS and time  %.7E\n\n", time);
    dat += line;
    for (std::size_t k = 0; k < rest.size(); ++k) {
      const Vector3d u = time * shift + (R - Matrix3d::Identity()) * rest[k];
      std::snprintf(line, sizeof(line), "%10d %13.6E %13.6E %13.6E\n", deck.point_nodes[k], u.x(),
                    u.y(), u.z());
      dat += line;
    }
  }
  const std::vector<FeaLoadLevel> levels = large_deflection_from_dat(dat, deck);
  ASSERT_EQ(levels.size(), 1u);
  EXPECT_EQ(levels[0].load_factor, 1.0);
  const Vector3d expected = shift + (R - Matrix3d::Identity()) * deck.load_point;
  // Seven digits of displacements of about 0.05 m: 5e-9 m each; over 0.15 m, 1e-7 rad.
  EXPECT_LT((levels[0].deflection.head<3>() - expected).norm(), 3e-8);
  EXPECT_LT((levels[0].deflection.tail<3>() - phi).norm(), 1e-6);
  // A missing node is an error, not a zero.
  const std::size_t last = dat.rfind("        22");
  EXPECT_THROW(large_deflection_from_dat(dat.substr(0, last), deck), std::runtime_error);
}

// One quick case of `fea --nonlinear` (docs/validation.md has the table): the default design
// pushed sideways at its handle by the force that deflects it by 20 % of the link radius in the
// linear model. Both MSA models agree with CalculiX NLGEOM at 1 % of the radius (the linear
// validation's +1.0 % of wrist-rehab, +1.4 % on this coarse mesh of 10 elements per link: bound
// 2.5 %); at 20 % only the large-displacement model still does, the linear one is 10 % off.
TEST(CalculixLargeDeflection, AgreesWithTheLargeDisplacementModel) {
  const spm::Design design = example("wrist-rehab");
  const Matrix3d Q = Matrix3d::Identity();
  MeshOptions mesh;
  mesh.elements_along = 10;
  LargeDeflectionLoad load;
  load.force = Vector3d(8.0, 0.0, 0.0);
  load.point = design.tool_point;
  // Under the sanitizers (MSA_SANITIZED: each MSA path of 4 arcs per link ~20 s) the 20 % level
  // only.
  const bool sanitized = std::getenv("MSA_SANITIZED") != nullptr;
  load.load_factors = sanitized ? std::vector<double>{1.0} : std::vector<double>{0.05, 1.0};
  const FeaLargeDeflection fea = run_calculix_large_deflection(
      calculix_large_deflection_deck(design, Q, {1, 1, 1}, mesh, load), test::scratch_directory());
  ASSERT_TRUE(fea.complete) << fea.message;
  ASSERT_EQ(fea.levels.size(), load.load_factors.size());
  const spm::RobotStiffness msa = spm::robot_stiffness(design, Q, {1, 1, 1}, engine::Solver::dense);
  const Matrix6d K_point = transport_stiffness(msa.K, Q * load.point);
  spm::RobotStructureOptions options;
  options.link_segments = 4;
  options.output_point = load.point;
  const engine::Structure structure = spm::robot_structure(design, Q, msa.theta, options);
  const auto relative = [](const Vector6d& a, const Vector6d& b, int at) {
    return (a.segment<3>(at) - b.segment<3>(at)).norm() / b.segment<3>(at).norm();
  };
  for (const FeaLoadLevel& level : fea.levels) {
    Vector6d wrench = Vector6d::Zero();
    wrench.head<3>() = level.load_factor * load.force;
    const engine::NonlinearSolution nonlinear = engine::solve_nonlinear(structure, wrench);
    ASSERT_EQ(nonlinear.status, engine::NonlinearStatus::converged) << nonlinear.message;
    const Vector6d linear = spm::platform_deflection(K_point, wrench);
    for (int at : {0, 3}) {
      EXPECT_LT(relative(nonlinear.output_deflection, level.deflection, at), 0.025)
          << level.load_factor;
      if (level.load_factor < 0.1) {
        EXPECT_LT(relative(linear, level.deflection, at), 0.025);
      } else {
        EXPECT_GT(relative(linear, level.deflection, at), 0.08);
      }
    }
  }
}

}  // namespace
}  // namespace msa::fea
