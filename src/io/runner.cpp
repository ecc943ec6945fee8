#include "rrr/io/runner.hpp"

#include <stdexcept>

#include "rrr/io/factory.hpp"
#include "rrr/tuning/level1.hpp"

namespace rrr {

ControllerRun run_controller(const Config& config, const ControllerConfig& controller) {
  const auto trajectory = make_trajectory(config.trajectory);
  const ControlLaw law = make_control_law(controller);
  ControllerRun run;
  run.name = controller.name;
  run.result = simulate(config.manipulator, *trajectory, law, config.simulation);
  return run;
}

void resolve_auto_scaling(Config& config) {
  for (ControllerConfig& c : config.controllers) {
    if (c.type != "fuzzy_pd" || !c.scaling_auto) continue;
    const ControllerRun run = run_controller(config, level1_pd(c));
    if (!run.result.complete)
      throw std::runtime_error("level 1 of " + c.name +
                               ": the PD run failed: " + run.result.status);
    c.scaling = level1_scaling(c.kp, c.kd, run.result.metrics.e_max);
    c.scaling_auto = false;
  }
}

std::vector<ControllerRun> run_scenarios(Config& config) {
  resolve_auto_scaling(config);
  const std::vector<Scenario> scenarios = make_scenarios(config);
  std::vector<ControllerRun> runs;
  for (const ControllerConfig& c : config.controllers) {
    const ControlLaw law = make_control_law(c);
    for (const Scenario& s : scenarios) {
      ControllerRun run;
      run.name = c.name + "@" + s.name;
      run.result =
          simulate_mismatched(s.plant, config.manipulator, *s.trajectory, law, s.simulation);
      runs.push_back(std::move(run));
    }
  }
  return runs;
}

std::vector<ControllerRun> run_all(Config& config) {
  resolve_auto_scaling(config);
  std::vector<ControllerRun> runs;
  for (const ControllerConfig& c : config.controllers) runs.push_back(run_controller(config, c));
  return runs;
}

}  // namespace rrr
