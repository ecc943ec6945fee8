// SPDX-License-Identifier: BSD-3-Clause
#include "rrr/app/tune/tuned_files.hpp"

#include "rrr/io/fis_export.hpp"
#include "rrr/io/fis_import.hpp"
#include "rrr/io/output_files.hpp"
#include "rrr/io/tuned_parameters.hpp"

namespace rrr {

namespace {

/// A .fll's defuzzifier resolution when the file gives none (fuzzylite's default).
constexpr int kDefaultFllResolution = 100;

}  // namespace

std::string tuned_system_name(const ControllerConfig& c) {
  return c.type != ControllerType::FuzzyPd && is_fll_path(c.file) ? "tuned.fll" : "tuned.fis";
}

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
    if (best.system) {
      // The system first, so that tuned.yaml never names a file not yet there; its path
      // relative to tuned.yaml, so that the folder can move. Numbers in full precision: it
      // reads back as the same system.
      const std::string file = tuned_system_name(own);
      const FisDescription& d = *best.system;
      write_file_atomically(
          dir + "/" + file,
          file == "tuned.fll" ? fll_text(d, d.resolution > 0 ? d.resolution : kDefaultFllResolution)
                              : fis_text(d));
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
