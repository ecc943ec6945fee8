// SPDX-License-Identifier: BSD-3-Clause
// S_ref of a fuzzy controller's tune (model.md 6c and "Round-4 decisions"): level 1's scaling
// under `scaling: auto` or with the breakpoints tuned (the paper's tune), the configured one
// otherwise, for the scaling genes and for the system's own genes alike; the torque bound is
// level 1's PD's peak either way. The untuned controller's row (interface.md round 4), the
// untuned controller kept in tuned.yaml, history.csv's breakpoint cells empty when the
// breakpoints are not tuned.
#include <cmath>
#include <filesystem>

#include "rrr/app/level1.hpp"
#include "rrr/app/tune.hpp"
#include "rrr/io/config.hpp"
#include "support.hpp"
#include "support/controllers.hpp"
#include "support/files.hpp"
#include "support/tune_cli.hpp"

namespace fs = std::filesystem;
using namespace rrr;

namespace {

using Rows = std::vector<std::vector<std::string>>;

/// The paper's case over 1 s (configured scaling: Table 2's 10, 1, 2), a small budget.
Config paper_case(std::vector<std::string> extra) {
  std::vector<std::string> o{"trajectory.duration=1.0", "simulation.output_dt=2e-3",
                             "tuning.population=6", "tuning.generations=2", "tuning.threads=2"};
  o.insert(o.end(), extra.begin(), extra.end());
  return load_default_config(o);
}

/// The user's own 5 x 5 system (configs/my_flc.yaml: configured scaling 10, 1, 2), tuned.
Config my_flc_case(std::vector<std::string> extra) {
  std::vector<std::string> o{"trajectory.duration=1.0", "simulation.output_dt=2e-3",
                             "tuning.population=6", "tuning.generations=2", "tuning.threads=2"};
  o.insert(o.end(), extra.begin(), extra.end());
  return load_config_file(std::string(RRR_SOURCE_DIR) + "/configs/my_flc.yaml", o);
}

std::vector<std::string> row_names(const Rows& s) {
  std::vector<std::string> names;
  for (size_t r = 1; r < s.size(); ++r) names.push_back(s[r][0]);
  return names;
}

const std::vector<std::string>& row(const Rows& s, const std::string& name) {
  for (const auto& r : s)
    if (r[0] == name) return r;
  FAIL("no row " << name);
  return s.front();
}

/// S 2^g of the factors se, sce, su from the genes at x[first...].
FuzzyScaling times_2g(const FuzzyScaling& s, const ga::Genes& x, size_t first) {
  FuzzyScaling t = s;
  t.se = s.se * std::exp2(x[first]);
  t.sce = s.sce * std::exp2(x[first + 1]);
  t.su = s.su * std::exp2(x[first + 2]);
  return t;
}

void check_scaling(const FuzzyScaling& got, const FuzzyScaling& want) {
  CHECK(got.se == want.se);
  CHECK(got.sce == want.sce);
  CHECK(got.su == want.su);
}

}  // namespace

TEST_CASE("scaling genes of a configured scaling search around it: rows, tuned.yaml, history",
          "[tuning][genes][sref]") {
  TuneOptions t;
  t.dir = test::tune_dir("sref-configured");
  const Config c = paper_case({"tuning.genes=scaling"});
  const ControllerConfig& own = test::controller_named(c, "fuzzy_pd");
  REQUIRE_FALSE(own.scaling_auto);
  const TuneOutcome out = tune(c, t);
  REQUIRE(out.best.size() == 3);
  // S = S_config 2^g (Table 2's 10, 1, 2), not level 1's.
  const Config tuned = load_config_file(t.dir + "/tuned.yaml", {});
  check_scaling(test::controller_named(tuned, "fuzzy_pd_tuned").scaling,
                times_2g(own.scaling, out.best, 0));
  CHECK_THAT(out.table, Catch::Contains("scaling reference: the configured se 10, sce 1, su 2"));
  // The torque bound is level 1's PD's peak, the first row's.
  const Rows s = test::text_rows(t.dir + "/summary.csv");
  CHECK(std::stod(row(s, "pd")[9]) == out.torque_bound);
  // The untuned controller's row (the configured scaling) between level 1's and the tuned one,
  // as a run of the config gives it; tuned.yaml keeps it under its own name.
  CHECK(row_names(s) == std::vector<std::string>{"pd", "fuzzy_pd_uniform", "fuzzy_pd_paper",
                                                 "fuzzy_pd", "fuzzy_pd_tuned"});
  CHECK(std::stod(row(s, "fuzzy_pd")[1]) == test::run_on_nominal(c, own).result.metrics.max_e_xy);
  const ControllerConfig& kept = test::controller_named(tuned, "fuzzy_pd");
  check_scaling(kept.scaling, own.scaling);
  CHECK(test::run_on_nominal(tuned, kept).result.metrics.max_e_xy ==
        std::stod(row(s, "fuzzy_pd")[1]));
  // history.csv: the breakpoints are not tuned: their cells empty; the scaling genes last.
  const Rows h = test::text_rows(t.dir + "/history.csv");
  REQUIRE(h[0].size() == 12);
  CHECK(h[0][4] == "best_s1_error");
  CHECK(h[0][11] == "best_g_su");
  for (size_t r = 1; r < h.size(); ++r)
    for (size_t k = 4; k < 8; ++k) CHECK(h[r][k].empty());
  CHECK(std::stod(h.back()[9]) == out.best[0]);
}

TEST_CASE("scaling: auto, or the breakpoints tuned, search around level 1's scaling",
          "[tuning][genes][sref]") {
  struct Case {
    std::vector<std::string> o;
    size_t first;  // the first scaling gene
    std::vector<std::string> rows;
  };
  const std::vector<std::string> paper_rows{"pd", "fuzzy_pd_uniform", "fuzzy_pd_paper",
                                            "fuzzy_pd_tuned"};
  // Under auto the untuned controller (Table 3's breakpoints at level 1's scaling) is
  // fuzzy_pd_paper: no row of its own.
  for (const Case& k : {Case{{"tuning.genes=scaling", "controllers.1.scaling=auto"}, 0, paper_rows},
                        Case{{"tuning.genes=[breakpoints, scaling]"}, 4, paper_rows}}) {
    INFO(k.o.front());
    TuneOptions t;
    t.dir = test::tune_dir("sref-level1");
    const Config c = paper_case(k.o);
    const TuneOutcome out = tune(c, t);
    REQUIRE(out.best.size() == k.first + 3);
    const FuzzyScaling l1 = level1(assemble(c), test::controller_named(c, "fuzzy_pd")).scaling;
    const Config tuned = load_config_file(t.dir + "/tuned.yaml", {});
    check_scaling(test::controller_named(tuned, "fuzzy_pd_tuned").scaling,
                  times_2g(l1, out.best, k.first));
    CHECK(out.table.find("scaling reference") == std::string::npos);
    CHECK(row_names(test::text_rows(t.dir + "/summary.csv")) == k.rows);
  }
}

TEST_CASE("mf genes of a configured scaling tune the system at that scaling",
          "[tuning][genes][sref]") {
  TuneOptions t;
  t.dir = test::tune_dir("sref-mf");
  const Config c = paper_case({"tuning.genes=mf", "tuning.mf=[error.E14]"});
  const TuneOutcome out = tune(c, t);
  REQUIRE_FALSE(out.best.empty());
  const Config tuned = load_config_file(t.dir + "/tuned.yaml", {});
  check_scaling(test::controller_named(tuned, "fuzzy_pd_tuned").scaling,
                test::controller_named(c, "fuzzy_pd").scaling);
  const Rows s = test::text_rows(t.dir + "/summary.csv");
  CHECK(row_names(s) == std::vector<std::string>{"pd", "fuzzy_pd_uniform", "fuzzy_pd_paper",
                                                 "fuzzy_pd", "fuzzy_pd_tuned"});
  // The search starts at the untuned controller (g = 0): never worse than it when feasible.
  if (std::stod(row(s, "fuzzy_pd")[9]) <= out.torque_bound)
    CHECK(std::stod(row(s, "fuzzy_pd_tuned")[1]) <= std::stod(row(s, "fuzzy_pd")[1]));
}

TEST_CASE("an imported controller's rows: level 1's, and itself untuned when configured",
          "[tuning][genes][sref]") {
  for (const bool automatic : {false, true}) {
    INFO(automatic);
    TuneOptions t;
    t.dir = test::tune_dir("sref-fis");
    const Config c = my_flc_case(automatic ? std::vector<std::string>{"controllers.2.scaling=auto"}
                                           : std::vector<std::string>{});
    const ControllerConfig& own = test::controller_named(c, "my_flc");
    const TuneOutcome out = tune(c, t);
    const Rows s = test::text_rows(t.dir + "/summary.csv");
    const Config tuned = load_config_file(t.dir + "/tuned.yaml", {});
    if (automatic) {
      CHECK(row_names(s) == std::vector<std::string>{"pd", "my_flc_level1", "my_flc_tuned"});
      continue;
    }
    CHECK(row_names(s) ==
          std::vector<std::string>{"pd", "my_flc_level1", "my_flc", "my_flc_tuned"});
    CHECK(std::stod(row(s, "my_flc")[1]) == test::run_on_nominal(c, own).result.metrics.max_e_xy);
    check_scaling(test::controller_named(tuned, "my_flc_tuned").scaling,
                  times_2g(own.scaling, out.best, 0));
  }
}
