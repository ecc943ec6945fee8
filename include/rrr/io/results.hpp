// The run files of interface.md: per-controller trajectory.csv and torques.csv, summary.csv,
// summary.json and the resolved config.yaml, each written to a temporary name and renamed
// into place so that no reader ever sees a half-written file.
#pragma once

#include <string>
#include <vector>

#include "rrr/io/config.hpp"
#include "rrr/sim/simulator.hpp"

namespace rrr {

struct ControllerRun {
  std::string name;
  SimulationResult result;
};

/// A result location the user must fix (exit 2).
class OutputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Creates dir (and parents) and proves it writable, before anything is simulated.
void prepare_output_dir(const std::string& dir);

/// Writes content to path.tmp-PID, then renames it to path.
void write_file_atomically(const std::string& path, const std::string& content);

std::string trajectory_csv(const SimulationResult& r);
std::string torques_csv(const SimulationResult& r, bool fuzzy);
std::string summary_csv(const std::vector<ControllerRun>& runs);
std::string summary_json(const std::vector<ControllerRun>& runs, const std::string& config_yaml);

/// Writes every run file under dir.
void write_run_files(const std::string& dir, const Config& resolved,
                     const std::vector<ControllerRun>& runs);

}  // namespace rrr
