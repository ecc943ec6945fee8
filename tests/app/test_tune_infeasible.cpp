// SPDX-License-Identifier: BSD-3-Clause
// A tune whose result is infeasible: its status, message and exit code, the constraints it
// breaks named in its rows, history.csv's fitness of the feasible candidates only.
#include <fcntl.h>
#include <sys/file.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>

#include "config_faults.hpp"
#include "rrr/app/tune.hpp"
#include "rrr/app/tune/history.hpp"
#include "rrr/app/tune/search.hpp"
#include "rrr/io/config.hpp"
#include "rrr/tuning/caching_evaluator.hpp"
#include "rrr/tuning/ga.hpp"
#include "rrr/tuning/threaded_evaluator.hpp"
#include "support.hpp"
#include "support/files.hpp"
#include "support/process.hpp"
#include "support/tune_cli.hpp"

namespace fs = std::filesystem;
using namespace rrr;

using namespace rrr::test;

TEST_CASE("An unreachable torque bound is an infeasible result: status, message, exit 1",
          "[tuning][faults][cli]") {
  const std::string d = faults_tmp("bound");
  // The whole circle: on the short case the tuned run of so small a search meets a
  // singularity, and its status says that instead.
  const Outcome o =
      sh(std::string(RRR_SIM_BINARY) +
         " tune -q --population 4 --generations 1 --set tuning.torque_bound=0.1 -o " + d);
  INFO(o.err);
  CHECK(o.status == 1);
  CHECK(o.err.find("breaks the torque bound 0.1 N m") != std::string::npos);
  CHECK(o.err.find("torque-variation") == std::string::npos);
  CHECK(status_of(d + "/summary.csv", "fuzzy_pd_tuned").rfind("infeasible: max |tau|", 0) == 0);
  CHECK(status_of(d + "/summary.csv", "pd") == "ok");
  CHECK_NOTHROW(load_config_file(d + "/tuned.yaml", {}));
}

TEST_CASE("An infeasible result names the constraint it breaks: the torque-variation bound",
          "[tuning][faults][cli]") {
  const std::string d = faults_tmp("variation");
  // A torque bound no candidate comes near, a torque-variation bound none meets.
  const Outcome o = sh(std::string(RRR_SIM_BINARY) +
                       " tune -q --population 4 --generations 1 --set tuning.torque_bound=100"
                       " --set tuning.torque_variation_bound=1e-6 -o " +
                       d);
  INFO(o.err);
  CHECK(o.status == 1);
  CHECK(o.err.find("breaks the torque-variation bound 1e-06 N m") != std::string::npos);
  CHECK(o.err.find("the torque bound") == std::string::npos);
  CHECK(status_of(d + "/summary.csv", "fuzzy_pd_tuned").rfind("infeasible: torque variation", 0) ==
        0);
}

TEST_CASE("An infeasible result that breaks both bounds names both in its rows",
          "[tuning][faults][cli]") {
  const std::string d = faults_tmp("both-bounds");
  const Outcome o = sh(std::string(RRR_SIM_BINARY) +
                       " tune -q --population 4 --generations 1 --set tuning.torque_bound=0.1"
                       " --set tuning.torque_variation_bound=1e-6 -o " +
                       d);
  INFO(o.err);
  CHECK(o.status == 1);
  CHECK(o.err.find("breaks the torque bound 0.1 N m") != std::string::npos);
  CHECK(o.err.find("and the torque-variation bound 1e-06 N m") != std::string::npos);
  const std::string status = status_of(d + "/summary.csv", "fuzzy_pd_tuned");
  INFO(status);
  CHECK(status.rfind("infeasible: max |tau|", 0) == 0);
  CHECK(status.find("; torque variation") != std::string::npos);
}

TEST_CASE("history.csv's best and mean are of the feasible candidates, empty when none is",
          "[tuning][faults]") {
  // Two feasible candidates (objectives 0.2, 0.4) and an infeasible one of lesser objective:
  // the mean is 0.3, not a penalised or Theta figure.
  const std::vector<ga::Individual> population = {
      {{0.1, 0.2, 0.3, 0.4}, {0.2, 0.0}},
      {{0.1, 0.3, 0.3, 0.4}, {0.4, 0.0}},
      {{0.1, 0.4, 0.3, 0.4}, {0.1, 0.5}},
  };
  ga::Report r;
  r.best = population[0].x;
  r.best_fitness = r.mean_fitness = 123.0;  // what the solver ranked: replaced
  const ga::Report f = feasible_report(r, population[0], population);
  CHECK(f.best_fitness == 0.2);
  CHECK(f.mean_fitness == Approx(0.3).epsilon(1e-15));
  // None feasible: both cells empty, the breakpoints of the best so far still there.
  const std::vector<ga::Individual> none = {population[2]};
  const std::string row = history_row(feasible_report(r, population[2], none), HistoryColumns{});
  const std::vector<std::string> cells = test::csv_fields(row.substr(0, row.size() - 1));
  REQUIRE(cells.size() == 9);
  CHECK(cells[2].empty());
  CHECK(cells[3].empty());
  CHECK(cells[4] == "0.1");
  // The scaling of an imported controller: no breakpoints (empty cells), its three genes last.
  GeneLayout scaling;
  scaling.groups = {GeneGroup::Scaling};
  ga::Report s = r;
  s.best = {1.0, -0.5, 0.25};
  const std::string fis = history_row(s, HistoryColumns{scaling});
  CHECK(fis == "0,0,123,123,,,,,0,1,-0.5,0.25\n");
  // A row for four genes in a file of three is a programming error, not a row.
  CHECK_THROWS_AS(history_row(r, HistoryColumns{scaling}), std::logic_error);
}

TEST_CASE("A tune that finds nothing feasible leaves history.csv's fitness cells empty",
          "[tuning][faults][cli]") {
  for (const std::string algorithm : {"ga", "isres"}) {
    INFO(algorithm);
    const std::string d = faults_tmp("no-feasible-" + algorithm);
    const Outcome o = tune_cli("--population 4 --generations 1 --algorithm " + algorithm +
                               " --set tuning.torque_bound=0.1 -o " + d);
    INFO(o.err);
    CHECK(o.status == 1);
    const auto rows = test::text_rows(d + "/history.csv");
    REQUIRE(rows.size() >= 2);
    REQUIRE(rows[0][2] == "best_fitness");
    REQUIRE(rows[0][3] == "mean_fitness");
    for (size_t k = 1; k < rows.size(); ++k) {
      INFO(k);
      REQUIRE(rows[k].size() == 9);
      CHECK(rows[k][8] == "0");  // feasible_fraction: the case of this test
      CHECK(rows[k][2].empty());
      CHECK(rows[k][3].empty());
    }
  }
}
