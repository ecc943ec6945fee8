// SPDX-License-Identifier: BSD-3-Clause
#include "rrr/app/tune.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "rrr/app/assembly.hpp"
#include "rrr/app/level1.hpp"
#include "rrr/app/run.hpp"
#include "rrr/app/run_controller.hpp"
#include "rrr/app/summary_table.hpp"
#include "rrr/app/tune/checkpoint.hpp"
#include "rrr/app/tune/progress.hpp"
#include "rrr/app/tune/search.hpp"
#include "rrr/app/tune/tuned_files.hpp"
#include "rrr/app/tune_subject.hpp"
#include "rrr/io/csv.hpp"
#include "rrr/io/output_files.hpp"
#include "rrr/io/output_folder.hpp"
#include "rrr/io/results.hpp"
#include "rrr/tuning/caching_evaluator.hpp"
#include "rrr/tuning/grid.hpp"

namespace rrr {

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

/// MATLAB's ga defaults for more than 10 genes (model.md 6c): population 200, and 100
/// generations per gene.
constexpr size_t kFewGenes = 10;
constexpr int kMatlabPopulation = 200;
constexpr int kMatlabGenerationsPerGene = 100;

/// A tune of many genes on a budget below MATLAB's defaults says so once, on stderr: the
/// search may end far from its optimum.
void warn_small_budget(const GeneLayout& layout, const TuningConfig& tc) {
  const size_t n = layout.dimension();
  const long generations = kMatlabGenerationsPerGene * long(n);
  if (n <= kFewGenes || !is_first_rank() || tc.algorithm != SearchAlgorithm::Ga ||
      (tc.population >= kMatlabPopulation && tc.generations >= generations))
    return;
  std::fprintf(stderr,
               "warning: tuning.genes: %s: %zu genes on population %d and %d generations, below "
               "MATLAB's defaults for more than %zu genes (population %d, generations %ld): the "
               "search may end far from its optimum (set tuning.population and "
               "tuning.generations)\n",
               genes_text(layout.groups).c_str(), n, tc.population, tc.generations, kFewGenes,
               kMatlabPopulation, generations);
}

/// What a candidate breaks, from its constraints (BreakpointProblem::evaluate: c_1 =
/// max |tau| / bound - 1, c_2 = torque variation / its bound - 1, the worst over the
/// scenarios); empty if none.
std::string violated_constraints(const ga::Evaluation& e, double bound, double variation_bound) {
  if (e.constraints.empty() || e.constraints.front() >= kFailedConstraint)
    return "any constraint (its simulation failed)";
  std::string out;
  char buf[160];
  if (e.constraints[0] > 0.0) {
    std::snprintf(buf, sizeof buf, "the torque bound %.6g N m (its max |tau| is %.6g N m)", bound,
                  (e.constraints[0] + 1.0) * bound);
    out = buf;
  }
  if (e.constraints.size() > 1 && e.constraints[1] > 0.0) {
    std::snprintf(buf, sizeof buf,
                  "the torque-variation bound %.6g N m (its torque variation is %.6g N m)",
                  variation_bound, (e.constraints[1] + 1.0) * variation_bound);
    out += (out.empty() ? "" : " and ") + std::string(buf);
  }
  return out;
}

/// The tuned rows carry what a reader must know: a torque above a bound, a tune cut short.
void mark_tuned_rows(std::vector<ControllerRun>& rows, size_t first, const std::string& tuned,
                     const SearchResult& r, int planned, double bound, double variation_bound) {
  for (size_t k = first; k < rows.size(); ++k) {
    SimulationResult& s = rows[k].result;
    if (s.status != "ok" || rows[k].name.rfind(tuned, 0) != 0) continue;
    char why[160];
    if (r.interrupted) {
      std::snprintf(why, sizeof why, "incomplete: tuning interrupted after generation %d of %d",
                    r.generations, planned);
      s.status = why;
      continue;
    }
    // Every bound the row breaks, the torque bound's first.
    std::string broken;
    if (s.metrics.max_abs_tau_all > bound) {
      std::snprintf(why, sizeof why, "max |tau| %.6g N m is above the torque bound %.6g N m",
                    s.metrics.max_abs_tau_all, bound);
      broken = why;
    }
    if (variation_bound > 0.0 && s.metrics.torque_variation > variation_bound) {
      std::snprintf(why, sizeof why,
                    "torque variation %.6g N m is above the torque-variation bound %.6g N m",
                    s.metrics.torque_variation, variation_bound);
      broken += (broken.empty() ? "" : "; ") + std::string(why);
    }
    if (!broken.empty()) s.status = "infeasible: " + broken;
  }
}

/// The least peak torque so far among the evaluated candidates that completed and met every
/// other constraint: c_1 = max |tau| / bound - 1 (BreakpointProblem::evaluate) and its genes,
/// ties to the smaller genes, so that the result does not depend on the order seen. It
/// watches every evaluation the search asks for (cache hits too: the same genes, the same
/// evaluation), a batch at a time.
class LeastTorque final : public ga::Evaluator {
 public:
  explicit LeastTorque(ga::Evaluator& inner) : inner_(inner) {}
  std::vector<ga::Evaluation> evaluate(const std::vector<ga::Genes>& xs) override {
    std::vector<ga::Evaluation> es = inner_.evaluate(xs);
    for (size_t k = 0; k < xs.size(); ++k) see(xs[k], es[k]);
    return es;
  }
  double c1() const { return c1_; }
  const ga::Genes& x() const { return x_; }

  /// TuneOptions::keep_least_torque's state in a checkpoint: c_1 and the genes in exact
  /// hexadecimal, one line.
  std::string text() const {
    std::string t = ga::hex(c1_);
    for (double v : x_) t += " " + ga::hex(v);
    return t + "\n";
  }
  /// Reads text() back (path and line name the checkpoint's line in a fault); checks every
  /// value, its genes as the population's are (bounds, the 2^-bits grid, ordering).
  void restore(const std::string& text, const std::string& path, size_t line,
               const ga::Problem& space, int bits) {
    std::istringstream in(text);
    std::vector<double> values;
    bool numbers = true;
    for (std::string word; in >> word;) {
      char* end = nullptr;
      values.push_back(std::strtod(word.c_str(), &end));
      numbers = numbers && *end == '\0';
    }
    auto fail = [&](const std::string& why) {
      throw OutputError(path + ":" + std::to_string(line) + ": the kept least-torque candidate " +
                        why + "; run without --resume to start over");
    };
    if (!numbers || (values.size() != 1 && values.size() != 1 + space.dimension()))
      fail("is malformed (" + std::to_string(values.size()) + " numbers)");
    const double c1 = values.front();
    // c_1 = max |tau| / bound - 1 >= -1; kFailedConstraint when none was seen.
    if (!std::isfinite(c1) || c1 < -1.0) fail("has c_1 " + std::to_string(c1));
    const ga::Genes x(values.begin() + 1, values.end());
    if (!x.empty()) check_genes(path, line, "the kept least-torque candidate", x, space, bits);
    c1_ = c1;
    x_ = x;
  }

 private:
  void see(const ga::Genes& genes, const ga::Evaluation& e) {
    if (e.constraints.empty() || e.constraints.front() > c1_) return;
    if (e.constraints.front() == c1_ && !(genes < x_)) return;
    for (size_t j = 1; j < e.constraints.size(); ++j)
      if (!(e.constraints[j] <= 0.0)) return;
    c1_ = e.constraints.front();
    x_ = genes;
  }
  ga::Evaluator& inner_;
  double c1_ = kFailedConstraint;
  ga::Genes x_;
};

}  // namespace

TuneOutcome tune(const Config& config, const TuneOptions& opt) {
  const auto start = Clock::now();
  const TuningConfig& tc = config.tuning;
  const ControllerConfig& fuzzy = tuning_controller(config);
  if (opt.resume && tc.algorithm != SearchAlgorithm::Ga)
    throw ConfigError({std::string("--resume: only the ga keeps a checkpoint (algorithm is ") +
                       enum_name(tc.algorithm) + ")"});

  // The output folder before level 1's simulation, so that a bad -o fails at once; only rank
  // 0 writes.
  // A tune stopped before its first checkpoint (killed in generation 0) has nothing to
  // continue: --resume starts it over, as a Pareto front's points do, and says so.
  // A missing or empty folder is no killed tune's (one leaves its manifest at least):
  // nothing to resume, refused rather than started over.
  if (opt.resume && is_first_rank()) check_resumable(opt.dir);
  TuneOptions started = opt;
  started.resume =
      opt.resume &&
      !(is_first_rank() &&
        !std::filesystem::exists(std::filesystem::symlink_status(opt.dir + "/checkpoint.txt")));
  OutputFolder folder;
  if (is_first_rank())
    folder =
        prepare_output_dir(opt.dir, "tune", started.resume, {}, input_files(config, opt.inputs));
  if (opt.resume && !started.resume)  // said once the folder is accepted as a tune's
    std::fprintf(stderr,
                 "note: --resume: %s holds no checkpoint yet (the tune stopped before its first "
                 "generation ended): the tune starts over\n",
                 opt.dir.c_str());

  // Level 1 (or the untuned controller's run) on the nominal case, agreed between MPI ranks.
  const Assembly a = assemble(config);
  TuneSubject subject = tune_subject(a, opt.level1);
  FuzzyScaling scaling = subject.scaling;
  double bound =
      tc.torque_bound_pd ? subject.reference.result.metrics.max_abs_tau_all : tc.torque_bound;
  const std::string print = fingerprint(config);
  agree_with_rank0(print, scaling, bound);
  set_scaling(subject, scaling);

  // Level 2's problem and the backend that evaluates its candidates.
  BreakpointProblem problem{a.model(), a.scenarios, tc.scenario_fitness == ScenarioFitness::Mean,
                            scaling, bound};
  problem.objective = tc.objective;
  // f_ref of the normalised problem: the reference run's own objective (level 1's PD run).
  problem.objective_reference = objective_value(tc.objective, subject.reference.result.metrics);
  if (!(problem.objective_reference > 0.0))
    throw std::runtime_error(
        std::string(subject.fuzzy ? "level 1: the PD run's " : "the untuned run's ") +
        enum_name(tc.objective) + " is zero: the tune has no scale for its objective");
  problem.torque_variation_bound = tc.torque_variation_bound;
  problem.genes = subject.layout;
  // A candidate is the controller's config with its tuned parameters replaced: one law for
  // every controller, the one a run of tuned.yaml builds.
  problem.control_law = [k = fuzzy, m = a.model()](const Candidate& c) {
    return make_control_law(with_candidate(k, k.name, c), m);
  };
  const GeneLayout layout = problem.layout();
  warn_small_budget(layout, tc);
  TuneOutcome out;
  const std::unique_ptr<ga::Evaluator> backend =
      evaluator_backend(evaluation_function(problem, opt.shared), tc.threads);
  if (!backend) {  // an MPI rank other than 0: it served rank 0's candidates
    out.worker = true;
    return out;
  }
  CachingEvaluator cache(*backend);
  LeastTorque least(cache);  // the evaluator the search uses: the cache, watched

  // The search (NLopt's genes are real numbers: no grid).
  const int bits = tc.algorithm == SearchAlgorithm::Ga ? tc.bits : 0;
  const ga::Problem space = problem.search_space(bits);
  SearchOutput so;
  so.dir = opt.dir;
  so.print = print;
  so.inputs = input_hashes(tune_input_files(config, opt.inputs));
  so.resume = started.resume;
  so.stop = opt.stop;
  so.cut = opt.cut;
  so.columns = {layout};
  so.initial = opt.initial_population;
  // With a scaling, a gain or the fuzzy system's own genes tuned, the search starts from the
  // reference controller (g = 0, on every grid; with the breakpoints too, its breakpoints rounded
  // to the grid, as the GA rounds every gene): the GA's first individual and NLopt's first point,
  // so that the result is never worse than it when it is feasible. The breakpoints alone start from
  // random draws only, as MATLAB's ga.
  if (layout.tunes_scaling() || layout.tunes_gains() || tunes_system(layout.groups)) {
    const ga::Genes seed = ga::on_grid(layout.start(), bits);
    if (space.feasible(seed)) {
      so.initial.insert(so.initial.begin(), seed);
      so.start = seed;
    } else {
      // Only a layout with the breakpoints can get here: rounding can merge or zero the
      // configured breakpoints (which come first).
      std::fprintf(stderr,
                   "note: tuning.genes: %s: level 1's start (breakpoints error [%s, %s], rate "
                   "[%s, %s] rounded to the 2^-%d grid: [%s, %s], [%s, %s]) is not ordered (0 < "
                   "S1 < S2 < 1): the GA starts from random draws only\n",
                   genes_text(layout.groups).c_str(), format_number(fuzzy.error.s1).c_str(),
                   format_number(fuzzy.error.s2).c_str(), format_number(fuzzy.rate.s1).c_str(),
                   format_number(fuzzy.rate.s2).c_str(), bits, format_number(seed[0]).c_str(),
                   format_number(seed[1]).c_str(), format_number(seed[2]).c_str(),
                   format_number(seed[3]).c_str());
    }
  }
  // --pareto's least-torque candidate travels inside the checkpoint, so that it is always of
  // the checkpoint's generation: a resumed run continues it exactly.
  if (opt.keep_least_torque) {
    so.kept = [&] { return least.text(); };
    so.restore = [&](const std::string& text, size_t line) {
      least.restore(text, opt.dir + "/checkpoint.txt", line, space, bits);
    };
  }
  so.write_tuned = [&](const ga::Genes& x) {
    write_tuned(opt.dir, config, space, fuzzy.name, layout, x);
  };
  ProgressPrinter progress(opt.progress, opt.progress_label, enum_name(tc.algorithm),
                           tc.generations, opt.progress_sink);
  so.progress = [&](const ga::Report& r) { progress.report(r); };
  SearchResult r = tc.algorithm == SearchAlgorithm::Ga ? search_ga(space, tc, least, so)
                                                       : search_nlopt(space, tc, least, so);
  progress.finish();
  out.interrupted = r.interrupted;
  out.generations = r.generations;
  out.evaluations = r.evaluations;
  out.generations_planned = tc.generations;
  if (!least.x().empty()) {
    out.least_torque = (least.c1() + 1.0) * bound;
    out.least_torque_x = least.x();
  }
  // Cut (TuneOptions::cut): the caller raises and must answer at once; the folder is a tune's
  // stopped at its last whole generation (checkpoint, history, tuned.yaml), as a killed one.
  if (opt.cut && *opt.cut) {
    out.wall_s = seconds_since(start);
    return out;
  }
  // --pareto's tight end: the least-torque candidate, under a bound at its own peak torque
  // (it met every other constraint: LeastTorque's rule). Its evaluation is the cache's.
  if (opt.least_torque_result && !least.x().empty() && !r.interrupted) {
    bound = (least.c1() + 1.0) * bound * (1.0 + kLeastTorqueMargin);
    Config written = config;
    written.tuning.torque_bound_pd = false;
    written.tuning.torque_bound = bound;
    r.best = {least.x(), least.evaluate({least.x()}).front()};
    r.best.e.violation = 0.0;  // under the new bound, which c_1 was made for no longer
    write_tuned(opt.dir, written, space, fuzzy.name, layout, r.best.x);
  }

  // The summary: the reference rows (tune_subject.hpp), then the tuned one.
  std::vector<ControllerRun> rows = comparison_rows(a, subject);
  const std::string checkpoint = opt.dir + "/checkpoint.txt";
  if (!r.found) {
    // No candidate met the ordering 0 < S1 < S2 < 1: there is nothing to write that loads,
    // and a tuned.yaml of an earlier run must not pass for this one's result.
    out.no_feasible_point = true;
    std::filesystem::remove(opt.dir + "/tuned.yaml");
    std::filesystem::remove(checkpoint);
    write_file_atomically(opt.dir + "/summary.csv", summary_csv(rows));
    out.simulations = cache.computed();
    out.wall_s = seconds_since(start);
    out.table = summary_table(rows, TableLayout::Tune);
    return out;
  }
  const ga::Genes& x = r.best.x;
  out.best = x;  // tuned.yaml holds it: the search wrote it when it became the best
  out.infeasible = r.best.e.violation > 0.0;
  if (out.infeasible)
    out.violated = violated_constraints(r.best.e, bound, tc.torque_variation_bound);
  out.torque_bound = bound;
  const size_t first_tuned_row = rows.size();
  const Candidate best = layout.decode(x);
  const std::string tuned_row = tuned_row_name(subject);
  const ControllerConfig tuned = with_candidate(fuzzy, tuned_row, best);
  rows.push_back(run_controller(a, tuned, nullptr, false));
  // Robust tuning: the PD (or the untuned controller) and the tuned one in every further
  // scenario too.
  for (size_t k = 1; k < a.scenarios.size(); ++k) {
    rows.push_back(run_controller(a, subject.baseline(), &a.scenarios[k], false));
    rows.push_back(run_controller(a, tuned, &a.scenarios[k], false));
  }
  mark_tuned_rows(rows, first_tuned_row, tuned_row, r, tc.generations, bound,
                  tc.torque_variation_bound);
  write_file_atomically(opt.dir + "/summary.csv", summary_csv(rows));
  out.simulations = cache.computed();
  out.wall_s = seconds_since(start);
  out.table = result_text(subject, enum_name(tc.algorithm), bound, x) +
              summary_table(rows, TableLayout::Tune);
  return out;
}

}  // namespace rrr
