// SPDX-License-Identifier: BSD-3-Clause
#include "rrr/io/tuned_parameters.hpp"

#include <algorithm>
#include <cmath>

#include "rrr/io/actuator_config.hpp"
#include "rrr/io/actuator_tuning.hpp"
#include "rrr/io/config_walker.hpp"
#include "rrr/io/csv.hpp"

namespace rrr {

bool level1_tuned(ControllerType t) {
  return t == ControllerType::FuzzyPd || t == ControllerType::Fis;
}

bool has_scaling(ControllerType t) {
  return level1_tuned(t) || t == ControllerType::FisPid;
}

bool scaling_reference_level1(const TuningConfig& t, const ControllerConfig& c) {
  const GeneGroups g = genes_of(t, c);
  return level1_tuned(c.type) &&
         (c.scaling_auto || std::find(g.begin(), g.end(), GeneGroup::Breakpoints) != g.end());
}

bool tunable_type(ControllerType t) {
  return t != ControllerType::OpenLoop;
}

std::vector<GainField> gain_fields(ControllerType t) {
  // A fuzzy controller's kp and kd feed level 1: its integral gain ki (the fuzzy PD + I's) is
  // its own; a PID's law is in kp, ki and kd, and so is a gain-scheduled PID's (its base
  // gains, model.md 6c); every other closed-loop controller's (pd, pd_gravity,
  // computed_torque: their model terms need no gain) in kp and kd.
  if (!tunable_type(t)) return {};
  if (level1_tuned(t)) return {{"ki", &ControllerConfig::ki}};
  if (t == ControllerType::Pid || t == ControllerType::FisPid)
    return {{"kp", &ControllerConfig::kp},
            {"ki", &ControllerConfig::ki},
            {"kd", &ControllerConfig::kd}};
  return {{"kp", &ControllerConfig::kp}, {"kd", &ControllerConfig::kd}};
}

GeneGroups default_genes(ControllerType t) {
  if (t == ControllerType::FuzzyPd) return {GeneGroup::Breakpoints};
  if (t == ControllerType::Fis) return {GeneGroup::Scaling};
  return {GeneGroup::Gains};
}

GeneGroups genes_of(const TuningConfig& t, const ControllerConfig& c) {
  return t.genes.empty() ? default_genes(c.type) : t.genes;
}

namespace {

/// The aliases of c's FIS inputs for tuning.mf: the signal each reads (model.md 6c), so
/// that `error.NB` names the input reading the error wherever `inputs` puts it.
std::vector<std::string> signal_aliases(const ControllerConfig& c) {
  const FisInputs in = fis_inputs(c);
  std::vector<std::string> aliases;
  for (int j = 0; j < in.count; ++j) aliases.push_back(enum_name(in.signal[size_t(j)]));
  return aliases;
}

}  // namespace

std::shared_ptr<const FisDescription> start_system(const ControllerConfig& c) {
  if (c.type == ControllerType::FuzzyPd)
    return std::make_shared<const FisDescription>(
        fuzzy_pd_description(c.error, c.rate, c.inference, c.name));
  return c.type == ControllerType::Fis || c.type == ControllerType::FisPid ? c.fis : nullptr;
}

GeneLayout gene_layout(const TuningConfig& t, const ControllerConfig& c,
                       const FuzzyScaling& scaling, const std::vector<FuzzyScaling>& others) {
  if (per_actuator_tuned(c)) return actuator_gene_layout(t, c, scaling, others);
  GeneLayout l{genes_of(t, c), scaling, c.error, c.rate, {}, t.gain_octaves, nullptr, {}, {}};
  l.scales_output = c.type != ControllerType::FisPid;
  if (l.tunes_gains())
    for (const GainField& k : gain_fields(c.type)) l.gains.push_back({k.name, c.*k.value});
  if (tunes_system(l.groups)) l.system = start_system(c);
  if (l.system && l.tunes(GeneGroup::Mf)) {
    std::vector<SetRef> sets;
    const std::string why = select_sets(*l.system, t.mf, sets, signal_aliases(c));
    if (!why.empty()) throw ConfigError({"tuning.mf: " + why});
    l.mf = mf_genes(*l.system, sets);
  }
  if (l.system && l.tunes(GeneGroup::Rules)) l.rules = rule_genes(*l.system);
  return l;
}

ControllerConfig with_candidate(const ControllerConfig& c, const std::string& name,
                                const Candidate& x) {
  if (!x.actuators.empty()) return with_actuator_candidates(c, name, x);
  ControllerConfig k = c;
  k.name = name;
  if (has_scaling(c.type)) {
    k.scaling_auto = false;
    k.scaling = x.scaling;
    k.error = x.error;
    k.rate = x.rate;
  }
  // A tuned description makes a fuzzy PD an imported controller of the candidate's system,
  // its centroid the fuzzy PD's (exact, or MATLAB's on `samples` points): the same law at the
  // start, bit for bit; an imported controller or a schedule keeps its type. tuned.yaml names
  // the file its system is written to.
  if (x.system) {
    if (k.type == ControllerType::FuzzyPd) {
      k.centroid = k.samples > 1 ? ImportedCentroid::Matlab : ImportedCentroid::Exact;
      k.type = ControllerType::Fis;
    }
    k.fis = x.system;
  }
  // The candidate's gains are the layout's, which are gain_fields' in order.
  const std::vector<GainField> fields = gain_fields(c.type);
  for (size_t i = 0; i < x.gains.size() && i < fields.size(); ++i) k.*fields[i].value = x.gains[i];
  return k;
}

std::string missing_group(const ControllerConfig& c, GeneGroup g) {
  const std::string type = enum_name(c.type);
  switch (g) {
    case GeneGroup::Breakpoints:
      if (c.type == ControllerType::FuzzyPd) return "";
      if (c.type == ControllerType::Fis)
        return "its sets are the file's own, so level 2 has no breakpoints to tune";
      return "a " + type + " controller has no fuzzy sets, so no breakpoints to tune";
    case GeneGroup::Scaling:
      if (has_scaling(c.type)) return "";
      return "a " + type + " controller has no scaling factors";
    case GeneGroup::Mf:
    case GeneGroup::Rules:
    case GeneGroup::Weights: {
      const std::shared_ptr<const FisDescription> d = start_system(c);
      if (!d) return "a " + type + " controller has no fuzzy system";
      if (g == GeneGroup::Rules && rule_genes(*d).empty())
        return "no rule of its system names an output set";
      if (g == GeneGroup::Weights && d->rules.empty()) return "its system has no rules";
      return "";
    }
    case GeneGroup::Gains: {
      const std::vector<GainField> gains = gain_fields(c.type);
      if (level1_tuned(c.type) && c.ki == 0.0)
        return "a " + type +
               " controller has no gain of its own to tune (its kp and kd feed level 1; only an "
               "integral gain ki is tuned)";
      for (const GainField& k : gains)
        if (c.*k.value == 0.0)
          return "its " + std::string(k.name) +
                 " is 0, which K = K_ref 2^g cannot move (a log scale): give it a value to start "
                 "from";
      return "";
    }
  }
  return "";
}

namespace {

/// tuning.mf and tuning.integer against the genes and the system they tune.
void check_system_genes(Walker& w, const YAML::Node& root, const TuningConfig& t,
                        const ControllerConfig& c, const GeneGroups& genes) {
  auto fail = [&](const std::string& path, const std::string& what) {
    w.fail(node_at(root, path), path, Fault::Value, what);
  };
  const bool mf = std::find(genes.begin(), genes.end(), GeneGroup::Mf) != genes.end();
  if (mf && std::find(genes.begin(), genes.end(), GeneGroup::Breakpoints) != genes.end())
    fail("tuning.genes",
         "names both breakpoints and mf, which move the same sets: tune one of them (got " +
             genes_text(genes) + ")");
  if (!t.mf.empty() && !mf)
    fail("tuning.mf", "chooses the sets of the mf genes, which tuning.genes does not list (got " +
                          genes_text(genes) + ")");
  if (t.integer == IntegerGenes::Milxpm)
    fail("tuning.integer",
         "milxpm (MATLAB's mixed-integer operators) is not available: integer genes are rounded "
         "real genes (round; docs/tuning.md)");
  if (!mf) return;
  // Each actuator's file with the names of its sets (actuator_tuning.hpp: "aN." prefixes).
  const bool each = per_actuator_tuned(c);
  for (int i = 0; i < (each ? 3 : 1); ++i) {
    const ControllerConfig a = each ? actuator_config(c, i) : c;
    const std::shared_ptr<const FisDescription> d = start_system(a);
    bool none = false;
    const std::vector<std::string> names = each ? actuator_mf_names(t.mf, i, none) : t.mf;
    if (!d || none) continue;
    std::vector<SetRef> sets;
    const std::string whose =
        each ? "'" + a.file + "' (actuator " + std::to_string(i + 1) + "): " : "";
    const std::string why = select_sets(*d, names, sets, signal_aliases(a));
    if (!why.empty())
      fail(t.mf.empty() ? "tuning.genes" : "tuning.mf", whose + why);
    else if (mf_genes(*d, sets).empty())
      fail(t.mf.empty() ? "tuning.genes" : "tuning.mf",
           whose + "the sets chosen have no parameter that can move (every width or slope is 0)");
  }
}

}  // namespace

void check_tuned_genes(Walker& w, const YAML::Node& root, const TuningConfig& t,
                       const std::vector<ControllerConfig>& controllers) {
  const bool given = bool(node_at(root, "tuning.genes"));
  const std::string key = given ? "tuning.genes" : "tuning.controller";
  auto fail = [&](const std::string& path, const std::string& what) {
    w.fail(node_at(root, path), path, Fault::Value, what);
  };
  for (const ControllerConfig& c : controllers) {
    if (c.name != t.controller || !tunable_type(c.type)) continue;
    const GeneGroups genes = genes_of(t, c);
    for (GeneGroup g : genes) {
      const std::string why = missing_group(c, g);
      if (why.empty()) continue;
      if (given)
        fail(key, std::string("names ") + enum_name(g) + ", which '" + c.name + "' (" +
                      enum_name(c.type) + ") does not have: " + why + " (got " + genes_text(genes) +
                      ")");
      else
        fail(key, "'" + c.name + "' (" + enum_name(c.type) + ") tunes " + enum_name(g) +
                      " by default, but " + why + "; set tuning.genes");
    }
    check_system_genes(w, root, t, c, genes);
    // A fuzzy_pd's genes are one system's (its breakpoints move the sets of all three
    // actuators): a scaling per actuator would leave two of them untuned.
    if (c.type == ControllerType::FuzzyPd && !c.other_scalings.empty())
      fail("tuning.controller", "'" + c.name +
                                    "' has a scaling per actuator, which a fuzzy_pd's tune "
                                    "cannot keep (its genes are one system's): give it one "
                                    "scaling, or tune a type: fis listing its files");
    // The grid k 2^-bits holds 2^bits - 1 points inside (0, 1); 0 < S1 < S2 < 1 needs two, so
    // one bit leaves a search space without a single feasible point (the GA could never start).
    const GeneLayout layout{genes, {}, {}, {}, {}, t.gain_octaves, nullptr, {}, {}};
    if (t.bits == 1 && layout.tunes_breakpoints())
      fail("tuning.bits",
           "must be 0 (real-coded) or >= 2: with 1 bit no grid point satisfies 0 < S1 < S2 < 1");
    // The gain genes' bounds +-G on the GA's grid, so that rounding keeps a gene inside them.
    const double steps = std::ldexp(t.gain_octaves, t.bits);
    if (layout.tunes_gains() && t.bits > 0 && steps != std::floor(steps))
      fail("tuning.gain_octaves", "must be a multiple of the genes' grid step 2^-" +
                                      std::to_string(t.bits) + " (got " +
                                      format_number(t.gain_octaves) + ")");
  }
}

}  // namespace rrr
