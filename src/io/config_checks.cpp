// SPDX-License-Identifier: BSD-3-Clause
#include "rrr/io/config_checks.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "config_checker.hpp"
#include "rrr/control/reference.hpp"
#include "rrr/io/actuator_config.hpp"
#include "rrr/io/make_trajectory.hpp"
#include "rrr/io/search_needs.hpp"
#include "rrr/io/tuned_parameters.hpp"
#include "rrr/model/forward_kinematics.hpp"
#include "rrr/tuning/scenario.hpp"

namespace rrr {
namespace {

/// Most bits of a GA gene: the grid k 2^-bits must fit an int.
constexpr int kMaxBits = 30;
/// Monte Carlo's relative errors draw factors on [1 - e, 1 + e]; e < 1/2 keeps every
/// length and mass at least half its nominal value.
constexpr double kMaxRelativeError = 0.5;

/// The name of one of the first `count` Monte Carlo draws: "mc1" ... "mc<count>".
bool monte_carlo_name(const std::string& name, int count) {
  if (name.size() < 3 || !same_name(name.substr(0, 2), "mc") || name[2] == '0' ||
      name.find_first_not_of("0123456789", 2) != std::string::npos || name.size() > 12)
    return false;
  return std::stoll(name.substr(2)) <= count;
}

}  // namespace

void Checker::fail(const std::string& path, const std::string& what) {
  w.fail(node_at(root, path), path, Fault::Value, what);
  if (!w.errors.empty() &&
      std::find(w.errors.begin(), w.errors.end() - 1, w.errors.back()) != w.errors.end() - 1)
    w.errors.pop_back();
}

void Checker::last_time(const std::string& path, const TrajectoryConfig& t) {
  const bool increasing = std::adjacent_find(t.times.begin(), t.times.end(),
                                             std::greater_equal<double>()) == t.times.end();
  const std::string key = path + (t.type == TrajectoryType::Waypoints ? ".points" : ".file");
  // Times that do not start at 0 or do not increase were refused when read.
  if (increasing && !t.times.empty() && t.times.front() == 0.0 && t.times.back() > t.duration)
    fail(key, "last time " + format_number(t.times.back()) + " s is after the duration " +
                  format_number(t.duration) + " s");
}

std::string Checker::blamed(std::initializer_list<std::string> keys) const {
  for (const std::string& k : keys)
    if (w.override_of(k)) return k;
  for (const std::string& k : keys)
    if (node_at(root, k)) return k;
  return *keys.begin();
}

void Checker::sensing(const std::string& path, const SensingSettings& z) {
  if (z.delay_samples > kMaxDelaySamples)
    fail(path + ".delay_samples", "must be <= " + std::to_string(kMaxDelaySamples) + " (got " +
                                      std::to_string(z.delay_samples) + ")");
  const bool difference = z.velocity == SensingSettings::Rate::Difference;
  if (z.rate_cutoff > 0.0 && !difference)
    fail(path + ".rate_cutoff", "filters the differenced rate: it needs velocity: difference");
  if (z.rate_noise > 0.0 && difference)
    fail(path + ".rate_noise",
         "is the exact rate's noise: with velocity: difference the rate inherits the angle's");
}

void Checker::controller(const std::string& path, const ControllerConfig& c) {
  if (node_at(root, path + ".name")) folder_name(path + ".name", c.name, "a folder");
  check_control_terms(w, root, path, c);
  if (c.type == ControllerType::FuzzyPd && c.samples == 1)
    fail(path + ".inference.samples", "must be 0 (exact) or >= 2 (got 1)");
  // Each actuator's file by its own semantics (model.md 5c: one file per actuator).
  for (int i = 0; i < (has_actuator_files(c) ? 3 : 1); ++i) {
    const ControllerConfig a = actuator_config(c, i);
    if (a.type == ControllerType::Fis && a.centroid == ImportedCentroid::Exact && a.fis)
      if (const std::string why = InferenceSystem::exact_centroid_refusal(*a.fis); !why.empty())
        fail(path + ".inference.centroid",
             "exact needs a piecewise-linear Mamdani system, and '" + a.file + "' is not: " + why);
    inference_cost(path, a, file_key(c, i));
  }
}

void Checker::tuning(const TuningConfig& t, const SimulationSettings& nominal,
                     const TrajectoryConfig& nominal_trajectory,
                     const std::vector<ControllerConfig>& controllers) {
  if (t.elite >= t.population) {
    // Blame the key the user just changed: a --set of the population, not the file's elite.
    const std::string both =
        " (elite " + std::to_string(t.elite) + ", population " + std::to_string(t.population) + ")";
    if (w.override_of("tuning.population") && !w.override_of("tuning.elite"))
      fail("tuning.population", "must be larger than tuning.elite" + both);
    else
      fail("tuning.elite", "must be smaller than the population" + both);
  }
  // NLopt checks its algorithm's needs only once the search starts, after level 1.
  if (t.population < least_population(t, controllers)) {
    const std::string key = blamed({"tuning.population", "tuning.algorithm", "tuning.genes"});
    fail(key,
         (key == "tuning.population" ? "is too small: " : "asks too much of the population: ") +
             least_population_reason(t, controllers) + " (tuning.population " +
             std::to_string(t.population) + ")");
  }
  if (t.crossover_fraction > 1.0)
    fail("tuning.crossover_fraction",
         "must be <= 1 (got " + format_number(t.crossover_fraction) + ")");
  if (t.bits > kMaxBits) fail("tuning.bits", "must be <= " + std::to_string(kMaxBits));
  // The genes against the tuned controller (model.md 6c).
  check_tuned_genes(w, root, t, controllers);
  if (w.use == ConfigUse::Tune) tuned_name(t, controllers);
  for (size_t k = 0; k < t.scenarios.size(); ++k) {
    const std::string path = "tuning.scenarios." + std::to_string(k);
    const ScenarioConfig& sc = t.scenarios[k];
    folder_name(path + ".name", sc.name, "the folders controller@" + sc.name);
    if (same_name(sc.name, "nominal") || monte_carlo_name(sc.name, t.monte_carlo.count))
      fail(path + ".name",
           "'" + sc.name + "' is the name of " +
               (same_name(sc.name, "nominal") ? std::string("the nominal case")
                                              : "a Monte Carlo draw (tuning.monte_carlo.count = " +
                                                    std::to_string(t.monte_carlo.count) + ")") +
               " (its runs are controller@" + sc.name + "): choose another name");
    if (sc.own_trajectory) last_time(path + ".trajectory", sc.trajectory);
    if (sc.own_trajectory || sc.control_dt >= 0.0) {
      // The scenario's own duration or control period: its runs' own budget.
      const std::string traj = sc.own_trajectory ? path + ".trajectory" : "trajectory";
      SimulationSettings sim = nominal;
      if (sc.control_dt >= 0.0) sim.control_dt = sc.control_dt;
      const std::string dt_key =
          sc.control_dt >= 0.0 ? path + ".control_dt" : "simulation.control_dt";
      const TrajectoryConfig& tc = sc.own_trajectory ? sc.trajectory : nominal_trajectory;
      periods(traj + ".duration", tc.duration, sim, dt_key);
      budget(traj + ".duration", tc.duration, sim, dt_key, oscillations(traj, tc, controllers));
    }
    if (sc.own_sensing) sensing(path + ".sensing", sc.sensing);
  }
  unique_names(t.scenarios, "tuning.scenarios");
  for (auto [k, v] : {std::pair{"length_error", t.monte_carlo.length_error},
                      std::pair{"mass_error", t.monte_carlo.mass_error}})
    if (v >= kMaxRelativeError)
      fail(std::string("tuning.monte_carlo.") + k,
           "must be < " + format_number(kMaxRelativeError) + " (a relative error)");
}

void Checker::sensing_period(const Config& c) {
  auto need = [&](const std::string& path, double dt) {
    if (!(dt > 0.0))
      fail(path,
           "needs sampled control: set simulation.control_dt > 0 (got " + format_number(dt) + ")");
  };
  if (c.simulation.sensing.present) need("sensing", c.simulation.control_dt);
  for (size_t k = 0; k < c.tuning.scenarios.size(); ++k) {
    const ScenarioConfig& sc = c.tuning.scenarios[k];
    const std::string path = "tuning.scenarios." + std::to_string(k);
    const double dt = sc.control_dt >= 0.0 ? sc.control_dt : c.simulation.control_dt;
    if (sc.own_sensing)
      need(path + ".sensing", dt);
    else if (c.simulation.sensing.present && sc.control_dt >= 0.0)
      need(path + ".control_dt", dt);
  }
}

void check_values(Walker& w, const YAML::Node& root, const Config& c) {
  Checker ck{w, root};
  ck.last_time("trajectory", c.trajectory);
  ck.periods("trajectory.duration", c.trajectory.duration, c.simulation, "simulation.control_dt");
  ck.budget("trajectory.duration", c.trajectory.duration, c.simulation, "simulation.control_dt",
            ck.oscillations("trajectory", c.trajectory, c.controllers));
  if (c.simulation.sensing.present) ck.sensing("sensing", c.simulation.sensing);
  for (size_t k = 0; k < c.controllers.size(); ++k)
    ck.controller("controllers." + std::to_string(k), c.controllers[k]);
  ck.unique_names(c.controllers, "controllers");
  ck.tuning(c.tuning, c.simulation, c.trajectory, c.controllers);
  if (uses_everything(w.use)) ck.runs(c);
  if (w.errors.empty()) ck.sensing_period(c);
}

void check_paths(Walker& w, const YAML::Node& root, Config& c) {
  auto check_path = [&](const TrajectoryConfig& tc, const std::string& path) {
    const auto t = make_trajectory(tc);
    const TrajectoryCheck ck =
        check_trajectory(c.manipulator, *t, std::min(c.simulation.output_dt, tc.duration / 1000.0));
    if (ck.ok) {
      if (ck.min_type1 < kSingularityWarning || ck.min_abs_type2 < kSingularityWarning) {
        char buf[200];
        std::snprintf(buf, sizeof buf,
                      " comes near a singularity (min |sin(beta_i - theta_i)| = %.3g, "
                      "min |det J_x| / l3 = %.3g)",
                      ck.min_type1, ck.min_abs_type2);
        c.warnings.push_back(path + buf);
      }
      return true;
    }
    char buf[200];
    std::snprintf(buf, sizeof buf, "at t=%.6g s, pose (%.6g, %.6g, %.6g): ", ck.t, ck.p(0), ck.p(1),
                  ck.p(2));
    w.fail(node_at(root, path), path, Fault::Value, buf + ck.reason);
    return false;
  };
  if (!check_path(c.trajectory, "trajectory")) return;  // the scenarios' paths after it is fixed
  for (size_t k = 0; k < c.tuning.scenarios.size(); ++k) {
    const ScenarioConfig& sc = c.tuning.scenarios[k];
    const std::string path = "tuning.scenarios." + std::to_string(k);
    if (sc.own_trajectory && !check_path(sc.trajectory, path + ".trajectory")) continue;
    // The scenario's plant starts at the model's q_d(0) (simulate_mismatched): a plant that
    // cannot close its loops there would run no step at all.
    const auto t = make_trajectory(sc.own_trajectory ? sc.trajectory : c.trajectory);
    const Manipulator plant = vary(c.manipulator, {sc.payload_mass, sc.payload_inertia, sc.l1_scale,
                                                   sc.l2_scale, sc.l3_scale, sc.mass_scale});
    const InitialState x0 = rest_at_start(c.manipulator, *t);
    if (!forward_kinematics_newton(plant, x0.q, x0.p).converged)
      w.fail(node_at(root, path + ".links"), path + ".links", Fault::Value,
             "give a plant that cannot assemble at the model's start joints q_d(0) = (" +
                 format_number(x0.q(0)) + ", " + format_number(x0.q(1)) + ", " +
                 format_number(x0.q(2)) + ")");
  }
}

}  // namespace rrr
