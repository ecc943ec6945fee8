// SPDX-License-Identifier: BSD-3-Clause
#include "rrr/app/tune_subject.hpp"

#include <cstdio>
#include <stdexcept>

#include "rrr/app/run_controller.hpp"
#include "rrr/io/actuator_tuning.hpp"
#include "rrr/io/csv.hpp"
#include "rrr/io/tuned_parameters.hpp"

namespace rrr {

TuneSubject tune_subject(const Assembly& a, std::shared_ptr<const Level1> level1_given) {
  TuneSubject s;
  s.controller = tuning_controller(a.config);
  s.fuzzy = level1_tuned(s.controller.type);
  if (s.fuzzy) {
    s.l1 = level1_given ? *level1_given : level1(a, s.controller);
    s.reference = s.l1.pd_run;
    s.scaling = s.l1.scaling;
    // One FIS per actuator: level 1's scaling of each file (one S for all when one file).
    if (per_actuator_tuned(s.controller)) {
      s.controller.other_scalings = s.l1.other_scalings;
      if (s.controller.other_scalings.empty()) s.controller.other_scalings.assign(2, s.scaling);
    }
  } else {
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
  auto nominal_row = [&](const std::string& name, Breakpoints e, Breakpoints rate) {
    return run_controller(a, fuzzy_pd_with(s.controller, name, s.scaling, e, rate), nullptr, false);
  };
  if (s.controller.type == ControllerType::Fis) {
    rows.push_back(
        nominal_row(s.controller.name + "_level1", s.controller.error, s.controller.rate));
  } else {
    rows.push_back(nominal_row("fuzzy_pd_uniform", kUniformBreakpoints, kUniformBreakpoints));
    rows.push_back(nominal_row("fuzzy_pd_paper", kTable3Error, kTable3Rate));
  }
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
                  s.reference.result.metrics.e_max, s.scaling.se, s.scaling.sce, s.scaling.su,
                  bound);
  else
    std::snprintf(buf, sizeof buf,
                  "reference: %s untuned, max |tau| %.6g N m, max_e_xy %.6g m; torque bound %.6g "
                  "N m\n",
                  s.controller.name.c_str(), s.reference.result.metrics.max_abs_tau_all,
                  s.reference.result.metrics.max_e_xy, bound);
  std::string text = buf;
  if (layout.tunes_breakpoints()) {
    const size_t b = layout.offset(GeneGroup::Breakpoints);
    std::snprintf(buf, sizeof buf,
                  "level 2 (%s): breakpoints error [%.6g, %.6g], rate [%.6g, %.6g]\n", algorithm,
                  x[b], x[b + 1], x[b + 2], x[b + 3]);
    text += buf;
  }
  if (layout.tunes_scaling()) {
    const size_t g = layout.offset(GeneGroup::Scaling);
    std::snprintf(buf, sizeof buf,
                  "level 2 (%s): scaling se %.6g, sce %.6g, su %.6g (2^g of level 1's, g = %.6g, "
                  "%.6g, %.6g)\n",
                  algorithm, best.scaling.se, best.scaling.sce, best.scaling.su, x[g], x[g + 1],
                  x[g + 2]);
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
