// SPDX-License-Identifier: BSD-3-Clause
// The `rules` genes' proof (model.md 6c): tuning the consequents of the paper's fuzzy PD
// whose 49 consequents were all set to the middle output set (configs/all_middle.fis: u = 0,
// no control) reaches at least the paper's own rule table (configs/table3.fis, the same sets)
// on the same case, at the same level-1 scaling and under the same torque bound. The full
// case (2 s, the default budget) is a benchmark: bench/tune_targets.sh rules.
#include <unistd.h>

#include <filesystem>

#include "rrr/app/tune.hpp"
#include "rrr/io/config.hpp"
#include "rrr/io/fis_import.hpp"
#include "support.hpp"
#include "support/controllers.hpp"
#include "support/files.hpp"

namespace fs = std::filesystem;
using namespace rrr;

namespace {

const std::string kConfig = std::string(RRR_SOURCE_DIR) + "/configs/rules_middle.yaml";

/// The shipped config over 1 s (a circle twice as fast as the paper's: the table's own result
/// is 87 mm there), with a budget of 40 candidates.
Config short_case() {
  return load_config_file(
      kConfig, {"trajectory.duration=1.0", "simulation.output_dt=2e-3", "tuning.population=10",
                "tuning.generations=3", "tuning.threads=2"});
}

}  // namespace

TEST_CASE("rules genes from the all-middle table reach the paper's rule table",
          "[tuning][genes][rules]") {
  // The start says nothing: every rule's consequent is the middle set U7 (0-based 6 of 13).
  const FisDescription start =
      read_fis_file(std::string(RRR_SOURCE_DIR) + "/configs/all_middle.fis", "");
  REQUIRE(start.rules.size() == 49);
  for (const auto& r : start.rules) REQUIRE(r.consequent[0] == 6);

  // The paper's table and the PD on the same case, as `rrr-sim run` runs them (level 1's
  // scaling for `scaling: auto`): the bound is the PD's peak torque.
  Config c = short_case();
  const std::vector<ControllerRun> runs = test::run_every_controller(c);
  REQUIRE(runs.size() == 3);
  const RunMetrics &pd = runs[0].result.metrics, &table = runs[1].result.metrics,
                   &nothing = runs[2].result.metrics;
  REQUIRE(runs[1].name == "table3");
  REQUIRE(table.max_abs_tau_all <= pd.max_abs_tau_all);  // the table meets the bound
  CHECK(nothing.max_abs_tau_all < 1e-12);                // the start applies no torque

  TuneOptions t;
  t.dir = std::string(TEST_TMP_DIR) + "/tune-rules-start-" + std::to_string(::getpid());
  fs::remove_all(t.dir);
  const TuneOutcome out = tune(short_case(), t);
  REQUIRE(!out.infeasible);
  REQUIRE(out.best.size() == 49);
  CHECK(out.torque_bound == pd.max_abs_tau_all);
  // The tuned row, reproduced by tuned.yaml's controller (reading tuned.fis), under the bound
  // and no worse than the paper's table.
  const Config tuned = load_config_file(t.dir + "/tuned.yaml", {});
  const ControllerRun again =
      test::run_on_nominal(tuned, test::controller_named(tuned, "all_middle_tuned"));
  INFO("tuned " << again.result.metrics.max_e_xy << " m at " << again.result.metrics.max_abs_tau_all
                << " N m; the paper's table " << table.max_e_xy << " m at " << table.max_abs_tau_all
                << " N m; bound " << pd.max_abs_tau_all);
  CHECK(again.result.metrics.max_abs_tau_all <= pd.max_abs_tau_all);
  CHECK(again.result.metrics.max_e_xy <= table.max_e_xy);
  // The consequents the tuned file holds are the result's genes, rounded (not the start's).
  const FisDescription d = read_fis_file(t.dir + "/tuned.fis", "");
  int changed = 0;
  for (size_t r = 0; r < 49; ++r) {
    CHECK(d.rules[r].consequent[0] == consequent_of(out.best[r], 13));
    changed += d.rules[r].consequent[0] != 6;
  }
  CHECK(changed > 0);
  fs::remove_all(t.dir);
}
