// SPDX-License-Identifier: BSD-3-Clause
#include "rrr/app/tune/tuned_files.hpp"

#include "rrr/io/actuator_config.hpp"
#include "rrr/io/fis_export.hpp"
#include "rrr/io/fis_import.hpp"
#include "rrr/io/output_files.hpp"
#include "rrr/io/tuned_parameters.hpp"

namespace rrr {

namespace {

/// A .fll's defuzzifier resolution when the file gives none (fuzzylite's default).
constexpr int kDefaultFllResolution = 100;

}  // namespace

std::string tuned_system_name(const ControllerConfig& c, int actuator) {
  const std::string stem = actuator > 0 ? "tuned." + std::to_string(actuator) : "tuned";
  return stem + (c.type != ControllerType::FuzzyPd && is_fll_path(c.file) ? ".fll" : ".fis");
}

namespace {

/// Writes the system d as dir/file in the file's format (numbers in full precision: it reads
/// back as the same system).
void write_system(const std::string& dir, const std::string& file, const FisDescription& d) {
  write_file_atomically(dir + "/" + file,
                        is_fll_path(file)
                            ? fll_text(d, d.resolution > 0 ? d.resolution : kDefaultFllResolution)
                            : fis_text(d));
}

}  // namespace

void write_tuned(const std::string& dir, const Config& config, const ga::Problem& space,
                 const std::string& controller, const GeneLayout& layout, const ga::Genes& x) {
  if (x.size() != space.dimension() || !space.feasible(x)) return;
  Config tuned = config;
  tuned.tuning.threads = 0;  // the thread count never changes a result: keep the default
  const std::string name = tuned_controller_name(controller);
  for (size_t k = 0; k < tuned.controllers.size(); ++k) {
    const ControllerConfig& own = tuned.controllers[k];
    if (own.name != controller) continue;
    const Candidate best = layout.decode(x);
    ControllerConfig candidate = with_candidate(own, name, best);
    // The systems first, so that tuned.yaml never names a file not yet there; their paths
    // relative to tuned.yaml, so that the folder can move. One FIS per actuator (model.md
    // "Round-4 decisions"): tuned.1.fis, tuned.2.fis, tuned.3.fis, each in its source's format.
    if (!best.actuators.empty() && has_actuator_files(candidate)) {
      bool tuned_system = false;
      for (const Candidate& a : best.actuators) tuned_system = tuned_system || a.system;
      for (int i = 0; tuned_system && i < 3; ++i) {
        const ControllerConfig source = actuator_config(own, has_actuator_files(own) ? i : 0);
        const std::string file = tuned_system_name(source, i + 1);
        write_system(dir, file, *actuator_config(candidate, i).fis);
        if (i == 0)
          candidate.file = file;
        else
          candidate.other_files[size_t(i - 1)].file = file;
      }
    } else if (best.system) {
      const std::string file = tuned_system_name(own);
      write_system(dir, file, *best.system);
      candidate.file = file;
    }
    // The untuned controller stays under its own name after the tuned one (which stays the
    // first of its kind, `fis export`'s default): its rows (the untuned, `<name>_level1`) are
    // rebuilt from it, not from the tuned system.
    tuned.controllers.insert(tuned.controllers.begin() + long(k), candidate);
    break;
  }
  tuned.tuning.controller = name;
  write_file_atomically(dir + "/tuned.yaml", resolved_config_yaml(tuned));
}

}  // namespace rrr
