// Runs every controller of a config on its trajectory, resolving level-1 scaling first.
#pragma once

#include <vector>

#include "rrr/io/config.hpp"
#include "rrr/io/results.hpp"

namespace rrr {

/// Level 1 for every fuzzy_pd with scaling: auto (a PD run with its kp, kd; model.md
/// section 6); the derived scaling replaces "auto" in config. Throws std::runtime_error if
/// that PD run fails.
void resolve_auto_scaling(Config& config);

/// Simulates one controller of the config.
ControllerRun run_controller(const Config& config, const ControllerConfig& controller);

/// resolve_auto_scaling, then every controller in order.
std::vector<ControllerRun> run_all(Config& config);

/// resolve_auto_scaling, then every controller in every scenario of make_scenarios (the
/// plant varied, the controller's model nominal); runs are named "controller@scenario".
std::vector<ControllerRun> run_scenarios(Config& config);

}  // namespace rrr
