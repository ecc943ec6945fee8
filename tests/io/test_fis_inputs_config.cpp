// SPDX-License-Identifier: BSD-3-Clause
// The config of a FIS's inputs and of the gain-scheduled PID (model.md 5c, "Round-4
// decisions"): the keys load, write and load again; a factor for a signal not read, a signal
// read twice, an integral twice, a count that is not the file's, a schedule naming a missing
// output and an S_u on a fis_pid are refused, each naming its key (exit 2 from the CLI).
#include <catch2/catch.hpp>

#include "rrr/app/assembly.hpp"
#include "support.hpp"
#include "support/closed_loop.hpp"
#include "support/config_errors.hpp"
#include "support/process.hpp"

using namespace rrr;
using rrr::test::errors_of;
using test::data;

namespace {

/// The one error of a config whose controllers are `controllers` (YAML, FILE(x) replaced by
/// the test data's path of x), or "" if it loads.
std::string error_of(const std::string& controllers) {
  std::string text = controllers;
  for (size_t at; (at = text.find("FILE(")) != std::string::npos;) {
    const size_t end = text.find(')', at);
    text.replace(at, end + 1 - at, data(text.substr(at + 5, end - at - 5)));
  }
  const std::vector<std::string> e = errors_of("controllers:\n" + text);
  return e.size() == 1 ? e.front() : (e.empty() ? "" : "several: " + e.front());
}

Config load(const std::string& controllers) {
  return parse_config("controllers:\n" + controllers, "x.yaml", data(""), {});
}

}  // namespace

TEST_CASE("FIS inputs and schedules load, and the written config loads to the same",
          "[config][fis_inputs]") {
  const Config c = load(
      "  - {name: p, type: fis, file: fuzzy_p_uniform.fis, scaling: {se: 10, su: 2}}\n"
      "  - name: pid3\n"
      "    type: fis\n"
      "    file: linear_pid3.fis\n"
      "    inputs: [integral, error, rate]\n"
      "    scaling: {se: 10, sce: 1, si: 5, su: 2}\n"
      "  - name: sched\n"
      "    type: fis_pid\n"
      "    file: gains_const.fis\n"
      "    kp: 10\n"
      "    ki: 0\n"
      "    kd: 1\n"
      "    schedule: {kp: dKp, ki: dKi}\n"
      "    schedule_gains: {kp: 2, ki: 1, kd: 1}\n"
      "    scaling: {se: 10, sce: 1}\n");
  REQUIRE(c.controllers.size() == 3);
  // Defaults by count: [error] for the one-input file.
  CHECK(fis_inputs(c.controllers[0]).count == 1);
  CHECK(fis_inputs(c.controllers[0]).signal[0] == FisSignal::Error);
  CHECK(fis_inputs(c.controllers[1]).signal[0] == FisSignal::Integral);
  CHECK(c.controllers[1].scaling.si == 5.0);
  CHECK(integral_term(c.controllers[1]).integrand == IntegralTerm::Integrand::FisInput);
  CHECK(integral_term(c.controllers[0]).integrand == IntegralTerm::Integrand::None);
  // ki = 0 but scheduled: the integral after the gain is in use.
  CHECK(integral_term(c.controllers[2]).integrand == IntegralTerm::Integrand::Scheduled);
  const GainSchedule g = gain_schedule(c.controllers[2]);
  CHECK(g.dkp == 0);
  CHECK(g.dki == 1);
  CHECK(g.dkd == -1);
  CHECK(g.gp == 2.0);

  const std::string written = resolved_config_yaml(c);
  const Config again = parse_config(written, "written.yaml", ".", {});
  CHECK(resolved_config_yaml(again) == written);
  // Only the factors of the signals read are written (a written config must load again).
  CHECK(written.find("scaling: {se: 10, su: 2}") != std::string::npos);
  CHECK(written.find("inputs: [integral, error, rate]") != std::string::npos);
  CHECK(written.find("schedule: {kp: \"dKp\", ki: \"dKi\"}") != std::string::npos);
}

TEST_CASE("FIS inputs and schedules that say nothing or too much are refused, naming the key",
          "[config][fis_inputs]") {
  const std::string p = "  - {name: a, type: fis, file: FILE(fuzzy_p_uniform.fis), ";
  const std::string pid3 = "  - {name: a, type: fis, file: FILE(linear_pid3.fis), ";
  const std::string sched = "  - {name: a, type: fis_pid, file: FILE(gains_const.fis), ";
  // A factor for a signal not read.
  CHECK_THAT(error_of(p + "scaling: {se: 10, sce: 1, su: 2}}\n"),
             Catch::Contains("controllers.0.scaling.sce") && Catch::Contains("rate"));
  CHECK_THAT(error_of(p + "inputs: [rate], scaling: {se: 10, sce: 1, su: 2}}\n"),
             Catch::Contains("controllers.0.scaling.se"));
  CHECK_THAT(error_of("  - {name: a, type: fuzzy_pd, scaling: {se: 1, sce: 1, si: 1, su: 1}}\n"),
             Catch::Contains("controllers.0.scaling.si"));
  // A signal read twice.
  CHECK_THAT(error_of(pid3 + "inputs: [error, rate, error]}\n"),
             Catch::Contains("controllers.0.inputs") && Catch::Contains("twice"));
  CHECK_THAT(error_of(pid3 + "inputs: [error, speed, integral]}\n"),
             Catch::Contains("controllers.0.inputs"));
  // Not the file's count.
  CHECK_THAT(error_of(pid3 + "inputs: [error, rate]}\n"),
             Catch::Contains("controllers.0.inputs") && Catch::Contains("3 inputs"));
  // The integral twice: ki (or c0) with an integral input.
  CHECK_THAT(error_of(pid3 + "ki: 2}\n"),
             Catch::Contains("controllers.0.ki") && Catch::Contains("integral input"));
  CHECK_THAT(error_of(pid3 + "c0: 2}\n"), Catch::Contains("controllers.0.c0"));
  CHECK_THAT(error_of(pid3 + "scaling: auto}\n"),
             Catch::Contains("controllers.0.scaling") && Catch::Contains("auto"));
  // A gain schedule: a missing output, an S_u, an S_i, a three-input file.
  CHECK_THAT(error_of(sched + "schedule: {kp: dKq}}\n"),
             Catch::Contains("controllers.0.schedule.kp") && Catch::Contains("dKq") &&
                 Catch::Contains("dKp, dKi, dKd"));
  CHECK_THAT(error_of(sched + "scaling: {se: 1, sce: 1, su: 2}}\n"),
             Catch::Contains("controllers.0.scaling.su"));
  CHECK_THAT(error_of(sched + "scaling: {se: 1, sce: 1, si: 2}}\n"),
             Catch::Contains("controllers.0.scaling.si"));
  CHECK_THAT(error_of("  - {name: a, type: fis_pid, file: FILE(linear_pid3.fis)}\n"),
             Catch::Contains("controllers.0.file") && Catch::Contains("3 inputs"));
  CHECK_THAT(error_of(sched + "anti_windup: none}\n"),
             Catch::Contains("controllers.0.anti_windup"));
  CHECK_THAT(error_of(sched + "c0: 1}\n"), Catch::Contains("controllers.0.c0"));
  // Level 1 normalises the output by its outermost set's centre: a linear output has none.
  CHECK_THAT(error_of("  - {name: a, type: fis, file: FILE(sugeno_linear.fis), scaling: auto}\n"),
             Catch::Contains("controllers.0.scaling") && Catch::Contains("linear"));
  // The good ones load (level 1 of a one-input FIS and of a schedule included).
  CHECK(error_of(p + "scaling: auto}\n").empty());
  CHECK(error_of(sched + "schedule: {ki: dKi}, anti_windup: none, scaling: auto}\n").empty());
  // A schedule's outputs are gain changes, not scaled (no S_u): an output whose sets are all
  // centred at 0 does not keep level 1 from scaling its inputs.
  CHECK(error_of("  - {name: a, type: fis_pid, file: FILE(gains_zero.fis), kp: 10, kd: 1, "
                 "schedule: {kp: dKp}, scaling: auto}\n")
            .empty());
  CHECK(
      error_of(pid3 + "inputs: [rate, integral, error], scaling: {se: 1, sce: 2, si: 3, su: 4}}\n")
          .empty());
}

TEST_CASE("rrr-sim refuses a schedule naming a missing output: one line, exit 2",
          "[config][fis_inputs][cli]") {
  const std::string dir = test::scratch_path("fis-inputs-config", "out");
  const test::Outcome o =
      test::rrr_sim("run -o " + dir + " --set 'controllers=[{name: a, type: fis_pid, file: " +
                    data("gains_zero.fis") + ", schedule: {kd: gain}}]'");
  CHECK(o.status == 2);
  CHECK_THAT(o.err, Catch::Contains("controllers.0.schedule.kd"));
  CHECK(std::count(o.err.begin(), o.err.end(), '\n') == 1);
  CHECK(test::sh("test -e " + dir).status != 0);  // nothing written
}
