// SPDX-License-Identifier: BSD-3-Clause
// The pages of a tune and of a front: their runs simulated again from tuned.yaml (a tune
// keeps no samples), the tuned controller's picture (its own sets and surface, imported or
// built-in), the history, the front's points with the reference controllers.
#include <cmath>
#include <filesystem>

#include "rrr/app/fis_picture.hpp"
#include "rrr/app/level1.hpp"
#include "rrr/app/report/pages.hpp"
#include "rrr/app/report/tune_start.hpp"
#include "rrr/io/output_files.hpp"
#include "rrr/io/tuned_parameters.hpp"

namespace rrr {

namespace {

/// A row of the paper's fuzzy PD (uniform or Table 3's breakpoints) beside a tuned one. A tune
/// of its sets or rules (mf, rules, weights genes) writes the tuned controller as a `fis` on
/// tuned.fis: the row is then the fuzzy PD again, with the tuned system's inference and
/// centroid (tuned_files.cpp keeps both).
ControllerConfig paper_row(const ControllerConfig& tuned, const std::string& name,
                           const FuzzyScaling& level1, Breakpoints error, Breakpoints rate) {
  ControllerConfig k = fuzzy_pd_with(tuned, name, level1, error, rate);
  if (k.type == ControllerType::Fis) {
    k.type = ControllerType::FuzzyPd;
    k.inference = tuned.fis && tuned.fis->imp_method == ImpMethod::Prod ? Inference::ProductSum
                                                                        : Inference::MinMax;
    if (tuned.centroid == ImportedCentroid::Exact) k.samples = 0;
    k.file.clear();
    k.fis.reset();
  }
  return k;
}
ControllerConfig paper_row(const ControllerConfig& tuned, const std::string& name,
                           const FuzzyScaling& level1, Breakpoints both) {
  return paper_row(tuned, name, level1, both, both);
}

/// The controller of a tune's summary row, as the tune ran it (tune.cpp): the PD, and the
/// uniform, the paper's or the imported fuzzy PD (`_level1`) at level 1's scaling, which
/// tuned.yaml's scaling is not when tuning.genes tunes it; else the tuned controller.
ControllerConfig tune_row_controller(const ControllerConfig& tuned, const FuzzyScaling& level1,
                                     const std::string& base) {
  const auto ends = [&](const std::string& tail) {
    return base.size() >= tail.size() &&
           base.compare(base.size() - tail.size(), tail.size(), tail) == 0;
  };
  if (base == "pd") return level1_pd(tuned);
  if (ends("_uniform")) return paper_row(tuned, base, level1, kUniformBreakpoints);
  if (ends("_paper")) return paper_row(tuned, base, level1, kTable3Error, kTable3Rate);
  if (ends("_level1")) return fuzzy_pd_with(tuned, base, level1, tuned.error, tuned.rate);
  return fuzzy_pd_with(tuned, base, tuned.scaling, tuned.error, tuned.rate);
}

const char* objective_unit(Objective o) {
  switch (o) {
    case Objective::MaxExy:
    case Objective::RmsExy:
      return "m";
    case Objective::IaeXy:
      return "m s";
    case Objective::IseXy:
      return "m^2 s";
    default:
      return "m s^2";
  }
}

/// The tuned controller as drawn: its picture (fis_picture.hpp), its scaling, and a fuzzy
/// PD's breakpoints (an imported controller's sets are its file's: null).
std::string controller_json(const ControllerConfig& c) {
  const std::string breakpoints = c.type == ControllerType::FuzzyPd
                                      ? "[" + json_number(c.error.s1) + "," +
                                            json_number(c.error.s2) + "," + json_number(c.rate.s1) +
                                            "," + json_number(c.rate.s2) + "]"
                                      : "null";
  return "{\"controller\":" + json_string(c.name) + ",\"type\":" + json_string(enum_name(c.type)) +
         ",\"picture\":" + fuzzy_picture_json(c) + ",\"breakpoints\":" + breakpoints +
         ",\"scaling\":[" + json_number(c.scaling.se) + "," + json_number(c.scaling.sce) + "," +
         json_number(c.scaling.su) + "]}";
}

/// The tuned controller's rules and its start system's sets and rules (tune_start.hpp), for
/// the page to draw the tuned sets and rules against the start: ",\"rules\":...,\"start\":
/// {...}" (null with \"start_note\" saying why when there is no start to draw).
std::string start_json(const std::string& dir, const ControllerConfig& tuned) {
  const TuneStart start = tune_start(dir);
  std::string s = ",\"rules\":" + rules_json(tuned) + ",\"start\":";
  if (!start.controller) return s + "null,\"start_note\":" + json_string(start.why_none);
  const ControllerConfig& k = *start.controller;
  return s + "{\"controller\":" + json_string(k.name) + ",\"picture\":" + fuzzy_picture_json(k) +
         ",\"rules\":" + rules_json(k) + "}";
}

/// The tune of folder dir as its files say.
struct TuneFolder {
  Config config;
  ControllerConfig tuned;
  TextTable summary, history;
  double bound = NAN;
};

TuneFolder read_tune(const std::string& dir) {
  const std::string yaml = dir + "/tuned.yaml";
  if (!std::filesystem::exists(yaml))
    throw ConfigError({yaml + ": missing (a tune that found no point writes none)"});
  TuneFolder f{load_config_file(yaml, {}),
               {},
               read_text_csv(dir + "/summary.csv"),
               read_text_csv(dir + "/history.csv"),
               NAN};
  f.tuned = tuning_controller(f.config);
  f.bound = f.config.tuning.torque_bound_pd ? cell_number(f.summary, "pd", "max_abs_tau")
                                            : f.config.tuning.torque_bound;
  return f;
}

/// The untuned controller, which tuned.yaml keeps under its own name beside the tuned one
/// (an older tune's may not: null).
const ControllerConfig* kept_untuned(const TuneFolder& f) {
  for (const ControllerConfig& c : f.config.controllers)
    if (tuned_controller_name(c.name) == f.tuned.name) return &c;
  return nullptr;
}

std::string history_json(const TuneFolder& f) {
  return "{\"table\":" + table_json(f.history) +
         ",\"objective\":" + json_string(enum_name(f.config.tuning.objective)) +
         ",\"unit\":" + json_string(objective_unit(f.config.tuning.objective)) +
         ",\"constraint_handling\":" + json_string(enum_name(f.config.tuning.constraint_handling)) +
         "}";
}

}  // namespace

PageParts tune_page(const std::string& dir) {
  PageParts p;
  const TuneFolder f = read_tune(dir);
  const Assembly a = assemble(f.config);
  p.nominal = a.model();
  p.summary = table_json(f.summary);
  const int name = f.summary.column("controller");
  if (name < 0) throw ConfigError({dir + "/summary.csv: no column controller"});
  // The rows before the tuned one are rebuilt from the untuned controller (without it, from
  // the tuned one).
  const ControllerConfig* kept = kept_untuned(f);
  const ControllerConfig& source = kept ? *kept : f.tuned;
  // Level 1's scaling, as the tune derived it (its PD run: kp and kd are tuned.yaml's).
  const bool own_scaling = !level1_tuned(f.tuned.type) ||
                           genes_of(f.config.tuning, f.tuned) == GeneGroups{GeneGroup::Breakpoints};
  // One FIS per actuator: each file's own level-1 scaling (level1's other_scalings).
  Level1 l1;
  l1.scaling = f.tuned.scaling;
  l1.other_scalings = f.tuned.other_scalings;
  if (!own_scaling) l1 = level1(a, source, "report");
  const FuzzyScaling& scaling = l1.scaling;
  // The untuned row (where the tune starts from it): the kept controller at S_ref.
  const bool s_ref_level1 = scaling_reference_level1(f.config.tuning, source);
  const FuzzyScaling s_ref = s_ref_level1 ? scaling : source.scaling;
  for (const auto& row : f.summary.rows) {
    const std::string& n = row[size_t(name)];
    const Scenario* s = scenario_of(a, n);
    const std::string base = n.substr(0, n.find('@'));
    // A controller without level 1: tuned.yaml holds both rows' controllers by name.
    auto named = [&]() -> const ControllerConfig& {
      for (const ControllerConfig& c : f.config.controllers)
        if (c.name == base) return c;
      throw ConfigError({dir + "/summary.csv: no controller '" + base + "' in tuned.yaml"});
    };
    const bool untuned_row = kept && base == kept->name;
    ControllerConfig k =
        !level1_tuned(f.tuned.type) ? named()
        : untuned_row               ? fuzzy_pd_with(source, base, s_ref, source.error, source.rate)
                      : tune_row_controller(base == f.tuned.name ? f.tuned : source, scaling, base);
    // Level 1's rows (and the untuned one at level 1's S_ref) take each file's own scaling.
    const bool level1_row = base != f.tuned.name && (!untuned_row || s_ref_level1);
    if (level1_tuned(f.tuned.type) && level1_row) k.other_scalings = l1.other_scalings;
    p.runs.push_back(view_from_result(run_controller(a, k, s), s ? s->plant : a.nominal().plant));
  }
  p.simulated = true;
  if (std::isfinite(f.bound) && f.bound > 0.0)
    p.bounds.push_back(bound_json("the tune's torque bound", f.bound));
  p.extra = ",\"tune\":{\"history\":" + history_json(f) + ",\"fis\":" +
            (has_scaling(f.tuned.type) ? controller_json(f.tuned) : std::string("null")) +
            (has_scaling(f.tuned.type) ? start_json(dir, f.tuned) : std::string()) + "}";
  return p;
}

PageParts pareto_page(const std::string& dir) {
  PageParts p;
  const TextTable front = read_text_csv(dir + "/pareto.csv");
  TextTable numbered = front;  // the table shown: each row's point (its folder pareto/k/)
  numbered.header.insert(numbered.header.begin(), "point");
  for (size_t k = 0; k < numbered.rows.size(); ++k)
    numbered.rows[k].insert(numbered.rows[k].begin(), std::to_string(k));
  p.summary = table_json(numbered);
  std::string points = "[", references, extra;
  const int bound_column = front.column("torque_bound");
  for (size_t k = 0; k < front.rows.size(); ++k) {
    const std::string point = dir + "/pareto/" + std::to_string(k);
    if (!std::filesystem::exists(point + "/tuned.yaml")) continue;
    const TuneFolder f = read_tune(point);
    const Assembly a = assemble(f.config);
    if (p.runs.empty()) {
      p.nominal = a.model();
      // The reference run: level 1's PD, or the untuned controller of one without level 1.
      const ControllerConfig* kept = kept_untuned(f);
      const ControllerConfig reference = level1_tuned(f.tuned.type)
                                             ? level1_pd(kept ? *kept : f.tuned)
                                         : kept ? *kept
                                                : f.tuned;
      p.runs.push_back(view_from_result(run_controller(a, reference), a.nominal().plant));
      // The tune's comparison rows beside the front (summary.csv's rows but the tuned one):
      // the PD and the uniform and Table 3's fuzzy PD of the paper's controller, level 1's
      // PD and the file's system at its scaling (`<name>_level1`) of an imported one, the
      // untuned controller of any other.
      const std::string obj = enum_name(f.config.tuning.objective);
      const int name_column = f.summary.column("controller");
      if (name_column < 0) throw ConfigError({point + "/summary.csv: no column controller"});
      for (const std::vector<std::string>& row : f.summary.rows) {
        const std::string& r = row[size_t(name_column)];
        if (r == f.tuned.name) continue;
        references += std::string(references.empty() ? "" : ",") + "{\"name\":" + json_string(r) +
                      ",\"objective\":" + json_number(cell_number(f.summary, r, obj)) +
                      ",\"max_abs_tau\":" + json_number(cell_number(f.summary, r, "max_abs_tau")) +
                      "}";
      }
      extra = ",\"objective\":" + json_string(obj) +
              ",\"unit\":" + json_string(objective_unit(f.config.tuning.objective));
    }
    const std::string name = "point " + std::to_string(k);
    const ControllerConfig tuned =
        fuzzy_pd_with(f.tuned, name, f.tuned.scaling, f.tuned.error, f.tuned.rate);
    p.runs.push_back(view_from_result(run_controller(a, tuned), a.nominal().plant));
    // Each point was tuned under its own bound (pareto.csv's torque_bound): drawn on its run.
    const double bound =
        bound_column < 0 ? NAN : std::strtod(front.rows[k][size_t(bound_column)].c_str(), nullptr);
    if (std::isfinite(bound) && bound > 0.0)
      p.bounds.push_back(bound_json("bound of " + name, bound, name));
    points += std::string(points.size() > 1 ? "," : "") +
              (has_scaling(f.tuned.type) ? controller_json(tuned) : std::string("null"));
  }
  p.simulated = true;
  p.extra = ",\"pareto\":{\"table\":" + table_json(front) + ",\"references\":[" + references + "]" +
            extra + ",\"fis\":" + points + "]}";
  return p;
}

}  // namespace rrr
