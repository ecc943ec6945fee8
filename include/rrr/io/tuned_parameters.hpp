// SPDX-License-Identifier: BSD-3-Clause
// Which controller has which genes (model.md 6c, "Round-4 decisions"): tuning.controller may
// name any closed-loop controller; the groups it has, its default groups, the gains `gains`
// tunes on it, and the config's check of tuning.genes against them (exit 2 at load, the key
// named). A controller type that adds gains lists them in gain_fields.
#pragma once

#include <string>
#include <vector>

#include "rrr/io/config.hpp"
#include "rrr/tuning/tuned_genes.hpp"

namespace YAML {
class Node;
}

namespace rrr {

struct Walker;

/// A gain of a controller's config: its key and its member.
struct GainField {
  const char* name;
  double ControllerConfig::*value;
};

/// Whether a tune's reference is level 1 (a fuzzy controller: level 1's PD sets its scaling
/// and the torque bound) rather than the controller's own untuned run.
bool level1_tuned(ControllerType t);

/// Whether a controller of this type has scaling factors the `scaling` genes tune: the fuzzy
/// PD, an imported one and a gain-scheduled PID (its inputs' only: it has no S_u).
bool has_scaling(ControllerType t);

/// Whether S_ref of c's scaling genes (and the scaling its other genes are tuned at) is
/// level 1's ("Round-4 decisions"): a level-1-tuned controller with `scaling: auto`, or whose
/// genes include the breakpoints (the paper's tune); otherwise the configured scaling.
bool scaling_reference_level1(const TuningConfig& t, const ControllerConfig& c);

/// Whether tuning.controller may name a controller of this type (any closed-loop one).
bool tunable_type(ControllerType t);

/// The gains `gains` tunes on a controller of type t, in order: kp, ki, kd of a PID and of a
/// gain-scheduled PID (its base gains); kp and
/// kd of a PD, a PD + gravity and computed torque; ki alone of a fuzzy PD or an imported one
/// (their kp and kd feed level 1; tuned only when ki > 0, a fuzzy PD + I).
std::vector<GainField> gain_fields(ControllerType t);

/// The groups a type tunes by default: breakpoints (fuzzy_pd), scaling (fis), gains (others).
GeneGroups default_genes(ControllerType t);

/// tuning.genes for the controller c: the configured groups, or c's default.
GeneGroups genes_of(const TuningConfig& t, const ControllerConfig& c);

/// The fuzzy system that c's `mf`, `rules` and `weights` genes start from: a fuzzy PD's
/// sets and rule table, an imported controller's or a gain-scheduled PID's file; null for any
/// other controller.
std::shared_ptr<const FisDescription> start_system(const ControllerConfig& c);

/// The layout a tune of c under t searches: its groups (genes_of), the scaling reference
/// `scaling` (g = 0), c's breakpoints, the gains of gain_fields at c's values when `gains` is
/// tuned, G; the start system with the `mf` genes of tuning.mf's sets and the rule genes
/// when those are tuned (a tuning.mf naming no set: ConfigError; the load refuses it first).
/// A controller with one FIS per actuator (actuator_tuning.hpp) has each actuator's genes,
/// actuators 2 and 3's at the references `others` (empty: their configured scaling).
GeneLayout gene_layout(const TuningConfig& t, const ControllerConfig& c,
                       const FuzzyScaling& scaling, const std::vector<FuzzyScaling>& others = {});

/// c with the candidate's parameters, named `name`: a fuzzy controller's scaling (and a fuzzy
/// PD's breakpoints; an imported controller keeps its file's sets), every gain of the layout.
ControllerConfig with_candidate(const ControllerConfig& c, const std::string& name,
                                const Candidate& x);

/// Why c has no group g, as a clause ("its sets are the file's own ..."); "" when it has it.
std::string missing_group(const ControllerConfig& c, GeneGroup g);

/// tuning.genes and tuning.gain_octaves against tuning.controller (when the config has it):
/// every group one the controller has, `gains` only of non-zero gains, the grid's bits enough
/// for ordered breakpoints, G on the genes' grid. Faults placed at tuning.genes (or
/// tuning.controller when the genes are its default).
void check_tuned_genes(Walker& w, const YAML::Node& root, const TuningConfig& t,
                       const std::vector<ControllerConfig>& controllers);

}  // namespace rrr
