// SPDX-License-Identifier: BSD-3-Clause
// The run files of interface.md: per-controller trajectory.csv and torques.csv, summary.csv,
// summary.json and the resolved config.yaml, each written to a temporary name and renamed
// into place so that no reader ever sees a half-written file (output_files.hpp).
#pragma once

#include <string>
#include <vector>

#include "rrr/io/config.hpp"
#include "rrr/io/output_files.hpp"
#include "rrr/io/text_sink.hpp"
#include "rrr/sim/simulator.hpp"

namespace rrr {

struct ControllerRun {
  std::string name;
  SimulationResult result;
};

/// trajectory.csv and torques.csv (interface.md's columns), written into a sink as they are
/// formatted.
void write_trajectory_csv(TextSink& out, const SimulationResult& r);
/// The columns torques.csv adds for a fuzzy controller (docs/files.md), so that saturation
/// of every normalised input can be seen: e_hat, de_hat, u_hat for a fuzzy_pd and a fis (a
/// signal the FIS does not read: empty cells), z_hat for a FIS reading the integral, and a
/// fis_pid's inputs and scheduled gains kp_eff, ki_eff, kd_eff (it has no single u_hat).
struct FuzzyColumns {
  bool any = false;
  bool error = false, rate = false, integral = false;  ///< the signals the FIS reads
  bool output = false;                                 ///< u_hat
  bool gains = false;                                  ///< kp_eff, ki_eff, kd_eff
};
/// The paper's fuzzy PD's nine columns.
inline constexpr FuzzyColumns kFuzzyPdColumns{true, true, true, false, true, false};
void write_torques_csv(TextSink& out, const SimulationResult& r, const FuzzyColumns& fuzzy);
/// The fuzzy columns of torques.csv of the run named run_name ("name" or "name@scenario").
FuzzyColumns fuzzy_columns(const Config& resolved, const std::string& run_name);
/// The same tables as strings.
std::string trajectory_csv(const SimulationResult& r);
std::string torques_csv(const SimulationResult& r, const FuzzyColumns& fuzzy);
std::string summary_csv(const std::vector<ControllerRun>& runs);
/// summary.json: the summary's figures and the resolved config (config_yaml) as JSON
/// (summary_json.cpp).
std::string summary_json(const std::vector<ControllerRun>& runs, const std::string& config_yaml);

/// Writes every run file under dir.
void write_run_files(const std::string& dir, const Config& resolved,
                     const std::vector<ControllerRun>& runs);

}  // namespace rrr
