// SPDX-License-Identifier: BSD-3-Clause
#include "rrr/app/pareto.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "rrr/app/assembly.hpp"
#include "rrr/app/level1.hpp"
#include "rrr/app/run.hpp"
#include "rrr/app/run_controller.hpp"
#include "rrr/io/csv.hpp"
#include "rrr/io/output_folder.hpp"
#include "rrr/io/results.hpp"
#include "rrr/io/tuned_parameters.hpp"
#include "rrr/tuning/breakpoint_problem.hpp"

namespace rrr {

namespace {

/// The front's last bound, as a multiple of the PD's peak torque: "the PD's and beyond", far
/// enough above it to show where a looser bound stops buying tracking.
constexpr double kParetoBeyondPd = 1.25;

/// The tight end's search (where model.md's range does not bind) runs under the loosest
/// search's least peak torque times this: a bound no candidate meets, so that the search ranks
/// its candidates by peak torque alone (ALGA beyond its shifts, the penalty by violation).
constexpr double kTightEndSearchBound = 1e-3;

struct Point {
  double bound, objective, max_e_xy, max_abs_tau;
  /// The point's genes (GeneLayout: the breakpoints first when tuned) and the tuned
  /// controller's scaling (se, sce, su): pareto.csv's columns.
  ga::Genes x;
  FuzzyScaling scaling;
  /// Over every scenario (the nominal one and tuning.scenarios): the largest peak torque, and
  /// whether every run completed and met every constraint but the torque bound; level 2's
  /// constraints are the worst over the scenarios (BreakpointProblem).
  double worst_tau;
  bool meets_others;

  /// The result meets every constraint of level 2 under the torque bound b.
  bool feasible_under(double b) const { return meets_others && worst_tau <= b; }
  bool feasible() const { return feasible_under(bound); }
};

/// The point of genes x as its tuned.yaml reproduces it.
Point reproduce(double bound, const std::string& tuned_yaml, const ga::Genes& x) {
  const Config tuned = load_config_file(tuned_yaml, {});
  const ControllerConfig& cc = tuning_controller(tuned);
  const Assembly a = assemble(tuned);
  const SimulationResult nominal = run_controller(a, cc).result;
  const RunMetrics& m = nominal.metrics;
  Point p{bound,      objective_value(tuned.tuning.objective, m),
          m.max_e_xy, m.max_abs_tau_all,
          x,          cc.scaling,
          0.0,        true};
  const double tv_bound = tuned.tuning.torque_variation_bound;  // 0: no such constraint
  auto count = [&](const SimulationResult& r) {
    p.worst_tau = std::max(p.worst_tau, r.metrics.max_abs_tau_all);
    p.meets_others =
        p.meets_others && r.complete && (tv_bound == 0.0 || r.metrics.torque_variation <= tv_bound);
  };
  count(nominal);
  for (size_t k = 1; k < a.scenarios.size(); ++k)
    count(run_controller(a, cc, &a.scenarios[k], false).result);
  return p;
}

/// pareto.csv. An infeasible point is not on the front: it is marked dominated and dominates
/// no other point. A point holding the same result as an earlier row (a short front's searches
/// can end on one optimum, or a point adopts another's) says so in `same_as`, that row's index
/// (-1: none). The breakpoint cells are empty when the breakpoints are not tuned; se, sce, su
/// (the tuned controller's scaling, S_ref where tuning.genes does not tune it; empty for a
/// controller without one) follow the other columns, then a best_<gene> column per other gene
/// (model.md "Round-4 decisions").
std::string pareto_csv(const std::vector<Point>& front, const GeneLayout& layout,
                       bool has_scaling) {
  const std::vector<std::string> names = layout.names();
  const size_t breakpoints = layout.count(GeneGroup::Breakpoints);  // 4 or 0, the first genes
  std::string csv =
      "torque_bound,objective,max_e_xy,max_abs_tau,s1_error,s2_error,s1_rate,s2_rate,dominated,"
      "feasible,same_as,se,sce,su";
  for (size_t k = breakpoints; k < names.size(); ++k) csv += ",best_" + names[k];
  csv += "\n";
  auto same = [](const Point& a, const Point& b) {
    return a.x == b.x && a.scaling.se == b.scaling.se && a.scaling.sce == b.scaling.sce &&
           a.scaling.su == b.scaling.su;
  };
  for (size_t k = 0; k < front.size(); ++k) {
    const Point& p = front[k];
    std::string same_as = "-1";
    for (size_t j = 0; j < k && same_as == "-1"; ++j)
      if (same(front[j], p)) same_as = std::to_string(j);
    bool dominated = !p.feasible();
    for (const Point& q : front)
      dominated = dominated ||
                  (q.feasible() && q.objective <= p.objective && q.max_abs_tau <= p.max_abs_tau &&
                   (q.objective < p.objective || q.max_abs_tau < p.max_abs_tau));
    csv += format_number(p.bound) + "," + format_number(p.objective) + "," +
           format_number(p.max_e_xy) + "," + format_number(p.max_abs_tau);
    for (size_t j = 0; j < 4; ++j) csv += "," + (j < breakpoints ? format_number(p.x[j]) : "");
    csv += std::string(",") + (dominated ? "1" : "0") + "," + (p.feasible() ? "1" : "0") + "," +
           same_as;
    for (double v : {p.scaling.se, p.scaling.sce, p.scaling.su})
      csv += "," + (has_scaling ? format_number(v) : "");
    for (size_t j = breakpoints; j < p.x.size(); ++j) csv += "," + format_number(p.x[j]);
    csv += "\n";
  }
  return csv;
}

/// Of the front's results, the best one feasible under point i's bound: the least objective,
/// ties to the least peak torque, then to i itself (the first such j otherwise); i itself if
/// none is feasible.
size_t best_under_bound(const std::vector<Point>& front, size_t i) {
  const double bound = front[i].bound;
  size_t best = i;
  for (size_t j = 0; j < front.size(); ++j) {
    const Point& q = front[j];
    const Point& b = front[best];
    if (!q.feasible_under(bound)) continue;
    if (!b.feasible_under(bound) || q.objective < b.objective ||
        (q.objective == b.objective && q.max_abs_tau < b.max_abs_tau))
      best = j;
  }
  return best;
}

/// Each bound takes the best result among all the points' that is feasible under it: a
/// tighter point's result meets every looser bound, but the warm starts pass results only from
/// the looser to the tighter points, so a looser point's own search may end worse. The
/// adopted result's tuned.yaml is the other point's with this point's torque bound (which no
/// run depends on), so that it reproduces the row. No simulation is run.
void adopt_best_results(std::vector<Point>& front, const std::string& dir) {
  auto tuned_yaml = [&](size_t k) { return dir + "/pareto/" + std::to_string(k) + "/tuned.yaml"; };
  const std::vector<Point> own = front;
  std::vector<Config> tuned;
  for (size_t k = 0; k < own.size(); ++k) tuned.push_back(load_config_file(tuned_yaml(k), {}));
  for (size_t i = 0; i < own.size(); ++i) {
    const size_t j = best_under_bound(own, i);
    if (j == i) continue;
    front[i] = own[j];
    front[i].bound = own[i].bound;
    Config c = tuned[j];
    c.tuning.torque_bound = own[i].bound;
    write_file_atomically(tuned_yaml(i), resolved_config_yaml(c));
  }
}

}  // namespace

TuneOutcome tune_pareto(const Config& config, const TuneOptions& opt, int points) {
  const auto start = std::chrono::steady_clock::now();
  // The output folder before level 1's simulation, so that a bad -o fails at once.
  OutputFolder folder;
  if (opt.resume && is_first_rank()) check_resumable(opt.dir);  // nothing to resume: refused
  if (is_first_rank())
    folder = prepare_output_dir(opt.dir, "pareto", opt.resume, {}, input_files(config, opt.inputs));
  // Level 1 once for the whole front: the torque bound does not enter it. A controller
  // without level 1 (a PD's gains) has its own untuned run as the reference instead (each
  // point's tune runs it again: one simulation).
  const ControllerConfig& fuzzy = tuning_controller(config);
  const bool has_level1 = level1_tuned(fuzzy.type);
  const Assembly a = assemble(config);
  const auto l1 = has_level1 ? std::make_shared<const Level1>(level1(a, fuzzy)) : nullptr;
  const double pd_peak = (has_level1 ? l1->pd_run : run_controller(a, fuzzy, nullptr, false))
                             .result.metrics.max_abs_tau_all;
  const double hi = kParetoBeyondPd * pd_peak;
  // The columns' genes (their names do not depend on the scaling reference).
  const GeneLayout layout = gene_layout(config.tuning, fuzzy, fuzzy.scaling);
  TuneOptions each = opt;
  // A caller's own cache (a test reads every evaluation of the front from it).
  if (!each.shared) each.shared = std::make_shared<SharedEvaluations>();
  each.level1 = l1;
  TuneOutcome total;
  // Every return, a stopped front's too, reports the front's wall time.
  const auto finish = [&]() -> TuneOutcome& {
    total.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return total;
  };
  total.pareto_points = points;

  // One point: a tune under `bound` in DIR/pareto/<k>/, warm-started. On MPI ranks other than
  // 0, the bounds come from rank 0.
  ga::Genes least_torque_x;  // the loosest point's least-torque candidate, once known
  // Of every point solved so far: the least peak torque met by a candidate that met every
  // other constraint, and its genes.
  double least_tau = INFINITY;
  ga::Genes least_x;
  auto solve = [&](int k, double bound) {
    Config c = config;
    c.tuning.torque_bound_pd = false;
    c.tuning.torque_bound = bound;
    each.dir = opt.dir + "/pareto/" + std::to_string(k);
    each.progress_label = "point " + std::to_string(k) + " of " + std::to_string(points) + ": ";
    // --resume: the points already started continue from their checkpoints, the rest start.
    each.resume = opt.resume && std::filesystem::exists(each.dir + "/checkpoint.txt");
    // Every point keeps its least-torque candidate with its checkpoint, so that a resumed
    // front chooses the same bounds and tight end.
    each.keep_least_torque = true;
    const TuneOutcome o = tune(c, each);
    if (!o.least_torque_x.empty() && o.least_torque < least_tau) {
      least_tau = o.least_torque;
      least_x = o.least_torque_x;
    }
    total.generations += o.generations;
    total.evaluations += o.evaluations;
    total.simulations = long(each.shared->at_unit_bound.size());
    total.interrupted = o.interrupted;
    total.no_feasible_point = o.no_feasible_point;
    if (o.interrupted ||
        o.no_feasible_point) {  // the point and its generations, which the message names
      total.stopped_point = k;
      total.stopped_generation = o.generations;
      total.generations_planned = o.generations_planned;
      total.torque_bound = bound;
    }
    // The warm start (docs/tuning.md): the next GA's first individuals are this result and the
    // loosest point's least-torque candidate (it meets every bound of the front); the rest are
    // drawn at random as in a cold start, whose diversity a tighter bound's optimum needs.
    each.initial_population.clear();
    for (const ga::Genes* x : {&o.best, static_cast<const ga::Genes*>(&least_torque_x)})
      if (!x->empty()) each.initial_population.push_back(*x);
    return o;
  };
  if (!is_first_rank()) {
    total.worker = true;
    double bound = 0.0;
    for (int k = 0; next_point_from_rank0(false, bound); ++k) solve(k, bound);
    return total;
  }

  // The loosest bound first: where its optimum's peak torque tau* lies decides the others.
  std::vector<Point> front(static_cast<size_t>(points));
  double top = hi;
  next_point_from_rank0(true, top);
  const TuneOutcome loosest = solve(points - 1, hi);
  // No result to warm-start the others from (the tighter points always have one: their looser
  // neighbour's).
  if (loosest.interrupted || loosest.no_feasible_point) {
    next_point_from_rank0(false, top);
    return finish();
  }
  front.back() = reproduce(hi, opt.dir + "/pareto/" + std::to_string(points - 1) + "/tuned.yaml",
                           loosest.best);
  const double tau_star = front.back().max_abs_tau;
  // model.md's reference: the uniform fuzzy PD at level 1's scaling; an imported controller
  // has no uniform form: itself at level 1's scaling. A controller without level 1 has no
  // linear-like FLC: its range is the payoff table's below (or tau* alone when its loosest
  // search met no candidate within every other constraint).
  double uniform_peak = tau_star;
  if (has_level1) {
    const bool imported = fuzzy.type == ControllerType::Fis;
    // One FIS per actuator: each file at its own level-1 scaling.
    const ControllerConfig uniform = l1->applied_to(fuzzy_pd_with(
        fuzzy, "fuzzy_pd_uniform", l1->scaling, imported ? fuzzy.error : kUniformBreakpoints,
        imported ? fuzzy.rate : kUniformBreakpoints));
    uniform_peak = run_controller(a, uniform, nullptr, false).result.metrics.max_abs_tau_all;
  }
  // model.md's range, from the uniform fuzzy PD's peak up; or, where no bound in it binds
  // (tau* below it: every point would be the loosest one), the epsilon-constraint method's
  // range from the payoff table: from the least peak torque the loosest search met up to
  // tau*, the loosest point standing for every bound from tau* on.
  const bool binds = (has_level1 && tau_star >= uniform_peak) || loosest.least_torque_x.empty();
  double lo = binds ? uniform_peak : loosest.least_torque * (1.0 + kLeastTorqueMargin);
  // The tight end (below model.md's range): point 0 is solved last, as a search for the least
  // peak torque (tune's least_torque_result), warm-started from point 1's result and the
  // least-torque candidate of every search before it; its result is then the least peak
  // torque any candidate of the front met, at its own torque.
  const bool tight_end = !binds && points > 1;
  if (!binds) {
    top = tau_star;
    least_torque_x = loosest.least_torque_x;
    each.initial_population.push_back(least_torque_x);
  }
  // Then from the loosest down, each point warm-started from its looser neighbour's optimum.
  for (int k = points - 2; k >= 0; --k) {
    const bool least_torque_search = tight_end && k == 0;
    double bound = least_torque_search ? loosest.least_torque * kTightEndSearchBound
                                       : lo + (top - lo) * k / (points - 1);
    each.least_torque_result = least_torque_search;
    if (least_torque_search) each.initial_population = {each.initial_population.front(), least_x};
    next_point_from_rank0(true, bound);
    // A tighter point without a result (interrupted; or an NLopt search, which takes no warm
    // start, that found no candidate inside the ordering): the front stops there, naming it.
    const TuneOutcome o = solve(k, bound);
    if (o.interrupted || o.no_feasible_point) {
      next_point_from_rank0(false, bound);
      return finish();
    }
    if (least_torque_search) lo = bound = o.torque_bound;
    front[size_t(k)] =
        reproduce(bound, opt.dir + "/pareto/" + std::to_string(k) + "/tuned.yaml", o.best);
  }
  next_point_from_rank0(false, top);
  adopt_best_results(front, opt.dir);
  for (int k = 0; k < points; ++k)
    if (!front[size_t(k)].feasible()) total.infeasible_points.push_back(k);
  total.infeasible = !total.infeasible_points.empty();
  const std::string csv = pareto_csv(front, layout, has_scaling(fuzzy.type));
  write_file_atomically(opt.dir + "/pareto.csv", csv);
  char buf[300];
  std::snprintf(buf, sizeof buf, "pareto: %d points, torque bounds %.6g .. %.6g N m%s\n", points,
                points > 1 ? lo : hi, hi,
                binds        ? ""
                : has_level1 ? " (below the uniform fuzzy PD's peak: the bound binds there)"
                             : " (from the least peak torque its searches met)");
  total.table = buf + csv;
  return finish();
}

}  // namespace rrr
