// msa-stiffness sweep STUDY --out DIR   and   msa-stiffness optimize STUDY --out DIR
// Design studies (docs/design-studies.md): DIR/designs.csv, DIR/sweep.json and a picture for a
// sweep; DIR/best.yaml, DIR/report.json, DIR/evaluations.csv, DIR/pareto.csv (several
// objectives), pictures and the optimum's map for an optimisation.
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <memory>
#include <numeric>
#include <optional>
#include <sstream>
#include <thread>

#include "commands.hpp"
#include "msa/errors.hpp"
#include "msa/io/design_yaml.hpp"
#include "msa/io/quantity.hpp"
#include "msa/study/report.hpp"
#include "msa/study/study.hpp"
#include "msa/study/study_yaml.hpp"
#include "msa/sys/directory_lock.hpp"
#include "msa/sys/output_files.hpp"
#include "msa/sys/text.hpp"
#include "progress.hpp"

namespace msa::cli {

namespace {

struct StudyOptions {
  std::string study_path, out;
  int threads = 0;
  bool json = false, quiet = false, progress = false, force = false;
  int top = 5;
  std::optional<std::string> seed, evaluations;  // checked by parse_count
};

// A count or a seed typed on the command line: digits only (CLI11 would read "-1" as 2^64 - 1),
// within [low, high].
std::uint64_t parse_count(const std::string& text, const std::string& flag, std::uint64_t low,
                          std::uint64_t high) {
  const bool digits = !text.empty() && text.size() <= 19 &&
                      text.find_first_not_of("0123456789") == std::string::npos;
  const std::uint64_t value = digits ? std::stoull(text) : 0;
  if (!digits || value < low || value > high) {
    throw UsageError(flag + ": expected an integer in [" + std::to_string(low) + ", " +
                     std::to_string(high) + "], got " + sys::quoted(text));
  }
  return value;
}

study::Study load_study_file(const std::string& path) {
  std::vector<std::string> warnings;
  study::Study s = study::load_study(path, &warnings);
  for (const std::string& warning : warnings) {
    std::cerr << warning << '\n';
  }
  return s;
}

// Designs a sweep evaluates at a time: a block's records (about 0.6 kB each) are all it holds.
constexpr std::size_t kSweepBlock = 65536;

void write_records(std::ostream& out, const study::Study& s,
                   const std::vector<study::DesignRecord>& records, bool header = true) {
  std::string text = header ? study::csv_line(study::record_columns(s)) : std::string();
  for (const study::DesignRecord& r : records) {
    text += study::csv_line(study::record_cells(s, r));
    if (text.size() > (1u << 20)) {
      out << text;
      text.clear();
    }
  }
  out << text;
}

// Columns of a table line up by code points (names may be UTF-8).
std::size_t display_width(const std::string& text) {
  std::size_t width = 0;
  for (const char c : text) {
    width += (static_cast<unsigned char>(c) & 0xC0) != 0x80 ? 1 : 0;
  }
  return width;
}

std::string shown(double value) {
  return std::isfinite(value) ? io::engineering(value, 5) : "-";
}

// The summary table of the best designs on stdout.
void print_summary(const study::Study& s, const std::vector<study::DesignRecord>& records,
                   const std::vector<std::size_t>& order, int top) {
  std::vector<std::string> header{"rank"};
  for (const study::Variable& v : s.variables) {
    header.push_back(v.key->key + (v.key->kind == io::QuantityKind::angle
                                       ? " (deg)"
                                       : std::string(" (") + io::bare_unit(v.key->kind) + ")"));
  }
  for (const study::Choice& c : s.choices) {
    header.push_back(c.key);
  }
  header.push_back("mode");
  for (const study::Objective& o : s.objectives) {
    header.push_back(o.measure.name() + " (" + o.measure.unit() + ")");
  }
  std::vector<std::vector<std::string>> rows;
  for (std::size_t n = 0; n < order.size() && static_cast<int>(rows.size()) < top; ++n) {
    const study::DesignRecord& r = records[order[n]];
    if (!r.evaluation.feasible) {
      break;
    }
    std::vector<std::string> row{std::to_string(rows.size() + 1)};
    for (std::size_t i = 0; i < s.variables.size(); ++i) {
      row.push_back(shown(r.x[i]));
    }
    for (std::size_t i = 0; i < s.choices.size(); ++i) {
      row.push_back(s.choices[i].labels[s.combinations[r.combination][i]]);
    }
    row.push_back(study::to_string(r.evaluation.mode));
    for (const double value : r.evaluation.objectives) {
      row.push_back(shown(value));
    }
    rows.push_back(row);
  }
  std::vector<std::size_t> width(header.size());
  for (std::size_t k = 0; k < header.size(); ++k) {
    width[k] = header[k].size();
    for (const auto& row : rows) {
      width[k] = std::max(width[k], display_width(row[k]));
    }
  }
  const auto print_row = [&](const std::vector<std::string>& row) {
    std::string line;
    for (std::size_t k = 0; k < row.size(); ++k) {
      line += (k ? "  " : "") + sys::escaped(row[k], 200) +
              std::string(width[k] - std::min(width[k], display_width(row[k])), ' ');
    }
    while (!line.empty() && line.back() == ' ') {
      line.pop_back();
    }
    std::cout << line << '\n';
  };
  print_row(header);
  for (const auto& row : rows) {
    print_row(row);
  }
}

// "feasible", or "infeasible: 'reachable' 0.65595 (min 0.7)" (every constraint it misses), or
// why it has no values: the base design's state beside the optimum (issue 27, item 8).
std::string baseline_state(const study::Study& s, const study::Evaluation& e) {
  if (!e.valid) {
    return "invalid: " + e.error;
  }
  if (e.feasible) {
    return "feasible";
  }
  const std::string missed = study::violations_text(s, e);
  return "infeasible" + (missed.empty()
                             ? std::string(" (an objective is undefined: no usable pose)")
                             : ": " + missed);
}

// The --out directory, created (with its missing parents) if need be, and locked for this run
// (sys::DirectoryLock: one run at a time). A run that fails before committing its files removes
// the directories its own mkdir made (only once it holds the lock: a run that loses the lock
// removes nothing, the winner may be writing there); keep() once they hold the run's files.
class OutputDirectory {
 public:
  explicit OutputDirectory(const std::string& out) : path_(out) {
    std::vector<std::filesystem::path> missing;  // the deepest first
    std::error_code error;
    for (std::filesystem::path p = std::filesystem::path(out).lexically_normal();
         !p.empty() && p != p.parent_path() && !std::filesystem::exists(p, error);
         p = p.parent_path()) {
      missing.push_back(p);
    }
    for (auto p = missing.rbegin(); p != missing.rend(); ++p) {
      if (::mkdir(p->c_str(), 0777) == 0) {
        created_.insert(created_.begin(), *p);
      } else if (errno != EEXIST) {
        const int reason = errno;
        remove_created();
        throw EnvironmentFailure("--out: cannot create the directory " + sys::quoted(out) + " (" +
                                 std::strerror(reason) + ")");
      }
    }
    if (!std::filesystem::is_directory(out, error)) {
      remove_created();
      throw EnvironmentFailure("--out: cannot create the directory " + sys::quoted(out) +
                               " (a file of that name exists)");
    }
    try {
      lock_.emplace(out, "--out");
    } catch (...) {
      created_.clear();  // another run holds it: its directory now
      throw;
    }
  }
  ~OutputDirectory() { remove_created(); }
  OutputDirectory(const OutputDirectory&) = delete;
  OutputDirectory& operator=(const OutputDirectory&) = delete;
  const std::string& path() const { return path_; }
  void keep() { created_.clear(); }

 private:
  void remove_created() {
    for (const std::filesystem::path& p : created_) {  // the deepest first; only empty ones go
      std::error_code ignored;
      std::filesystem::remove(p, ignored);
    }
    created_.clear();
  }
  std::string path_;
  std::vector<std::filesystem::path> created_;  // by this run's mkdir, the deepest first
  std::optional<sys::DirectoryLock> lock_;
};

// The longest run a study command starts without --force, s (docs/design-studies.md,
// "Estimates"); MSA_ESTIMATE_LIMIT_SECONDS overrides it (tests).
double estimate_limit() {
  const char* text = std::getenv("MSA_ESTIMATE_LIMIT_SECONDS");
  return text != nullptr ? std::strtod(text, nullptr) : 3600.0;
}

int thread_count(const StudyOptions& options) {
  return options.threads > 0 ? options.threads
                             : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
}

// The timed start of a study for its estimate: `rate` designs a second, from the last block.
struct Pilot {
  std::size_t done = 0;  ///< designs [0, done) evaluated
  double rate = 0.0;     ///< designs a second in the last block
  double seconds = 0.0;  ///< the pilot's own time, part of the run's
};

// Runs `run(first, last)` over blocks of one design per thread, then twice as many each time,
// until a block takes kPilotSeconds or `total` is done. The rate is the last block's: the first
// calls carry one-off costs (threads started, buffers and a robot's plan made) that made an
// estimate from one design per thread 5000 times too long for a one-pose sweep (11 h for 8 s).
template <class Run>
Pilot run_pilot(const StudyOptions& options, std::size_t total, Run&& run) {
  constexpr double kPilotSeconds = 0.25;
  Pilot pilot;
  std::size_t size = static_cast<std::size_t>(thread_count(options));
  while (pilot.done < total) {
    const std::size_t count = std::min({size, total - pilot.done, kSweepBlock});
    const auto start = std::chrono::steady_clock::now();
    run(pilot.done, pilot.done + count);
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    pilot.done += count;
    pilot.seconds += seconds;
    pilot.rate = static_cast<double>(count) / std::max(seconds, 1e-9);
    if (seconds >= kPilotSeconds) {
      break;
    }
    size *= 2;
  }
  return pilot;
}

// Before a long run: "sweep: 390,625 designs x 7,701 poses: about 40 min on 2 threads" for
// `total` designs (or evaluations) taking `estimate` seconds, on stderr unless --quiet; above
// estimate_limit() a UsageError naming --force (exit 2) unless it is given.
void check_estimate(const StudyOptions& options, const study::Study& s, const char* what,
                    const char* unit, std::size_t total, double estimate) {
  const int threads = thread_count(options);
  const std::string size = with_thousands(total) + " " + unit + " x " +
                           with_thousands(s.workspace.poses.size()) + " poses";
  const std::string text = "about " + about_duration(estimate) + " on " + std::to_string(threads) +
                           (threads == 1 ? " thread" : " threads");
  if (!options.quiet) {
    std::fprintf(stderr, "%s: %s: %s\n", what, size.c_str(), text.c_str());
  }
  const double limit = estimate_limit();
  if (estimate > limit && !options.force) {
    throw UsageError("--force: the " + std::string(what) + " of " + size + " would take " + text +
                     ", above the " + about_duration(limit) +
                     " a run takes without --force; give --force to run it, or fewer " + unit);
  }
}

int run_sweep(const StudyOptions& options) {
  const study::Study s = load_study_file(options.study_path);
  OutputDirectory directory(options.out);
  const std::string& dir = directory.path();
  sys::OutputFiles outputs;
  outputs.add_input(options.study_path, "STUDY");
  const std::string csv = dir + "/designs.csv", json = dir + "/sweep.json",
                    png = dir + "/sweep.png";
  std::ostream& csv_file = outputs.open(csv, "--out");
  std::ostream& json_file = outputs.open(json, "--out");
  const std::string png_temporary = outputs.reserve(png, "--out");
  const std::size_t total = study::sweep_size(s);
  const auto start = std::chrono::steady_clock::now();
  // Designs in blocks: each block's rows go to designs.csv, only the best `top` (and the best of
  // all, feasible or not) stay in memory (docs/reliability.md, "Bounds"). The first block is a
  // pilot (run_pilot), timed for the estimate (check_estimate), and kept.
  const std::vector<double> hypercube = study::sweep_hypercube(s);
  std::vector<study::DesignRecord> records;  // the best so far, in order of merit
  std::size_t feasible = 0;
  write_records(csv_file, s, {});
  const auto absorb = [&](std::vector<study::DesignRecord>& block) {
    write_records(csv_file, s, block, false);
    for (study::DesignRecord& r : block) {
      feasible += r.evaluation.feasible ? 1 : 0;
      records.push_back(std::move(r));
    }
    // Stable: of equal designs the earlier stays first, as in one sort of every design.
    std::stable_sort(records.begin(), records.end(),
                     [&](const study::DesignRecord& x, const study::DesignRecord& y) {
                       return study::better(s, x.evaluation, y.evaluation);
                     });
    records.resize(std::min<std::size_t>(records.size(), static_cast<std::size_t>(options.top)));
  };
  const Pilot pilot = run_pilot(options, total, [&](std::size_t first, std::size_t last) {
    std::vector<study::DesignRecord> block =
        study::sweep(s, first, last, options.threads, {}, hypercube);
    absorb(block);
  });
  check_estimate(options, s, "sweep", "designs", total,
                 pilot.seconds + static_cast<double>(total - pilot.done) / pilot.rate);
  ProgressPrinter bar(progress_mode(options.quiet, options.progress), "sweep", total, "designs");
  for (std::size_t first = pilot.done; first < total; first += kSweepBlock) {
    const std::size_t last = std::min(total, first + kSweepBlock);
    std::vector<study::DesignRecord> block =
        study::sweep(s, first, last, options.threads, bar.callback(first), hypercube);
    absorb(block);
  }
  bar.finish(total);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::vector<std::size_t> order(records.size());
  std::iota(order.begin(), order.end(), 0);
  nlohmann::json meta = study::study_json(s, invocation());
  meta["method"] = s.sweep.method == study::SweepSettings::Method::grid ? "grid" : "lhs";
  meta["points"] = s.sweep.points;
  meta["samples"] = s.sweep.samples;
  meta["seed"] = s.sweep.seed;
  meta["designs"] = total;
  meta["feasible"] = feasible;
  meta["seconds"] = seconds;
  nlohmann::json best = nlohmann::json::array();
  for (std::size_t n = 0; n < order.size() && static_cast<int>(best.size()) < options.top; ++n) {
    if (records[order[n]].evaluation.feasible) {
      best.push_back(study::record_json(s, records[order[n]]));
    }
  }
  meta["best"] = best;
  require_finite(meta);
  json_file << meta.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) << "\n";
  outputs.flush();
  run_python_module("msa_stiffness.study_plot",
                    {"sweep", outputs.written_path(0), outputs.written_path(1), png_temporary});
  outputs.commit();
  directory.keep();
  if (options.json) {
    print_json({{"study", s.name},
                {"designs", total},
                {"feasible", feasible},
                {"best", best},
                {"files", {csv, json, png}},
                {"seconds", seconds}});
  } else {
    std::cout << "sweep " << sys::escaped(s.name, 200) << ": " << total << " designs, " << feasible
              << " feasible";
    if (feasible > 0 && !s.objectives.empty()) {
      std::cout << "; the best " << std::min<std::size_t>(feasible, options.top) << ":\n";
      print_summary(s, records, order, options.top);
    } else {
      std::cout << "\n";
      if (!records.empty() && !s.constraints.empty() && feasible == 0) {
        const study::DesignRecord& r = records[order.front()];
        if (r.evaluation.valid && r.evaluation.violated >= 0) {
          std::cout << "no design meets every constraint; the least violating misses "
                    << study::violations_text(s, r.evaluation) << "\n";
        }
      }
    }
  }
  if (!options.quiet) {
    std::fprintf(stderr, "sweep: %zu designs in %.3f s; wrote %s, %s, %s\n", total, seconds,
                 sys::escaped(csv, 200).c_str(), sys::escaped(json, 200).c_str(),
                 sys::escaped(png, 200).c_str());
  }
  return 0;
}

// The indices of a study that a map can draw: its pose measures except clearance.
std::string map_indices(const study::Study& s) {
  std::vector<std::string> names;
  const auto add = [&](const study::Measure& m) {
    if (robot::find_pose_index(m.index) != nullptr &&
        std::find(names.begin(), names.end(), m.index) == names.end()) {
      names.push_back(m.index);
    }
  };
  for (const study::Objective& o : s.objectives) {
    add(o.measure);
  }
  for (const study::Constraint& c : s.constraints) {
    add(c.measure);
  }
  std::string list;
  for (const std::string& name : names) {
    list += (list.empty() ? "" : ",") + name;
  }
  return list.empty() ? "effective-rot-stiffness" : list;
}

// Runs `map` of the optimum (DIR/best.yaml, still a temporary file of `outputs`) into temporary
// files reserved in `outputs` for DIR/best-map.{csv,json,png}; the map's JSON records the command
// line it stands for. Returns the map's exit status (its message printed).
int run_optimum_map(const study::Study& s, const study::OptimizeResult& result,
                    sys::OutputFiles& outputs, const std::string& dir) {
  const std::string design = outputs.written_path(2);  // best.yaml, opened third
  const std::string prefix =
      outputs.reserve_group(dir + "/best-map", {".csv", ".json", ".png"}, "--out");
  std::string at;
  for (int k = 0; k < s.workspace.at.size(); ++k) {
    at += (k ? "," : "") + format_value(s.workspace.at(k));
  }
  std::string wrench;
  for (int k = 0; k < 6 && s.wrench != Vector6d::Zero(); ++k) {
    wrench += (k ? "," : "") + format_value(s.wrench(k));
  }
  // The map's arguments, reading `design_file` and writing `out_prefix`.
  const auto map_arguments = [&](const std::string& design_file, const std::string& out_prefix) {
    std::vector<std::string> arguments{"msa-stiffness",
                                       "map",
                                       design_file,
                                       "--grid",
                                       s.workspace.spec,
                                       "--at",
                                       at,
                                       "--mode",
                                       study::to_string(result.best.evaluation.mode),
                                       "--index",
                                       map_indices(s),
                                       "--point",
                                       s.at_tool_point ? "tool" : "centre",
                                       "--out",
                                       out_prefix,
                                       "--quiet",
                                       "--singularity-threshold",
                                       format_value(s.singularity_threshold)};
    if (!wrench.empty()) {
      arguments.push_back("--wrench");
      arguments.push_back(wrench);
      arguments.push_back("--wrench-frame");
      arguments.push_back(robot::to_string(s.wrench_frame));
    }
    return arguments;
  };
  const auto pointers = [](std::vector<std::string>& arguments) {
    std::vector<char*> argv;
    for (std::string& argument : arguments) {
      argv.push_back(argument.data());
    }
    return argv;
  };
  std::vector<std::string> as_typed = map_arguments(dir + "/best.yaml", dir + "/best-map");
  std::vector<char*> typed_argv = pointers(as_typed);
  const std::string shown =
      quoted_command_line(static_cast<int>(typed_argv.size()), typed_argv.data());
  std::vector<std::string> arguments = map_arguments(design, prefix);
  std::vector<char*> argv = pointers(arguments);
  const std::string saved = invocation();
  set_nested_invocation(shown);
  set_path_alias(design, dir + "/best.yaml");
  const int status = run_command_line(static_cast<int>(argv.size()), argv.data());
  set_path_alias("", "");
  set_invocation_text(saved);
  return status;
}

int run_optimize(const StudyOptions& options) {
  study::Study s = load_study_file(options.study_path);
  if (s.objectives.empty()) {
    throw UsageError(options.study_path +
                     ": key 'objectives': optimize needs at least one objective");
  }
  if (options.seed) {
    s.optimize.seed = parse_count(*options.seed, "--seed", 0, study::kMaxSeed);
  }
  if (options.evaluations) {
    s.optimize.evaluations = parse_count(*options.evaluations, "--evaluations",
                                         study::kMinEvaluations, study::kMaxEvaluations);
  }
  if (s.optimize.evaluations < study::minimum_evaluations(s)) {
    throw UsageError((options.evaluations ? std::string("--evaluations")
                                          : options.study_path + ": key 'optimize.evaluations'") +
                     ": expected " + study::evaluations_expected(s) + ", got " +
                     std::to_string(s.optimize.evaluations));
  }
  OutputDirectory directory(options.out);
  const std::string& dir = directory.path();
  // The estimate (check_estimate) from a pilot of the study's first sweep designs (run_pilot):
  // designs drawn over the variables' box, as the optimiser's are (the base design alone
  // is not typical: all its poses reachable, evaluated cold). A sweep design with `mode: any` is
  // evaluated in every mode, an optimiser's evaluation in one (a subproblem or gene per mode):
  // each pilot design counts as that many evaluations. Then the base design as written, for
  // comparison ("how much better than the default").
  const std::size_t modes = s.mode ? 1 : s.robot().working_modes(s.bases.front()).size();
  const Pilot pilot =
      run_pilot(options, std::min<std::size_t>(study::sweep_size(s), s.optimize.evaluations),
                [&](std::size_t first, std::size_t last) {
                  static_cast<void>(study::sweep(s, first, last, options.threads));
                });
  check_estimate(options, s, "optimize", "evaluations", s.optimize.evaluations,
                 pilot.seconds + static_cast<double>(s.optimize.evaluations) /
                                     (pilot.rate * static_cast<double>(modes)));
  study::EvaluationBuffers buffers;
  study::DesignRecord baseline;
  for (std::size_t i = 0; i < s.variables.size(); ++i) {
    baseline.x.push_back(
        study::to_file_units(*s.variables[i].key, s.variables[i].key->get(s.bases.front())));
  }
  baseline.evaluation = study::evaluate_design(s, s.bases.front(), options.threads, buffers);
  const auto start = std::chrono::steady_clock::now();
  ProgressPrinter bar(progress_mode(options.quiet, options.progress), "optimize",
                      s.optimize.evaluations, "evaluations");
  const study::OptimizeResult result = study::optimize(s, options.threads, bar.callback());
  bar.finish(result.evaluations);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  sys::OutputFiles outputs;
  outputs.add_input(options.study_path, "STUDY");
  const std::string report = dir + "/report.json", evaluations = dir + "/evaluations.csv",
                    best_yaml = dir + "/best.yaml", pareto_csv = dir + "/pareto.csv",
                    convergence_png = dir + "/convergence.png", pareto_png = dir + "/pareto.png";
  std::ostream& report_file = outputs.open(report, "--out");
  std::ostream& evaluations_file = outputs.open(evaluations, "--out");
  std::vector<std::string> files{report, evaluations};
  write_records(evaluations_file, s, result.all);
  if (result.feasible) {
    outputs.open(best_yaml, "--out") << s.robot().to_yaml(result.best_design);
    files.push_back(best_yaml);
  }
  const bool several = s.objectives.size() > 1;
  if (several) {
    write_records(outputs.open(pareto_csv, "--out"), s, result.pareto);
    files.push_back(pareto_csv);
  }
  nlohmann::json j = study::study_json(s, invocation());
  const nlohmann::json best = study::record_json(s, result.best);
  j["variables"] = best["variables"];
  j["choices"] = best["choices"];
  j["mode"] = best["mode"];
  j["objectives"] = best["objectives"];
  j["constraints"] = best["constraints"];
  j["feasible"] = result.feasible;
  j["reachable"] = best["reachable"];
  j["worst_pose"] = best["worst_pose"];
  if (best.contains("worst_pose_zyx_deg")) {
    j["worst_pose_zyx_deg"] = best["worst_pose_zyx_deg"];
  }
  j["baseline"] = study::record_json(s, baseline);
  j["evaluations"] = result.evaluations;
  j["method"] = result.method;
  j["seconds"] = seconds;
  j["seed"] = s.optimize.seed;
  j["threads"] = options.threads;
  j.update(study::history_json(s, result));  // history, history_meaning, hypervolume_reference
  if (several) {
    j["pareto"] = result.pareto.size();
    j["population"] = result.population;
  }
  j["violations"] = best["violations"];
  std::string unmet;
  if (!result.feasible) {
    // Every constraint the least violating design misses, with its value and limit (the values
    // of one design: a best value over all designs may come from one failing another constraint).
    const study::Evaluation& e = result.best.evaluation;
    if (e.valid && e.violated >= 0) {
      const std::vector<study::Violation> missed = study::violations(s, e);
      unmet = "no feasible design in " + std::to_string(result.evaluations) +
              " evaluations: the least violating design misses " +
              (missed.size() == 1 ? std::string("constraint ")
                                  : std::to_string(missed.size()) + " constraints: ") +
              study::violations_text(s, e);
      j["unmet_constraint"] = s.constraints[e.violated].measure.name();
      j["best_value_reached"] = study::number_or_null(e.constraints[e.violated]);
    } else {
      unmet = "no feasible design in " + std::to_string(result.evaluations) + " evaluations: " +
              (e.error.empty() ? std::string("no pose of the workspace is reachable") : e.error);
    }
    j["message"] = unmet;
  }
  j["files"] = files;
  require_finite(j);
  report_file << j.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) << "\n";
  const std::string convergence_temporary = outputs.reserve(convergence_png, "--out");
  const std::string pareto_temporary = several ? outputs.reserve(pareto_png, "--out") : "";
  outputs.flush();
  run_python_module("msa_stiffness.study_plot",
                    {"convergence", outputs.written_path(0), convergence_temporary});
  files.push_back(convergence_png);
  if (several) {
    run_python_module("msa_stiffness.study_plot",
                      {"pareto", outputs.written_path(0), outputs.written_path(1),
                       outputs.written_path(result.feasible ? 3 : 2), pareto_temporary});
    files.push_back(pareto_png);
  }
  // The optimum's map over the workspace (a grid or preset), by the map command itself, into
  // temporary files of this transaction: the directory gets every new file or none.
  const bool with_map = result.feasible && s.workspace.kind != "poses";
  if (with_map) {
    const int status = run_optimum_map(s, result, outputs, dir);
    if (status != 0) {
      return status;
    }
    for (const char* extension : {".csv", ".json", ".png"}) {
      files.push_back(dir + "/best-map" + extension);
    }
  }
  // What an earlier run left and this one does not write goes: the directory is this run's.
  const auto stale = [&](const std::string& path, bool written) {
    if (!written) {
      outputs.remove_on_commit(path, "--out");
    }
  };
  stale(best_yaml, result.feasible);
  stale(pareto_csv, several);
  stale(pareto_png, several);
  for (const char* extension : {".csv", ".json", ".png"}) {
    stale(dir + "/best-map" + extension, with_map);
  }
  outputs.commit();
  directory.keep();
  if (options.json) {
    nlohmann::json summary{{"study", s.name},
                           {"feasible", result.feasible},
                           {"variables", j["variables"]},
                           {"choices", j["choices"]},
                           {"mode", j["mode"]},
                           {"objectives", j["objectives"]},
                           {"evaluations", result.evaluations},
                           {"seconds", seconds},
                           {"files", files}};
    print_json(summary);
  } else if (result.feasible) {
    std::cout << "optimize " << sys::escaped(s.name, 200) << ": " << result.method << ", "
              << result.evaluations << " evaluations, " << io::engineering(seconds, 3) << " s\n";
    std::vector<study::DesignRecord> shown_records{result.best};
    print_summary(s, shown_records, {0}, 1);
    if (several) {
      std::cout << result.pareto.size() << " designs on the Pareto front (" << pareto_csv
                << "); best.yaml is the compromise nearest the ideal point\n";
    }
    for (std::size_t k = 0; k < s.objectives.size(); ++k) {
      const double base = baseline.evaluation.valid ? baseline.evaluation.objectives[k]
                                                    : std::numeric_limits<double>::quiet_NaN();
      std::cout << s.objectives[k].measure.name() << ": "
                << shown(result.best.evaluation.objectives[k]) << " "
                << s.objectives[k].measure.unit() << " (the base design: " << shown(base) << ")\n";
    }
    std::cout << "the base design is " << baseline_state(s, baseline.evaluation) << "\n";
    // The base design is not among the evaluations (the optimisers start from their own
    // samples): a small budget can end worse than it, which must not pass for an optimum.
    if (!several && baseline.evaluation.feasible &&
        study::better(s, baseline.evaluation, result.best.evaluation)) {
      std::cout << "the base design is better than the best found: best.yaml is not an "
                   "improvement; raise --evaluations (now "
                << s.optimize.evaluations << ")\n";
    }
  }
  if (!options.quiet) {
    std::string list;
    for (const std::string& f : files) {
      list += (list.empty() ? "" : ", ") + sys::escaped(f, 200);
    }
    std::fprintf(stderr, "optimize: %zu evaluations in %.3f s; wrote %s\n", result.evaluations,
                 seconds, list.c_str());
  }
  if (!result.feasible) {
    throw PoseError(unmet);
  }
  return 0;
}

void add_study_options(CLI::App& command, StudyOptions& options) {
  command.add_option("STUDY", options.study_path, "study file (YAML, docs/design-studies.md)")
      ->required();
  command.add_option("--out", options.out, "output directory (created if missing)")->required();
  command.add_option("--threads", options.threads, "threads (default: all cores)")
      ->check(CLI::Range(1, 1024));
  command.add_flag("--json", options.json, "machine-readable summary on stdout");
  command.add_flag("--quiet", options.quiet,
                   "no estimate, progress or file list on stderr (a refusal still is)");
  command.add_flag("--progress", options.progress,
                   "progress on stderr also when it is not a terminal (a line about every 10 s)");
  command.add_flag("--force", options.force,
                   "run even when the estimate is above 1 h (docs/design-studies.md)");
}

}  // namespace

void add_sweep_command(CLI::App& app, Runner& runner) {
  auto options = std::make_shared<StudyOptions>();
  CLI::App* command = app.add_subcommand(
      "sweep",
      "evaluates a grid or Latin hypercube of designs (times every choice and, for mode any, "
      "every working mode) over the study's workspace: DIR/designs.csv (one row per design), "
      "DIR/sweep.json, DIR/sweep.png; the best feasible designs on stdout");
  add_study_options(*command, *options);
  command->add_option("--top", options->top, "how many of the best designs to list (default 5)")
      ->check(CLI::Range(1, 1000));
  command->callback([options, &runner] { runner = [options] { return run_sweep(*options); }; });
}

void add_optimize_command(CLI::App& app, Runner& runner) {
  auto options = std::make_shared<StudyOptions>();
  CLI::App* command = app.add_subcommand(
      "optimize",
      "the constrained optimum of one objective (NLopt DIRECT-L then COBYLA) or the Pareto front "
      "of several (pagmo2 NSGA-II): DIR/best.yaml, DIR/report.json, DIR/evaluations.csv, "
      "DIR/pareto.csv, pictures and the optimum's map; exit 3 when no design is feasible");
  add_study_options(*command, *options);
  command->add_option("--seed", options->seed,
                      "random seed in [0, 4294967295] (default: the study's, else 1)");
  command->add_option("--evaluations", options->evaluations,
                      "evaluation budget in [10, 100000]: the most designs evaluated (default: "
                      "the study's, else 2000)");
  command->callback([options, &runner] { runner = [options] { return run_optimize(*options); }; });
}

}  // namespace msa::cli
