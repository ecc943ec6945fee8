// SPDX-License-Identifier: BSD-3-Clause
// One FIS per actuator (model.md 5c, "Round-4 decisions"): a fuzzy controller's `file` may list
// three files and its `scaling` three mappings, actuator i using the i-th. Every consumer
// (the control law, level 1, the tune, fis eval/export/describe) works on actuator i's
// controller: the controller as if it had that one file and that one scaling.
#pragma once

#include <string>

#include "rrr/io/config.hpp"

namespace rrr {

/// Whether c's `file` lists three files (its actuators may evaluate different systems).
inline bool has_actuator_files(const ControllerConfig& c) {
  return !c.other_files.empty();
}

/// Whether c has a file or a scaling of its own per actuator.
inline bool per_actuator(const ControllerConfig& c) {
  return has_actuator_files(c) || !c.other_scalings.empty();
}

/// Actuator i's (0, 1, 2) file, as `file` names it (c.file when one file serves all three).
const std::string& actuator_file(const ControllerConfig& c, int i);

/// Actuator i's scaling (c.scaling when one mapping serves all three).
const FuzzyScaling& actuator_scaling(const ControllerConfig& c, int i);

/// Actuator i's controller (i = 0, 1, 2): c with actuator i's file, system and scaling as its
/// only ones (no per-actuator lists), what a single-file controller of that file would be.
ControllerConfig actuator_config(const ControllerConfig& c, int i);

/// Sets actuator i's scaling: c.scaling for i = 0 (all three's while c has one scaling), else
/// the i-th of the list (made from c.scaling first when c has one scaling).
void set_actuator_scaling(ControllerConfig& c, int i, const FuzzyScaling& s);

/// "actuator 2's" for the messages of a per-actuator controller, "" otherwise.
std::string actuator_phrase(const ControllerConfig& c, int i);

}  // namespace rrr
