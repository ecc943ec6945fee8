// SPDX-License-Identifier: BSD-3-Clause
// The config's semantic checks, once its keys are read and type-checked: rules across
// fields (elite < population, output_dt within the duration, sensing needs sampled
// control, ...), unique and safe names, bounds on the work a run may ask for, and the path
// check (reachable, clear of singularities).
#pragma once

#include "rrr/io/config_walker.hpp"

namespace rrr {

/// Most runs a config may ask for (docs/robustness.md, "The work budget"): a hundred times
/// the paper's tune (population 100 x generations 100).
constexpr double kMaxRuns = 1e6;

/// The runs a tune of t asks for at most: population x generations x scenarios (the nominal
/// case, the listed ones, the Monte Carlo draws).
double tune_runs(const TuningConfig& t);

/// Every rule on the values of c (read from root); faults into w.
void check_values(Walker& w, const YAML::Node& root, const Config& c);

/// The rules of one controller's integral and model-based terms (config_checks_control.cpp),
/// the controller read from root at path ("controllers.N").
void check_control_terms(Walker& w, const YAML::Node& root, const std::string& path,
                         const ControllerConfig& c);

/// The keys of the scaling of the controller at path: "scaling", or "scaling.0" to
/// "scaling.2" when it lists one mapping per actuator (model.md 5c).
std::vector<std::string> scaling_keys(const YAML::Node& root, const std::string& path);

/// The key naming actuator i's (0, 1, 2) file: "file", or "file.<i>" when `file` lists three.
std::string file_key(const ControllerConfig& c, int i);

/// The nominal trajectory and each scenario's own: the start pose closes the loops and the
/// whole path stays reachable and regular. Near-singular paths add warnings to c.
void check_paths(Walker& w, const YAML::Node& root, Config& c);

}  // namespace rrr
