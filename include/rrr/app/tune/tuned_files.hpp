// SPDX-License-Identifier: BSD-3-Clause
// What a tune leaves of its result (interface.md, model.md 6c): tuned.yaml, the config with
// the tuned controller, and, when the genes tune the fuzzy system's own sets, rules or
// weights, that system beside it in its source's format (tuned.fis, or tuned.fll for a .fll),
// which tuned.yaml's controller reads.
#pragma once

#include <string>

#include "rrr/io/config.hpp"
#include "rrr/tuning/ga.hpp"
#include "rrr/tuning/tuned_genes.hpp"

namespace rrr {

/// The file name of the tuned system beside tuned.yaml for a controller c: tuned.fll when c
/// reads a .fll, else tuned.fis (MATLAB's format; also the fuzzy PD's); actuator N's
/// (1, 2, 3) of a controller with one FIS per actuator: tuned.N.fis (tuned.N.fll).
std::string tuned_system_name(const ControllerConfig& c, int actuator = 0);

/// Writes dir/tuned.yaml (and the tuned system) for the genes x of `layout`: the config with
/// `controller` replaced by its tuned copy `<name>_tuned` (beside it for a controller without
/// level 1: the summary's comparison row, which nothing else in tuned.yaml reproduces), and
/// tuning.controller naming it. Only a point inside the search space (bounds and ordering)
/// makes a config that loads: anything else writes nothing.
void write_tuned(const std::string& dir, const Config& config, const ga::Problem& space,
                 const std::string& controller, const GeneLayout& layout, const ga::Genes& x);

}  // namespace rrr
