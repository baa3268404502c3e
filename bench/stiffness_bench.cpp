// Benchmarks of K_C per pose (issue 5): the paper's dense method, a sparse LU of the same system,
// the engine's structured solver, the batch kernel on one and on all cores, IK alone, the link
// clearance, and a bare 78 x 78 LU as the fair baseline for the dense method. All in one run; a
// summary table with the ratios to dense follows Google Benchmark's own output.
#include <benchmark/benchmark.h>
#include <unistd.h>
#include "parallel_bench.hpp"

#include <Eigen/LU>
#include <Eigen/SparseCore>
#include <Eigen/SparseLU>
#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <thread>

#include "msa/constants.hpp"
#include "msa/elements/corotational.hpp"
#include "msa/elements/straight_beam.hpp"
#include "msa/engine/nonlinear.hpp"
#include "msa/engine/structure.hpp"
#include "msa/io/design_yaml.hpp"
#include "msa/planar/batch.hpp"
#include "msa/spm/batch.hpp"
#include "msa/spm/clearance.hpp"
#include "msa/spm/robot_structure.hpp"
#include "msa/study/study.hpp"
#include "msa/study/study_yaml.hpp"
#include "msa/sys/process.hpp"

namespace {

using namespace msa;
const spm::Design& design_named(const std::string& name) {
  static std::map<std::string, spm::Design> designs;
  auto found = designs.find(name);
  if (found == designs.end()) {
    found = designs
                .emplace(name, io::load_design(std::string(MSA_SOURCE_DIR) + "/examples/" + name +
                                               ".yaml"))
                .first;
  }
  return found->second;
}

// Reachable, non-singular poses of the wrist's range of motion, the same for every benchmark.
const std::vector<Vector3d>& poses_for(const std::string& name) {
  static std::map<std::string, std::vector<Vector3d>> cache;
  auto found = cache.find(name);
  if (found != cache.end()) {
    return found->second;
  }
  const spm::BatchPlan plan = spm::make_batch_plan(design_named(name));
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> angle(-30 * kDegree, 30 * kDegree);
  std::vector<Vector3d> poses;
  while (poses.size() < 4096) {
    const Vector3d zyx(angle(rng), angle(rng), angle(rng));
    robot::PoseResult result;
    spm::evaluate_pose(plan, spm::orientation_from_zyx(zyx(0), zyx(1), zyx(2)), {1, 1, 1},
                       robot::BatchRequest{}, result);
    if (result.status == robot::PoseStatus::ok) {
      poses.push_back(zyx);
    }
  }
  return cache.emplace(name, poses).first->second;
}

Matrix3d orientation(const Vector3d& zyx) {
  return spm::orientation_from_zyx(zyx(0), zyx(1), zyx(2));
}

void per_pose_counters_for(benchmark::State& state, std::size_t poses) {
  state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(poses));
  state.counters["us_per_pose"] = benchmark::Counter(
      static_cast<double>(state.iterations()) * static_cast<double>(poses) * 1e-6,
      benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

void per_pose_counters(benchmark::State& state) {
  state.SetItemsProcessed(state.iterations());
  state.counters["us_per_pose"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * 1e-6,
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

// The paper's method: IK, then per leg the 84-unknown system and K = D - C A^-1 B by dense LU.
void BM_Dense(benchmark::State& state, const std::string& name) {
  const spm::Design& design = design_named(name);
  const spm::BatchPlan plan = spm::make_batch_plan(design);
  const auto& poses = poses_for(name);
  robot::BatchRequest request;
  request.solver = engine::Solver::dense;
  robot::PoseResult result;
  std::size_t k = 0;
  for (auto _ : state) {
    spm::evaluate_pose(plan, orientation(poses[k++ % poses.size()]), {1, 1, 1}, request, result);
    benchmark::DoNotOptimize(result.K.data());
  }
  per_pose_counters(state);
}

// The same 84-unknown systems solved by Eigen's SparseLU (COLAMD ordering) of A.
void BM_SparseLU(benchmark::State& state, const std::string& name) {
  const spm::Design& design = design_named(name);
  const auto& poses = poses_for(name);
  Eigen::SparseLU<Eigen::SparseMatrix<double>> lu;
  std::size_t k = 0;
  for (auto _ : state) {
    const Matrix3d Q = orientation(poses[k++ % poses.size()]);
    const spm::InverseKinematics ik = spm::inverse_kinematics(design, Q, {1, 1, 1});
    Matrix6d K = Matrix6d::Zero();
    for (int i = 0; i < 3; ++i) {
      const engine::Model model = spm::leg_model(design, i, Q, ik.theta[i]);
      engine::Data data(model);
      engine::assemble_system(model, data);
      const int n = model.unknown_count() - 6;
      const Eigen::SparseMatrix<double> A = data.system.topLeftCorner(n, n).sparseView();
      lu.compute(A);
      const MatrixXd X = lu.solve(MatrixXd(data.system.topRightCorner(n, 6)));
      K -= data.system.bottomLeftCorner(6, n) * X;
    }
    benchmark::DoNotOptimize(K.data());
  }
  per_pose_counters(state);
}

// The general structure model (M30-M33) on the whole robot: IK, the structure built per pose, the
// sparse condensation with the pattern analysed once (StructureData reused, as a map would).
void BM_Structure(benchmark::State& state, const std::string& name) {
  const spm::Design& design = design_named(name);
  const auto& poses = poses_for(name);
  engine::StructureData data;
  std::size_t k = 0;
  for (auto _ : state) {
    const Matrix3d Q = orientation(poses[k++ % poses.size()]);
    const spm::InverseKinematics ik = spm::inverse_kinematics(design, Q, {1, 1, 1});
    const Matrix6d K = engine::output_stiffness(spm::robot_structure(design, Q, ik.theta), data);
    benchmark::DoNotOptimize(K.data());
  }
  per_pose_counters(state);
}

// A space-frame tower of closed loops: `levels` square levels of 4 nodes, each level joined to
// the one below by 4 columns, 4 beams around it and 2 diagonals (10 straight beams per level),
// the base clamped, the top tied rigidly to an output at its centre.
engine::Structure lattice_tower(int levels) {
  const Section section = tube_section(0.02, 0.002, std::nullopt);
  const Material steel = make_material(210e9, 0.3);
  engine::StructureBuilder b;
  const double a = 0.5;
  const double h = 0.25;
  std::vector<int> below;
  const auto beam = [&](int i, int j, const Vector3d& p, const Vector3d& q) {
    const Vector3d axis = q - p;
    const Vector3d hint =
        std::abs(axis.z()) > 0.9 * axis.norm() ? Vector3d::UnitX() : Vector3d::UnitZ();
    const StraightBeam element =
        make_straight_beam(axis.norm(), section, steel, BeamTheory::timoshenko);
    b.add_element_stiffness(
        i, j, straight_beam_global_stiffness(element, straight_beam_frame(p, q, hint)));
  };
  std::vector<Vector3d> points;
  for (int level = 0; level <= levels; ++level) {
    std::vector<int> here;
    for (int c = 0; c < 4; ++c) {
      const Vector3d p(c == 1 || c == 2 ? a : 0.0, c >= 2 ? a : 0.0, h * level);
      here.push_back(b.add_node(p));
      points.push_back(p);
    }
    if (level == 0) {
      for (const int n : here) {
        b.ground(n);
      }
    } else {
      for (int c = 0; c < 4; ++c) {
        beam(below[c], here[c], points[below[c]], points[here[c]]);
        beam(here[c], here[(c + 1) % 4], points[here[c]], points[here[(c + 1) % 4]]);
      }
      beam(below[0], here[2], points[below[0]], points[here[2]]);
      beam(below[1], here[3], points[below[1]], points[here[3]]);
    }
    below = here;
  }
  const int top = b.add_node(Vector3d(a / 2, a / 2, h * levels));
  for (const int n : below) {
    b.add_rigid_link(n, top);
  }
  b.add_output(top);
  return b.build();
}

// The target: 1,000 elements condensed (assembly, equilibration, sparse LU, mobility
// test, condensation) in under 10 ms, three ways:
// - fresh: a new StructureData each time, nothing reused: every buffer is allocated and its pages
//   touched for the first time (glibc returns the freed heap top to the kernel each time);
// - new-topology: one StructureData, but two towers of different sizes in turn, so that the
//   pattern is analysed (ordering, elimination tree) and factorised every time in buffers that
//   are already there, as for a program that condenses many different mechanisms;
// - reused: one StructureData and one tower (its pattern analysed once, as for many
//   configurations of one mechanism).
enum class TowerReuse { fresh, new_topology, reused };

void BM_LatticeTower(benchmark::State& state, TowerReuse reuse) {
  const engine::Structure tower = lattice_tower(100);
  const engine::Structure other = lattice_tower(99);
  engine::StructureData kept;
  bool odd = false;
  for (auto _ : state) {
    engine::StructureData fresh;
    odd = !odd;
    const bool use_other = reuse == TowerReuse::new_topology && odd;
    const Matrix6d K = engine::output_stiffness(use_other ? other : tower,
                                                reuse == TowerReuse::fresh ? fresh : kept);
    benchmark::DoNotOptimize(K.data());
  }
  state.counters["elements"] = tower.element_count();
  state.counters["ms"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * 1e-3,
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

// Issue 13's target: the nonlinear solution of the default design under a handle load (0.12 m
// above O): 10 N sideways at home (20 N there is past the limit load), or 20 N along the
// platform axis at Z,Y,X = 20,-15,10 deg (the two cases; the linear model deflects O by
// 24 mm and 30 mm). Each curved link in `segments` arcs; `load_steps` 10 (deflection
// --nonlinear's default, a new work buffer each time as for the one solution of the command) or 1
// (the map's indices, M49: the path control splits the load where the path bends; one work
// buffer for all, as a map's thread keeps it from pose to pose, M45a). Timed: the structure's
// solution, Newton's iterations and the loaded tangent.
enum class HandleLoad { sideways_10N_at_home, along_axis_20N_tilted };

void BM_NonlinearHandleLoad(benchmark::State& state, int segments, int load_steps,
                            HandleLoad load) {
  const spm::Design& design = design_named("wrist-rehab");
  const Matrix3d Q =
      load == HandleLoad::sideways_10N_at_home
          ? Matrix3d::Identity()
          : spm::orientation_from_zyx(20.0 * kPi / 180.0, -15.0 * kPi / 180.0, 10.0 * kPi / 180.0);
  const spm::InverseKinematics ik = spm::inverse_kinematics(design, Q, {1, 1, 1});
  spm::RobotStructureOptions options;
  options.link_segments = segments;
  const engine::Structure structure = spm::robot_structure(design, Q, ik.theta, options);
  const Vector3d handle = 0.12 * Q.col(2);
  const Vector3d force = load == HandleLoad::sideways_10N_at_home ? Vector3d(10.0 * Q.col(0))
                                                                  : Vector3d(20.0 * Q.col(2));
  Vector6d wrench;
  wrench << force, handle.cross(force);
  // The map's own path (spm::large_displacement_path) for its one step; deflection --nonlinear's
  // defaults for ten.
  engine::NonlinearOptions path;
  path.load_steps = load_steps;
  if (load_steps == 1) {
    path = spm::large_displacement_path(1);
  }
  engine::NonlinearData kept;
  int iterations = 0;
  for (auto _ : state) {
    engine::NonlinearData fresh;
    const engine::NonlinearSolution solution =
        engine::solve_nonlinear(structure, wrench, path, load_steps == 1 ? kept : fresh);
    if (solution.status != engine::NonlinearStatus::converged) {
      state.SkipWithError(solution.message.c_str());
      break;
    }
    iterations = 0;
    for (const engine::LoadStep& step : solution.steps) {
      iterations += step.iterations;
    }
    benchmark::DoNotOptimize(solution.output_deflection.data());
  }
  state.counters["newton_iterations"] = iterations;
  state.counters["ms"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * 1e-3,
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

// One co-rotational element's energy, forces and tangent (B in closed form, one forward
// automatic differentiation of the forces, M42a-M43a).
void BM_CorotationalElement(benchmark::State& state) {
  const StraightBeam beam = make_straight_beam(0.3, rectangle_section(0.02, 0.01),
                                               make_material(210e9, 0.3), BeamTheory::timoshenko);
  const Vector3d p(0.0, 0.0, 0.0);
  const Vector3d q(0.3, 0.0, 0.0);
  const CorotationalElement element = make_corotational_element(
      straight_beam_global_stiffness(beam, straight_beam_frame(p, q, Vector3d::UnitY())), p, q,
      Vector3d::UnitY());
  const NodeState i{Vector3d(0.001, 0.002, 0.0), rotation_matrix(Vector3d(0.1, 0.05, -0.1))};
  const NodeState j{Vector3d(0.31, 0.02, 0.01), rotation_matrix(Vector3d(-0.05, 0.2, 0.15))};
  for (auto _ : state) {
    const CorotationalResponse r = corotational_response(element, i, j);
    benchmark::DoNotOptimize(r.tangent.data());
  }
}

// The engine's structured solver (eq. M17), models built per pose.
void BM_EngineFast(benchmark::State& state, const std::string& name) {
  const spm::Design& design = design_named(name);
  const spm::BatchPlan plan = spm::make_batch_plan(design);
  const auto& poses = poses_for(name);
  robot::BatchRequest request;
  request.solver = engine::Solver::fast;
  std::size_t k = 0;
  for (auto _ : state) {
    const Matrix3d Q = orientation(poses[k++ % poses.size()]);
    const spm::InverseKinematics ik = spm::inverse_kinematics(design, Q, {1, 1, 1});
    Matrix6d K = Matrix6d::Zero();
    for (int i = 0; i < 3; ++i) {
      K += engine::cartesian_stiffness_fast(spm::leg_model(design, i, Q, ik.theta[i]));
    }
    benchmark::DoNotOptimize(K.data());
  }
  per_pose_counters(state);
}

// The batch kernel (M23), one pose at a time, K_C including IK.
void BM_Kernel(benchmark::State& state, const std::string& name) {
  const spm::BatchPlan plan = spm::make_batch_plan(design_named(name));
  const auto& poses = poses_for(name);
  robot::PoseResult result;
  const robot::BatchRequest request;
  std::size_t k = 0;
  for (auto _ : state) {
    spm::evaluate_pose(plan, orientation(poses[k++ % poses.size()]), {1, 1, 1}, request, result);
    benchmark::DoNotOptimize(result.K.data());
  }
  per_pose_counters(state);
}

// The batch (vectorised lanes) on `threads` threads over 2^16 poses per iteration (13 ms of work,
// so starting the threads, ~0.1 ms, does not hide the scaling).
void BM_Batch(benchmark::State& state, const std::string& name) {
  const spm::BatchPlan plan = spm::make_batch_plan(design_named(name));
  const auto& base = poses_for(name);
  std::vector<Vector3d> poses;
  for (std::size_t k = 0; k < (1u << 16); ++k) {
    poses.push_back(base[k % base.size()]);
  }
  std::vector<robot::PoseResult> results(poses.size());
  const int threads = static_cast<int>(state.range(0));
  for (auto _ : state) {
    spm::evaluate_batch(plan, poses, {1, 1, 1}, robot::BatchRequest{}, threads, results);
    benchmark::DoNotOptimize(results.data());
  }
  state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(poses.size()));
  state.counters["us_per_pose"] =
      benchmark::Counter(static_cast<double>(state.iterations() * poses.size()) * 1e-6,
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["threads"] = threads;
}

// The batch on a design with an elastic platform (M34): the whole structure per pose on one
// thread, its sparse pattern analysed once per thread (compare structure/wrist-rehab, which
// reuses one StructureData by hand, and batch/wrist-rehab, the rigid platform's kernel).
void BM_BatchElasticPlatform(benchmark::State& state) {
  const std::string name = "wrist-rehab-elastic-platform";
  const spm::BatchPlan plan = spm::make_batch_plan(design_named(name));
  const auto& base = poses_for(name);
  std::vector<Vector3d> poses;
  for (std::size_t k = 0; k < 512; ++k) {
    poses.push_back(base[k % base.size()]);
  }
  std::vector<robot::PoseResult> results(poses.size());
  for (auto _ : state) {
    spm::evaluate_batch(plan, poses, {1, 1, 1}, robot::BatchRequest{}, 1, results);
    benchmark::DoNotOptimize(results.data());
  }
  state.counters["us_per_pose"] =
      benchmark::Counter(static_cast<double>(state.iterations() * poses.size()) * 1e-6,
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

// The planar 3-RRR's batch (planar::evaluate_batch): robot_stiffness per pose, no leg ranks, on one
// thread, over 512 poses of its workspace (x, y within 0.1 m, phi within 30 deg).
void BM_PlanarBatch(benchmark::State& state) {
  const planar::Design design = planar::default_design();
  std::vector<planar::Pose> poses;
  for (std::size_t k = 0; k < 512; ++k) {
    const double t = static_cast<double>(k) / 512.0;
    poses.emplace_back(0.1 * std::sin(2 * kPi * 7 * t), 0.1 * std::cos(2 * kPi * 5 * t),
                       0.5 * std::sin(2 * kPi * 3 * t));
  }
  std::vector<robot::PoseResult> results;
  for (auto _ : state) {
    planar::evaluate_batch(design, poses, design.working_mode, robot::BatchRequest{}, 1, results);
    benchmark::DoNotOptimize(results.data());
  }
  state.counters["us_per_pose"] =
      benchmark::Counter(static_cast<double>(state.iterations() * poses.size()) * 1e-6,
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

// Inverse kinematics alone (the library's, with its trigonometric calls).
void BM_InverseKinematics(benchmark::State& state, const std::string& name) {
  const spm::Design& design = design_named(name);
  const auto& poses = poses_for(name);
  std::size_t k = 0;
  for (auto _ : state) {
    const spm::InverseKinematics ik =
        spm::inverse_kinematics(design, orientation(poses[k++ % poses.size()]), {1, 1, 1});
    benchmark::DoNotOptimize(ik.theta.data());
  }
  per_pose_counters(state);
}

// The clearance between the links of different legs (docs/model.md, M29) with a plan: 12 exact
// arc-arc distances per pose for 3 legs (the actuated angles from the inverse kinematics, outside
// the timing).
void BM_LinkClearance(benchmark::State& state, const std::string& name) {
  const spm::Design& design = design_named(name);
  const auto& poses = poses_for(name);
  const spm::ClearancePlan plan = spm::make_clearance_plan(design);
  std::vector<Matrix3d> orientations;
  std::vector<std::array<double, spm::kMaxBatchLegs>> angles;
  for (const Vector3d& zyx : poses) {
    orientations.push_back(orientation(zyx));
    const spm::InverseKinematics ik =
        spm::inverse_kinematics(design, orientations.back(), {1, 1, 1});
    angles.emplace_back();
    std::copy(ik.theta.begin(), ik.theta.end(), angles.back().begin());
  }
  std::size_t k = 0;
  for (auto _ : state) {
    const std::size_t i = k++ % poses.size();
    const spm::Clearance clearance = spm::link_clearance(plan, orientations[i], angles[i]);
    benchmark::DoNotOptimize(clearance.distance);
  }
  per_pose_counters(state);
}

// One design of a study over the wrist's range on a 5 deg grid (341 poses): the effective
// stiffness at the tool point, the singularity measures and the mass, in one working mode
// (Arg 0) or the best of all eight (Arg 1, `mode: any`). Designs per second is what a sweep or
// an optimiser gets per core.
void BM_StudyDesign(benchmark::State& state) {
  const std::string text = std::string("design: wrist-rehab.yaml\n") +
                           "workspace: {grid: \"y:-70:80:31,x:-20:30:11\"}\n" +
                           (state.range(0) ? "mode: any\n" : "mode: \"+++\"\n") +
                           "point: tool\n"
                           "objectives:\n  - {maximize: effective-rot-stiffness, over: min}\n"
                           "constraints:\n  - {index: parallel-singularity, over: min, min: 0.05}\n"
                           "  - {index: mass, max: 0.5 kg}\n";
  const study::Study s =
      study::parse_study(text, "<bench>", std::string(MSA_SOURCE_DIR) + "/examples");
  study::EvaluationBuffers buffers;
  for (auto _ : state) {
    const study::Evaluation e = study::evaluate_design(s, s.bases.front(), 1, buffers);
    benchmark::DoNotOptimize(e.objectives.data());
  }
  state.counters["designs_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

// End to end as a user runs it: `msa-stiffness sweep` of 400 designs (a Latin hypercube of four
// angles, mode +++) over the same 341 poses, files and picture included.
void BM_EndToEndSweep(benchmark::State& state) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "msa-bench-sweep";
  std::filesystem::create_directories(dir);
  {
    std::ofstream study(dir / "study.yaml");
    study << "design: " << MSA_SOURCE_DIR << "/examples/wrist-rehab.yaml\n"
          << "workspace: {grid: \"y:-70:80:31,x:-20:30:11\"}\nmode: \"+++\"\npoint: tool\n"
          << "variables:\n  angles.alpha1: [30, 90]\n  angles.alpha2: [60, 120]\n"
          << "  angles.beta1: [0, 40]\n  angles.beta2: [60, 110]\n"
          << "objectives:\n  - {maximize: effective-rot-stiffness, over: min}\n"
          << "sweep: {method: lhs, samples: 400, seed: 1}\n";
  }
  for (auto _ : state) {
    sys::ProcessRequest request;
    request.arguments = {
        MSA_PROGRAM, "sweep", (dir / "study.yaml").string(), "--out", (dir / "out").string(),
        "--quiet"};
    request.log_path = (dir / "log.txt").string();
    if (!sys::run_process(request).succeeded()) {
      state.SkipWithError(("sweep failed: " + sys::last_line_of(request.log_path)).c_str());
      break;
    }
  }
  state.counters["designs_per_s"] = benchmark::Counter(
      400.0 * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  std::filesystem::remove_all(dir);
}

// The fair baseline: Eigen's PartialPivLU of a 78 x 78 matrix and a 6-column solve, three times
// (one per leg), per pose.
void BM_BareLU78(benchmark::State& state) {
  std::mt19937 rng(1);
  std::normal_distribution<double> normal(0.0, 1.0);
  MatrixXd A(78, 78), B(78, 6);
  for (int r = 0; r < 78; ++r) {
    for (int c = 0; c < 78; ++c) {
      A(r, c) = normal(rng) + (r == c ? 20.0 : 0.0);
    }
    for (int c = 0; c < 6; ++c) {
      B(r, c) = normal(rng);
    }
  }
  Eigen::PartialPivLU<MatrixXd> lu(78);
  MatrixXd X(78, 6);
  for (auto _ : state) {
    for (int leg = 0; leg < 3; ++leg) {
      lu.compute(A);
      X = lu.solve(B);
      benchmark::DoNotOptimize(X.data());
    }
  }
  per_pose_counters(state);
}

// Largest relative difference of K_C between the kernel and the dense method on the benchmark's
// poses (reported, and required below 1e-10).
double agreement(const std::string& name) {
  const spm::BatchPlan plan = spm::make_batch_plan(design_named(name));
  robot::BatchRequest dense;
  dense.solver = engine::Solver::dense;
  double worst = 0.0;
  for (const Vector3d& zyx : poses_for(name)) {
    robot::PoseResult a, b;
    spm::evaluate_pose(plan, orientation(zyx), {1, 1, 1}, robot::BatchRequest{}, a);
    spm::evaluate_pose(plan, orientation(zyx), {1, 1, 1}, dense, b);
    worst = std::max(worst, (a.K - b.K).cwiseAbs().maxCoeff() / b.K.cwiseAbs().maxCoeff());
  }
  return worst;
}

// ---- End to end, as a user runs it: files, the program, Python (issue 10, points 5 and 6) ----
// N poses (MSA_BENCH_POSES, default 1e7) uniform in +-30 deg, written once as a CSV; each case
// runs once (a run is seconds long) and is compared with the kernel on the same poses and the
// same request, in the same run.
std::size_t end_to_end_poses() {
  const char* text = std::getenv("MSA_BENCH_POSES");
  return text != nullptr ? static_cast<std::size_t>(std::stod(text)) : 10000000u;
}

const std::filesystem::path& end_to_end_directory() {
  static const std::filesystem::path directory = [] {
    const std::filesystem::path d =
        std::filesystem::temp_directory_path() / ("msa-bench-" + std::to_string(::getpid()));
    std::filesystem::create_directories(d);
    return d;
  }();
  return directory;
}

// The poses in degrees (as the CSV writes them, so the kernel sees the very same numbers).
const std::vector<Vector3d>& end_to_end_degrees() {
  static const std::vector<Vector3d> degrees = [] {
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> angle(-30.0, 30.0);
    std::vector<Vector3d> out(end_to_end_poses());
    std::ofstream csv(end_to_end_directory() / "poses.csv");
    csv << "z,y,x\n";
    char line[96];
    for (Vector3d& pose : out) {
      for (int k = 0; k < 3; ++k) {
        pose(k) = std::round(angle(rng) * 1e6) / 1e6;
      }
      std::snprintf(line, sizeof(line), "%.6f,%.6f,%.6f\n", pose(0), pose(1), pose(2));
      csv << line;
    }
    return out;
  }();
  return degrees;
}

// The kernel for `batch --fields effective-rot-stiffness` (indices on), the request of every
// end-to-end case.
void BM_EndToEndKernel(benchmark::State& state) {
  const spm::BatchPlan plan = spm::make_batch_plan(design_named("wrist-rehab"));
  std::vector<Vector3d> radians;
  for (const Vector3d& d : end_to_end_degrees()) {
    radians.push_back(d * (3.14159265358979323846 / 180.0));
  }
  robot::BatchRequest request;
  request.indices = true;
  std::vector<robot::PoseResult> results;
  for (auto _ : state) {
    // In chunks as the program evaluates them (its memory stays bounded).
    const std::size_t chunk = 1 << 16;
    std::vector<Vector3d> part;
    for (std::size_t first = 0; first < radians.size(); first += chunk) {
      part.assign(
          radians.begin() + static_cast<std::ptrdiff_t>(first),
          radians.begin() + static_cast<std::ptrdiff_t>(std::min(radians.size(), first + chunk)));
      spm::evaluate_batch(plan, part, {1, 1, 1}, request, 0, results);
      benchmark::DoNotOptimize(results.data());
    }
  }
  per_pose_counters_for(state, radians.size());
}

// `msa-stiffness batch DESIGN --poses poses.csv --fields effective-rot-stiffness --out FILE`.
void BM_EndToEndProgram(benchmark::State& state, const std::string& extension) {
  end_to_end_degrees();
  const std::filesystem::path out = end_to_end_directory() / ("k" + extension);
  for (auto _ : state) {
    sys::ProcessRequest request;
    request.arguments = {MSA_PROGRAM, std::string(MSA_SOURCE_DIR) + "/examples/wrist-rehab.yaml",
                         "--poses",   (end_to_end_directory() / "poses.csv").string(),
                         "--fields",  "effective-rot-stiffness",
                         "--quiet",   "--out",
                         out.string()};
    request.arguments.insert(request.arguments.begin() + 1, "batch");
    if (!sys::run_process(request).succeeded()) {
      state.SkipWithError("the program failed");
    }
  }
  per_pose_counters_for(state, end_to_end_degrees().size());
}

// Python: msa.batch on an (N, 3) numpy array with the one field of the program's cases, timed
// inside Python (the import and the array's making excluded), reported as manual time.
void BM_EndToEndPython(benchmark::State& state) {
  const std::size_t n = end_to_end_degrees().size();
  const std::filesystem::path log = end_to_end_directory() / "python.log";
  for (auto _ : state) {
    sys::ProcessRequest request;
    request.arguments = {
        "/usr/bin/python3", "-c",
        "import time, numpy as np, msa_stiffness as msa\n"
        "d = msa.Design.from_yaml('" +
            std::string(MSA_SOURCE_DIR) +
            "/examples/wrist-rehab.yaml')\n"
            "p = np.loadtxt('" +
            (end_to_end_directory() / "poses.csv").string() +
            "', delimiter=',', skiprows=1, ndmin=2) if " + std::to_string(n) +
            " <= 2000000 else np.random.default_rng(7).uniform(-30, 30, (" + std::to_string(n) +
            ", 3))\n"
            "t = time.perf_counter(); r = msa.batch(d, p, fields=('effective-rot-stiffness',)); "
            "print(time.perf_counter() - t)\n"};
    request.environment = {{"PYTHONPATH", MSA_PYTHON_PATH}};
    request.log_path = log.string();
    if (!sys::run_process(request).succeeded()) {
      state.SkipWithError(("python failed: " + sys::last_line_of(log.string())).c_str());
      break;
    }
    state.SetIterationTime(std::stod(sys::last_line_of(log.string())));
  }
  per_pose_counters_for(state, n);
}

// Collects every run to print the summary table after Google Benchmark's own.
class SummaryReporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    ConsoleReporter::ReportRuns(runs);
    for (const Run& run : runs) {
      const auto found = run.counters.find("us_per_pose");
      if (found != run.counters.end() && run.run_type == Run::RT_Iteration) {
        seconds_per_pose[run.benchmark_name()] = found->second.value * 1e-6;
      }
    }
  }
  std::map<std::string, double> seconds_per_pose;
};

}  // namespace

int main(int argc, char** argv) {
  const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
  for (const std::string name : {"wrist-rehab", "agile-eye"}) {
    benchmark::RegisterBenchmark(("dense/" + name).c_str(), BM_Dense, name);
    benchmark::RegisterBenchmark(("sparse-lu/" + name).c_str(), BM_SparseLU, name);
    benchmark::RegisterBenchmark(("structure/" + name).c_str(), BM_Structure, name);
    benchmark::RegisterBenchmark(("engine-fast/" + name).c_str(), BM_EngineFast, name);
    benchmark::RegisterBenchmark(("kernel/" + name).c_str(), BM_Kernel, name);
    benchmark::RegisterBenchmark(("batch/" + name).c_str(), BM_Batch, name)
        ->Arg(1)
        ->Arg(static_cast<int>(cores))
        ->Unit(benchmark::kMicrosecond)
        ->UseRealTime();
    benchmark::RegisterBenchmark(("ik/" + name).c_str(), BM_InverseKinematics, name);
    benchmark::RegisterBenchmark(("clearance/" + name).c_str(), BM_LinkClearance, name);
  }
  benchmark::RegisterBenchmark("batch/wrist-rehab-elastic-platform-512-poses",
                               BM_BatchElasticPlatform)
      ->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("planar/batch-512-poses", BM_PlanarBatch)
      ->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("bare-lu-78x78-x3", BM_BareLU78);
  benchmark::RegisterBenchmark("nonlinear/wrist-rehab-10N-handle-1-segment-10-steps",
                               BM_NonlinearHandleLoad, 1, 10, HandleLoad::sideways_10N_at_home)
      ->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("nonlinear/wrist-rehab-10N-handle-4-segments-10-steps",
                               BM_NonlinearHandleLoad, 4, 10, HandleLoad::sideways_10N_at_home)
      ->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("nonlinear/wrist-rehab-10N-handle-4-segments-map-path",
                               BM_NonlinearHandleLoad, 4, 1, HandleLoad::sideways_10N_at_home)
      ->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("nonlinear/wrist-rehab-20N-along-axis-4-segments-map-path",
                               BM_NonlinearHandleLoad, 4, 1, HandleLoad::along_axis_20N_tilted)
      ->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("nonlinear/corotational-element", BM_CorotationalElement);
  benchmark::RegisterBenchmark("structure/lattice-tower-1004-elements", BM_LatticeTower,
                               TowerReuse::fresh)
      ->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("structure/lattice-tower-1004-elements-new-topology",
                               BM_LatticeTower, TowerReuse::new_topology)
      ->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("structure/lattice-tower-1004-elements-reused", BM_LatticeTower,
                               TowerReuse::reused)
      ->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("study/design-341-poses", BM_StudyDesign)
      ->Arg(0)
      ->Arg(1)
      ->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("end-to-end/sweep-400-designs", BM_EndToEndSweep)
      ->Iterations(1)
      ->Unit(benchmark::kSecond)
      ->UseRealTime();
  benchmark::RegisterBenchmark("end-to-end/kernel-indices", BM_EndToEndKernel)
      ->Iterations(1)
      ->Unit(benchmark::kSecond)
      ->UseRealTime();
  benchmark::RegisterBenchmark("end-to-end/program-csv", BM_EndToEndProgram, ".csv")
      ->Iterations(1)
      ->Unit(benchmark::kSecond)
      ->UseRealTime();
  benchmark::RegisterBenchmark("end-to-end/program-npy", BM_EndToEndProgram, ".npy")
      ->Iterations(1)
      ->Unit(benchmark::kSecond)
      ->UseRealTime();
  benchmark::RegisterBenchmark("end-to-end/python-batch", BM_EndToEndPython)
      ->Iterations(1)
      ->Unit(benchmark::kSecond)
      ->UseManualTime();
  msa::bench::register_parallel_benchmarks(cores);
  benchmark::Initialize(&argc, argv);
  SummaryReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  benchmark::Shutdown();

  // The summary: per-pose time, poses per second, ratio to dense, agreement, FLOPs.
  // Floating-point operations of the fast kernel per pose, counted by hand from
  // src/spm/batch_kernel.cpp (adds and multiplies; sqrt, division and atan2 one each), per leg:
  //   v = Q v^P 15, A B C 19, rho^2 and checks 5, phi gamma theta 18, w 18, two arc normals 24,
  //   serial measure 6, m 10, two links 2 x 120 (projections 15, f1 f2 f3 21, C_ff 36, c_fm 26,
  //   c_mm 13, e1 9), actuator 8, cofactor inverse 30, g and s 22, K updates 69 -> 484;
  //   three legs 1452, parallel measure 14, atan2 3, Q from Euler angles 19: about 1500.
  // Peak: 16 double-precision flops per cycle per core (two 256-bit FMA pipes; AVX-512 on this
  // processor is double-pumped on the same pipes) at the nominal clock of /proc/cpuinfo.
  const double flops_per_pose = 1500.0;
  double megahertz = 0.0;
  {
    std::ifstream cpuinfo("/proc/cpuinfo");
    std::string line;
    while (megahertz == 0.0 && std::getline(cpuinfo, line)) {
      if (line.rfind("cpu MHz", 0) == 0) {
        megahertz = std::stod(line.substr(line.find(':') + 1));
      }
    }
  }
  const double peak_per_core = 16.0 * megahertz * 1e6;
  std::printf("\nSummary (same run)\n%-28s %14s %14s %12s\n", "method", "us per pose",
              "poses per s", "dense / this");
  for (const std::string name : {"wrist-rehab", "agile-eye"}) {
    const double dense = reporter.seconds_per_pose["dense/" + name];
    if (dense == 0.0) {
      continue;  // filtered out (--benchmark_filter)
    }
    for (const auto& [label, seconds] : reporter.seconds_per_pose) {
      if (label.find(name) == std::string::npos) {
        continue;
      }
      std::printf("%-28s %14.4f %14.0f %12.1f\n", label.c_str(), seconds * 1e6, 1.0 / seconds,
                  dense / seconds);
    }
    std::printf("%-28s %14.3g   (kernel vs dense, max relative entry of K_C)\n",
                ("agreement/" + name).c_str(), agreement(name));
    const double one = reporter.seconds_per_pose["batch/" + name + "/1/real_time"];
    const double all =
        reporter.seconds_per_pose["batch/" + name + "/" + std::to_string(cores) + "/real_time"];
    std::printf(
        "%-28s %14.0f   flops per pose: %.2f GFLOP/s on 1 core (%.0f %% of its peak "
        "%.1f), %.2f on %u (%.0f %%); scaling 1 -> %u threads: %.2f\n",
        ("flops/" + name).c_str(), flops_per_pose, flops_per_pose / one * 1e-9,
        100.0 * flops_per_pose / one / peak_per_core, peak_per_core * 1e-9,
        flops_per_pose / all * 1e-9, cores, 100.0 * flops_per_pose / all / (peak_per_core * cores),
        cores, one / all);
  }
  const double kernel =
      reporter.seconds_per_pose["end-to-end/kernel-indices/iterations:1/real_time"];
  std::printf(
      "\nEnd to end, %zu poses of wrist-rehab, one field (effective-rot-stiffness), "
      "against the kernel with indices on the same poses (targets: .npy <= 3, CSV <= "
      "10, Python <= 1.3)\n",
      end_to_end_poses());
  for (const char* label : {"end-to-end/program-csv/iterations:1/real_time",
                            "end-to-end/program-npy/iterations:1/real_time",
                            "end-to-end/python-batch/iterations:1/manual_time"}) {
    const double seconds = reporter.seconds_per_pose[label];
    std::printf("%-50s %8.3f s  %6.2f x kernel (%.3f s)\n", label,
                seconds * static_cast<double>(end_to_end_poses()), seconds / kernel,
                kernel * static_cast<double>(end_to_end_poses()));
  }
  std::filesystem::remove_all(end_to_end_directory());
  msa::bench::print_parallel_summary(reporter.seconds_per_pose, cores);
  const double bare = reporter.seconds_per_pose["bare-lu-78x78-x3"];
  std::printf("%-28s %14.4f   (dense wrist-rehab / bare = %.2f)\n", "bare-lu-78x78-x3", bare * 1e6,
              reporter.seconds_per_pose["dense/wrist-rehab"] / bare);
  return 0;
}
