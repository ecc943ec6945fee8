// SPDX-License-Identifier: BSD-3-Clause
// The work a config may ask for, bounded before it starts: the cost of one right-hand side
// (the fuzzy inferences' rules x centroid points), the runs a command asks for, output samples
// and integrator steps.
#include <algorithm>
#include <cmath>

#include "config_checker.hpp"
#include "rrr/io/config_checks.hpp"
#include "rrr/sim/integrators.hpp"

namespace rrr {
namespace {

/// Largest number of output samples a config may ask for (the rows a run keeps in memory).
constexpr double kMaxOutputSamples = 1e7;
/// An adaptive integrator follows an oscillation (a circle's turn, a sine torque's period)
/// only with at least two steps per period (a longer step cannot see it: Nyquist), so a run
/// of n periods needs at least 2 n steps: a lower bound, the real need is far larger.
constexpr double kMinStepsPerPeriod = 2.0;

/// Most points of a sampled centroid (inference.samples, or a .fll's own resolution): 10^5
/// points are a thousand times MATLAB's 101, and each point costs every evaluation
/// (2e9 made `run` and `fis eval` hang; 10^6 on configs/my_flc.yaml took 0.12 s per
/// right-hand side, a run 17 minutes).
constexpr int kMaxInferenceSamples = 100000;
/// Most rule evaluations of one sampled inference (rules x centroid points): the cost of one
/// controller evaluation, three per right-hand side. At about 1.6 ns each (0.12 s for
/// 3 x 25 x 10^6 on my_flc), 10^6 is at most about 5 ms per right-hand side.
constexpr double kMaxRuleSamples = 1e6;
/// The paper's fuzzy PD: 7 x 7 rules (model.md 5.3).
constexpr int kPaperRules = 49;

}  // namespace

double tune_runs(const TuningConfig& t) {
  return double(t.population) * t.generations *
         (1.0 + double(t.scenarios.size()) + double(t.monte_carlo.count));
}

void Checker::inference_cost(const std::string& path, const ControllerConfig& c,
                             const std::string& file_key) {
  const bool imported = c.type == ControllerType::Fis;
  if (imported
          ? !c.fis || c.fis->kind != SystemKind::Mamdani || c.centroid == ImportedCentroid::Exact
          : c.type != ControllerType::FuzzyPd || c.samples < 2)
    return;  // no centroid points: the exact centroid, a Sugeno system (or an unread file)
  // The points as the controller takes them (model.md 6b): inference.samples, else 101 for
  // MATLAB's centroid and the .fll's own resolution (else 100) for fuzzylite's.
  const bool own = imported && c.samples == 0 && c.centroid == ImportedCentroid::Fuzzylite &&
                   c.fis->resolution > 0;
  const int points = c.samples > 0                            ? c.samples
                     : c.centroid == ImportedCentroid::Matlab ? 101
                     : own                                    ? c.fis->resolution
                                                              : 100;
  const std::string key = own ? path + "." + file_key : path + ".inference.samples";
  const int rules = imported ? int(c.fis->rules.size()) : kPaperRules;
  const double cost = double(rules) * points;
  const std::string estimate = format_number(cost) + " rule evaluations per inference (" +
                               std::to_string(rules) + " rules x " + std::to_string(points) +
                               " centroid points; three inferences per right-hand side)";
  if (points > kMaxInferenceSamples)
    fail(key, std::string(own ? "defuzzifies on more than " : "must be at most ") +
                  std::to_string(kMaxInferenceSamples) + " centroid points (" +
                  (own ? "the file's own resolution " : "got ") + std::to_string(points) + ": " +
                  estimate + (own ? "; set inference.samples" : "") + ")");
  else if (cost > kMaxRuleSamples)
    fail(key, "asks for " + estimate + ", more than " + format_number(kMaxRuleSamples));
}

void Checker::runs(const Config& c) {
  const TuningConfig& t = c.tuning;
  const double scenarios = 1.0 + double(t.scenarios.size()) + double(t.monte_carlo.count);
  const bool tune = w.use == ConfigUse::Tune;
  // A tune runs each candidate in every scenario; `run --scenarios` each controller.
  const double runs = tune ? tune_runs(t) : double(c.controllers.size()) * scenarios;
  if (runs <= kMaxRuns) return;
  const std::string what = tune ? "population " + std::to_string(t.population) + " x generations " +
                                      std::to_string(t.generations)
                                : std::to_string(c.controllers.size()) + " controllers";
  const std::string key =
      tune ? blamed({"tuning.monte_carlo.count", "tuning.scenarios", "tuning.population",
                     "tuning.generations"})
           : blamed({"tuning.monte_carlo.count", "tuning.scenarios", "controllers"});
  fail(key, "asks for " + format_number(runs) + " runs (" + what + " x " +
                format_number(scenarios) + " scenarios: the nominal case, " +
                std::to_string(t.scenarios.size()) + " listed, " +
                std::to_string(t.monte_carlo.count) + " Monte Carlo draws), more than " +
                format_number(kMaxRuns) + " (the runs a config may ask for)");
}

void Checker::periods(const std::string& duration_key, double duration,
                      const SimulationSettings& sim, const std::string& control_dt_key) {
  for (auto [key, dt] : {std::pair{std::string("simulation.output_dt"), sim.output_dt},
                         std::pair{control_dt_key, sim.control_dt}})
    if (dt > duration) {
      const std::string both = " (" + format_number(dt) + " > " + format_number(duration) + ")";
      if (blame(key, duration_key) == key)
        fail(key, "is longer than the trajectory's duration" + both);
      else
        fail(duration_key, "is shorter than " + key + both);
    }
  if (sim.output_dt > 0.0 && duration / sim.output_dt > kMaxOutputSamples)
    fail(blame("simulation.output_dt", duration_key),
         "gives more than " + format_number(kMaxOutputSamples) + " output samples (" +
             format_number(duration) + " s / output_dt " + format_number(sim.output_dt) + " s)");
}

std::vector<std::pair<std::string, double>> Checker::oscillations(
    const std::string& path, const TrajectoryConfig& tc,
    const std::vector<ControllerConfig>& controllers) {
  std::vector<std::pair<std::string, double>> out;
  if (tc.type == TrajectoryType::Circle) out.push_back({path + ".turns", std::abs(tc.turns)});
  for (size_t k = 0; k < controllers.size(); ++k) {
    const ControllerConfig& c = controllers[k];
    if (c.type != ControllerType::OpenLoop || c.torque.type != TorqueType::Sine) continue;
    double f = 0.0;
    for (int i = 0; i < 3; ++i)
      if (c.torque.amplitude(i) != 0.0) f = std::max(f, c.torque.frequency(i));
    if (f > 0.0)
      out.push_back({"controllers." + std::to_string(k) + ".torque.frequency", f * tc.duration});
  }
  return out;
}

void Checker::budget(const std::string& duration_key, double duration,
                     const SimulationSettings& sim, const std::string& control_dt_key,
                     const std::vector<std::pair<std::string, double>>& periods) {
  const bool rk4 = sim.integrator == IntegratorKind::Rk4;
  std::vector<std::pair<std::string, double>> needs;  // key, steps it needs at least
  auto per = [&](const std::string& key, double dt) {
    if (dt > 0.0) needs.push_back({key, duration / dt});
  };
  if (rk4) {
    // rk4 splits each interval between stop times into whole steps: a period dt of the
    // stops takes ceil(dt / step) steps (the intervals it holds need at least that many
    // together), a partly filled last one aside.
    per("simulation.output_dt", sim.output_dt);
    per(control_dt_key, sim.control_dt);
    double steps = sim.step > 0.0 ? duration / sim.step : 0.0;
    for (double dt : {sim.output_dt, sim.control_dt})
      if (dt > 0.0 && sim.step > 0.0)
        steps = std::max(steps, std::floor(duration / dt) *
                                    std::max(1.0, std::ceil(dt / sim.step - kStepCountSlack)));
    if (steps > 0.0) needs.push_back({"simulation.step", steps});
  } else {
    per("simulation.max_step", sim.max_step);
    for (const auto& [key, n] : periods) needs.push_back({key, kMinStepsPerPeriod * n});
  }
  if (!rk4) per(control_dt_key, sim.control_dt);
  if (needs.empty()) return;
  const auto most = std::max_element(
      needs.begin(), needs.end(), [](const auto& a, const auto& b) { return a.second < b.second; });
  if (!(most->second > double(sim.max_steps))) return;
  const std::string need = "at least " + format_number(std::ceil(most->second)) +
                           " integrator steps over " + format_number(duration) + " s";
  // A scenario's duration is at fault against the nominal run's settings (which passed),
  // not against the scenario's own keys: its turns ask for steps whatever the duration.
  const std::string part = duration_key.substr(0, duration_key.rfind("trajectory.duration"));
  const bool shared_setting = most->first.rfind(part, 0) != 0;
  const std::string key = own_duration(duration_key) && shared_setting
                              ? blamed({duration_key, most->first, "simulation.max_steps"})
                              : blamed({most->first, duration_key, "simulation.max_steps"});
  if (key == "simulation.max_steps")
    fail(key, "is below what " + most->first + " asks for: " + need + " (got " +
                  std::to_string(sim.max_steps) + ")");
  else
    fail(key, "asks for " + need + ", more than simulation.max_steps = " +
                  std::to_string(sim.max_steps) + " (the work budget)");
}

}  // namespace rrr
