// SPDX-License-Identifier: BSD-3-Clause
// The tune of a controller with one FIS per actuator (model.md 5c, "Round-4 decisions": genes
// are per file): each actuator's own scaling, `mf`, `rules` and `weights` genes, from its own
// file and its own scaling reference; the controller's gains once. tuning.mf names the sets of
// every file alike, or those of actuator N's file alone with the prefix "aN." ("a2.error.NB").
#pragma once

#include <string>
#include <vector>

#include "rrr/io/config.hpp"
#include "rrr/tuning/tuned_genes.hpp"

namespace rrr {

/// Whether a tune of c tunes each actuator's genes apart: a fis (or fis_pid) controller whose
/// `file` or `scaling` lists one per actuator.
bool per_actuator_tuned(const ControllerConfig& c);

/// tuning.mf's names for actuator i's (0, 1, 2) file: the unprefixed names and those prefixed
/// "a<i+1>." (without the prefix). `mf` empty: empty (every set). Sets `none` when mf names
/// sets but none of this file's: this file has no `mf` genes.
std::vector<std::string> actuator_mf_names(const std::vector<std::string>& mf, int i, bool& none);

/// The layout of a per-actuator tune of c: actuator i's layout from its own file (gene_layout
/// of actuator_config(c, i)) at its scaling reference (scaling for actuator 1, others[i - 1]
/// else, or the actuator's configured scaling when others is empty); the gains in actuator 1's
/// layout alone.
GeneLayout actuator_gene_layout(const TuningConfig& t, const ControllerConfig& c,
                                const FuzzyScaling& scaling,
                                const std::vector<FuzzyScaling>& others);

/// c with each actuator's candidate (x.actuators): its scaling and, when tuned, its system;
/// the gains of actuator 1's candidate.
ControllerConfig with_actuator_candidates(const ControllerConfig& c, const std::string& name,
                                          const Candidate& x);

}  // namespace rrr
