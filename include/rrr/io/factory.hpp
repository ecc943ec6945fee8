// Builds the model, control and simulation objects a config describes.
#pragma once

#include <memory>

#include "rrr/control/controllers.hpp"
#include "rrr/control/trajectory.hpp"
#include "rrr/io/config.hpp"

namespace rrr {

std::unique_ptr<Trajectory> make_trajectory(const TrajectoryConfig& t);

/// The FIS of a fuzzy_pd controller (breakpoints, inference, centroid).
Fis make_fis(const ControllerConfig& c);

/// The control law of a controller; a fuzzy_pd with scaling: auto must have been resolved.
ControlLaw make_control_law(const ControllerConfig& c);

}  // namespace rrr
