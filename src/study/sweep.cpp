// Sweeps (docs/design-studies.md, "Sweep"): a full-factorial grid or a Latin hypercube of the
// variables, times every combination of the choices, evaluated on all cores.
#include <atomic>
#include <charconv>
#include <chrono>
#include <cmath>
#include <exception>
#include <limits>
#include <mutex>
#include <random>
#include <thread>

#include "msa/constants.hpp"
#include "msa/errors.hpp"
#include "msa/study/study.hpp"

namespace msa::study {

namespace {

std::size_t points_per_combination(const Study& study) {
  if (study.variables.empty()) {
    return 1;
  }
  if (study.sweep.method == SweepSettings::Method::lhs) {
    return study.sweep.samples;
  }
  std::size_t count = 1;
  for (std::size_t i = 0; i < study.variables.size(); ++i) {
    count *= static_cast<std::size_t>(study.sweep.points);
  }
  return count;
}

// A uniform double in [0, 1) from 53 bits of the generator, and a uniform integer in [0, n)
// by rejection: both defined here, not by the standard library's distributions (whose output
// is left to each implementation), so that a seed gives the same designs everywhere.
double unit_uniform(std::mt19937_64& rng) {
  return static_cast<double>(rng() >> 11) * 0x1.0p-53;
}
std::size_t below(std::mt19937_64& rng, std::size_t n) {
  const std::uint64_t limit = ~std::uint64_t{0} - (~std::uint64_t{0} % n);
  std::uint64_t r = rng();
  while (r >= limit) {
    r = rng();
  }
  return static_cast<std::size_t>(r % n);
}

}  // namespace

// The Latin hypercube of the study's seed: samples x variables values in [0, 1): each variable's
// samples fall one in each of `samples` equal strata, in a random order (Fisher-Yates), at a
// random place inside the stratum (McKay, Beckman and Conover, Technometrics 21 (1979) 239).
// Row-major and flat: 8 bytes a value (at most kMaxSweepDesigns rows).
std::vector<double> sweep_hypercube(const Study& study) {
  if (study.sweep.method != SweepSettings::Method::lhs || study.variables.empty()) {
    return {};
  }
  const std::size_t n = study.sweep.samples, d = study.variables.size();
  std::mt19937_64 rng(study.sweep.seed);
  std::vector<double> unit(n * d);
  std::vector<std::uint32_t> order(n);
  for (std::size_t j = 0; j < d; ++j) {
    for (std::size_t k = 0; k < n; ++k) {
      order[k] = static_cast<std::uint32_t>(k);
    }
    for (std::size_t k = n; k > 1; --k) {
      std::swap(order[k - 1], order[below(rng, k)]);
    }
    for (std::size_t k = 0; k < n; ++k) {
      unit[k * d + j] =
          (static_cast<double>(order[k]) + unit_uniform(rng)) / static_cast<double>(n);
    }
  }
  return unit;
}

namespace {

std::vector<double> grid_point(const Study& study, std::size_t point) {
  std::vector<double> x(study.variables.size());
  const std::size_t p = static_cast<std::size_t>(study.sweep.points);
  // The last variable varies fastest.
  for (std::size_t i = study.variables.size(); i-- > 0;) {
    const Variable& v = study.variables[i];
    const std::size_t j = point % p;
    point /= p;
    x[i] = p == 1 ? 0.5 * (v.lower + v.upper)
                  : v.lower +
                        (v.upper - v.lower) * static_cast<double>(j) / static_cast<double>(p - 1);
  }
  return x;
}

DesignRecord record_at(const Study& study, std::size_t k, const std::vector<double>& hypercube) {
  const std::size_t per = points_per_combination(study);
  DesignRecord record;
  record.combination = k / per;
  const std::size_t point = k % per;
  if (study.sweep.method == SweepSettings::Method::lhs && !study.variables.empty()) {
    record.x.resize(study.variables.size());
    for (std::size_t i = 0; i < study.variables.size(); ++i) {
      const Variable& v = study.variables[i];
      record.x[i] = v.lower + (v.upper - v.lower) * hypercube[point * study.variables.size() + i];
    }
  } else {
    record.x = grid_point(study, point);
  }
  return record;
}

void evaluate_record(const Study& study, DesignRecord& record, EvaluationBuffers& buffers) {
  RobotDesign design;
  try {
    design = make_design(study, record.combination, record.x);
  } catch (const InvalidInput& error) {
    record.evaluation = Evaluation{};
    record.evaluation.error = error.what();
    return;
  }
  record.evaluation = evaluate_design(study, design, 1, buffers);
}

std::string number(double value) {
  if (!std::isfinite(value)) {
    return "";
  }
  char buffer[32];
  const auto [end, error] = std::to_chars(buffer, buffer + sizeof(buffer), value);
  return std::string(buffer, error == std::errc() ? end : buffer);
}

}  // namespace

std::size_t sweep_size(const Study& study) {
  return points_per_combination(study) * study.bases.size();
}

DesignRecord sweep_design(const Study& study, std::size_t k) {
  DesignRecord record = record_at(study, k, sweep_hypercube(study));
  EvaluationBuffers buffers;
  evaluate_record(study, record, buffers);
  return record;
}

std::vector<DesignRecord> sweep(const Study& study, std::size_t first, std::size_t last,
                                int threads, const std::function<void(std::size_t)>& progress) {
  return sweep(study, first, last, threads, progress, sweep_hypercube(study));
}

std::vector<DesignRecord> sweep(const Study& study, std::size_t first, std::size_t last,
                                int threads, const std::function<void(std::size_t)>& progress,
                                const std::vector<double>& hypercube) {
  last = std::min(last, sweep_size(study));
  first = std::min(first, last);
  std::vector<DesignRecord> records(last - first);
  for (std::size_t k = first; k < last; ++k) {
    records[k - first] = record_at(study, k, hypercube);
  }
  if (threads <= 0) {
    threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  }
  const std::size_t count = records.size();
  const std::size_t workers = std::max<std::size_t>(1, std::min<std::size_t>(threads, count));
  std::atomic<std::size_t> done{0};
  std::exception_ptr failure;
  std::atomic<bool> failed{false};
  std::mutex failure_mutex;
  // Designs are handed out one at a time (their costs differ: invalid designs cost nothing,
  // `any` costs one evaluation per mode); each result goes to its own slot, so the output does
  // not depend on the order.
  std::atomic<std::size_t> next{0};
  const auto work = [&] {
    EvaluationBuffers buffers;
    try {
      for (std::size_t k = next++; k < count; k = next++) {
        evaluate_record(study, records[k], buffers);
        ++done;
      }
    } catch (...) {
      const std::lock_guard<std::mutex> lock(failure_mutex);
      if (!failure) {
        failure = std::current_exception();
      }
      failed = true;
      next = count;
    }
  };
  std::vector<std::thread> pool;
  try {
    for (std::size_t t = 1; t < workers; ++t) {
      pool.emplace_back(work);
    }
  } catch (...) {
    next = count;
    for (std::thread& thread : pool) {
      thread.join();
    }
    throw;
  }
  if (progress) {
    // The calling thread reports progress while the workers run, then joins the work.
    std::thread last_worker(work);
    while (done.load() < count && !failed.load()) {
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
      progress(done.load());
    }
    last_worker.join();
  } else {
    work();
  }
  for (std::thread& thread : pool) {
    thread.join();
  }
  if (failure) {
    std::rethrow_exception(failure);
  }
  if (progress) {
    progress(count);
  }
  return records;
}

namespace {

// The measures' columns: each objective's and constraint's measure once (a constraint on an
// objective's measure shares its column), in the study's order.
std::vector<std::string> measure_columns(const Study& study) {
  std::vector<std::string> names;
  const auto add = [&](const Measure& m) {
    if (std::find(names.begin(), names.end(), m.name()) == names.end()) {
      names.push_back(m.name());
    }
  };
  for (const Objective& o : study.objectives) {
    add(o.measure);
  }
  for (const Constraint& c : study.constraints) {
    add(c.measure);
  }
  return names;
}

// "margin:NAME" per constraint; a second constraint on the same measure gets "#2".
std::vector<std::string> margin_columns(const Study& study) {
  std::vector<std::string> names;
  for (const Constraint& c : study.constraints) {
    std::string name = "margin:" + c.measure.name();
    for (int n = 2; std::find(names.begin(), names.end(), name) != names.end(); ++n) {
      name = "margin:" + c.measure.name() + "#" + std::to_string(n);
    }
    names.push_back(name);
  }
  return names;
}

}  // namespace

std::vector<std::string> record_columns(const Study& study) {
  std::vector<std::string> columns;
  for (const Variable& v : study.variables) {
    columns.push_back(v.key->key);
  }
  for (const Choice& c : study.choices) {
    columns.push_back(c.key);
  }
  columns.push_back("mode");
  for (const std::string& name : measure_columns(study)) {
    columns.push_back(name);
  }
  for (const std::string& name : margin_columns(study)) {
    columns.push_back(name);
  }
  columns.push_back("feasible");
  columns.push_back("violated");
  const robot::PoseCoordinates& coordinates = pose_coordinates(study.robot(), study.bases.front());
  for (int k = 0; k < coordinates.count; ++k) {
    columns.push_back(std::string("worst_") + coordinates.names[static_cast<std::size_t>(k)]);
  }
  columns.push_back("error");
  return columns;
}

std::vector<std::string> record_cells(const Study& study, const DesignRecord& record) {
  std::vector<std::string> cells;
  for (std::size_t i = 0; i < study.variables.size(); ++i) {
    cells.push_back(number(record.x[i]));
  }
  for (std::size_t i = 0; i < study.choices.size(); ++i) {
    cells.push_back(study.choices[i].labels[study.combinations[record.combination][i]]);
  }
  const Evaluation& e = record.evaluation;
  cells.push_back(e.valid ? to_string(e.mode) : "");
  for (const std::string& name : measure_columns(study)) {
    double value = std::numeric_limits<double>::quiet_NaN();
    for (std::size_t i = 0; i < study.objectives.size() && e.valid; ++i) {
      if (study.objectives[i].measure.name() == name) {
        value = e.objectives[i];
      }
    }
    for (std::size_t i = 0; i < study.constraints.size() && e.valid; ++i) {
      if (study.constraints[i].measure.name() == name) {
        value = e.constraints[i];
      }
    }
    cells.push_back(number(value));
  }
  for (std::size_t i = 0; i < study.constraints.size(); ++i) {
    cells.push_back(e.valid ? number(e.margins[i]) : "");
  }
  cells.push_back(e.feasible ? "1" : "0");
  // Every constraint not met, separated by ';' (a name holds no ';': INDEX or INDEX:OVER).
  std::string violated;
  for (const Violation& v : violations(study, e)) {
    violated += (violated.empty() ? "" : ";") + study.constraints[v.constraint].measure.name();
  }
  cells.push_back(violated);
  const robot::Pose worst = worst_pose_as_written(study, e);
  for (int k = 0; k < worst.size(); ++k) {
    cells.push_back(e.valid ? number(worst(k)) : "");
  }
  cells.push_back(e.error);
  return cells;
}

}  // namespace msa::study
