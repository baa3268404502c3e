#pragma once
// The generic parallel family's benchmarks (bench/parallel_bench.cpp), registered and summarised
// by bench/stiffness_bench.cpp's main.
#include <map>
#include <string>

namespace msa::bench {

void register_parallel_benchmarks(unsigned cores);
/// The summary lines from the same run's seconds per pose by benchmark name.
void print_parallel_summary(const std::map<std::string, double>& seconds_per_pose, unsigned cores);

}  // namespace msa::bench
