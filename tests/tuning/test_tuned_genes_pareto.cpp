// SPDX-License-Identifier: BSD-3-Clause
// tuning.genes under --pareto (model.md 6, "Tuned genes"): every layout's front, each row's
// tuned.yaml reproducing the row's genes and figures.
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "rrr/app/assembly.hpp"
#include "rrr/io/config.hpp"
#include "support.hpp"
#include "support/controllers.hpp"
#include "support/files.hpp"
#include "support/process.hpp"

namespace fs = std::filesystem;
using namespace rrr;

namespace {

using test::Outcome;
using test::rrr_sim;

std::string dir(const std::string& name) {
  const std::string d =
      std::string(TEST_TMP_DIR) + "/genes-pareto-" + std::to_string(::getpid()) + "-" + name;
  fs::remove_all(d);
  return d;
}

}  // namespace

TEST_CASE("tune --pareto under every tuning.genes: each row's tuned.yaml reproduces it",
          "[tuning][genes][pareto][cli]") {
  // scaling, both, and an imported controller's scaling: each row's se, sce, su and figures
  // are its tuned.yaml's run; the breakpoint cells empty unless the breakpoints are tuned
  // (both), a best_<gene> column per scaling gene at the end (model.md "Round-4 decisions").
  const std::string d = dir("pareto-genes");
  fs::create_directories(d);
  fs::copy_file(std::string(RRR_SOURCE_DIR) + "/configs/my_flc.fis", d + "/my_flc.fis",
                fs::copy_options::overwrite_existing);
  const std::string flc = d + "/flc.yaml";
  std::ofstream(flc) << "trajectory: {type: circle, duration: 0.3}\n"
                        "controllers:\n  - {name: pd, type: pd}\n"
                        "  - {name: my_flc, type: fis, file: my_flc.fis, scaling: auto}\n"
                        "tuning: {controller: my_flc, genes: scaling}\n";
  struct Case {
    std::string what, args;
  };
  for (const Case& c : {Case{"scaling", "--set tuning.genes=scaling"},
                        Case{"both", "--set tuning.genes=both"}, Case{"fis", flc}}) {
    INFO(c.what);
    const std::string out = d + "/out-" + c.what;
    // No hybrid: at this budget its polls (up to 100 per gene) would cost most of the time.
    const Outcome o = rrr_sim(
        "tune -q --set trajectory.duration=0.3 --population 6 "
        "--generations 2 --set tuning.hybrid=none --pareto 3 -o " +
        out + " " + c.args);
    INFO(o.err);
    REQUIRE((o.status == 0 || o.status == 1));  // 1: a point infeasible, named
    const std::vector<std::vector<std::string>> rows = test::text_rows(out + "/pareto.csv");
    REQUIRE(rows.size() == 4);
    REQUIRE(rows[0].size() == 17);
    CHECK(rows[0][11] == "se");
    CHECK(rows[0][13] == "su");
    CHECK(rows[0][14] == "best_g_se");
    CHECK(rows[0][16] == "best_g_su");
    for (size_t k = 1; k < rows.size(); ++k) {
      const Config t =
          load_config_file(out + "/pareto/" + std::to_string(k - 1) + "/tuned.yaml", {});
      const ControllerConfig& tuned = tuning_controller(t);
      CHECK(std::stod(rows[k][11]) == tuned.scaling.se);
      CHECK(std::stod(rows[k][12]) == tuned.scaling.sce);
      CHECK(std::stod(rows[k][13]) == tuned.scaling.su);
      CHECK(rows[k][4].empty() == (c.what != "both"));
      const ControllerRun again = test::run_on_nominal(t, tuned);
      CHECK(again.result.metrics.max_e_xy == std::stod(rows[k][2]));
      CHECK(again.result.metrics.max_abs_tau_all == std::stod(rows[k][3]));
    }
  }
}
