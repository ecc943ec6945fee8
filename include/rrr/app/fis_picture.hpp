// SPDX-License-Identifier: BSD-3-Clause
// The picture of a fuzzy controller: what the report's page and scripts/plot.py draw of it,
// computed once here from its inference system's description (make_inference_system), so
// that no drawing code evaluates a membership function of its own. Every variable's sets are
// sampled by FuzzySet itself (on a grid that holds each set's corners), and the control
// surface is the controller's own output over its first two inputs' ranges.
#pragma once

#include <functional>
#include <string>

#include "rrr/control/inference_system.hpp"
#include "rrr/io/config.hpp"

namespace rrr {

/// Points of the uniform grid a variable's sets are sampled on (its sets' own parameters
/// inside the range are added, so that a triangle's corners are drawn where they are).
constexpr int kPictureSamples = 201;
/// Grid of the control surface, per axis.
constexpr int kPictureSurfaceGrid = 41;

/// The picture as JSON: {"name", "kind", "rules", "inputs": [variable], "outputs":
/// [variable], "surface": {"n", "x", "y", "u"}} where a variable is {"name", "range": [lo, hi],
/// "x": [samples], "sets": [{"name", "type", "params", "mu": [at x] or null}]} (null: a
/// Sugeno output's constant or linear value, which is no set over the range) and u[i n + j]
/// is u at (x[i], y[j]). `surface` evaluates the system at (x1, x2) (a one-input system's y
/// axis is its one input again, the surface u(x1)).
std::string fis_picture_json(const InferenceSystem::Description& d,
                             const std::function<double(double, double)>& surface,
                             int grid = kPictureSurfaceGrid);

/// The picture of a fuzzy controller (fuzzy_pd or fis): its description and its surface as
/// the controller computes it (the built-in's exact centroid included). Of actuator
/// `actuator`'s (0, 1, 2) file; a controller with a file per actuator (model.md 5c) adds
/// "actuator": actuator + 1 and "actuators": 3, so that a reader says whose system it draws.
std::string fuzzy_picture_json(const ControllerConfig& c, int grid = kPictureSurfaceGrid,
                               int actuator = 0);

}  // namespace rrr
