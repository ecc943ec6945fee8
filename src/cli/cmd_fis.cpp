// SPDX-License-Identifier: BSD-3-Clause
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <stdexcept>

#include "commands.hpp"
#include "fis_points.hpp"
#include "rrr/app/assembly.hpp"
#include "rrr/app/fis_picture.hpp"
#include "rrr/app/level1.hpp"
#include "rrr/io/actuator_config.hpp"
#include "rrr/io/c_export.hpp"
#include "rrr/io/csv.hpp"
#include "rrr/io/fis_export.hpp"
#include "rrr/io/results.hpp"

namespace rrr::cli {

namespace {
/// `--centroid config`: the controller's own centroid (its inference.samples).
constexpr const char* kOwnCentroid = "config";

struct FisOptions {
  std::string config;
  std::string controller;
  std::string format;
  std::string output;
  std::string centroid = kOwnCentroid;
  std::vector<std::string> sets;
  std::string points;
  int samples = 0;  ///< 0: default_samples
  int grid = 21;
  int actuator = 1;  ///< 1, 2 or 3: whose file and scaling (model.md 5c: one FIS per actuator)
};

const ControllerConfig& fuzzy_controller(const Config& c, const std::string& name) {
  for (const auto& k : c.controllers)
    if ((k.type == ControllerType::FuzzyPd || k.type == ControllerType::Fis ||
         k.type == ControllerType::FisPid) &&
        (name.empty() || k.name == name))
      return k;
  throw UsageError(name.empty()
                       ? "the config has no fuzzy controller (fuzzy_pd, fis or fis_pid)"
                       : "no fuzzy controller (fuzzy_pd, fis or fis_pid) named '" + name + "'");
}

/// The chosen actuator's controller (--actuator; a single file serves all three actuators).
ControllerConfig chosen_controller(const Config& c, const FisOptions& o) {
  return actuator_config(fuzzy_controller(c, o.controller), o.actuator - 1);
}

/// --actuator N: whose file and scaling (one FIS per actuator, model.md 5c).
void add_actuator_option(CLI::App& app, FisOptions& o) {
  app.add_option("--actuator", o.actuator,
                 "actuator 1, 2 or 3: its own file and scaling when the controller has one per "
                 "actuator (default 1; one file serves all three)")
      ->check(CLI::Range(1, 3));
}

/// A controller's surface: each input sampled over its own range, in the system's units
/// (the paper's fuzzy PD: [-1, 1]^2; model.md 6b), the first input outermost; columns e_hat,
/// de_hat, z_hat by position and u_hat, the controller's output.
std::string surface(const InferenceSystem& f, int grid) {
  static const char* kNames[] = {"e_hat", "de_hat", "z_hat"};
  const auto& in = f.description().inputs;
  const int n = int(in.size());
  std::string s;
  for (int j = 0; j < n; ++j) s += std::string(kNames[j]) + ",";
  s += "u_hat\n";
  std::vector<double> x(in.size()), y(f.description().outputs.size());
  int rows = 1;
  for (int j = 0; j < n; ++j) rows *= grid;
  for (int r = 0; r < rows; ++r) {
    for (int j = n - 1, rest = r; j >= 0; --j, rest /= grid) {
      const int i = rest % grid;
      x[size_t(j)] = in[size_t(j)].lo + (in[size_t(j)].hi - in[size_t(j)].lo) * i / (grid - 1);
    }
    f.evaluate(x.data(), y.data());
    for (int j = 0; j < n; ++j) s += format_number(x[size_t(j)]) + ",";
    s += format_number(y[0]) + "\n";
  }
  return s;
}
}  // namespace

void setup_fis(CLI::App& app, Action& action) {
  CLI::App* fis = app.add_subcommand(
      "fis", "The fuzzy controller: export it, evaluate or describe its surface");
  fis->require_subcommand(1);

  auto ex = std::make_shared<FisOptions>();
  CLI::App* exp = fis->add_subcommand("export",
                                      "Write the fuzzy controller as a MATLAB/Octave .fis, a "
                                      "fuzzylite .fll or C99 (NAME.c, NAME.h)");
  exp->add_option("config", ex->config, "config file (default: embedded)");
  exp->add_option("--controller", ex->controller, "fuzzy controller name (default: the first)");
  exp->add_option("--format", ex->format, enum_choices<ExportFormat>())
      ->required()
      ->check(CLI::IsMember(enum_words<ExportFormat>()));
  exp->add_option("-o,--output", ex->output,
                  "output file (- for standard output; c: DIR/NAME.c, also writes DIR/NAME.h)")
      ->required();
  add_actuator_option(*exp, *ex);
  add_set_option(*exp, ex->sets);
  exp->callback([ex, &action] {
    action = [ex] {
      if (ex->format == "c")  // NAME.c and NAME.h, before level 1's run
        checked_c_export_header(ex->output);
      else
        check_output_path(ex->output);
      Config c = load(ex->config, ex->sets, ConfigUse::Controllers);
      for (const std::string& w : c.warnings) std::fprintf(stderr, "warning: %s\n", w.c_str());
      const ControllerConfig k = chosen_controller(c, *ex);
      ExportFormat format = ExportFormat::Fis;
      parse_enum(ex->format, format);  // CLI11 let only the table's words in
      const InferenceSystem f = make_inference_system(k);
      if (format == ExportFormat::C) {
        FuzzyScaling scaling = k.scaling;
        if (k.scaling_auto)  // level 1 on the nominal case (the tuning section is not read)
          scaling =
              level1(assemble(c, AssemblyScope::NominalOnly), k, "level 1 of " + k.name).scaling;
        // A fis_pid's FIS is its gain schedule: its outputs, no torque entry.
        const bool sched = k.type == ControllerType::FisPid;
        const GainSchedule g = sched ? gain_schedule(k) : GainSchedule{};
        write_c_controller(ex->output, f,
                           {scaling, k.torque_limit, fis_inputs(k), sched ? &g : nullptr,
                            sched ? 0.0 : k.ki, k.c0});
        return 0;
      }
      // A .fll's Centroid takes its cells: the sampled centroid's, else the file's own or 100.
      const Defuzzifier z = f.defuzzifier();
      const int own = f.description().resolution;
      const int cells = z.rule != CentroidRule::Exact ? z.samples : own > 0 ? own : 100;
      std::string text;
      try {  // fis_text refuses what a .fis cannot hold (fuzzylite's hedges): bad input
        text = format == ExportFormat::Fis ? fis_text(f.description())
                                           : fll_text(f.description(), cells);
      } catch (const std::invalid_argument& e) {
        throw UsageError("--format " + ex->format + ": " + k.name + ": " + e.what());
      }
      write_output_file(ex->output, text);
      return 0;
    };
  });

  auto ev = std::make_shared<FisOptions>();
  CLI::App* eval = fis->add_subcommand(
      "eval",
      "Write the control surface e_hat,de_hat,u_hat on an N x N grid over [-1, 1]^2 (an "
      "imported controller: over its inputs' own ranges)");
  eval->add_option("config", ev->config, "config file (default: embedded)");
  eval->add_option("--controller", ev->controller, "fuzzy controller name (default: the first)");
  eval->add_option("--grid", ev->grid, "grid points per axis (default 21)")
      ->check(CLI::Range(2, kMaxGridAxis));
  std::vector<std::string> centroids{kOwnCentroid};
  for (const std::string& w : enum_words<CentroidRule>()) centroids.push_back(w);
  eval->add_option(
          "--centroid", ev->centroid,
          std::string(kOwnCentroid) + " (the controller's own) | " + enum_choices<CentroidRule>())
      ->check(CLI::IsMember(centroids));
  eval->add_option("--samples", ev->samples,
                   "points (cells for fuzzylite) of a sampled centroid (default: fuzzylite's a "
                   ".fll's own resolution, else 100; the others 101)")
      ->check(CLI::Range(2, 10000000));
  eval->add_option("--points", ev->points,
                   "CSV of the points to evaluate at instead of a grid: columns named by the "
                   "system's inputs (or e_hat,de_hat); each output appended as a column")
      ->excludes("--grid");
  eval->add_option("-o,--output", ev->output, "output CSV file (- for standard output)")
      ->required();
  add_actuator_option(*eval, *ev);
  add_set_option(*eval, ev->sets);
  eval->callback([ev, &action] {
    action = [ev] {
      CentroidRule rule = CentroidRule::Exact;
      const bool own = !parse_enum(ev->centroid, rule);  // CLI11 let only the listed words in
      const CsvTable table = ev->points.empty() ? CsvTable{} : read_points(ev->points);
      // The points evaluated: a two-input grid until the system's input count is known.
      double points = ev->points.empty() ? double(ev->grid) * ev->grid : double(table.rows.size());
      const std::string where =
          ev->points.empty() ? "--grid " + std::to_string(ev->grid) : "--points " + ev->points;
      // At most kMaxFisSamples centroid samples in all; `what` says whose samples.
      auto check_samples = [&](double samples, const std::string& what) {
        if (points * samples > kMaxFisSamples)
          throw UsageError(where + what + ": more than " + format_number(kMaxFisSamples) +
                           " centroid samples in all (" +
                           (ev->points.empty() ? "grid^2" : "points") + " x samples)");
      };
      if (!own && rule != CentroidRule::Exact && ev->samples > 0)
        check_samples(ev->samples, " --samples " + std::to_string(ev->samples));
      check_output_path(ev->output);
      const Config c = load(ev->config, ev->sets, ConfigUse::Controllers);
      for (const std::string& w : c.warnings) std::fprintf(stderr, "warning: %s\n", w.c_str());
      const ControllerConfig k = chosen_controller(c, *ev);
      InferenceSystem f = make_inference_system(k);
      if (!own) {
        if (rule == CentroidRule::Exact)
          if (const std::string why = InferenceSystem::exact_centroid_refusal(f.description());
              !why.empty())
            throw UsageError("--centroid exact: " + k.name + " is not piecewise linear: " + why);
        f = f.with_defuzzifier(
            {rule, rule == CentroidRule::Exact
                       ? 0
                       : (ev->samples > 0 ? ev->samples : default_samples(rule, k))});
      }
      if (ev->points.empty()) points = std::pow(double(ev->grid), f.input_count());
      if (points > kMaxGridPoints)
        throw UsageError("--grid " + std::to_string(ev->grid) + ": more than " +
                         format_number(kMaxGridPoints) + " points for " + k.name + "'s " +
                         std::to_string(f.input_count()) + " inputs (grid^inputs)");
      const int samples = f.defuzzifier().rule == CentroidRule::Exact ? 0 : f.defuzzifier().samples;
      if (own)
        check_samples(samples, " with " + k.name + "'s " +
                                   (k.samples > 0 ? "inference.samples " + std::to_string(samples)
                                                  : std::to_string(samples) + " centroid samples"));
      else if (ev->samples == 0)
        check_samples(samples, " --centroid " + ev->centroid + "'s default " +
                                   std::to_string(samples) + " samples");
      if (ev->points.empty()) {
        write_output_file(ev->output, surface(f, ev->grid));
        return 0;
      }
      const auto& d = f.description();
      std::vector<std::string> inputs, outputs;
      for (const FuzzyVariable& v : d.inputs) inputs.push_back(v.name);
      for (const FuzzyVariable& v : d.outputs) outputs.push_back(v.name);
      write_output_file(ev->output,
                        points_table(table, ev->points, inputs, outputs,
                                     [&](const std::vector<double>& x, std::vector<double>& u) {
                                       f.evaluate(x.data(), u.data());
                                     }));
      return 0;
    };
  });

  auto de = std::make_shared<FisOptions>();
  de->grid = kPictureSurfaceGrid;
  CLI::App* describe = fis->add_subcommand(
      "describe",
      "Write the fuzzy controller's picture as JSON: each variable's sets sampled over its "
      "range and the control surface on an N x N grid (what rrr-sim report and plot.py draw)");
  describe->add_option("config", de->config, "config file (default: embedded)");
  describe->add_option("--controller", de->controller,
                       "fuzzy controller name (default: the first)");
  describe->add_option("--grid", de->grid, "surface points per axis (default 41)")
      ->check(CLI::Range(2, kMaxGridAxis));
  describe->add_option("-o,--output", de->output, "output JSON file (- for standard output)")
      ->required();
  add_actuator_option(*describe, *de);
  add_set_option(*describe, de->sets);
  describe->callback([de, &action] {
    action = [de] {
      check_output_path(de->output);
      const Config c = load(de->config, de->sets, ConfigUse::Controllers);
      const ControllerConfig k = chosen_controller(c, *de);
      const ControllerConfig& full = fuzzy_controller(c, de->controller);
      const int samples = std::max(1, make_inference_system(k).defuzzifier().samples);
      if (double(de->grid) * de->grid * samples > kMaxFisSamples)
        throw UsageError("--grid " + std::to_string(de->grid) + " with " + k.name + "'s " +
                         std::to_string(samples) + " centroid samples: more than " +
                         format_number(kMaxFisSamples) + " in all (grid^2 x samples)");
      write_output_file(de->output, fuzzy_picture_json(full, de->grid, de->actuator - 1) + "\n");
      return 0;
    };
  });
}

}  // namespace rrr::cli
