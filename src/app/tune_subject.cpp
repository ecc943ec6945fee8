// SPDX-License-Identifier: BSD-3-Clause
#include "rrr/app/tune_subject.hpp"

#include <algorithm>
#include <cstdio>
#include <stdexcept>

#include "rrr/app/run_controller.hpp"
#include "rrr/io/actuator_tuning.hpp"
#include "rrr/io/csv.hpp"
#include "rrr/io/tuned_parameters.hpp"

namespace rrr {

namespace {

bool same_scaling(const FuzzyScaling& a, const FuzzyScaling& b) {
  return a.se == b.se && a.sce == b.sce && a.su == b.su && a.si == b.si;
}

bool same_breakpoints(Breakpoints a, Breakpoints b) {
  return a.s1 == b.s1 && a.s2 == b.s2;
}

}  // namespace

TuneSubject tune_subject(const Assembly& a, std::shared_ptr<const Level1> level1_given) {
  TuneSubject s;
  s.controller = tuning_controller(a.config);
  s.fuzzy = level1_tuned(s.controller.type);
  if (s.fuzzy) {
    // Level 1's PD sets the torque bound and f_ref whatever S_ref is (model.md 6: the bound
    // defaults to the PD run's peak); S_ref ("Round-4 decisions") is level 1's scaling under
    // `scaling: auto` or with the breakpoints tuned (the paper's tune), else the configured.
    s.l1 = level1_given ? *level1_given : level1(a, s.controller);
    s.reference = s.l1.pd_run;
    s.level1_reference = scaling_reference_level1(a.config.tuning, s.controller);
    s.scaling = s.level1_reference ? s.l1.scaling : s.controller.scaling;
    // One FIS per actuator: each file's S_ref, level 1's of each file or the configured list
    // (one S for all when one scaling is given).
    if (per_actuator_tuned(s.controller)) {
      if (s.level1_reference) s.controller.other_scalings = s.l1.other_scalings;
      if (s.controller.other_scalings.empty()) s.controller.other_scalings.assign(2, s.scaling);
    }
  } else {
    s.scaling = s.controller.scaling;  // a fis_pid's inputs' (the others have none)
    // A fis_pid's scaling: auto follows its kp and kd through level 1, which its gains genes
    // change: the tune takes its scaling as numbers (a run's config.yaml holds level 1's).
    if (s.controller.scaling_auto)
      throw ConfigError({"tuning.controller: '" + s.controller.name +
                         "' has scaling: auto, which its tuned gains would move; give its "
                         "scaling as numbers (rrr-sim run writes level 1's in config.yaml)"});
    // model.md 6c: a controller without level 1 is measured against its own untuned run.
    s.reference = run_controller(a, s.controller, nullptr, false);
    if (!s.reference.result.complete)
      throw std::runtime_error("the untuned run of '" + s.controller.name +
                               "' (the tune's reference) failed: " + s.reference.result.status);
  }
  s.layout = gene_layout(a.config.tuning, s.controller, s.scaling, s.controller.other_scalings);
  return s;
}

void set_scaling(TuneSubject& s, const FuzzyScaling& scaling) {
  s.scaling = scaling;
  s.layout.level1 = scaling;
}

std::vector<ControllerRun> comparison_rows(const Assembly& a, const TuneSubject& s) {
  std::vector<ControllerRun> rows{s.reference};
  if (!s.fuzzy) return rows;
  // Level 1's fuzzy controllers: the uniform and the paper's fuzzy PD (an imported
  // controller: itself) at level 1's scaling.
  const ControllerConfig& k = s.controller;
  std::vector<ControllerConfig> shown;
  // One FIS per actuator: each file at its own level-1 scaling (applied_to).
  if (k.type == ControllerType::Fis) {
    shown.push_back(
        s.l1.applied_to(fuzzy_pd_with(k, k.name + "_level1", s.l1.scaling, k.error, k.rate)));
  } else {
    shown.push_back(s.l1.applied_to(fuzzy_pd_with(k, "fuzzy_pd_uniform", s.l1.scaling,
                                                  kUniformBreakpoints, kUniformBreakpoints)));
    shown.push_back(s.l1.applied_to(
        fuzzy_pd_with(k, "fuzzy_pd_paper", s.l1.scaling, kTable3Error, kTable3Rate)));
  }
  // The untuned controller, where the tune starts from it (interface.md round 4): S_ref, its
  // own breakpoints (the paper's tune of the breakpoints starts from random draws), unless a
  // row above is that controller already.
  const ControllerConfig untuned = fuzzy_pd_with(k, k.name, s.scaling, k.error, k.rate);
  const bool listed = std::any_of(shown.begin(), shown.end(), [&](const ControllerConfig& r) {
    bool same_others = r.other_scalings.size() == untuned.other_scalings.size();
    for (size_t i = 0; same_others && i < r.other_scalings.size(); ++i)
      same_others = same_scaling(r.other_scalings[i], untuned.other_scalings[i]);
    return same_scaling(r.scaling, untuned.scaling) && same_others &&
           same_breakpoints(r.error, untuned.error) && same_breakpoints(r.rate, untuned.rate);
  });
  if (!s.layout.tunes_breakpoints() && !listed) shown.push_back(untuned);
  for (const ControllerConfig& r : shown) rows.push_back(run_controller(a, r, nullptr, false));
  return rows;
}

std::string tuned_row_name(const TuneSubject& s) {
  // The tuned controller's own name, as tuned.yaml gives it (interface.md's fuzzy_pd_tuned
  // for the paper's controller, named fuzzy_pd).
  return tuned_controller_name(s.controller.name);
}

std::string result_text(const TuneSubject& s, const char* algorithm, double bound,
                        const ga::Genes& x) {
  char buf[300];
  const GeneLayout& layout = s.layout;
  const Candidate best = layout.decode(x);
  if (s.fuzzy)
    std::snprintf(buf, sizeof buf,
                  "level 1: e_max %.6g rad -> se %.6g, sce %.6g, su %.6g; torque bound %.6g N m\n",
                  s.reference.result.metrics.e_max, s.l1.scaling.se, s.l1.scaling.sce,
                  s.l1.scaling.su, bound);
  else
    std::snprintf(buf, sizeof buf,
                  "reference: %s untuned, max |tau| %.6g N m, max_e_xy %.6g m; torque bound %.6g "
                  "N m\n",
                  s.controller.name.c_str(), s.reference.result.metrics.max_abs_tau_all,
                  s.reference.result.metrics.max_e_xy, bound);
  std::string text = buf;
  const char* reference = s.level1_reference ? "level 1's" : "the configured";
  if (s.fuzzy && !s.level1_reference) {
    std::snprintf(buf, sizeof buf,
                  "scaling reference: the configured se %.6g, sce %.6g, su %.6g (not level 1's)\n",
                  s.scaling.se, s.scaling.sce, s.scaling.su);
    text += buf;
  }
  if (layout.tunes_breakpoints()) {
    const size_t b = layout.offset(GeneGroup::Breakpoints);
    std::snprintf(buf, sizeof buf,
                  "level 2 (%s): breakpoints error [%.6g, %.6g], rate [%.6g, %.6g]\n", algorithm,
                  x[b], x[b + 1], x[b + 2], x[b + 3]);
    text += buf;
  }
  if (layout.tunes_scaling() && layout.scales_output) {
    const size_t g = layout.offset(GeneGroup::Scaling);
    std::snprintf(buf, sizeof buf,
                  "level 2 (%s): scaling se %.6g, sce %.6g, su %.6g (2^g of %s, g = %.6g, "
                  "%.6g, %.6g)\n",
                  algorithm, best.scaling.se, best.scaling.sce, best.scaling.su, reference, x[g],
                  x[g + 1], x[g + 2]);
    text += buf;
  } else if (layout.tunes_scaling()) {  // a fis_pid's inputs only
    const size_t g = layout.offset(GeneGroup::Scaling);
    std::snprintf(buf, sizeof buf,
                  "level 2 (%s): scaling se %.6g, sce %.6g (2^g of the configured, g = %.6g, "
                  "%.6g)\n",
                  algorithm, best.scaling.se, best.scaling.sce, x[g], x[g + 1]);
    text += buf;
  }
  if (layout.tunes_gains()) {
    std::string values, genes;
    const size_t g = layout.offset(GeneGroup::Gains);
    for (size_t k = 0; k < layout.gains.size(); ++k) {
      values += (k ? ", " : "") + layout.gains[k].name + " " + format_number(best.gains[k]);
      genes += (k ? ", " : "") + format_number(x[g + k]);
    }
    text += "level 2 (" + std::string(algorithm) + "): gains " + values +
            " (2^g of the configured, g = " + genes + ")\n";
  }
  return text;
}

}  // namespace rrr
