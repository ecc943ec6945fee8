// SPDX-License-Identifier: BSD-3-Clause
// The config of model.md 5c's controllers: the keys load, write and load again; a key that
// would do nothing, or count a term twice, is refused naming it (exit 2 from the CLI).
#include <catch2/catch.hpp>

#include "rrr/app/assembly.hpp"
#include "support.hpp"
#include "support/config_errors.hpp"
#include "support/process.hpp"

using namespace rrr;
using rrr::test::errors_of;

namespace {

/// The one error of a config whose controllers are `controllers` (YAML), or "" if it loads.
std::string error_of(const std::string& controllers) {
  const std::vector<std::string> e = errors_of("controllers:\n" + controllers);
  return e.size() == 1 ? e.front() : (e.empty() ? "" : "several: " + e.front());
}

}  // namespace

TEST_CASE("Integral and model keys load, and the written config loads to the same",
          "[config][control_terms]") {
  const std::string text =
      "controllers:\n"
      "  - {name: pid, type: pid, kp: 10, ki: 2, kd: 1, torque_limit: 2.0, anti_windup: none}\n"
      "  - {name: pdi, type: fuzzy_pd, scaling: auto, kp: 10, kd: 1, ki: 2}\n"
      "  - {name: fpar, type: fuzzy_pd, scaling: {se: 10, sce: 1, su: 2}, c0: 20}\n"
      "  - {name: ctc, type: computed_torque, kp: 100, kd: 20}\n"
      "  - {name: pdg, type: pd_gravity, kp: 10, kd: 1, model: {gravity: [0, -9.7]}}\n"
      "  - name: pd_ff\n"
      "    type: pd\n"
      "    feedforward: inverse_dynamics\n"
      "    model: {platform: {mass: 0.6}, motor: {damping: 0.01}}\n";
  const Config c = parse_config(text, "x.yaml", ".", {});
  REQUIRE(c.controllers.size() == 6);
  CHECK(c.controllers[0].ki == 2.0);
  CHECK(c.controllers[0].anti_windup == AntiWindup::None);
  CHECK(integral_term(c.controllers[1]).integrand == IntegralTerm::Integrand::Error);
  CHECK(integral_term(c.controllers[2]).integrand == IntegralTerm::Integrand::FuzzyOutput);
  CHECK(model_term(c.controllers[3]) == ModelTerm::ComputedTorque);
  CHECK(model_term(c.controllers[5]) == ModelTerm::Feedforward);
  // The controller's model: the overrides on the manipulator, the rest the manipulator's.
  const Manipulator model = with_overrides(c.manipulator, c.controllers[5].model);
  CHECK(model.platform_mass == 0.6);
  CHECK(model.motor_damping == 0.01);
  CHECK(model.platform_inertia == c.manipulator.platform_inertia);
  CHECK(with_overrides(c.manipulator, c.controllers[4].model).gravity == Vec2(0, -9.7));

  const std::string written = resolved_config_yaml(c);
  const Config again = parse_config(written, "written.yaml", ".", {});
  CHECK(resolved_config_yaml(again) == written);
  CHECK(written.find("platform: {mass: 0.6}") != std::string::npos);
  // Keys at their defaults are not written: a PD's config is what it was.
  const Config pd = parse_config("controllers: [{name: pd, type: pd}]\n", "x.yaml", ".", {});
  const std::string pd_text = resolved_config_yaml(pd);
  for (const char* key : {"ki", "c0", "anti_windup", "feedforward", "model"})
    CHECK(pd_text.find(std::string(key) + ":") == std::string::npos);
}

TEST_CASE("Terms that would do nothing or count twice are refused, naming the key",
          "[config][control_terms]") {
  CHECK_THAT(error_of("  - {name: a, type: pd, model: {platform: {mass: 0.6}}}\n"),
             Catch::Contains("controllers.0.model") && Catch::Contains("no model terms"));
  CHECK_THAT(error_of("  - {name: a, type: pid, ki: 1, model: {platform: {mass: 0.6}}}\n"),
             Catch::Contains("controllers.0.model"));
  CHECK_THAT(error_of("  - {name: a, type: computed_torque, feedforward: inverse_dynamics}\n"),
             Catch::Contains("controllers.0.feedforward") && Catch::Contains("counted twice"));
  CHECK_THAT(error_of("  - {name: a, type: pd_gravity, feedforward: inverse_dynamics}\n"),
             Catch::Contains("controllers.0.feedforward") && Catch::Contains("gravity"));
  CHECK_THAT(error_of("  - {name: a, type: fuzzy_pd, ki: 1, c0: 2}\n"),
             Catch::Contains("controllers.0.c0"));
  CHECK_THAT(error_of("  - {name: a, type: pid, ki: 0, anti_windup: none}\n"),
             Catch::Contains("controllers.0.anti_windup") && Catch::Contains("no integral"));
  // An integral on an open-loop controller: it has no error to integrate.
  CHECK_THAT(error_of("  - {name: a, type: open_loop, ki: 1, torque: {type: sine}}\n"),
             Catch::Contains("controllers.0.ki"));
  CHECK_THAT(error_of("  - {name: a, type: open_loop, model: {}, torque: {type: sine}}\n"),
             Catch::Contains("controllers.0.model"));
  CHECK_THAT(error_of("  - {name: a, type: computed_torque, ki: 1}\n"),
             Catch::Contains("controllers.0.ki"));
  CHECK_THAT(error_of("  - {name: a, type: pd_gravity, model: {platform: {mass: -1}}}\n"),
             Catch::Contains("controllers.0.model.platform.mass"));
  // The good ones load.
  CHECK(error_of("  - {name: a, type: pid, ki: 1, anti_windup: none}\n").empty());
  // On a type that has no integral at all the key is unknown: one message, not two.
  CHECK_THAT(error_of("  - {name: a, type: pd, anti_windup: none}\n"),
             Catch::StartsWith("x.yaml") && Catch::Contains("anti_windup is not a known key"));
}

TEST_CASE("rrr-sim refuses a model on a controller that uses none: one line, exit 2",
          "[config][control_terms][cli]") {
  const std::string dir = test::scratch_path("control-config", "out");
  const test::Outcome o = test::rrr_sim(
      "run -o " + dir + " --set 'controllers=[{name: a, type: pd, model: {platform: {mass: 1}}}]'");
  CHECK(o.status == 2);
  CHECK_THAT(o.err, Catch::Contains("controllers.0.model"));
  CHECK(std::count(o.err.begin(), o.err.end(), '\n') == 1);
  CHECK(test::sh("test -e " + dir).status != 0);  // nothing written
}
