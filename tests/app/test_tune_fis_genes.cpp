// SPDX-License-Identifier: BSD-3-Clause
// A tune of the fuzzy system's own genes (model.md 6c, "Round-4 decisions"): the fuzzy PD's
// sets (`mf`) and an imported .fll's rules and weights. The tuned system is written beside
// tuned.yaml in its source's format (tuned.fis, tuned.fll), listed in the manifest; tuned.yaml
// loads again, reads it and reproduces the tuned row bit for bit; `fis export` takes it; the
// search never ends worse than its start; threads change nothing.
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "rrr/app/tune.hpp"
#include "rrr/control/fis.hpp"
#include "rrr/io/config.hpp"
#include "rrr/io/fis_export.hpp"
#include "rrr/io/fis_import.hpp"
#include "support.hpp"
#include "support/controllers.hpp"
#include "support/files.hpp"
#include "support/process.hpp"

namespace fs = std::filesystem;
using namespace rrr;

namespace {

using Rows = std::vector<std::vector<std::string>>;

std::string dir(const std::string& name) {
  const std::string d =
      std::string(TEST_TMP_DIR) + "/tune-fis-genes-" + std::to_string(::getpid()) + "-" + name;
  fs::remove_all(d);
  return d;
}

/// The paper's case over 1 s with a small budget, tuning the fuzzy PD's genes `genes`.
Config short_case(const std::string& genes, std::vector<std::string> extra = {}) {
  std::vector<std::string> o{"trajectory.duration=1.0", "simulation.output_dt=2e-3",
                             "tuning.genes=" + genes,   "tuning.population=8",
                             "tuning.generations=3",    "tuning.threads=2"};
  o.insert(o.end(), extra.begin(), extra.end());
  return load_default_config(o);
}

/// The summary row named `name`.
const std::vector<std::string>& row(const Rows& s, const std::string& name) {
  for (const auto& r : s)
    if (r[0] == name) return r;
  throw std::logic_error("no row " + name);
}

/// The tuned row's max_e_xy and max |tau| (columns 1 and 9) reproduced by a run of tuned.yaml's
/// controller, which reads the tuned system from the file beside it.
void check_reproduced(const std::string& d, const std::string& name, const std::string& file) {
  const Config tuned = load_config_file(d + "/tuned.yaml", {});
  CHECK(tuned.tuning.controller == name);
  const ControllerConfig& k = test::controller_named(tuned, name);
  CHECK(k.type == ControllerType::Fis);
  CHECK(k.file == fs::weakly_canonical(d + "/" + file).string());
  const Rows s = test::text_rows(d + "/summary.csv");
  const ControllerRun again = test::run_on_nominal(tuned, k);
  CHECK(again.result.metrics.max_e_xy == std::stod(row(s, name)[1]));
  CHECK(again.result.metrics.max_abs_tau_all == std::stod(row(s, name)[9]));
  // The manifest lists the system: the folder is the tune's.
  CHECK(test::slurp(d + "/.rrr-sim").find("\n" + file + "\n") != std::string::npos);
}

}  // namespace

TEST_CASE("mf genes of the fuzzy PD: tuned.fis beside tuned.yaml, reproducing the tuned row",
          "[tuning][genes][mf]") {
  TuneOptions t;
  t.dir = dir("mf");
  // scaling: auto: S_ref is level 1's (model.md "Round-4 decisions"), so the start is the
  // paper's row (at the configured 10, 1, 2 this short case meets a singularity).
  const TuneOutcome out = tune(short_case("mf", {"controllers.1.scaling=auto"}), t);
  REQUIRE(out.best.size() == 81);
  check_reproduced(t.dir, "fuzzy_pd_tuned", "tuned.fis");
  // The search starts from the configured sets (the paper's, at level 1's scaling): when that
  // row meets the bound, the tuned one is no worse.
  const Rows s = test::text_rows(t.dir + "/summary.csv");
  if (std::stod(row(s, "fuzzy_pd_paper")[9]) <= out.torque_bound)
    CHECK(std::stod(row(s, "fuzzy_pd_tuned")[1]) <= std::stod(row(s, "fuzzy_pd_paper")[1]));
  // history.csv: a column per mf gene after the breakpoint columns.
  const Rows h = test::text_rows(t.dir + "/history.csv");
  REQUIRE(h[0].size() == 9 + 81);
  CHECK(h[0][9] == "best_mf_in1_E11_1");
  CHECK(h[0].back() == "best_mf_out1_U13_3");
  // The tuned system is the written file's, read back exactly.
  const FisDescription d = read_fis_file(t.dir + "/tuned.fis", "");
  CHECK(fis_text(d) == test::slurp(t.dir + "/tuned.fis"));
  // `fis export` of the tuned controller writes the same system.
  const test::Outcome e = test::rrr_sim("fis export " + t.dir +
                                        "/tuned.yaml --controller fuzzy_pd_tuned --format fis -o " +
                                        t.dir + "/exported.fis");
  INFO(e.err);
  REQUIRE(e.status == 0);
  CHECK(test::slurp(t.dir + "/exported.fis") == test::slurp(t.dir + "/tuned.fis"));
}

TEST_CASE("mf genes tune the same on 1 and 2 threads", "[tuning][genes][mf]") {
  TuneOptions one, two;
  one.dir = dir("mf-threads-1");
  two.dir = dir("mf-threads-2");
  tune(short_case("[scaling, mf]", {"tuning.threads=1", "tuning.mf=[error.*, output1.U7]"}), one);
  tune(short_case("[scaling, mf]", {"tuning.mf=[error.*, output1.U7]"}), two);
  CHECK(test::slurp(one.dir + "/tuned.fis") == test::slurp(two.dir + "/tuned.fis"));
  CHECK(test::slurp(one.dir + "/history.csv") == test::slurp(two.dir + "/history.csv"));
  // 7 error sets and U7, three positions each, after the three scaling genes.
  CHECK(test::text_rows(one.dir + "/history.csv")[0].size() == 9 + 3 + 24);
}

TEST_CASE("rules and weights of an imported .fll: tuned.fll beside tuned.yaml",
          "[tuning][genes][rules]") {
  const std::string d = dir("fll");
  fs::create_directories(d);
  const std::string file = d + "/paper.fll";
  std::ofstream(file) << fll_text(
      fuzzy_pd_description(kTable3Error, kTable3Rate, Inference::MinMax, "paper"), 200);
  TuneOptions t;
  t.dir = d + "/out";
  const Config c = load_default_config(
      {"trajectory.duration=1.0", "simulation.output_dt=2e-3",
       "controllers=[{name: pd, type: pd, kp: 10, kd: 1}, {name: f, type: fis, file: " + file +
           ", scaling: auto, kp: 10, kd: 1}]",
       "tuning.controller=f", "tuning.genes=[rules, weights]", "tuning.population=8",
       "tuning.generations=2", "tuning.threads=2"});
  const TuneOutcome out = tune(c, t);
  REQUIRE(out.best.size() == 49 + 49);
  check_reproduced(t.dir, "f_tuned", "tuned.fll");
  // The consequents the genes say, rounded; the weights themselves.
  const FisDescription tuned = read_fis_file(t.dir + "/tuned.fll", "");
  for (size_t r = 0; r < 49; ++r) {
    CHECK(tuned.rules[r].consequent[0] == consequent_of(out.best[r], 13));
    CHECK(tuned.rules[r].weight == out.best[49 + r]);
  }
}
