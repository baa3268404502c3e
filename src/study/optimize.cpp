// Optimisation (docs/design-studies.md, "Optimise"). One objective: per combination of the
// choices (and per working mode for `any`), a deterministic global search (NLopt's DIRECT-L,
// Gablonsky and Kelley 2001) on the penalised objective, then a local polish with the
// constraints (COBYLA, Powell 1994) from its best point. Several objectives: NSGA-II (pagmo2,
// Deb et al. 2002) over the variables and the combination as an integer, infeasible designs
// dominated by every feasible one. In both, every evaluation is kept, and the answer is the best
// feasible design evaluated (the front of the feasible ones): never worse than anything seen.
#include <nlopt.hpp>
#include <pagmo/algorithms/nsga2.hpp>
#include <pagmo/batch_evaluators/member_bfe.hpp>
#include <pagmo/bfe.hpp>
#include <pagmo/population.hpp>
#include <pagmo/problem.hpp>
#include <pagmo/utils/hypervolume.hpp>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <exception>
#include <limits>
#include <memory>
#include <mutex>
#include <thread>

#include "msa/errors.hpp"
#include "msa/study/report.hpp"
#include "msa/study/study.hpp"

namespace msa::study {

namespace {

// Objective values of infeasible designs: above every feasible one (whose normalised values
// stay within a few units of 1 in magnitude), ordered by their violation.
constexpr double kInfeasible = 1e3;

struct Subproblem {
  std::size_t combination = 0;
  std::optional<WorkingMode> mode;  // set for `any`: one mode per subproblem
};

std::vector<Subproblem> subproblems(const Study& study, bool split_modes) {
  std::vector<Subproblem> list;
  for (std::size_t c = 0; c < study.bases.size(); ++c) {
    if (!split_modes || study.mode) {
      list.push_back({c, study.mode});
      continue;
    }
    for (const WorkingMode& mode : study.robot().working_modes(study.bases[c])) {
      list.push_back({c, mode});
    }
  }
  return list;
}

double scaled_objective(const Study& study, const DesignRecord& r, std::size_t k, double scale);

ConvergencePoint convergence_point(std::size_t evaluations, double best) {
  ConvergencePoint point;
  point.evaluations = evaluations;
  point.best = best;
  return point;
}

// Every evaluation of a run, the best so far and, with several objectives, the feasible
// non-dominated designs (kept as each design arrives: a design dominated once stays dominated,
// and what a newcomer dominates leaves, so the set equals the non-dominated subset of all the
// feasible records at any time, in O(front) a design instead of O(records^2) a generation).
class Archive {
 public:
  explicit Archive(const Study& study) : study_(study) {}

  void add(const DesignRecord& record) {
    const std::lock_guard<std::mutex> lock(mutex_);
    records_.push_back(record);
    if (!has_best_ || better(study_, record.evaluation, best_.evaluation)) {
      best_ = record;
      has_best_ = true;
    }
    if (study_.objectives.size() == 1 && best_.evaluation.feasible) {
      history_.push_back(convergence_point(records_.size(), best_.evaluation.objectives[0]));
    }
    if (study_.objectives.size() > 1 && record.evaluation.feasible) {
      add_to_front(records_.size() - 1);
    }
  }
  std::size_t size() const { return records_.size(); }
  const std::vector<DesignRecord>& records() const { return records_; }
  const DesignRecord& best() const { return best_; }
  bool has_best() const { return has_best_; }
  std::vector<ConvergencePoint>& history() { return history_; }
  /// The front's records in the order they arrived.
  const std::vector<std::size_t>& front() const { return front_; }
  /// The front's objectives to minimise (signed, as scaled_objective with scale 1), m a member.
  const std::vector<double>& front_values() const { return front_values_; }

 private:
  void add_to_front(std::size_t k) {
    const DesignRecord& r = records_[k];
    const std::size_t m = study_.objectives.size();
    // The objectives to minimise (signed), flat per front member: the comparisons touch no
    // record (a front of 1e4 designs is checked 1e5 times in a long run).
    std::vector<double> g(m);
    for (std::size_t j = 0; j < m; ++j) {
      g[j] = scaled_objective(study_, r, j, 1.0);
    }
    const auto compare = [&](const double* f) {  // -1: f dominates g, 1: g dominates f, 0
      bool f_better = false, g_better = false;
      for (std::size_t j = 0; j < m; ++j) {
        f_better = f_better || f[j] < g[j];
        g_better = g_better || g[j] < f[j];
      }
      return f_better == g_better ? 0 : (f_better ? -1 : 1);
    };
    for (std::size_t i = 0; i < front_.size(); ++i) {
      const double* f = &front_values_[i * m];
      const int order = compare(f);
      if (order < 0) {
        return;
      }
      if (order == 0 && std::equal(g.begin(), g.end(), f)) {
        const DesignRecord& other = records_[front_[i]];
        if (other.combination == r.combination && other.x == r.x &&
            other.evaluation.mode == r.evaluation.mode) {
          return;  // a repeat
        }
      }
    }
    std::size_t kept = 0;
    for (std::size_t i = 0; i < front_.size(); ++i) {
      if (compare(&front_values_[i * m]) <= 0) {  // not dominated by the newcomer
        front_[kept] = front_[i];
        std::copy_n(&front_values_[i * m], m, &front_values_[kept * m]);
        ++kept;
      }
    }
    front_.resize(kept);
    front_values_.resize(kept * m);
    front_.push_back(k);
    front_values_.insert(front_values_.end(), g.begin(), g.end());
  }

  const Study& study_;
  std::mutex mutex_;
  std::vector<DesignRecord> records_;
  DesignRecord best_;
  bool has_best_ = false;
  std::vector<ConvergencePoint> history_;
  std::vector<std::size_t> front_;
  std::vector<double> front_values_;  // m per member of front_
};

// Evaluates the variables in the unit cube `u` for one subproblem.
DesignRecord evaluate_unit(const Study& study, const Subproblem& sub, const double* u, int threads,
                           EvaluationBuffers& buffers) {
  DesignRecord record;
  record.combination = sub.combination;
  record.x.resize(study.variables.size());
  for (std::size_t i = 0; i < study.variables.size(); ++i) {
    const Variable& v = study.variables[i];
    const double t = std::clamp(u[i], 0.0, 1.0);
    record.x[i] = v.lower + (v.upper - v.lower) * t;
  }
  try {
    const RobotDesign design = make_design(study, record.combination, record.x);
    record.evaluation = evaluate_design(study, design, sub.mode, threads, buffers);
  } catch (const InvalidInput& error) {
    record.evaluation = Evaluation{};
    record.evaluation.error = error.what();
  }
  return record;
}

// The objective k of a record, to be minimised, divided by a reference magnitude.
double scaled_objective(const Study& study, const DesignRecord& r, std::size_t k, double scale) {
  const double value = r.evaluation.objectives[k];
  return (study.objectives[k].maximize ? -value : value) / scale;
}

double penalised(const Study& study, const DesignRecord& r, std::size_t k, double scale) {
  if (!r.evaluation.valid) {
    return 2.0 * kInfeasible;
  }
  if (!r.evaluation.feasible) {
    return kInfeasible + std::min(r.evaluation.violation, kInfeasible / 2);
  }
  return scaled_objective(study, r, k, scale);
}

// Per constraint, the relative amount by which it is not met (<= 0 when met), for COBYLA.
double constraint_excess(const Study& study, const DesignRecord& r, std::size_t c) {
  if (!r.evaluation.valid || std::isnan(r.evaluation.constraints[c])) {
    return 1.0;
  }
  const Constraint& constraint = study.constraints[c];
  const double value = r.evaluation.constraints[c];
  double excess = -std::numeric_limits<double>::infinity();
  const auto scale = [](double limit) { return std::abs(limit) > 0.0 ? std::abs(limit) : 1.0; };
  if (constraint.min) {
    excess = std::max(excess, (*constraint.min - value) / scale(*constraint.min));
  }
  if (constraint.max) {
    excess = std::max(excess, (value - *constraint.max) / scale(*constraint.max));
  }
  return excess;
}

// The objectives' reference magnitudes: their absolute values at the middle of the box of the
// first combination (1 where zero or undefined), so that penalties dominate any feasible value.
std::vector<double> reference_scales(const Study& study, int threads) {
  EvaluationBuffers buffers;
  const std::vector<double> middle(study.variables.size(), 0.5);
  const DesignRecord r =
      evaluate_unit(study, Subproblem{0, study.mode}, middle.data(), threads, buffers);
  std::vector<double> scales(study.objectives.size(), 1.0);
  for (std::size_t k = 0; k < scales.size() && r.evaluation.valid; ++k) {
    const double value = std::abs(r.evaluation.objectives[k]);
    if (std::isfinite(value) && value > 0.0) {
      scales[k] = value;
    }
  }
  return scales;
}

struct Progress {
  const std::function<void(std::size_t)>& callback;
  std::size_t last = 0;
  void operator()(std::size_t done) {
    if (callback && (done - last >= 50 || done < last)) {
      last = done;
      callback(done);
    }
  }
};

struct NloptContext {
  const Study* study;
  const Subproblem* sub;
  Archive* archive;
  EvaluationBuffers* buffers;
  int threads;
  double scale;
  Progress* progress;
  bool penalise;
  // The last evaluation, shared by the objective and the constraints of the same point.
  std::vector<double> last_u;
  DesignRecord last;
  std::size_t objective = 0;  // the objective minimised (its scaled, signed value)
  // The archive's size at which the search stops: the budget is a hard limit, whatever the
  // algorithm's own count of evaluations (NLopt counts the cached repeats too).
  std::size_t limit = std::numeric_limits<std::size_t>::max();
};

const DesignRecord& evaluate_cached(NloptContext& c, const double* u) {
  const std::size_t n = c.study->variables.size();
  if (c.last_u.size() == n && std::equal(c.last_u.begin(), c.last_u.end(), u)) {
    return c.last;
  }
  if (c.archive->size() >= c.limit) {
    throw nlopt::forced_stop();  // NLopt ends the run; run_nlopt keeps what was found
  }
  c.last = evaluate_unit(*c.study, *c.sub, u, c.threads, *c.buffers);
  c.last_u.assign(u, u + n);
  c.archive->add(c.last);
  (*c.progress)(c.archive->size());
  return c.last;
}

double nlopt_objective(unsigned n, const double* u, double* gradient, void* data) {
  (void)n;
  (void)gradient;  // derivative-free algorithms only
  NloptContext& c = *static_cast<NloptContext*>(data);
  const DesignRecord& r = evaluate_cached(c, u);
  if (c.penalise) {
    return penalised(*c.study, r, c.objective, c.scale);
  }
  if (!r.evaluation.valid || std::isnan(r.evaluation.objectives[c.objective])) {
    return 2.0 * kInfeasible;
  }
  return scaled_objective(*c.study, r, c.objective, c.scale);
}

void nlopt_constraints(unsigned m, double* result, unsigned n, const double* u, double* gradient,
                       void* data) {
  (void)n;
  (void)gradient;
  NloptContext& c = *static_cast<NloptContext*>(data);
  const DesignRecord& r = evaluate_cached(c, u);
  for (unsigned j = 0; j < m; ++j) {
    result[j] = constraint_excess(*c.study, r, j);
  }
}

void run_nlopt(nlopt::opt& opt, std::vector<double>& u) {
  double value = 0.0;
  try {
    opt.optimize(u, value);
  } catch (const nlopt::roundoff_limited&) {
    // The best point so far is kept in the archive: a roundoff stop is an answer, not a failure.
  } catch (const nlopt::forced_stop&) {
    // The budget is spent (evaluate_cached): the archive holds the answer.
  }
}

// COBYLA from u (the unit cube) on the context's objective, with the constraints as such.
void polish(NloptContext& context, std::vector<double>& u, std::size_t evaluations) {
  const std::size_t n = u.size();
  const Study& study = *context.study;
  context.penalise = false;
  context.limit = context.archive->size() + evaluations;
  nlopt::opt local(nlopt::LN_COBYLA, static_cast<unsigned>(n));
  local.set_lower_bounds(std::vector<double>(n, 0.0));
  local.set_upper_bounds(std::vector<double>(n, 1.0));
  local.set_min_objective(nlopt_objective, &context);
  if (!study.constraints.empty()) {
    local.add_inequality_mconstraint(nlopt_constraints, &context,
                                     std::vector<double>(study.constraints.size(), 1e-9));
  }
  local.set_maxeval(static_cast<int>(std::min<std::size_t>(evaluations, 1u << 30)));
  local.set_xtol_rel(1e-7);
  local.set_initial_step(std::vector<double>(n, 0.05));
  run_nlopt(local, u);
}

OptimizeResult optimize_one(const Study& study, int threads,
                            const std::function<void(std::size_t)>& callback) {
  const std::vector<Subproblem> subs = subproblems(study, true);
  const std::vector<double> scales = reference_scales(study, threads);
  Archive archive(study);
  Progress progress{callback};
  EvaluationBuffers buffers;
  const std::size_t n = study.variables.size();
  // The budget is the total: split evenly over the subproblems (the first ones get the
  // remainder), at least one evaluation each (minimum_evaluations, checked by optimize()).
  const std::size_t budget = study.optimize.evaluations;
  nlopt::srand(study.optimize.seed);
  for (std::size_t s = 0; s < subs.size(); ++s) {
    const Subproblem& sub = subs[s];
    const std::size_t per = budget / subs.size() + (s < budget % subs.size() ? 1 : 0);
    NloptContext context{&study,    &sub,      &archive, &buffers, threads,
                         scales[0], &progress, true,     {},       {}};
    const std::size_t before = archive.size();
    context.limit = before + per;
    if (n == 0) {
      const double none = 0.0;
      evaluate_cached(context, &none);
      continue;
    }
    // Global: DIRECT-L on the penalised objective (box constraints only), 60 % of the share.
    std::vector<double> u(n, 0.5);
    {
      nlopt::opt global(nlopt::GN_DIRECT_L, static_cast<unsigned>(n));
      global.set_lower_bounds(std::vector<double>(n, 0.0));
      global.set_upper_bounds(std::vector<double>(n, 1.0));
      global.set_min_objective(nlopt_objective, &context);
      context.limit = before + std::max<std::size_t>(1, per * 6 / 10);
      global.set_maxeval(static_cast<int>(context.limit - before));
      run_nlopt(global, u);
    }
    // Local: COBYLA from the best point of this subproblem, the constraints as such.
    const DesignRecord* start = nullptr;
    for (std::size_t k = before; k < archive.size(); ++k) {
      const DesignRecord& r = archive.records()[k];
      if (start == nullptr || better(study, r.evaluation, start->evaluation)) {
        start = &r;
      }
    }
    for (std::size_t i = 0; i < n && start != nullptr; ++i) {
      const Variable& v = study.variables[i];
      u[i] = v.upper > v.lower ? (start->x[i] - v.lower) / (v.upper - v.lower) : 0.5;
    }
    const std::size_t used = archive.size() - before;
    if (used < per) {
      polish(context, u, per - used);
    }
  }
  OptimizeResult result;
  result.method = "DIRECT-L + COBYLA (NLopt " + std::to_string(nlopt::version_major()) + "." +
                  std::to_string(nlopt::version_minor()) + ")";
  result.evaluations = archive.size();
  result.all = archive.records();
  result.best = archive.best();
  result.feasible = result.best.evaluation.feasible;
  result.history = archive.history();
  return result;
}

// NSGA-II's problem: the unit cube of the variables and, with several subproblems, an integer
// selecting one; objectives minimised, infeasible designs pushed above every feasible one.
struct ParetoProblem {
  const Study* study = nullptr;
  std::shared_ptr<std::vector<Subproblem>> subs;
  std::shared_ptr<Archive> archive;
  std::vector<double> scales;
  int threads = 1;
  std::shared_ptr<Progress> progress;

  std::size_t dimension() const { return study->variables.size() + (subs->size() > 1 ? 1 : 0); }

  DesignRecord evaluate(const double* z, EvaluationBuffers& buffers) const {
    const std::size_t n = study->variables.size();
    const std::size_t s =
        subs->size() > 1 ? std::min(subs->size() - 1,
                                    static_cast<std::size_t>(std::llround(std::max(0.0, z[n]))))
                         : 0;
    const double none = 0.0;
    return evaluate_unit(*study, (*subs)[s], n == 0 ? &none : z, 1, buffers);
  }

  pagmo::vector_double objectives_of(const DesignRecord& r) const {
    pagmo::vector_double f(study->objectives.size());
    for (std::size_t k = 0; k < f.size(); ++k) {
      f[k] = penalised(*study, r, k, scales[k]);
    }
    return f;
  }

  pagmo::vector_double fitness(const pagmo::vector_double& z) const {
    EvaluationBuffers buffers;
    const DesignRecord r = evaluate(z.data(), buffers);
    archive->add(r);
    return objectives_of(r);
  }

  // The population on every thread; results are kept in the population's order, so the archive
  // and the search do not depend on the thread count.
  pagmo::vector_double batch_fitness(const pagmo::vector_double& zs) const {
    const std::size_t d = dimension();
    const std::size_t count = zs.size() / d;
    std::vector<DesignRecord> records(count);
    std::atomic<std::size_t> next{0};
    std::exception_ptr failure;
    std::mutex failure_mutex;
    const auto work = [&] {
      EvaluationBuffers buffers;
      try {
        for (std::size_t k = next++; k < count; k = next++) {
          records[k] = evaluate(zs.data() + k * d, buffers);
        }
      } catch (...) {
        const std::lock_guard<std::mutex> lock(failure_mutex);
        failure = failure ? failure : std::current_exception();
        next = count;
      }
    };
    std::vector<std::thread> pool;
    const std::size_t workers = std::max<std::size_t>(1, std::min<std::size_t>(threads, count));
    for (std::size_t t = 1; t < workers; ++t) {
      pool.emplace_back(work);
    }
    work();
    for (std::thread& thread : pool) {
      thread.join();
    }
    if (failure) {
      std::rethrow_exception(failure);
    }
    pagmo::vector_double f;
    for (const DesignRecord& r : records) {
      archive->add(r);
      const pagmo::vector_double fr = objectives_of(r);
      f.insert(f.end(), fr.begin(), fr.end());
    }
    (*progress)(archive->size());
    return f;
  }

  std::pair<pagmo::vector_double, pagmo::vector_double> get_bounds() const {
    pagmo::vector_double lower(dimension(), 0.0), upper(dimension(), 1.0);
    if (subs->size() > 1) {
      upper.back() = static_cast<double>(subs->size() - 1);
    }
    return {lower, upper};
  }
  pagmo::vector_double::size_type get_nobj() const { return study->objectives.size(); }
  pagmo::vector_double::size_type get_nix() const { return subs->size() > 1 ? 1 : 0; }
  std::string get_name() const { return "msa-stiffness design study"; }
};

// The feasible non-dominated records, without repeats, sorted by the first objective.
std::vector<DesignRecord> pareto_front(const Study& study, const Archive& archive) {
  std::vector<DesignRecord> front;
  for (const std::size_t k : archive.front()) {
    front.push_back(archive.records()[k]);
  }
  std::sort(front.begin(), front.end(), [&](const DesignRecord& a, const DesignRecord& b) {
    return scaled_objective(study, a, 0, 1.0) < scaled_objective(study, b, 0, 1.0);
  });
  return front;
}

// The front's compromise: the design nearest the ideal point in the Chebyshev sense, each
// objective normalised by its range over the front.
std::size_t compromise(const Study& study, const std::vector<DesignRecord>& front) {
  const std::size_t m = study.objectives.size();
  std::vector<double> low(m, std::numeric_limits<double>::infinity()), high(m, -low[0]);
  for (const DesignRecord& r : front) {
    for (std::size_t k = 0; k < m; ++k) {
      const double f = scaled_objective(study, r, k, 1.0);
      low[k] = std::min(low[k], f);
      high[k] = std::max(high[k], f);
    }
  }
  std::size_t best = 0;
  double best_distance = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < front.size(); ++i) {
    double distance = 0.0;
    for (std::size_t k = 0; k < m; ++k) {
      const double range = high[k] - low[k];
      const double f = scaled_objective(study, front[i], k, 1.0);
      distance = std::max(distance, range > 0.0 ? (f - low[k]) / range : 0.0);
    }
    if (distance < best_distance) {
      best_distance = distance;
      best = i;
    }
  }
  return best;
}

// The history's hypervolume and best objectives (docs/design-studies.md, "Outputs"): each
// recorded front (`fronts`, minimised objectives, m a member) normalised by the final front's
// ideal (0) and nadir (1), against the reference point kHypervolumeReference in each objective;
// members beyond it add no volume and are left out. Every earlier front member is weakly
// dominated by a final one, so its normalised objectives are >= 0; and since the archive's front
// only improves (a design dominated once stays dominated), the hypervolume never falls, unlike
// the front's size. Exact and O(n log n) for two and three objectives (pagmo's hv2d, hv3d);
// not computed for more (its cost grows exponentially with them).
void add_hypervolumes(const Study& study, const std::vector<std::vector<double>>& fronts,
                      OptimizeResult& result) {
  const std::size_t m = study.objectives.size();
  if (fronts.empty() || fronts.back().empty()) {
    return;
  }
  const std::vector<double>& last = fronts.back();
  std::vector<double> ideal(m, std::numeric_limits<double>::infinity()), nadir(m, -ideal[0]);
  for (std::size_t i = 0; i < last.size(); ++i) {
    ideal[i % m] = std::min(ideal[i % m], last[i]);
    nadir[i % m] = std::max(nadir[i % m], last[i]);
  }
  result.hypervolume_ideal = ideal;
  result.hypervolume_nadir = nadir;
  std::vector<double> range(m);
  for (std::size_t j = 0; j < m; ++j) {
    // A front flat in an objective: its own magnitude as the unit (1 if zero).
    range[j] =
        nadir[j] > ideal[j] ? nadir[j] - ideal[j] : (ideal[j] != 0.0 ? std::abs(ideal[j]) : 1.0);
  }
  for (std::size_t p = 0; p < fronts.size() && p < result.history.size(); ++p) {
    const std::vector<double>& values = fronts[p];
    if (values.empty()) {
      continue;
    }
    ConvergencePoint& point = result.history[p];
    point.best_objectives.assign(m, std::numeric_limits<double>::infinity());
    std::vector<pagmo::vector_double> inside;
    for (std::size_t i = 0; i < values.size(); i += m) {
      pagmo::vector_double u(m);
      bool counts = true;
      for (std::size_t j = 0; j < m; ++j) {
        point.best_objectives[j] = std::min(point.best_objectives[j], values[i + j]);
        u[j] = (values[i + j] - ideal[j]) / range[j];
        counts = counts && u[j] < kHypervolumeReference;
      }
      if (counts) {
        inside.push_back(u);
      }
    }
    for (std::size_t j = 0; j < m; ++j) {  // back to the objective's own sign
      point.best_objectives[j] *= study.objectives[j].maximize ? -1.0 : 1.0;
    }
    if (m <= 3) {
      point.hypervolume = inside.empty()
                              ? 0.0
                              : pagmo::hypervolume(inside, false)
                                    .compute(pagmo::vector_double(m, kHypervolumeReference));
    }
  }
}

// NSGA-II's population: the study's, or the largest multiple of 4 (at least 8) that 80 % of a
// smaller budget can evaluate once.
std::size_t nsga2_population(const Study& study) {
  const std::size_t wanted = static_cast<std::size_t>(study.optimize.population);
  const std::size_t affordable = study.optimize.evaluations * 8 / 10 / 4 * 4;
  return std::max<std::size_t>(8, std::min(wanted, affordable));
}

OptimizeResult optimize_many(const Study& study, int threads,
                             const std::function<void(std::size_t)>& callback) {
  ParetoProblem udp;
  udp.study = &study;
  udp.subs = std::make_shared<std::vector<Subproblem>>(subproblems(study, true));
  udp.archive = std::make_shared<Archive>(study);
  udp.scales = reference_scales(study, threads);
  udp.threads =
      threads <= 0 ? static_cast<int>(std::max(1u, std::thread::hardware_concurrency())) : threads;
  udp.progress = std::make_shared<Progress>(Progress{callback});
  // 80 % of the budget for NSGA-II (the first population and the generations, a population of
  // evaluations each), the rest to polish the front's ends (below). A budget smaller than the
  // population shrinks the population (NSGA-II's tournament needs a multiple of 4, at least 8).
  const std::size_t population = nsga2_population(study);
  const std::size_t rounds = study.optimize.evaluations * 8 / 10 / population;
  const unsigned generations = static_cast<unsigned>(rounds > 0 ? rounds - 1 : 0);
  pagmo::problem problem{udp};
  // NSGA-II's defaults (crossover 0.95, distribution indices 10 and 50, mutation 1/n).
  const double mutation = 1.0 / static_cast<double>(std::max<std::size_t>(1, udp.dimension()));
  const pagmo::bfe evaluator{pagmo::member_bfe{}};
  OptimizeResult result;
  pagmo::population pop(problem, evaluator, population, static_cast<unsigned>(study.optimize.seed));
  result.population = population;
  std::vector<std::vector<double>> fronts;  // at each history point, for add_hypervolumes
  const auto record = [&](const Archive& archive) {
    result.history.push_back(
        convergence_point(archive.size(), static_cast<double>(archive.front().size())));
    fronts.push_back(archive.front_values());
  };
  // At most kMaxHistoryGenerations generations recorded, evenly spaced (and the last): each
  // keeps its front for the hypervolume, and 1e5 evaluations make 1,250 generations whose fronts
  // took 440 MiB and 5 s (Budget.OptimizeWithTheLargestBudget).
  constexpr unsigned kMaxHistoryGenerations = 100;
  const unsigned stride = (generations + kMaxHistoryGenerations - 1) / kMaxHistoryGenerations;
  for (unsigned g = 0; g < generations; ++g) {
    pagmo::nsga2 algorithm(1, 0.95, 10.0, mutation, 50.0,
                           static_cast<unsigned>(study.optimize.seed + g));
    algorithm.set_bfe(evaluator);
    pop = algorithm.evolve(pop);
    if ((g + 1) % stride == 0 || g + 1 == generations) {
      record(*pop.get_problem().extract<ParetoProblem>()->archive);
    }
  }
  Archive& archive = *pop.get_problem().extract<ParetoProblem>()->archive;
  // The front's ends: an evolutionary front is thin near its extremes, so each objective alone
  // is polished by COBYLA (constraints kept) from the front's best design for it (the
  // "anchor points" of multi-objective practice). Their designs join the archive and the front.
  const std::size_t n = study.variables.size();
  const std::size_t remaining =
      study.optimize.evaluations > archive.size() ? study.optimize.evaluations - archive.size() : 0;
  for (std::size_t k = 0; k < study.objectives.size() && n > 0; ++k) {
    const std::vector<DesignRecord> front = pareto_front(study, archive);
    if (front.empty()) {
      break;
    }
    const DesignRecord* anchor = &front.front();
    for (const DesignRecord& r : front) {
      if (scaled_objective(study, r, k, 1.0) < scaled_objective(study, *anchor, k, 1.0)) {
        anchor = &r;
      }
    }
    const Subproblem sub{anchor->combination, anchor->evaluation.mode};
    std::vector<double> u(n);
    for (std::size_t i = 0; i < n; ++i) {
      const Variable& v = study.variables[i];
      u[i] = (anchor->x[i] - v.lower) / (v.upper - v.lower);
    }
    EvaluationBuffers buffers;
    NloptContext context{
        &study, &sub, &archive, &buffers, threads, udp.scales[k], udp.progress.get(),
        false,  {},   {}};
    context.objective = k;
    const std::size_t budget = remaining / study.objectives.size();
    if (budget >= 2 * n + 2) {
      polish(context, u, budget);
    }
  }
  record(archive);
  add_hypervolumes(study, fronts, result);
  result.method = "NSGA-II (pagmo2) + COBYLA at the front's ends (NLopt)";
  result.evaluations = archive.size();
  result.all = archive.records();
  result.pareto = pareto_front(study, archive);
  result.feasible = !result.pareto.empty();
  result.best = result.feasible ? result.pareto[compromise(study, result.pareto)] : archive.best();
  return result;
}

}  // namespace

std::size_t minimum_evaluations(const Study& study) {
  if (study.objectives.size() != 1) {
    return kMinEvaluations;
  }
  return std::max(kMinEvaluations, subproblems(study, true).size());
}

std::string evaluations_expected(const Study& study) {
  const std::size_t least = minimum_evaluations(study);
  std::string text = "an evaluation budget in [" + std::to_string(least) + ", " +
                     std::to_string(kMaxEvaluations) + "]";
  if (least > kMinEvaluations) {
    text += " (one design at least for each of the " + std::to_string(least) +
            " combinations of choices" + (study.mode ? "" : " and working modes") + ")";
  }
  return text;
}

OptimizeResult optimize(const Study& study, int threads,
                        const std::function<void(std::size_t)>& progress) {
  if (study.objectives.empty()) {
    throw InvalidInput("objectives", "at least one objective", "none");
  }
  const std::size_t least = minimum_evaluations(study);
  if (study.optimize.evaluations < least || study.optimize.evaluations > kMaxEvaluations) {
    throw InvalidInput("evaluations", evaluations_expected(study),
                       std::to_string(study.optimize.evaluations));
  }
  OptimizeResult result = study.objectives.size() == 1 ? optimize_one(study, threads, progress)
                                                       : optimize_many(study, threads, progress);
  if (result.best.evaluation.valid) {
    result.best_design = make_design(study, result.best.combination, result.best.x);
    if (study.robot().set_mode && !result.best.evaluation.mode.empty()) {
      study.robot().set_mode(result.best_design, result.best.evaluation.mode);
    }
    // Named after the study, so that maps and tables of the optimum say what it is.
    std::visit(
        [&](auto& design) {
          const std::string name = study.name + " optimum (of " + design.name + ")";
          design.name = name.size() <= 200 ? name : design.name;
        },
        result.best_design);
  }
  return result;
}

nlohmann::json history_json(const Study& study, const OptimizeResult& result) {
  const std::size_t m = study.objectives.size();
  const bool several = m > 1;
  nlohmann::json history = nlohmann::json::array();
  for (const ConvergencePoint& p : result.history) {
    nlohmann::json entry = nlohmann::json::array({p.evaluations, p.best});
    if (several) {
      entry.push_back(number_or_null(p.hypervolume));
      for (std::size_t k = 0; k < m; ++k) {
        entry.push_back(k < p.best_objectives.size() ? number_or_null(p.best_objectives[k])
                                                     : nlohmann::json());
      }
    }
    history.push_back(entry);
  }
  nlohmann::json out;
  out["history"] = history;
  if (!several) {
    out["history_meaning"] = "[evaluations, best feasible objective]";
    return out;
  }
  std::string meaning = "[evaluations, designs on the Pareto front, hypervolume";
  for (const Objective& o : study.objectives) {
    meaning += ", best " + o.measure.name();
  }
  out["history_meaning"] = meaning + "]";
  if (!result.hypervolume_ideal.empty()) {
    nlohmann::json ideal = nlohmann::json::array(), nadir = nlohmann::json::array();
    for (std::size_t k = 0; k < m; ++k) {
      const double sign = study.objectives[k].maximize ? -1.0 : 1.0;
      ideal.push_back(number_or_null(sign * result.hypervolume_ideal[k]));
      nadir.push_back(number_or_null(sign * result.hypervolume_nadir[k]));
    }
    out["hypervolume_reference"] = {
        {"ideal", ideal},
        {"nadir", nadir},
        {"reference", kHypervolumeReference},
        {"meaning",
         "each objective normalised to 0 at the final front's best value (ideal) and 1 at its "
         "worst (nadir); the reference point is 1.1 in each; the volume the front dominates "
         "up to it (its largest value is 1.1^m)"}};
  }
  return out;
}

}  // namespace msa::study
