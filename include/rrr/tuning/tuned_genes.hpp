// SPDX-License-Identifier: BSD-3-Clause
// What level 2 tunes (model.md 6 "Tuned genes", 6c): one group of genes or several, all tuned
// together, laid out one after another in a fixed order; a candidate's genes decoded into the
// tuned controller's parameters. A scaling gene g in [-2, 2] means S = S_ref 2^g and a gain
// gene g in [-G, G] means K = K_ref 2^g: log2 units around the reference, so that g = 0 is the
// reference controller and one unit doubles or halves a factor whatever its size.
//
// The fuzzy system's own genes (`mf`, `rules`, `weights`: fis_genes.hpp) decode into a copy of
// the start system, the Candidate's `system`.
//
// Adding a group: its GeneGroup value (in layout order), its genes' names, bounds and start in
// GeneLayout::names / search_space / start, its decoding in GeneLayout::decode (a field of
// Candidate), and which controllers have it in io/tuned_parameters.cpp.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "rrr/control/controllers.hpp"
#include "rrr/control/fis.hpp"
#include "rrr/model/enum_names.hpp"
#include "rrr/tuning/fis_genes.hpp"
#include "rrr/tuning/ga.hpp"

namespace rrr {

/// A group of tuning.genes, in the order its genes are laid out.
enum class GeneGroup { Breakpoints, Scaling, Gains, Mf, Rules, Weights };

template <>
struct EnumNames<GeneGroup> {
  static constexpr std::array<std::pair<GeneGroup, const char*>, 6> table{
      {{GeneGroup::Breakpoints, "breakpoints"},
       {GeneGroup::Scaling, "scaling"},
       {GeneGroup::Gains, "gains"},
       {GeneGroup::Mf, "mf"},
       {GeneGroup::Rules, "rules"},
       {GeneGroup::Weights, "weights"}}};
};

/// How integer genes (`rules`) are searched: rounded real genes (default), or MATLAB's
/// mixed-integer ga (`milxpm`: Laplace crossover, power mutation; model.md "Round-4
/// decisions").
enum class IntegerGenes { Round, Milxpm };

template <>
struct EnumNames<IntegerGenes> {
  static constexpr std::array<std::pair<IntegerGenes, const char*>, 2> table{
      {{IntegerGenes::Round, "round"}, {IntegerGenes::Milxpm, "milxpm"}}};
};

/// tuning.genes: the groups in layout order, each once; empty: the tuned controller's
/// default (io/tuned_parameters.hpp).
using GeneGroups = std::vector<GeneGroup>;

/// Whether the groups tune the fuzzy system's own description (mf, rules or weights).
bool tunes_system(const GeneGroups& groups);

/// round 3's `tuning.genes: both`, still read: the breakpoints and the scaling.
constexpr const char* kBothGenesWord = "both";

/// The groups in layout order, each once (a list given in any order means the same tune).
GeneGroups canonical(GeneGroups groups);

/// The groups for a message or a file: one word, or "[a, b]".
std::string genes_text(const GeneGroups& groups);

/// The scaling genes' range [-kScalingGeneBound, kScalingGeneBound] (log2 units): a factor
/// from a quarter to four times the reference's.
constexpr double kScalingGeneBound = 2.0;

/// `tuning.gain_octaves`' default G: a gain from 1/8 to 8 times the configured one.
constexpr double kDefaultGainOctaves = 3.0;

/// A candidate as a controller: its scaling, breakpoints and gains, and its fuzzy system when
/// its description is tuned.
struct Candidate {
  FuzzyScaling scaling;
  Breakpoints error, rate;
  /// The gains of GeneLayout::gains, in that order (the references when not tuned).
  std::vector<double> gains;
  /// The start system with the candidate's sets, consequents and weights; null when the
  /// layout tunes none of them.
  std::shared_ptr<const FisDescription> system = nullptr;
  /// One FIS per actuator (model.md 5c): each actuator's candidate (the fields above are
  /// actuator 1's); empty for a controller with one file and one scaling.
  std::vector<Candidate> actuators{};
};

/// A gain the `gains` group tunes: its key (kp, kd, ki) and its reference K_ref (the
/// controller's configured value, never 0: a log scale cannot leave 0).
struct TunedGain {
  std::string name;
  double reference = 0.0;
};

/// The genes of a layout, in GeneGroup order: the breakpoints (S1_error, S2_error, S1_rate,
/// S2_rate), the scaling genes (g_se, g_sce, g_su), the gain genes (g_<gain> each).
struct GeneLayout {
  GeneGroups groups{GeneGroup::Breakpoints};
  FuzzyScaling level1;           ///< the scaling at g = 0 (and the scaling when not tuned)
  Breakpoints error, rate;       ///< the controller's own, when the breakpoints are not tuned
  std::vector<TunedGain> gains;  ///< the `gains` group's, in the controller's order
  double gain_octaves = kDefaultGainOctaves;  ///< G: gain genes in [-G, G]
  /// The start system of the `mf`, `rules` and `weights` genes (null when none is tuned),
  /// the `mf` genes of its chosen sets and the `rules` genes.
  std::shared_ptr<const FisDescription> system = nullptr;
  std::vector<MfGene> mf{};
  std::vector<RuleGene> rules{};
  /// Whether the scaling genes include g_su: a fis_pid's torque is its PID's, it has no S_u
  /// (model.md 5c), so its scaling genes are g_se and g_sce.
  bool scales_output = true;
  /// One FIS per actuator (model.md 5c, actuator_genes.cpp): each actuator's layout, laid out
  /// one after another (actuator 1's first, with the controller's gains; the others without),
  /// the genes named a1_..., a2_..., a3_...; empty: the fields above are the layout.
  std::vector<GeneLayout> actuators{};

  bool tunes(GeneGroup g) const;
  bool tunes_breakpoints() const { return tunes(GeneGroup::Breakpoints); }
  bool tunes_scaling() const { return tunes(GeneGroup::Scaling); }
  bool tunes_gains() const { return tunes(GeneGroup::Gains); }
  /// The number of genes of group g in this layout (0 when not tuned).
  size_t count(GeneGroup g) const;
  /// The index of group g's first gene (the genes of the groups before it).
  size_t offset(GeneGroup g) const;
  size_t dimension() const;
  /// The genes' names, as history.csv's columns carry them after "best_": s1_error,
  /// s2_error, s1_rate, s2_rate, g_se, g_sce, g_su (not a fis_pid's), g_kp, ..., mf_in1_<set>_1,
  /// ..., rule1, ..., w_rule1, ... (those of the layout).
  std::vector<std::string> names() const;
  /// x as a controller.
  Candidate decode(const ga::Genes& x) const;
  /// The genes of the reference controller (g = 0, its own breakpoints): the search's start
  /// when a scaling or a gain is tuned.
  ga::Genes start() const;
  /// Bounds and ordering of the genes, with their unit-box map (objective_reference and
  /// constraints left to the problem): each breakpoint in [delta, 1 - delta] and S2_w - S1_w
  /// >= delta, delta = 2^-bits (one grid step) or 1e-3 for real-coded genes; the unit box maps
  /// each pair (S1, S2) from (u, t) in [0, 1]^2 as S1 = delta + (1 - 3 delta) u, S2 = S1 +
  /// delta + (1 - 2 delta - S1) t, every point of the box an ordered pair. The scaling genes
  /// in [-2, 2], the gain genes in [-G, G], each mapped linearly from [0, 1]. The `mf`, rule
  /// and weight genes in their bounds (fis_genes.hpp; on the grid, rounded inwards), the
  /// `mf` genes' validity as linear constraints; with them the unit box maps to the point
  /// shrunk towards the start until feasible (ga::shrink_to_feasible), which is also where
  /// the GA's random draws go (ga::Problem::creation_centre).
  ga::Problem search_space(int bits) const;
};

/// The per-actuator layout's counterparts of GeneLayout's members (actuator_genes.cpp): the
/// genes of l.actuators one after another. count and dimension sum over the actuators, offset
/// is within actuator 1's genes (which come first), names are prefixed "a<i>_" (the gains'
/// are not: they are the controller's), decode gives each actuator's candidate in
/// Candidate::actuators (actuator 1's also in the candidate's own fields), the search space
/// joins the actuators' bounds, constraints and unit-box maps.
size_t actuator_count(const GeneLayout& l, GeneGroup g);
std::vector<std::string> actuator_names(const GeneLayout& l);
Candidate actuator_decode(const GeneLayout& l, const ga::Genes& x);
ga::Genes actuator_start(const GeneLayout& l);
ga::Problem actuator_search_space(const GeneLayout& l, int bits);

/// S_ref 2^g for each factor (g = 0: exactly the reference; g = 1: exactly twice).
FuzzyScaling scaled(const FuzzyScaling& level1, double g_se, double g_sce, double g_su);

}  // namespace rrr
