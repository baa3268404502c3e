// The validation report (docs/validation.md): for the example designs at several poses, the MSA
// model against the VJM model, the whole-mechanism frame model and CalculiX, with a mesh
// convergence study. `make validate` regenerates docs/validation.md; `--quick` (run by ctest) does
// one design and one pose on a coarse mesh; `--large-deflection-only` prints only the section of
// large deflections (its ccx runs are most of the report's time), to splice into the report.
#include <unistd.h>
#include <Eigen/Eigenvalues>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <limits>
#include <optional>
#include <string>

#include "msa/constants.hpp"
#include "msa/engine/nonlinear.hpp"
#include "msa/fea/calculix.hpp"
#include "msa/io/design_yaml.hpp"
#include "msa/io/planar_design_yaml.hpp"
#include "msa/planar/stiffness.hpp"
#include "msa/spatial.hpp"
#include "msa/spm/robot_structure.hpp"
#include "msa/spm/vjm.hpp"
#include "support/mechanism_frame_model.hpp"

namespace {

using namespace msa;
// Infinite when either holds a non-finite entry (maxCoeff may drop a NaN).
double max_relative(const Matrix6d& a, const Matrix6d& b) {
  if (!a.allFinite() || !b.allFinite()) {
    return std::numeric_limits<double>::infinity();
  }
  return (a - b).cwiseAbs().maxCoeff() / b.cwiseAbs().maxCoeff();
}

// Relative differences (%) of the block eigenvalues of `a` against `b`.
Vector3d eigen_differences(const Matrix6d& a, const Matrix6d& b, bool rotational) {
  const auto eig = [&](const Matrix6d& K) {
    return Eigen::SelfAdjointEigenSolver<Matrix3d>(rotational
                                                       ? Matrix3d(K.bottomRightCorner<3, 3>())
                                                       : Matrix3d(K.topLeftCorner<3, 3>()),
                                                   Eigen::EigenvaluesOnly)
        .eigenvalues();
  };
  return 100.0 * (eig(a) - eig(b)).array() / eig(b).array();
}

std::string range_text(const Vector3d& d) {
  char text[64];
  std::snprintf(text, sizeof(text), "%+.2f .. %+.2f", d.minCoeff(), d.maxCoeff());
  return text;
}

// The report is also a test: each comparison has a bound, and a run that breaks one exits 1
// naming it (ctest runs --quick). Bounds, with their reasons:
//  - VJM: the same beam model by other algebra, so rounding only: 1e-12.
//  - frame model, 64 chords per link: its discretisation error, N^-2, measured 6.5e-5..1.9e-4
//    on the examples (docs/validation.md); 5e-4 leaves a margin of 2.5 and still catches a wrong
//    compliance entry (which moves K by percents).
//  - CalculiX: solid links are 1..5 % stiffer than beams (rigid joint faces, no warping;
//    docs/validation.md "Why they differ"); any eigenvalue outside [-1, +6] % on the default mesh,
//    or outside [-3, +15] % on the quick coarse mesh (8 along, 1 x 1 across: its under-integrated
//    elements are softer, measured +0.5..+7 %), means the models disagree.
int failures = 0;
void check(bool ok, const std::string& what) {
  if (!ok) {
    std::fprintf(stderr, "msa_validate: FAILED: %s\n", what.c_str());
    ++failures;
  }
}

}  // namespace

// Large deflections (M48): CalculiX NLGEOM against the large-displacement MSA model (4 arcs per
// link) and the linear one, for a force at a point of the platform whose linear deflection there
// is 20 % of the distal link's radius, at 1 to 20 % of it. Rows to stdout, the differences to
// `csv` for the plot (tools/plot_large_deflection.py).
struct LargeDeflectionCase {
  std::string design;
  Vector3d zyx;         // deg
  Vector3d direction;   // of the force, platform frame
  bool at_tool = true;  // at the design's tool point, else at O
  std::string label;
};

void large_deflection_rows(const std::string& examples, const fea::MeshOptions& mesh,
                           const std::filesystem::path& scratch, std::FILE* csv) {
  const std::vector<LargeDeflectionCase> cases{
      {"wrist-rehab", {0, 0, 0}, {1, 0, 0}, true, "sideways at home"},
      {"wrist-rehab", {20, -15, 10}, {0, 0, 1}, true, "along the platform axis"},
      {"agile-eye", {10, 5, -5}, {1, 0, 0}, false, "sideways at O"}};
  const std::vector<double> factors{0.05, 0.1, 0.25, 0.5, 0.75, 1.0};
  for (const LargeDeflectionCase& c : cases) {
    const spm::Design design = io::load_design(examples + c.design + ".yaml");
    const Matrix3d Q =
        spm::orientation_from_zyx(c.zyx(0) * kDegree, c.zyx(1) * kDegree, c.zyx(2) * kDegree);
    const spm::WorkingMode mode = spm::default_mode(design);
    const spm::RobotStiffness msa = spm::robot_stiffness(design, Q, mode, engine::Solver::dense);
    const Vector3d point = c.at_tool ? design.tool_point : Vector3d::Zero();
    const Matrix6d K_point = transport_stiffness(msa.K, Q * point);
    Vector6d unit = Vector6d::Zero();
    unit.head<3>() = Q * c.direction;
    const double radius = design.distal.radius;
    const double force = 0.2 * radius / spm::platform_deflection(K_point, unit).head<3>().norm();
    fea::LargeDeflectionLoad load;
    load.force = force * unit.head<3>();
    load.point = point;
    load.load_factors = factors;
    const fea::FeaLargeDeflection fea = fea::run_calculix_large_deflection(
        fea::calculix_large_deflection_deck(design, Q, mode, mesh, load), scratch);
    std::fprintf(stderr, "ccx NLGEOM: %s %s in %.1f s\n", c.design.c_str(), c.label.c_str(),
                 fea.seconds);
    const std::string where = c.design + " " + c.label;
    check(fea.complete, "CalculiX NLGEOM short of the full load, " + where + ": " + fea.message);
    spm::RobotStructureOptions options;
    options.link_segments = 4;
    options.output_point = point;
    const engine::Structure structure = spm::robot_structure(design, Q, msa.theta, options);
    double top_nonlinear = 0.0, top_linear = 0.0;
    for (const fea::FeaLoadLevel& level : fea.levels) {
      const Vector6d wrench = level.load_factor * force * unit;
      const engine::NonlinearSolution nonlinear = engine::solve_nonlinear(structure, wrench);
      check(nonlinear.status == engine::NonlinearStatus::converged,
            "the large-displacement model short of the load, " + where + ": " + nonlinear.message);
      const Vector6d linear = spm::platform_deflection(K_point, wrench);
      // Both named differences (engine::relative_difference), in %: d of the vectors (direction
      // and size), s of their magnitudes (size), for the translation (at 0) and the rotation (3).
      // CalculiX's deflection is never zero here (a nonzero force), so both are given; NaN if not.
      const auto relative = [&](const Vector6d& model, int at, bool size) {
        const engine::RelativeDifference r =
            engine::relative_difference(model.segment<3>(at), level.deflection.segment<3>(at));
        const std::optional<double>& value = size ? r.size : r.direction_and_size;
        return value ? 100.0 * *value : std::numeric_limits<double>::quiet_NaN();
      };
      const Vector6d* models[2] = {&nonlinear.output_deflection, &linear};
      double d[4], s[4];  // nonlinear dp, phi, linear dp, phi
      for (int k = 0; k < 4; ++k) {
        d[k] = relative(*models[k / 2], 3 * (k % 2), false);
        s[k] = relative(*models[k / 2], 3 * (k % 2), true);
      }
      std::printf(
          "| %s | %g, %g, %g | %s, %.3g N | %.0f %% | %.2f, %.2f | %.2f / %.2f | %.2f / %.2f | "
          "%.2f / %.2f | %.2f / %.2f |\n",
          c.design.c_str(), c.zyx(0), c.zyx(1), c.zyx(2), c.label.c_str(),
          level.load_factor * force, 100.0 * level.load_factor * 0.2,
          1e3 * level.deflection.head<3>().norm(), level.deflection.tail<3>().norm() / kDegree,
          d[0], s[0], d[1], s[1], d[2], s[2], d[3], s[3]);
      if (csv != nullptr) {
        std::fprintf(csv, "%s (%s),%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g\n",
                     c.design.c_str(), c.label.c_str(), 100.0 * level.load_factor * 0.2, d[0], d[1],
                     d[2], d[3], s[0], s[1], s[2], s[3]);
      }
      // The size's difference never exceeds the vectors' (||a| - |b|| <= |a - b|): both given and
      // named in that order.
      for (int k = 0; k < 4; ++k) {
        check(std::isfinite(d[k] + s[k]) && s[k] <= d[k] * (1.0 + 1e-12),
              "the size difference beyond the direction-and-size one, " + where);
      }
      // Within the linear validation's bound for CalculiX (+6 %) at every level.
      check(std::isfinite(d[0] + d[1]) && d[0] <= 6.0 && d[1] <= 6.0,
            "large-displacement MSA vs CalculiX NLGEOM beyond 6 %, " + where);
      top_nonlinear = std::max(d[0], d[1]);
      top_linear = std::max(d[2], d[3]);
    }
    check(top_linear > top_nonlinear,
          "the linear model closer to CalculiX NLGEOM than the nonlinear one at 20 %, " + where);
  }
}

// The section of large deflections: its heading, the columns' meaning and the rows.
void large_deflection_section(const std::string& examples, const fea::MeshOptions& mesh,
                              const std::filesystem::path& scratch, std::FILE* csv) {
  std::printf(
      "\n## Large deflections (CalculiX NLGEOM)\n\n"
      "`fea --nonlinear` (M48): the same solid model, geometrically nonlinear, its joints kept "
      "exact at large rotations, a force ramped from zero at a point of the platform (the "
      "handle, or O). The full force deflects that point by 20 %% of the link radius in the "
      "linear model; rows at 1 to 20 %%. Columns: CalculiX's displacement |dp| of the point and "
      "rotation |phi| of the platform; then, for the large-displacement MSA model (4 "
      "co-rotational arcs per link, M40-M47) and for the linear one, how far the translation dp "
      "and the rotation vector phi are from CalculiX's, named both ways as `fea --nonlinear` "
      "prints them: direction and size, |model - CalculiX| / |CalculiX| of the vectors, then "
      "size, ||model| - |CalculiX|| / |CalculiX| of their magnitudes (a vector as long as "
      "CalculiX's but pointing elsewhere differs in direction and size only). ![differences "
      "against load](images/large-deflection.png)\n\n"
      "| design | pose Z,Y,X (deg) | force | load (of R) | CalculiX \\|dp\\| (mm), \\|phi\\| "
      "(deg) | nonlinear MSA dp: direction and size / size (%%) | nonlinear MSA phi (%%) | "
      "linear MSA dp: direction and size / size (%%) | linear MSA phi (%%) |\n"
      "|---|---|---|---|---|---|---|---|---|\n");
  large_deflection_rows(examples, mesh, scratch, csv);
}

// The end of a run: the scratch directory removed, the table closed; 1 if a bound was broken.
int finish(const std::filesystem::path& scratch, std::FILE* csv) {
  std::filesystem::remove_all(scratch);
  if (csv != nullptr && std::fclose(csv) != 0) {
    std::fprintf(stderr, "msa_validate: cannot write the large-deflection table\n");
    return 4;
  }
  return failures == 0 ? 0 : 1;
}

int main(int argc, char** argv) {
  bool quick = false, large_deflection_only = false;
  const char* csv_path = nullptr;
  for (int k = 1; k < argc; ++k) {
    if (std::strcmp(argv[k], "--quick") == 0) {
      quick = true;
    } else if (std::strcmp(argv[k], "--large-deflection-only") == 0) {
      large_deflection_only = true;
    } else if (std::strcmp(argv[k], "--large-deflection-csv") == 0 && k + 1 < argc) {
      csv_path = argv[++k];
    } else {
      std::fprintf(stderr,
                   "msa_validate: unknown argument '%s' (expected --quick, "
                   "--large-deflection-csv FILE, --large-deflection-only)\n",
                   argv[k]);
      return 2;
    }
  }
  std::FILE* csv = nullptr;
  if (csv_path != nullptr) {
    csv = std::fopen(csv_path, "w");
    if (csv == nullptr) {
      std::fprintf(stderr, "msa_validate: cannot write %s\n", csv_path);
      return 4;
    }
    // The direction-and-size differences (%) under their first names (the plot reads them),
    // then the size ones.
    std::fprintf(csv,
                 "case,load_percent_of_radius,nonlinear_translation,nonlinear_rotation,"
                 "linear_translation,linear_rotation,nonlinear_translation_size,"
                 "nonlinear_rotation_size,linear_translation_size,linear_rotation_size\n");
  }
  const std::string examples = std::string(MSA_SOURCE_DIR) + "/examples/";
  const std::vector<std::string> designs =
      quick ? std::vector<std::string>{"agile-eye"}
            : std::vector<std::string>{"agile-eye", "non-symmetric", "wrist-rehab"};
  const std::vector<Vector3d> poses =
      quick ? std::vector<Vector3d>{{10, 5, -5}}
            : std::vector<Vector3d>{{0, 0, 0}, {10, 5, -5}, {20, -10, 5}};
  const std::filesystem::path scratch =
      std::filesystem::temp_directory_path() / ("msa_validate_" + std::to_string(::getpid()));
  fea::MeshOptions mesh;
  if (quick) {
    mesh.elements_along = 8;
    mesh.elements_radial = mesh.elements_normal = 1;
  }
  if (large_deflection_only) {
    large_deflection_section(examples, mesh, scratch, csv);
    return finish(scratch, csv);
  }
  std::printf(
      "# Validation report\n\n"
      "Generated by `make validate` (`build/bin/msa_validate > docs/validation.md`).\n"
      "Reference: the MSA model, dense solver, timoshenko beams (docs/model.md). Columns:\n"
      "max |K - K_msa| / max |K_msa| for the VJM model (M24) and the whole-mechanism frame\n"
      "model of the test suite (64 straight elements per link); for CalculiX (M25, C3D20R\n"
      "solid links, default mesh: one element per 3 deg along, 2 x 2 across) the relative\n"
      "differences of the eigenvalues of the translational and rotational 3x3 blocks.\n\n"
      "%s"
      "| design | pose Z,Y,X (deg) | VJM | frame, 64/link | CalculiX trans. eig. (%%) | "
      "CalculiX rot. eig. (%%) |\n|---|---|---|---|---|---|\n",
      quick ? "(--quick: one case on a coarse mesh, 8 along and 1 x 1 across, as a smoke "
              "test; not the report.)\n\n"
            : "");
  for (const std::string& name : designs) {
    const spm::Design design = io::load_design(examples + name + ".yaml");
    for (const Vector3d& zyx : poses) {
      const Matrix3d Q =
          spm::orientation_from_zyx(zyx(0) * kDegree, zyx(1) * kDegree, zyx(2) * kDegree);
      const spm::WorkingMode mode = spm::default_mode(design);
      const Matrix6d msa = spm::robot_stiffness(design, Q, mode, engine::Solver::dense).K;
      const Matrix6d vjm = spm::robot_stiffness_vjm(design, Q, mode).K;
      const Matrix6d frame = test::frame_model_stiffness(design, Q, 64);
      const fea::FeaResult fea =
          fea::run_calculix(fea::calculix_deck(design, Q, mode, mesh), scratch);
      const Vector3d translational = eigen_differences(fea.K, msa, false);
      const Vector3d rotational = eigen_differences(fea.K, msa, true);
      std::printf("| %s | %g, %g, %g | %.1e | %.1e | %s | %s |\n", name.c_str(), zyx(0), zyx(1),
                  zyx(2), max_relative(vjm, msa), max_relative(frame, msa),
                  range_text(translational).c_str(), range_text(rotational).c_str());
      // Timings depend on the machine: on stderr, so that the report is reproducible.
      std::fprintf(stderr, "ccx: %s at %g, %g, %g in %.1f s\n", name.c_str(), zyx(0), zyx(1),
                   zyx(2), fea.seconds);
      const std::string where = name + " at " + std::to_string(zyx(0)) + "," +
                                std::to_string(zyx(1)) + "," + std::to_string(zyx(2));
      check(max_relative(vjm, msa) <= 1e-12, "VJM vs MSA beyond 1e-12, " + where);
      check(max_relative(frame, msa) <= 5e-4, "frame model vs MSA beyond 5e-4, " + where);
      const double low = quick ? -3.0 : -1.0, high = quick ? 15.0 : 6.0;
      for (const Vector3d& d : {translational, rotational}) {
        check(d.allFinite() && d.minCoeff() >= low && d.maxCoeff() <= high,
              "CalculiX eigenvalues outside [" + std::to_string(low) + ", " + std::to_string(high) +
                  "] %, " + where);
      }
    }
  }
  if (!quick) {
    // The general structure model's two new cases (M33, M34 and docs/planar-3rrr.md): an elastic
    // platform (spokes as solids) and the planar robot (straight links as solids), against
    // CalculiX on the default mesh with the bound of the curved links.
    std::printf(
        "\n## Elastic platform and planar 3-RRR (CalculiX)\n\n"
        "The spherical robot with an elastic platform (its spokes C3D20R solids too) and the "
        "planar 3-RRR robot (straight C3D20R links between the joint points). For the planar "
        "robot the blocks are the in-plane (x, y, phi_z) and out-of-plane (z, phi_x, phi_y) "
        "ones of K_C at P.\n\n"
        "| design | pose | elements | first block eig. (%%) | second block eig. (%%) |\n"
        "|---|---|---|---|---|\n");
    const spm::Design elastic = io::load_design(examples + "wrist-rehab-elastic-platform.yaml");
    for (const Vector3d& zyx : poses) {
      const Matrix3d Q =
          spm::orientation_from_zyx(zyx(0) * kDegree, zyx(1) * kDegree, zyx(2) * kDegree);
      const spm::WorkingMode mode = spm::default_mode(elastic);
      const Matrix6d msa = spm::robot_stiffness(elastic, Q, mode, engine::Solver::dense).K;
      const fea::FeaResult fea =
          fea::run_calculix(fea::calculix_deck(elastic, Q, mode, mesh), scratch);
      const Vector3d translational = eigen_differences(fea.K, msa, false);
      const Vector3d rotational = eigen_differences(fea.K, msa, true);
      std::printf(
          "| wrist-rehab-elastic-platform | Z,Y,X %g, %g, %g deg | %d | trans. %s | rot. %s "
          "|\n",
          zyx(0), zyx(1), zyx(2), fea.elements, range_text(translational).c_str(),
          range_text(rotational).c_str());
      for (const Vector3d& d : {translational, rotational}) {
        check(d.allFinite() && d.minCoeff() >= -1.0 && d.maxCoeff() <= 6.0,
              "CalculiX (elastic platform) eigenvalues outside [-1, 6] %");
      }
    }
    const planar::Design planar_design = io::load_planar_design(examples + "planar-3rrr.yaml");
    for (const Vector3d& pose :
         {Vector3d(0, 0, 0), Vector3d(0.01, -0.005, 5), Vector3d(-0.04, 0.03, 15)}) {
      const planar::Pose P(pose(0), pose(1), pose(2) * kDegree);
      const Matrix6d msa = planar::robot_stiffness(planar_design, P, planar_design.working_mode,
                                                   engine::Solver::dense)
                               .K;
      const fea::FeaResult fea =
          fea::run_calculix(fea::calculix_deck(planar_design, P, planar_design.working_mode, mesh),
                            scratch, "planar");
      const auto block_differences = [&](bool in_plane) {
        const auto eig = [&](const Matrix6d& K) {
          return Eigen::SelfAdjointEigenSolver<Matrix3d>(
                     in_plane ? planar::in_plane_block(K) : planar::out_of_plane_block(K),
                     Eigen::EigenvaluesOnly)
              .eigenvalues();
        };
        return Vector3d(100.0 * (eig(fea.K) - eig(msa)).array() / eig(msa).array());
      };
      const Vector3d in_plane = block_differences(true);
      const Vector3d out_of_plane = block_differences(false);
      std::printf(
          "| planar-3rrr | x, y, phi %g m, %g m, %g deg | %d | in plane %s | out of plane "
          "%s |\n",
          pose(0), pose(1), pose(2), fea.elements, range_text(in_plane).c_str(),
          range_text(out_of_plane).c_str());
      for (const Vector3d& d : {in_plane, out_of_plane}) {
        check(d.allFinite() && d.minCoeff() >= -1.0 && d.maxCoeff() <= 6.0,
              "CalculiX (planar) eigenvalues outside [-1, 6] %");
      }
    }
    std::printf(
        "\n## Mesh convergence (CalculiX, pose 10, 5, -5)\n\n"
        "| design | elements along x across | elements | trans. eig. (%%) | rot. eig. "
        "(%%) |\n|---|---|---|---|---|\n");
    for (const std::string& name : {std::string("agile-eye"), std::string("non-symmetric")}) {
      const spm::Design design = io::load_design(examples + name + ".yaml");
      const Matrix3d Q = spm::orientation_from_zyx(10 * kDegree, 5 * kDegree, -5 * kDegree);
      const Matrix6d msa =
          spm::robot_stiffness(design, Q, spm::default_mode(design), engine::Solver::dense).K;
      for (const auto& [along, across] : {std::pair<int, int>{15, 2}, {0, 2}, {60, 2}, {0, 3}}) {
        fea::MeshOptions m;
        m.elements_along = along;
        m.elements_radial = m.elements_normal = across;
        const fea::FeaResult fea =
            fea::run_calculix(fea::calculix_deck(design, Q, spm::default_mode(design), m), scratch);
        std::printf("| %s | %s x %d x %d | %d | %s | %s |\n", name.c_str(),
                    along == 0 ? "default" : std::to_string(along).c_str(), across, across,
                    fea.elements, range_text(eigen_differences(fea.K, msa, false)).c_str(),
                    range_text(eigen_differences(fea.K, msa, true)).c_str());
        std::fprintf(stderr, "ccx: %s, %d elements in %.1f s\n", name.c_str(), fea.elements,
                     fea.seconds);
      }
    }
    large_deflection_section(examples, mesh, scratch, csv);
    std::printf(
        "\n## Why they differ\n\n"
        "- VJM and MSA are the same beam model solved by different algebra (bordered system of "
        "virtual joints versus the 84-unknown MSA system): they agree to rounding.\n"
        "- The frame model replaces each arc by 64 straight chords; its error falls as N^-2 (the "
        "test suite checks the ratio 4 and a Richardson extrapolation to 1e-6), largest for the "
        "slender 90 deg arcs of the Agile Eye.\n"
        "- CalculiX models the links as solids. It is 1 to 5 %% stiffer: the rigid bodies that "
        "carry the joints make each link's end faces rigid (no warping of the section and no "
        "distortion of the section at the joints), while the beam theory lets the section warp "
        "freely along the whole arc. Warping matters most for elongated rectangles: 20 x 8 mm "
        "(Agile Eye) +3 to +5 %%, 20 x 8 and 16 x 10 mm (non-symmetric) +2.5 to +3.6 %%, the "
        "10 x 10 mm square of wrist-rehab +1 %%. The beam theory's shear form factor 6/5 and its "
        "thin-curved-beam kinematics (h/R up to 0.17) account for the rest. Refining the mesh "
        "moves the result by less than 1 %%, toward MSA.\n"
        "- The elastic platform adds straight 10 x 6 mm spokes: +1.1 to +1.3 %%, as for the square "
        "links of the same design.\n"
        "- The planar robot's 400 mm links are stocky (40 x 60 mm, length 7 to 10 times the "
        "section): in the plane, where the links bend across their 40 mm width, +0.8 %%; out of "
        "the plane +2.0 to +2.4 %%, where they bend across their 60 mm height and twist, and the "
        "rigid end faces restrain the warping of the rectangle most.\n"
        "- Under large deflections the large-displacement model keeps the linear validation's "
        "difference (the solid model's stiffer joint faces) at every load, while the linear "
        "model drifts: it misses the rotation of the links and of the platform under load, "
        "so its error grows about in proportion to the deflection. Most of that error is of "
        "direction: along the platform axis at 20 %%, the linear dp is 28.53 %% off as a vector "
        "but 11.98 %% in length, its rotation 56.50 %% and 25.15 %%. The joints and springs of "
        "the NLGEOM model are exact up to the lever springs of the actuators (moment k sin phi "
        "cos phi, 0.2 %% low at 3 deg). The elastic platform is not in the table: CalculiX's "
        "Newton iterations on it stall at 95 %% of the 20 %% load (the rotation node of one "
        "spoke's outer face keeps being corrected by 1e-4 rad), where the MSA model converges "
        "with a positive definite tangent; unexplained so far.\n");
  }
  return finish(scratch, csv);
}
