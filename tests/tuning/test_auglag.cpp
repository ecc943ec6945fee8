// SPDX-License-Identifier: BSD-3-Clause
// MATLAB's augmented Lagrangian GA (src/tuning/auglag.cpp) on constrained problems of the GA
// literature with known optima, and on the paper's case.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>

#include "rrr/app/tune.hpp"
#include "rrr/io/config.hpp"
#include "rrr/tuning/auglag.hpp"
#include "support.hpp"
#include "support/files.hpp"
#include "support/function_evaluator.hpp"

using namespace rrr::ga;

namespace {

using rrr::test::FunctionEvaluator;

/// An evaluation from an objective and constraints c_j <= 0.
Evaluation constrained(double f, std::vector<double> c) {
  double v = 0.0;
  for (double cj : c) v = std::max(v, cj);
  return {f, v, std::move(c)};
}

Problem box(std::vector<double> lo, std::vector<double> hi) {
  Problem p;
  p.lower = std::move(lo);
  p.upper = std::move(hi);
  return p;
}

using rrr::test::text_rows;

AuglagState solve(const AugmentedLagrangianGa& a, FunctionEvaluator& ev) {
  AuglagState s = a.start(ev);
  while (!a.finished(s)) a.advance(s, ev);
  return s;
}

/// ALGA's best individual on ev over problem p with the given population and generations.
Individual best_of_alga(FunctionEvaluator& ev, Problem p, int population, int generations) {
  Options o;
  o.population = population;
  o.generations = generations;
  const AugmentedLagrangianGa a(std::move(p), o);
  const AuglagState s = solve(a, ev);
  return a.best(s);  // a copy: best() refers into the state
}

}  // namespace

TEST_CASE("ALGA's Theta is MATLAB's subproblem f - sum lambda_i s_i log(s_i - c_i)", "[auglag]") {
  Options o;
  o.population = 4;
  o.elite = 1;
  const AugmentedLagrangianGa a(box({0.0}, {1.0}), o);
  AuglagState s;
  s.rho = 10.0;
  s.lambda = {2.0, 0.5};
  const std::vector<double> sh = a.shifts(s);  // s_i = lambda_i / rho
  REQUIRE(sh[0] == Approx(0.2));
  REQUIRE(sh[1] == Approx(0.05));
  const Evaluation e = constrained(3.0, {-0.1, 0.01});
  CHECK(a.theta(s, e) ==
        Approx(3.0 - 2.0 * 0.2 * std::log(0.2 + 0.1) - 0.5 * 0.05 * std::log(0.05 - 0.01)));
  // Beyond a shift the logarithm is undefined: such a candidate ranks after every other.
  CHECK(a.theta(s, constrained(-1e6, {0.0, 0.06})) > a.theta(s, e));
  CHECK(a.theta(s, constrained(0.0, {0.0, 0.06})) < a.theta(s, constrained(0.0, {0.0, 0.07})));
}

TEST_CASE("ALGA: max x + y on the unit disc, its multiplier tends to the KKT one", "[auglag]") {
  // min -(x + y), x^2 + y^2 - 1 <= 0: x = y = 1/sqrt(2), f = -sqrt(2), KKT lambda = 1/sqrt(2).
  FunctionEvaluator ev([](const Genes& x) {
    return constrained(-(x[0] + x[1]), {x[0] * x[0] + x[1] * x[1] - 1.0});
  });
  Options o;
  o.population = 60;
  o.generations = 300;
  const AugmentedLagrangianGa a(box({0.0, 0.0}, {1.0, 1.0}), o);
  const AuglagState s = solve(a, ev);
  const Individual& b = a.best(s);
  CHECK(b.e.violation == 0.0);
  CHECK(b.e.objective == Approx(-std::sqrt(2.0)).margin(2e-3));
  CHECK(s.subproblem >= 2);
  CHECK(s.lambda[0] == Approx(1.0 / std::sqrt(2.0)).epsilon(0.1));
}

TEST_CASE("ALGA finds g08's optimum (Michalewicz and Schoenauer)", "[auglag]") {
  // g08: min -sin^3(2 pi x1) sin(2 pi x2) / (x1^3 (x1 + x2)), x1^2 - x2 + 1 <= 0,
  // 1 - x1 + (x2 - 4)^2 <= 0, 0 <= x <= 10; f* = -0.0958250415 at (1.2279713, 4.2453733).
  const double pi = 3.141592653589793;
  FunctionEvaluator ev([&](const Genes& x) {
    const double f = -std::pow(std::sin(2 * pi * x[0]), 3) * std::sin(2 * pi * x[1]) /
                     (std::pow(x[0], 3) * (x[0] + x[1]));
    return constrained(f, {x[0] * x[0] - x[1] + 1.0, 1.0 - x[0] + std::pow(x[1] - 4.0, 2)});
  });
  const Individual b = best_of_alga(ev, box({1e-3, 1e-3}, {10.0, 10.0}), 50, 200);
  INFO(b.x[0] << ", " << b.x[1]);
  CHECK(b.e.violation == 0.0);
  CHECK(b.e.objective == Approx(-0.0958250415).epsilon(1e-3));
}

TEST_CASE("ALGA finds g06's optimum on its thin feasible crescent", "[auglag]") {
  // g06: min (x1 - 10)^3 + (x2 - 20)^3, (x1 - 5)^2 + (x2 - 5)^2 >= 100,
  // (x1 - 6)^2 + (x2 - 5)^2 <= 82.81, 13 <= x1 <= 100, 0 <= x2 <= 100;
  // f* = -6961.81388 at (14.095, 0.84296). Constraints normalised by their constants.
  FunctionEvaluator ev([](const Genes& x) {
    const double f = std::pow(x[0] - 10.0, 3) + std::pow(x[1] - 20.0, 3);
    const double d5 = std::pow(x[0] - 5.0, 2) + std::pow(x[1] - 5.0, 2);
    const double d6 = std::pow(x[0] - 6.0, 2) + std::pow(x[1] - 5.0, 2);
    return constrained(f, {1.0 - d5 / 100.0, d6 / 82.81 - 1.0});
  });
  const Individual b = best_of_alga(ev, box({13.0, 0.0}, {100.0, 100.0}), 100, 400);
  INFO(b.x[0] << ", " << b.x[1]);
  CHECK(b.e.violation == 0.0);
  CHECK(b.e.objective == Approx(-6961.81388).epsilon(1e-2));
}

TEST_CASE("An ALGA state survives its checkpoint text exactly", "[auglag]") {
  FunctionEvaluator ev([](const Genes& x) {
    return constrained(x[0] * x[1], {x[0] + x[1] - 0.5, -x[0]});
  });
  Options o;
  o.population = 10;
  o.generations = 40;
  const AugmentedLagrangianGa a(box({-1.0, -1.0}, {1.0, 1.0}), o);
  AuglagState whole = a.start(ev), part = a.start(ev);
  while (!a.finished(whole)) a.advance(whole, ev);
  for (int k = 0; k < 17; ++k) a.advance(part, ev);
  AuglagState resumed = deserialise_auglag(serialise(part));
  REQUIRE(serialise(resumed) == serialise(part));
  while (!a.finished(resumed)) a.advance(resumed, ev);
  CHECK(serialise(resumed) == serialise(whole));
}

TEST_CASE("Both constraint handlings keep the paper's case within a torque bound", "[auglag]") {
  // A bound below Table 3's controller's peak (1.098 N m) so that the constraint is active.
  const double bound = 1.0;
  for (const std::string handling : {"auglag", "penalty"}) {
    const rrr::Config c = rrr::load_default_config({"tuning.population=12", "tuning.generations=6",
                                                    "tuning.threads=2", "simulation.output_dt=2e-3",
                                                    "tuning.torque_bound=1.0",
                                                    "tuning.constraint_handling=" + handling});
    rrr::TuneOptions t;
    t.dir = std::string(TEST_TMP_DIR) + "/auglag-bound-" + handling;
    std::filesystem::remove_all(t.dir);
    rrr::tune(c, t);
    const std::vector<std::vector<std::string>> s = text_rows(t.dir + "/summary.csv");
    INFO(handling);
    REQUIRE(s[0][9] == "max_abs_tau");
    REQUIRE(s.back()[0] == "fuzzy_pd_tuned");
    CHECK(std::stod(s.back()[9]) <= bound);
  }
}

namespace {

/// Three candidates of the sensing example (configs/sensing.yaml, measured with `rrr-sim
/// run`): the level-1 PD's max_e_xy 0.0400 m and peak torque 1.388 N m (the bound), then
/// (f [m], peak torque [N m]) of a 1.16 mm optimum, a 2.65 mm candidate and a 13.7 mm one.
constexpr double kPdError = 0.04001581517024504, kPdTorque = 1.387976930150764;
const std::vector<std::pair<double, double>> kSensingCandidates{
    {0.00116, 1.24}, {0.002647184993272537, 1.1855280167871691}, {0.0137, 0.9}};

/// The candidates' ranks by Theta at ALGA's start (lambda 1, rho 10) with the objective in
/// the given unit (1: metres, 1000: millimetres).
std::vector<size_t> theta_order(double unit) {
  Problem p = box({0.0}, {1.0});
  p.objective_reference = kPdError * unit;
  Options o;
  o.population = 4;
  o.elite = 1;
  const AugmentedLagrangianGa a(p, o);
  AuglagState s;
  s.rho = 10.0;
  s.lambda = {1.0};
  std::vector<double> theta;
  for (const auto& [f, tau] : kSensingCandidates)
    theta.push_back(a.theta(s, constrained(f * unit, {tau / kPdTorque - 1.0})));
  std::vector<size_t> order{0, 1, 2};
  std::sort(order.begin(), order.end(), [&](size_t i, size_t j) { return theta[i] < theta[j]; });
  return order;
}

}  // namespace

TEST_CASE("ALGA ranks by f / f_ref: the same order in metres and millimetres, error first",
          "[auglag]") {
  // Without the normalisation, Theta in metres is the barrier's (about 0.14 to 0.16 against
  // an objective of 0.001 to 0.014): the 13.7 mm candidate at 0.9 N m would rank first.
  const std::vector<size_t> metres = theta_order(1.0), millimetres = theta_order(1000.0);
  CHECK(metres == millimetres);
  CHECK(metres == std::vector<size_t>{0, 1, 2});
}

TEST_CASE("The penalty GA's score is f / f_ref plus the weighted violation, in any unit",
          "[auglag]") {
  for (double unit : {1.0, 1000.0}) {
    Problem p = box({0.0}, {1.0});
    p.objective_reference = kPdError * unit;
    Options o;
    o.population = 4;
    o.elite = 1;
    const GeneticAlgorithm g(p, o);
    State s;
    s.penalty = 10.0;
    const Individual feasible{{0.5}, constrained(0.002 * unit, {-0.1})};
    const Individual violating{{0.5}, constrained(0.001 * unit, {0.01})};
    INFO(unit);
    CHECK(g.score(s, feasible) == Approx(0.002 / kPdError));
    CHECK(g.score(s, violating) == Approx(0.001 / kPdError + 10.0 * 0.01));
    // The report stays in the problem's units.
    s.population = {feasible, violating};
    s.has_best_feasible = true;
    s.best_feasible = feasible;
    CHECK(g.report(s).best_fitness == 0.002 * unit);
  }
}

TEST_CASE("ALGA stops by MATLAB's outer-iteration stall test, not on a stalled best feasible",
          "[auglag]") {
  // A flat objective: the best feasible objective never changes, which the earlier stop (its
  // average change over stall_generations generations) took for convergence at generation
  // stall_generations, whatever the multipliers. MATLAB's test watches Theta at the
  // subproblems' minimisers over stall_generations outer iterations.
  FunctionEvaluator ev([](const Genes& x) { return constrained(1.0, {x[0] - 0.5}); });
  Options o;
  o.population = 10;
  o.generations = 1000;
  o.stall_generations = 6;
  const AugmentedLagrangianGa a(box({0.0}, {1.0}), o);
  // Every subproblem's Theta, as it ends: the state keeps only the stall test's window.
  std::vector<double> outer;
  AuglagState s = a.start(ev);
  while (!a.finished(s)) {
    const int subproblems = s.subproblem;
    a.advance(s, ev);
    if (s.subproblem > subproblems) outer.push_back(s.outer_theta.back());
  }
  CHECK(s.ga.generation > o.stall_generations + 1);
  CHECK(s.ga.generation < o.generations);  // it converged, by the outer test
  REQUIRE(int(outer.size()) > o.stall_generations + 1);
  CHECK(s.outer_feasible);
  // The state's window is the last stall_generations + 1 of them.
  CHECK(s.outer_theta == std::vector<double>(outer.end() - o.stall_generations - 1, outer.end()));
  const std::vector<double> window(outer.end() - o.stall_generations - 1, outer.end());
  CHECK(average_relative_change(window) <= o.function_tolerance);
  const std::vector<double> before(outer.end() - o.stall_generations - 2, outer.end() - 1);
  CHECK(average_relative_change(before) > o.function_tolerance);  // and not a subproblem earlier
}

TEST_CASE("ALGA's state, and so its checkpoint, does not grow with the generations", "[auglag]") {
  // A tolerance that no change meets: the subproblem never ends, and every generation appends
  // its best Theta to the subproblem's stall record (the outer record's bound: above).
  FunctionEvaluator ev([](const Genes& x) { return constrained(1.0 + x[0], {x[0] - 0.5}); });
  Options o;
  o.population = 6;
  o.generations = 100000;
  o.stall_generations = 8;
  o.function_tolerance = -1.0;
  const AugmentedLagrangianGa a(box({0.0}, {1.0}), o);
  AuglagState s = a.start(ev);
  auto run_to = [&](int generation) {
    while (s.ga.generation < generation) a.advance(s, ev);
    return serialise(s).size();
  };
  const size_t at_100 = run_to(100), at_400 = run_to(400);
  INFO(at_100 << " vs " << at_400 << " bytes");
  CHECK(s.subproblem == 0);
  CHECK(s.theta_best.size() <= size_t(o.stall_generations) + 1);
  // The same records' sizes: only the digits of the counters differ.
  CHECK(at_400 <= at_100 + 16);
}
