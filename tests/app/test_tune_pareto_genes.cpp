// SPDX-License-Identifier: BSD-3-Clause
// tune --pareto under layouts beyond the breakpoints (model.md "Round-4 decisions"):
// pareto.csv keeps its breakpoint columns, empty when the breakpoints are not tuned, and adds a
// best_<gene> column per other gene; a PD's gains (no level 1: its range from its own untuned
// run) and an imported controller's configured scaling make fronts whose rows their
// tuned.yaml reproduce.
#include <unistd.h>

#include <cmath>
#include <functional>

#include "rrr/app/pareto.hpp"
#include "rrr/io/config.hpp"
#include "support.hpp"
#include "support/controllers.hpp"
#include "support/files.hpp"
#include "support/tune_cli.hpp"

using namespace rrr;

namespace {

using Row = std::vector<std::string>;
using Check = std::function<void(const Row&, const Config&, const ControllerConfig&)>;

/// A front of 3 points of c: the breakpoint columns kept (empty), a best_<gene> column per
/// gene at the end, each row's objective reproduced by its tuned.yaml and `check`ed with it.
void check_front(const Config& c, const std::string& name, const std::vector<std::string>& genes,
                 const Check& check) {
  TuneOptions t;
  t.dir = test::tune_dir(name);
  const TuneOutcome out = tune_pareto(c, t, 3);
  CHECK_FALSE(out.interrupted);
  const std::vector<Row> p = test::text_rows(t.dir + "/pareto.csv");
  REQUIRE(p.size() == 4);
  REQUIRE(p[0].size() == 14 + genes.size());
  CHECK(p[0][4] == "s1_error");
  CHECK(p[0][11] == "se");
  for (size_t g = 0; g < genes.size(); ++g) CHECK(p[0][14 + g] == "best_" + genes[g]);
  for (size_t r = 1; r < p.size(); ++r) {
    INFO("point " << r - 1);
    for (size_t k = 4; k < 8; ++k) CHECK(p[r][k].empty());
    const Config tuned =
        load_config_file(t.dir + "/pareto/" + std::to_string(r - 1) + "/tuned.yaml", {});
    const ControllerConfig& k = tuning_controller(tuned);
    CHECK(test::run_on_nominal(tuned, k).result.metrics.max_e_xy == std::stod(p[r][2]));
    check(p[r], tuned, k);
  }
}

}  // namespace

TEST_CASE("tune --pareto of a PD's gains: its own run's range, a column per gain",
          "[tuning][pareto][gains]") {
  const Config c = load_default_config({"trajectory.duration=0.6", "simulation.output_dt=2e-3",
                                        "tuning.controller=pd", "tuning.population=6",
                                        "tuning.generations=2", "tuning.threads=2"});
  check_front(c, "pareto-pd-gains", {"g_kp", "g_kd"},
              [](const Row& r, const Config& tuned, const ControllerConfig& k) {
                // No scaling: its cells empty; K = K_ref 2^g of the untuned PD kept beside.
                for (size_t j = 11; j < 14; ++j) CHECK(r[j].empty());
                const ControllerConfig& own = test::controller_named(tuned, "pd");
                CHECK(k.kp == own.kp * std::exp2(std::stod(r[14])));
                CHECK(k.kd == own.kd * std::exp2(std::stod(r[15])));
              });
}

TEST_CASE("tune --pareto of an imported controller's configured scaling",
          "[tuning][pareto][genes]") {
  const Config c =
      load_config_file(std::string(RRR_SOURCE_DIR) + "/configs/my_flc.yaml",
                       {"trajectory.duration=0.6", "simulation.output_dt=2e-3",
                        "tuning.population=6", "tuning.generations=2", "tuning.threads=2"});
  check_front(c, "pareto-fis-scaling", {"g_se", "g_sce", "g_su"},
              [](const Row& r, const Config&, const ControllerConfig& k) {
                // S = S_config 2^g (configs/my_flc.yaml: 10, 1, 2), the se cells k's scaling.
                CHECK(k.scaling.se == 10.0 * std::exp2(std::stod(r[14])));
                CHECK(k.scaling.sce == 1.0 * std::exp2(std::stod(r[15])));
                CHECK(k.scaling.su == 2.0 * std::exp2(std::stod(r[16])));
                CHECK(std::stod(r[11]) == k.scaling.se);
              });
}
