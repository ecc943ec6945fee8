// Builds the model, control and simulation objects a config describes.
#pragma once

#include <memory>

#include "rrr/control/controllers.hpp"
#include "rrr/control/trajectory.hpp"
#include "rrr/io/config.hpp"
#include "rrr/tuning/scenario.hpp"

namespace rrr {

std::unique_ptr<Trajectory> make_trajectory(const TrajectoryConfig& t);

/// The PD of level 1 for a fuzzy_pd controller: its kp, kd and torque limit.
ControllerConfig level1_pd(const ControllerConfig& fuzzy);

/// A fuzzy_pd controller's centroid: exact, or MATLAB's discrete rule on `samples` points.
Defuzzifier defuzzifier_of(const ControllerConfig& c);

/// The FIS of a fuzzy_pd controller (breakpoints, inference, centroid).
Fis make_fis(const ControllerConfig& c);

/// The robustness scenarios of a config: "nominal" first, then tuning.scenarios in order,
/// then tuning.monte_carlo's draws ("mc1", "mc2", ...; the same seed, the same draws).
std::vector<Scenario> make_scenarios(const Config& c);

/// The control law of a controller; a fuzzy_pd with scaling: auto must have been resolved.
ControlLaw make_control_law(const ControllerConfig& c);

}  // namespace rrr
