// SPDX-License-Identifier: BSD-3-Clause
// Shared test support for the closed-loop tests of the controllers (tests/sim/, tests/control/):
// the paper's case with other controllers, one of them run, and the test FIS files.
#pragma once

#include <string>
#include <vector>

#include "rrr/app/assembly.hpp"
#include "rrr/io/config.hpp"
#include "rrr/sim/simulator.hpp"

namespace rrr::test {

/// tests/data/fis/FILE of the source tree.
inline std::string data(const std::string& file) {
  return std::string(RRR_SOURCE_DIR) + "/tests/data/fis/" + file;
}

/// The embedded paper's case with `controllers` (a YAML list) and the `--set`s `more`.
inline Config config_with(const std::string& controllers, std::vector<std::string> more = {}) {
  more.push_back("controllers=" + controllers);
  return load_default_config(more);
}

/// Controller k of c simulated on c's trajectory, with its own model of c's manipulator.
inline SimulationResult run(const Config& c, size_t k) {
  const auto trajectory = make_trajectory(c.trajectory);
  return simulate(c.manipulator, *trajectory, make_control_law(c.controllers[k], c.manipulator),
                  c.simulation);
}

}  // namespace rrr::test
