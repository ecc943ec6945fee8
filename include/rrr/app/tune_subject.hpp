// SPDX-License-Identifier: BSD-3-Clause
// What a tune tunes and what it is measured against (model.md 6, 6c; interface.md round 4):
// a fuzzy controller's reference is level 1 (a PD run: the scaling, the torque bound, f_ref)
// and its summary compares the PD, level 1's fuzzy controllers and the tuned one; any other
// controller's reference is its own untuned run, and its summary compares it with
// `<name>_tuned`.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "rrr/app/level1.hpp"
#include "rrr/tuning/tuned_genes.hpp"

namespace rrr {

struct TuneSubject {
  ControllerConfig controller;  ///< tuning.controller's config
  bool fuzzy = false;           ///< level 1 is its reference (level1_tuned)
  Level1 l1;                    ///< a fuzzy controller's level 1 (else its pd_run is unused)
  /// The reference run: level 1's PD run, or the controller's own; its peak torque is the
  /// bound of `torque_bound: pd`, its objective f_ref.
  ControllerRun reference;
  /// S_ref: the scaling at g = 0, at which every candidate runs when `scaling` is not tuned
  /// (level 1's, or the configured one: scaling_reference_level1).
  FuzzyScaling scaling;
  bool level1_reference = true;  ///< S_ref is level 1's scaling
  GeneLayout layout;             ///< tuning.genes for this controller (scaling: `scaling`)
  /// The controller compared with the tuned one in every scenario: level 1's PD or itself.
  ControllerConfig baseline() const { return fuzzy ? l1.pd : controller; }
};

/// The subject of a tune of the assembled config a; level1: a --pareto front's level 1 (run
/// once for all its points), else it is run here. Throws as level1() when the reference run
/// fails, ConfigError for a controller the tune cannot take.
TuneSubject tune_subject(const Assembly& a, std::shared_ptr<const Level1> level1);

/// The subject with another scaling reference (rank 0's under MPI): its layout's too.
void set_scaling(TuneSubject& s, const FuzzyScaling& scaling);

/// The summary's rows before the tuned ones: the reference run, then (a fuzzy controller)
/// level 1's fuzzy rows (the uniform and the paper's fuzzy PD, or an imported `<name>_level1`).
std::vector<ControllerRun> comparison_rows(const Assembly& a, const TuneSubject& s);

/// The tuned row's name: `<name>_tuned` (fuzzy_pd_tuned for the paper's fuzzy PD).
std::string tuned_row_name(const TuneSubject& s);

/// The printed lines of the result x: level 1 (or the reference run) and every tuned group.
std::string result_text(const TuneSubject& s, const char* algorithm, double bound,
                        const ga::Genes& x);

}  // namespace rrr
