// SPDX-License-Identifier: BSD-3-Clause
// The genes of a gain-scheduled PID (model.md 6c, "Round-4 decisions"): `gains` its base gains
// kp, ki, kd (a zero one refused, as a PID's), `scaling` its inputs' factors only (no S_u),
// `mf` its schedule's sets; the tuned controller stays a fis_pid and tuned.yaml reproduces
// its row.
#include <array>
#include <cmath>
#include <filesystem>

#include "rrr/app/tune.hpp"
#include "rrr/io/config.hpp"
#include "support.hpp"
#include "support/controllers.hpp"
#include "support/files.hpp"
#include "support/fis_text.hpp"
#include "support/tune_cli.hpp"

using namespace rrr;

namespace {

/// The paper's case over 0.5 s tuning a fis_pid whose kp and kd follow schedule_linear.fis.
Config sched_case(const std::string& genes, const std::string& ki = "2") {
  return load_default_config(
      {"trajectory.duration=0.5", "simulation.output_dt=2e-3",
       "controllers=[{name: s, type: fis_pid, file: " + test::kFisData +
           "schedule_linear.fis, kp: 10, ki: " + ki +
           ", kd: 1, scaling: {se: 5, sce: 0.5}, schedule: {kp: dKp, kd: dKd}}]",
       "tuning.controller=s", "tuning.genes=" + genes, "tuning.population=6",
       "tuning.generations=2", "tuning.threads=2"});
}

/// The tune of c: its genes, tuned.yaml's untuned and tuned controllers, the tuned row
/// reproduced by a run of tuned.yaml.
struct Tuned {
  TuneOutcome out;
  Config yaml;
  ControllerConfig own, tuned;
};

Tuned tune_of(const Config& c, const std::string& name) {
  TuneOptions t;
  t.dir = test::tune_dir(name);
  Tuned r{tune(c, t), load_config_file(t.dir + "/tuned.yaml", {}), {}, {}};
  r.own = test::controller_named(r.yaml, "s");
  r.tuned = test::controller_named(r.yaml, "s_tuned");
  CHECK(r.tuned.type == ControllerType::FisPid);
  const auto s = test::text_rows(t.dir + "/summary.csv");
  REQUIRE(s.back()[0] == "s_tuned");
  CHECK(test::run_on_nominal(r.yaml, r.tuned).result.metrics.max_e_xy == std::stod(s.back()[1]));
  return r;
}

}  // namespace

TEST_CASE("gains genes of a fis_pid: its base kp, ki and kd", "[tuning][genes][fis_pid]") {
  const Tuned r = tune_of(sched_case("gains"), "fis-pid-gains");
  REQUIRE(r.out.best.size() == 3);
  CHECK(r.tuned.kp == 10.0 * std::exp2(r.out.best[0]));
  CHECK(r.tuned.ki == 2.0 * std::exp2(r.out.best[1]));
  CHECK(r.tuned.kd == 1.0 * std::exp2(r.out.best[2]));
  // A zero base gain cannot leave 0 on the log scale: refused at load, as a PID's.
  CHECK_THROWS_WITH(sched_case("gains", "0"),
                    Catch::Contains("its ki is 0, which K = K_ref 2^g cannot move"));
}

TEST_CASE("scaling genes of a fis_pid: its inputs' factors around the configured, no su",
          "[tuning][genes][fis_pid]") {
  const Tuned r = tune_of(sched_case("scaling"), "fis-pid-scaling");
  REQUIRE(r.out.best.size() == 2);
  CHECK(r.tuned.scaling.se == 5.0 * std::exp2(r.out.best[0]));
  CHECK(r.tuned.scaling.sce == 0.5 * std::exp2(r.out.best[1]));
  CHECK(r.tuned.scaling.su == r.own.scaling.su);
  CHECK(r.tuned.kp == 10.0);
  CHECK_THAT(r.out.table, Catch::Contains("scaling se"));
}

TEST_CASE("mf genes of a fis_pid: its schedule's sets, written as tuned.fis",
          "[tuning][genes][fis_pid]") {
  const Tuned r = tune_of(sched_case("mf"), "fis-pid-mf");
  // Two inputs of two trimf sets (3 parameters each) and four constants.
  CHECK(r.out.best.size() == 2 * 2 * 3 + 4);
  REQUIRE(r.tuned.fis);
  CHECK(r.tuned.schedule.kp == "dKp");
  CHECK(std::filesystem::path(r.tuned.file).filename() == "tuned.fis");
  // The sets moved, the untuned schedule kept beside it.
  CHECK(r.own.fis->inputs[0].sets[0].p == std::array<double, 4>{-3, -1, 1, 0});
}
