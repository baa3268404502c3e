// Benchmarks of the generic parallel family (robot: parallel, docs/parallel-robot.md): one pose
// (inverse kinematics, the structure at the pose, its condensation at P), many poses on every
// core, the program end to end on a poses file (batch --out .npy), and the spherical robot
// through the generic family against the structure model of its own family (targets of issue 28:
// at least 20,000 poses/s on 2 threads for the hexapod and the Delta end to end; the spherical
// robot within 3x the structure model).
#include "parallel_bench.hpp"

#include <benchmark/benchmark.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>

#include "msa/io/parallel_design_yaml.hpp"
#include "msa/parallel/batch.hpp"
#include "msa/sys/process.hpp"

namespace msa::bench {

namespace {

constexpr std::size_t kEndToEndPoses = 20000;

const parallel::BatchPlan& plan_named(const std::string& name) {
  static std::map<std::string, parallel::BatchPlan> cache;
  const auto found = cache.find(name);
  if (found != cache.end()) {
    return found->second;
  }
  return cache
      .emplace(name, parallel::make_batch_plan(io::load_parallel_design(
                         std::string(MSA_SOURCE_DIR) + "/examples/parallel/" + name + ".yaml")))
      .first->second;
}

// Poses around the reference assembly (lengths +-30 mm, angles +-6 deg), SI, every one reachable
// (checked), fixed seed.
const std::vector<robot::Pose>& poses_named(const std::string& name) {
  static std::map<std::string, std::vector<robot::Pose>> cache;
  const auto found = cache.find(name);
  if (found != cache.end()) {
    return found->second;
  }
  const parallel::BatchPlan& plan = plan_named(name);
  const parallel::PoseSpecification& spec = plan.design.pose;
  std::mt19937 rng(28);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::vector<robot::Pose> poses;
  parallel::PoseWork work;
  while (poses.size() < kEndToEndPoses) {
    robot::Pose pose(static_cast<Eigen::Index>(spec.chosen.size()));
    for (std::size_t k = 0; k < spec.chosen.size(); ++k) {
      const bool angle = parallel::is_angle(spec.chosen[k]);
      pose(static_cast<Eigen::Index>(k)) =
          spec.reference(static_cast<int>(spec.chosen[k])) + (angle ? 0.1 : 0.03) * unit(rng);
    }
    robot::PoseResult result;
    parallel::evaluate_pose(plan, pose, robot::BatchRequest{}, work, result);
    if (result.status == robot::PoseStatus::ok) {
      poses.push_back(pose);
    }
  }
  return cache.emplace(name, poses).first->second;
}

void per_pose(benchmark::State& state, std::size_t poses) {
  state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(poses));
  state.counters["us_per_pose"] = benchmark::Counter(
      static_cast<double>(state.iterations()) * static_cast<double>(poses) * 1e-6,
      benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

// One pose at a time on one thread, with `indices` (what a map of one index asks).
void BM_ParallelPose(benchmark::State& state, const std::string& name) {
  const parallel::BatchPlan& plan = plan_named(name);
  const std::vector<robot::Pose>& poses = poses_named(name);
  robot::BatchRequest request;
  request.indices = true;
  parallel::PoseWork work;
  robot::PoseResult result;
  std::size_t k = 0;
  for (auto _ : state) {
    parallel::evaluate_pose(plan, poses[k++ % poses.size()], request, work, result);
    benchmark::DoNotOptimize(result.K.data());
  }
  per_pose(state, 1);
}

// The library's batch on `threads` threads over kEndToEndPoses poses.
void BM_ParallelBatch(benchmark::State& state, const std::string& name) {
  const parallel::BatchPlan& plan = plan_named(name);
  const std::vector<robot::Pose>& poses = poses_named(name);
  robot::BatchRequest request;
  request.indices = true;
  std::vector<robot::PoseResult> results;
  for (auto _ : state) {
    parallel::evaluate_batch(plan, poses, request, static_cast<int>(state.range(0)), results);
    benchmark::DoNotOptimize(results.data());
  }
  per_pose(state, poses.size());
}

std::filesystem::path poses_file(const std::string& name) {
  const std::filesystem::path path =
      std::filesystem::temp_directory_path() / ("msa-bench-parallel-" + name + ".csv");
  const parallel::BatchPlan& plan = plan_named(name);
  std::ofstream csv(path);
  const parallel::PoseSpecification& spec = plan.design.pose;
  for (std::size_t k = 0; k < spec.chosen.size(); ++k) {
    csv << (k ? "," : "") << parallel::to_string(spec.chosen[k]);
  }
  csv << "\n";
  csv.precision(17);
  for (const robot::Pose& pose : poses_named(name)) {
    for (Eigen::Index k = 0; k < pose.size(); ++k) {
      const bool angle = parallel::is_angle(spec.chosen[static_cast<std::size_t>(k)]);
      csv << (k ? "," : "") << (angle ? pose(k) * 180.0 / 3.14159265358979323846 : pose(k));
    }
    csv << "\n";
  }
  return path;
}

// `msa-stiffness batch FILE --poses poses.csv --fields effective-trans-stiffness --out k.npy`.
void BM_ParallelProgram(benchmark::State& state, const std::string& name) {
  const std::filesystem::path poses = poses_file(name);
  const std::filesystem::path out = poses.parent_path() / ("msa-bench-parallel-" + name + ".npy");
  for (auto _ : state) {
    sys::ProcessRequest request;
    request.arguments = {MSA_PROGRAM,
                         "batch",
                         std::string(MSA_SOURCE_DIR) + "/examples/parallel/" + name + ".yaml",
                         "--poses",
                         poses.string(),
                         "--fields",
                         "effective-trans-stiffness",
                         "--quiet",
                         "--out",
                         out.string()};
    if (!sys::run_process(request).succeeded()) {
      state.SkipWithError("the program failed");
    }
  }
  std::filesystem::remove(poses);
  std::filesystem::remove(out);
  per_pose(state, kEndToEndPoses);
}

}  // namespace

void register_parallel_benchmarks(unsigned cores) {
  for (const std::string name : {"hexapod", "delta", "spherical-3rrr", "3prs"}) {
    benchmark::RegisterBenchmark(("parallel/pose/" + name).c_str(), BM_ParallelPose, name);
  }
  for (const std::string name : {"hexapod", "delta"}) {
    benchmark::RegisterBenchmark(("parallel/batch/" + name).c_str(), BM_ParallelBatch, name)
        ->Arg(static_cast<int>(cores))
        ->Iterations(1)
        ->Unit(benchmark::kSecond)
        ->UseRealTime();
    benchmark::RegisterBenchmark(("end-to-end/parallel-npy/" + name).c_str(), BM_ParallelProgram,
                                 name)
        ->Iterations(1)
        ->Unit(benchmark::kSecond)
        ->UseRealTime();
  }
}

void print_parallel_summary(const std::map<std::string, double>& seconds_per_pose, unsigned cores) {
  const auto seconds = [&](const std::string& label) {
    const auto found = seconds_per_pose.find(label);
    return found == seconds_per_pose.end() ? 0.0 : found->second;
  };
  std::printf(
      "\nThe generic parallel family (targets: >= 20,000 poses/s end to end on 2 threads "
      "for the hexapod and the Delta; the spherical robot within 3x the structure "
      "model)\n");
  for (const std::string name : {"hexapod", "delta"}) {
    const double batch =
        seconds("parallel/batch/" + name + "/" + std::to_string(cores) + "/iterations:1/real_time");
    const double program = seconds("end-to-end/parallel-npy/" + name + "/iterations:1/real_time");
    if (batch > 0.0 && program > 0.0) {
      std::printf("%-16s library %9.0f poses/s on %u threads, program (.npy) %9.0f poses/s\n",
                  name.c_str(), 1.0 / batch, cores, 1.0 / program);
    }
  }
  const double generic = seconds("parallel/pose/spherical-3rrr");
  const double structure = seconds("structure/wrist-rehab");
  if (generic > 0.0 && structure > 0.0) {
    std::printf(
        "spherical-3rrr through the generic family: %.1f us a pose, %.2f x the structure "
        "model of its family (%.1f us)\n",
        generic * 1e6, generic / structure, structure * 1e6);
  }
}

}  // namespace msa::bench
