// SPDX-License-Identifier: BSD-3-Clause
// tune --pareto (model.md 6): one tune per torque bound sharing one cache and level 1, each
// row reproduced by its tuned.yaml, dominated rows marked, the same for 1 and 2 threads,
// resumed as uninterrupted.
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "rrr/app/pareto.hpp"
#include "rrr/app/run_controller.hpp"
#include "rrr/app/tune.hpp"
#include "rrr/io/config.hpp"
#include "rrr/io/csv.hpp"
#include "rrr/tuning/breakpoint_problem.hpp"
#include "rrr/tuning/nlopt_search.hpp"
#include "rrr/tuning/threaded_evaluator.hpp"
#include "support.hpp"
#include "support/controllers.hpp"
#include "support/files.hpp"
#include "support/tune_cli.hpp"

namespace fs = std::filesystem;
using namespace rrr;

using namespace rrr::test::tune_case;
using test::slurp;

TEST_CASE(
    "tune --pareto: each row reproduced by its tuned.yaml, dominated rows marked, "
    "the same for 1 and 2 threads",
    "[tuning][pareto]") {
  TuneOptions one, two;
  one.dir = dir("pareto1");
  two.dir = dir("pareto2");
  tune_pareto(short_case(1), one, 3);
  tune_pareto(short_case(2), two, 3);
  CHECK(slurp(one.dir + "/pareto.csv") == slurp(two.dir + "/pareto.csv"));
  const CsvTable p = read_csv(one.dir + "/pareto.csv");
  REQUIRE(p.rows.size() == 3);
  const int obj = p.column("objective"), tau = p.column("max_abs_tau"),
            bound = p.column("torque_bound"), dom = p.column("dominated");
  for (size_t k = 0; k < p.rows.size(); ++k) {
    const std::vector<double>& r = p.rows[k];
    CHECK(r[size_t(tau)] <= r[size_t(bound)]);
    if (k > 0) CHECK(r[size_t(bound)] > p.rows[k - 1][size_t(bound)]);
    // dominated = 1 exactly where another row is no worse in both and better in one.
    bool dominated = false;
    for (const std::vector<double>& q : p.rows)
      dominated =
          dominated || (q[size_t(obj)] <= r[size_t(obj)] && q[size_t(tau)] <= r[size_t(tau)] &&
                        (q[size_t(obj)] < r[size_t(obj)] || q[size_t(tau)] < r[size_t(tau)]));
    CHECK(r[size_t(dom)] == (dominated ? 1.0 : 0.0));
    const Config c = load_config_file(one.dir + "/pareto/" + std::to_string(k) + "/tuned.yaml", {});
    const ControllerRun again = test::run_on_nominal(c, c.controllers[1]);
    CHECK(again.result.metrics.max_e_xy == r[size_t(obj)]);
    CHECK(again.result.metrics.max_abs_tau_all == r[size_t(tau)]);
  }
}

TEST_CASE("tune uses a given level 1 (the front runs level 1 once)", "[tuning][pareto]") {
  const Config c = short_case(1);
  Level1 l1 = level1(assemble(c), tuning_controller(c));
  l1.scaling.se *= 2.0;  // not what this config's own level 1 gives
  TuneOptions o;
  o.dir = dir("given-level1");
  o.level1 = std::make_shared<const Level1>(l1);
  tune(c, o);
  const Config tuned = load_config_file(o.dir + "/tuned.yaml", {});
  CHECK(tuning_controller(tuned).scaling.se == l1.scaling.se);
  CHECK(tuning_controller(tuned).scaling.su == l1.scaling.su);
}

TEST_CASE(
    "tune --pareto: the points share one cache, each warm-started from its looser "
    "neighbour's result",
    "[tuning][pareto]") {
  const Config c = small_case(0.6, 8, 3);
  const auto [p, front] = pareto_front(c, "pareto-shared", 2);
  CHECK(front.wall_s > 0.0);  // the front's time, printed by tune (was 0)
  const CsvTable t = front_table(p.dir, 2);
  const size_t bound = size_t(t.column("torque_bound"));
  // The same two points as tunes of their own, the loosest first, the other started from its
  // result (this case's loosest optimum reaches the uniform fuzzy PD's peak torque, so the
  // least-torque seed does not apply).
  auto at = [&](size_t row) {
    Config k = c;
    k.tuning.torque_bound_pd = false;
    k.tuning.torque_bound = t.rows[row][bound];
    return k;
  };
  for (bool shared : {false, true}) {
    TuneOptions loose, tight;
    loose.dir = dir(shared ? "shared-1" : "alone-1");
    tight.dir = dir(shared ? "shared-0" : "alone-0");
    if (shared) loose.shared = tight.shared = std::make_shared<SharedEvaluations>();
    const TuneOutcome a1 = tune(at(1), loose);
    tight.initial_population = {a1.best};
    const TuneOutcome a0 = tune(at(0), tight);
    if (shared) {
      // The front's points are exactly these tunes (the shared cache's evaluations, rescaled
      // from a 1 N m bound, may differ in the last bit from direct ones: compared shared).
      CHECK(slurp(tight.dir + "/history.csv") == slurp(p.dir + "/pareto/0/history.csv"));
      CHECK(slurp(loose.dir + "/history.csv") == slurp(p.dir + "/pareto/1/history.csv"));
      CHECK(front.simulations == long(loose.shared->at_unit_bound.size()));
    } else {
      // Sharing saved simulations: at least the warm start's, evaluated by the loosest point.
      CHECK(front.simulations <= a1.simulations + a0.simulations - 1);
      CHECK(a0.simulations > 0);
    }
  }
}

TEST_CASE(
    "tune --pareto: where no bound from the uniform fuzzy PD's peak up binds, the bounds go "
    "down to the least peak torque met, every point feasible, the same for 1 and 2 threads",
    "[tuning][pareto]") {
  // A full second of the circle: the loosest optimum's peak torque lies below the uniform
  // fuzzy PD's.
  Config c = small_case(1.0, 10, 3);
  TuneOptions p, two;
  p.dir = dir("pareto-binding");
  two.dir = dir("pareto-binding-2");
  tune_pareto(c, p, 3);
  Config c2 = c;
  c2.tuning.threads = 2;
  tune_pareto(c2, two, 3);
  CHECK(slurp(two.dir + "/pareto.csv") == slurp(p.dir + "/pareto.csv"));
  const CsvTable t = front_table(p.dir, 3);
  const size_t bound = size_t(t.column("torque_bound")), tau = size_t(t.column("max_abs_tau"));
  // The PD's and the uniform fuzzy PD's peak torques, recomputed.
  const Assembly a = assemble(c);
  const Level1 l1 = level1(a, tuning_controller(c));
  const double pd_peak = l1.pd_run.result.metrics.max_abs_tau_all;
  const double uniform_peak =
      run_controller(a,
                     fuzzy_pd_with(tuning_controller(c), "u", l1.scaling, kUniformBreakpoints,
                                   kUniformBreakpoints),
                     nullptr, false)
          .result.metrics.max_abs_tau_all;
  // tau*: the loosest point's own result (its summary.csv's tuned row), from which the range is
  // chosen; its pareto.csv row may hold a tighter point's better result (docs/tuning.md).
  const double tau_star = [&] {
    auto cells = [](const std::string& line) {
      std::vector<std::string> out;
      std::istringstream in(line);
      for (std::string cell; std::getline(in, cell, ',');) out.push_back(cell);
      return out;
    };
    std::istringstream summary(slurp(p.dir + "/pareto/2/summary.csv"));
    std::string line;
    std::getline(summary, line);
    const std::vector<std::string> header = cells(line);
    while (std::getline(summary, line) && line.rfind("fuzzy_pd_tuned,", 0) != 0) continue;
    const std::vector<std::string> tuned = cells(line);
    const size_t at =
        size_t(std::find(header.begin(), header.end(), "max_abs_tau") - header.begin());
    REQUIRE(at < tuned.size());
    return std::stod(tuned[at]);
  }();
  CHECK(t.rows[2][tau] <= tau_star);  // the loosest bound's result is no worse than its own
  REQUIRE(tau_star < uniform_peak);   // the case this test is about
  CHECK(t.rows[2][bound] == 1.25 * pd_peak);
  // The points between evenly spaced from the loosest search's least peak torque lo up to
  // tau* (excluded); the tight end at the least peak torque of every search: no more than lo.
  CHECK(t.rows[0][bound] <= tau_star);
  const double lo = 2.0 * t.rows[1][bound] - tau_star;
  CHECK(t.rows[0][bound] <= lo * (1.0 + 1e-12));
  for (const std::vector<double>& r : t.rows) CHECK(r[tau] <= r[bound]);
}

TEST_CASE("tune --pareto with bounds below model.md's range: resumed equals uninterrupted",
          "[tuning][pareto]") {
  const Config c = small_case(1.0, 10, 3);
  TuneOptions whole, part;
  whole.dir = dir("binding-whole");
  part.dir = dir("binding-part");
  tune_pareto(c, whole, 3);
  // A finished front resumed: every point continues from its finished checkpoint; the range
  // comes from the loosest point's least-torque candidate, kept with its checkpoint.
  TuneOptions again = whole;
  again.resume = true;
  const std::string first = slurp(whole.dir + "/pareto.csv");
  tune_pareto(c, again, 3);
  CHECK(slurp(whole.dir + "/pareto.csv") == first);
  // Stopped at the loosest point's generation 0, then resumed: the least-torque candidate
  // covers the generations before the stop too.
  std::atomic<bool> stop{true};
  part.stop = &stop;
  CHECK(tune_pareto(c, part, 3).interrupted);
  stop = false;
  part.resume = true;
  tune_pareto(c, part, 3);
  CHECK(slurp(part.dir + "/pareto.csv") == first);
}

TEST_CASE("tune --pareto --resume: a malformed kept least-torque candidate is an error naming it",
          "[tuning][pareto]") {
  const Config c = small_case(0.4, 6, 1);
  TuneOptions p;
  p.dir = dir("pareto-bad-least");
  tune_pareto(c, p, 2);
  const std::string file = p.dir + "/pareto/1/checkpoint.txt", good = slurp(file);
  CHECK_FALSE(fs::exists(p.dir + "/pareto/1/least_torque.txt"));  // kept inside the checkpoint
  const size_t kept = good.find("\nkept ") + 1, state = good.find("\nstate ") + 1;
  REQUIRE(kept > 0);
  REQUIRE(state > kept);
  for (const std::string text : {"0x1p-1 nonsense\n", "0x1p-1 0x1p-2\n", "", "nan\n", "-0x1p+1\n",
                                 "-0x1p-2 0x1p-1 0x1p-2 0x1p-3 0x1p-2\n"}) {
    INFO(text);
    std::ofstream(file, std::ios::binary) << good.substr(0, kept) << "kept " << text.size() << "\n"
                                          << text << good.substr(state);
    p.resume = true;
    CHECK_THROWS_WITH(
        tune_pareto(c, p, 2),
        Catch::Contains(file + ":") && Catch::Contains(": the kept least-torque candidate"));
  }
  // Off the 2^-6 grid (the population's genes are refused so): its line and field named.
  const std::string line =
      std::to_string(std::count(good.begin(), good.begin() + long(kept), '\n') + 2);
  const std::string off = "-0x1p-2 0x1.0000001p-6 0x1p-1 0x1p-2 0x1p-1\n";
  std::ofstream(file, std::ios::binary) << good.substr(0, kept) << "kept " << off.size() << "\n"
                                        << off << good.substr(state);
  CHECK_THROWS_WITH(tune_pareto(c, p, 2),
                    Catch::Contains(file + ":" + line +
                                    ": the kept least-torque candidate's gene 1 is "
                                    "0.015625000058207661, not on the 2^-6 grid"));
}

TEST_CASE("tune --pareto interrupted and resumed equals an uninterrupted one", "[tuning][pareto]") {
  TuneOptions whole, part;
  whole.dir = dir("pareto-whole");
  part.dir = dir("pareto-part");
  tune_pareto(short_case(2), whole, 2);
  // Stop the first point solved (the loosest, 1) at once: its checkpoint holds generation 0,
  // point 0 has none.
  std::atomic<bool> stop{true};
  part.stop = &stop;
  CHECK(tune_pareto(short_case(2), part, 2).interrupted);
  CHECK_FALSE(fs::exists(part.dir + "/pareto.csv"));
  stop = false;
  part.resume = true;
  tune_pareto(short_case(2), part, 2);
  CHECK(slurp(part.dir + "/pareto.csv") == slurp(whole.dir + "/pareto.csv"));
  for (const std::string k : {"0", "1"})
    CHECK(slurp(part.dir + "/pareto/" + k + "/history.csv") ==
          slurp(whole.dir + "/pareto/" + k + "/history.csv"));
}

TEST_CASE(
    "tune --pareto: each bound holds the best result among the points' feasible under it, "
    "reproduced by its tuned.yaml",
    "[tuning][pareto]") {
  // A second of the circle: the loosest point's own search ends worse than a tighter point's
  // result, which meets the loosest bound too.
  const Config c = small_case(1.0, 10, 3);
  const auto [p, front] = pareto_front(c, "pareto-best-under-bound", 4);
  CHECK_FALSE(front.infeasible);
  const CsvTable t = front_table(p.dir, 4);
  const size_t obj = size_t(t.column("objective")), tau = size_t(t.column("max_abs_tau")),
               bound = size_t(t.column("torque_bound"));
  for (size_t i = 0; i < t.rows.size(); ++i) {
    for (const std::vector<double>& q : t.rows)
      if (q[tau] <= t.rows[i][bound]) CHECK(t.rows[i][obj] <= q[obj]);
    const Config tuned =
        load_config_file(p.dir + "/pareto/" + std::to_string(i) + "/tuned.yaml", {});
    CHECK(tuned.tuning.torque_bound == t.rows[i][bound]);
    const ControllerRun again = test::run_on_nominal(tuned, tuning_controller(tuned));
    CHECK(again.result.metrics.max_e_xy == t.rows[i][obj]);
    CHECK(again.result.metrics.max_abs_tau_all == t.rows[i][tau]);
  }
}
