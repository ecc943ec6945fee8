// SPDX-License-Identifier: BSD-3-Clause
// Level 1 of the two-level tuning (model.md section 6), the one place it runs: a PD run with
// the fuzzy_pd controller's kp, kd on the nominal case, and the scaling from its e_max.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "rrr/app/assembly.hpp"
#include "rrr/io/results.hpp"

namespace rrr {

struct Level1 {
  ControllerConfig pd;   ///< level1_pd of the fuzzy controller
  ControllerRun pd_run;  ///< its nominal run (figures only)
  FuzzyScaling scaling;  ///< S_e, S_ce, S_u (level1_scaling); actuator 1's with a file per actuator
  /// Actuators 2 and 3's, each from its own file's ranges, when the controller has a file per
  /// actuator (model.md 5c); empty otherwise.
  std::vector<FuzzyScaling> other_scalings;
  /// c at this level 1's scaling: actuator 1's S, and each file's own when c lists files (one
  /// S for all three otherwise), model.md 5c "Level 1 for any FIS".
  ControllerConfig applied_to(ControllerConfig c) const {
    c.scaling = scaling;
    c.other_scalings = other_scalings;
    c.scaling_auto = false;
    return c;
  }
};

/// Throws std::runtime_error "<what>: the PD run (kp = .., kd = ..) failed: <status>" if the PD
/// run fails.
Level1 level1(const Assembly& a, const ControllerConfig& fuzzy,
              const std::string& what = "level 1");

/// Level 1 for every fuzzy_pd with scaling: auto; the derived scaling replaces "auto" in
/// a.config. A controller whose PD run fails keeps "auto"; the result maps its name to why
/// (the other controllers can still run).
std::map<std::string, std::string> resolve_auto_scaling(Assembly& a);

}  // namespace rrr
