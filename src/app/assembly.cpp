// SPDX-License-Identifier: BSD-3-Clause
#include "rrr/app/assembly.hpp"

#include <random>
#include <stdexcept>

#include "rrr/control/scheduled_pid.hpp"
#include "rrr/io/actuator_config.hpp"
#include "rrr/io/tuned_parameters.hpp"
#include "rrr/tuning/breakpoint_problem.hpp"

namespace rrr {

Assembly assemble(const Config& config, AssemblyScope scope) {
  Assembly a{config, {}};
  if (scope == AssemblyScope::Everything)
    a.scenarios = make_scenarios(a.config);
  else
    a.scenarios = {
        {"nominal", config.manipulator, make_trajectory(config.trajectory), config.simulation}};
  return a;
}

std::vector<Scenario> make_scenarios(const Config& c) {
  std::shared_ptr<const Trajectory> nominal = make_trajectory(c.trajectory);
  std::vector<Scenario> out{{"nominal", c.manipulator, nominal, c.simulation}};
  for (const ScenarioConfig& sc : c.tuning.scenarios) {
    Scenario s{sc.name,
               vary(c.manipulator, {sc.payload_mass, sc.payload_inertia, sc.l1_scale, sc.l2_scale,
                                    sc.l3_scale, sc.mass_scale}),
               sc.own_trajectory ? make_trajectory(sc.trajectory) : nominal, c.simulation};
    if (sc.control_dt >= 0.0) s.simulation.control_dt = sc.control_dt;
    if (sc.own_sensing) s.simulation.sensing = sc.sensing;
    out.push_back(s);
  }
  const MonteCarloConfig& mc = c.tuning.monte_carlo;
  std::mt19937_64 rng(uint64_t(mc.seed));  // its output sequence is fixed by the standard
  auto uniform = [&](double a, double b) { return a + (b - a) * double(rng() >> 11) * 0x1.0p-53; };
  for (int k = 0; k < mc.count; ++k) {
    PlantVariation v;
    v.payload_mass = uniform(0.0, mc.payload_mass);
    v.payload_inertia = uniform(0.0, mc.payload_inertia);
    v.l1_scale = uniform(1.0 - mc.length_error, 1.0 + mc.length_error);
    v.l2_scale = uniform(1.0 - mc.length_error, 1.0 + mc.length_error);
    v.l3_scale = uniform(1.0 - mc.length_error, 1.0 + mc.length_error);
    v.mass_scale = uniform(1.0 - mc.mass_error, 1.0 + mc.mass_error);
    out.push_back({"mc" + std::to_string(k + 1), vary(c.manipulator, v), nominal, c.simulation});
    if (mc.vary_noise_seed) out.back().simulation.sensing.seed += std::uint64_t(k + 1);
  }
  return out;
}

Defuzzifier defuzzifier_of(const ControllerConfig& c) {
  return c.samples > 1 ? Defuzzifier{CentroidRule::Discrete, c.samples}
                       : Defuzzifier{CentroidRule::Exact, 0};
}

int default_samples(CentroidRule rule, const ControllerConfig& c) {
  if (rule != CentroidRule::Midpoint) return 101;
  return c.fis && c.fis->resolution > 0 ? c.fis->resolution : 100;
}

Defuzzifier imported_defuzzifier(const ControllerConfig& c) {
  if (c.centroid == ImportedCentroid::Exact) return {CentroidRule::Exact, 0};
  const CentroidRule rule =
      c.centroid == ImportedCentroid::Matlab ? CentroidRule::Discrete : CentroidRule::Midpoint;
  return {rule, c.samples > 0 ? c.samples : default_samples(rule, c)};
}

InferenceSystem::Description describe(const ControllerConfig& c) {
  if (c.type == ControllerType::FuzzyPd)
    return fuzzy_pd_description(c.error, c.rate, c.inference, c.name);
  if ((c.type != ControllerType::Fis && c.type != ControllerType::FisPid) || !c.fis)
    throw std::logic_error("describe: " + c.name + " is not a fuzzy controller");
  return *c.fis;
}

InferenceSystem make_inference_system(const ControllerConfig& c) {
  return InferenceSystem(
      describe(c), c.type == ControllerType::FuzzyPd ? defuzzifier_of(c) : imported_defuzzifier(c));
}

ControlLaw make_feedback_law(const ControllerConfig& c) {
  const bool fuzzy = c.type == ControllerType::FuzzyPd || c.type == ControllerType::Fis;
  if ((fuzzy || c.type == ControllerType::FisPid) && c.scaling_auto)
    throw std::logic_error("scaling: auto must be resolved by level 1");
  std::array<std::unique_ptr<ActuatorController>, 3> axes;
  if (fuzzy || c.type == ControllerType::FisPid) {
    // The one fuzzy law (level 2 evaluates it too: make_control_law of each candidate), each
    // actuator with its own file and scaling (model.md 5c), compiled once when they share one.
    std::unique_ptr<const InferenceSystem> fis;
    for (int i = 0; i < 3; ++i) {
      const ControllerConfig a = actuator_config(c, i);
      if (!fis || has_actuator_files(c))
        fis = std::make_unique<const InferenceSystem>(make_inference_system(a));
      if (fuzzy)
        axes[size_t(i)] = std::make_unique<FuzzyController>(a.scaling, *fis, fis_inputs(a));
      else
        axes[size_t(i)] = std::make_unique<ScheduledPid>(gain_schedule(a), a.scaling, *fis);
    }
    return ControlLaw(std::move(axes), c.torque_limit);
  }
  for (int i = 0; i < 3; ++i) {
    if (c.type != ControllerType::OpenLoop) {
      // pd, pid, pd_gravity, computed_torque: K_P e + K_D de (the integral and model terms are
      // the law's, control_terms.cpp).
      axes[i] = std::make_unique<PdController>(c.kp, c.kd);
    } else if (c.torque.type == TorqueType::Sine) {
      axes[i] = std::make_unique<SineTorque>(c.torque.offset(i), c.torque.amplitude(i),
                                             c.torque.frequency(i), c.torque.phase(i));
    } else {
      std::vector<double> tau;
      for (const Vec3& v : c.torque.torques) tau.push_back(v(i));
      axes[i] = std::make_unique<TabulatedTorque>(c.torque.times, tau);
    }
  }
  return ControlLaw(std::move(axes), c.torque_limit);
}

GainSchedule gain_schedule(const ControllerConfig& c) {
  GainSchedule g;
  g.kp = c.kp;
  g.ki = c.ki;
  g.kd = c.kd;
  auto output = [&](const std::string& name) {
    return name.empty() ? -1 : schedule_output(*c.fis, name);
  };
  g.dkp = output(c.schedule.kp);
  g.dki = output(c.schedule.ki);
  g.dkd = output(c.schedule.kd);
  g.gp = c.schedule_gains.kp;
  g.gi = c.schedule_gains.ki;
  g.gd = c.schedule_gains.kd;
  return g;
}

ControllerConfig level1_pd(const ControllerConfig& fuzzy) {
  ControllerConfig pd;
  pd.name = "pd";
  // The matching linear law (model.md "Round-4 decisions"): a PID with the same ki for a
  // fuzzy PD + I, the same feedforward from the same model.
  pd.type = fuzzy.ki > 0.0 ? ControllerType::Pid : ControllerType::Pd;
  pd.kp = fuzzy.kp;
  pd.kd = fuzzy.kd;
  pd.ki = fuzzy.ki;
  pd.anti_windup = fuzzy.anti_windup;
  pd.feedforward = fuzzy.feedforward;
  pd.model = fuzzy.model;
  pd.torque_limit = fuzzy.torque_limit;
  return pd;
}

ControllerConfig fuzzy_pd_with(const ControllerConfig& fuzzy, const std::string& name,
                               const FuzzyScaling& scaling, Breakpoints error, Breakpoints rate) {
  ControllerConfig k = fuzzy;
  k.name = name;
  k.scaling_auto = false;
  k.scaling = scaling;
  k.error = error;
  k.rate = rate;
  return k;
}

const ControllerConfig& tuning_controller(const Config& c) {
  for (const ControllerConfig& k : c.controllers) {
    if (k.name != c.tuning.controller || !tunable_type(k.type)) continue;
    // The load refuses genes the controller does not have; this guards a config built in code.
    for (GeneGroup g : genes_of(c.tuning, k)) {
      const std::string why = missing_group(k, g);
      if (!why.empty())
        throw ConfigError({"tuning.genes: " + std::string(enum_name(g)) + " is not a gene of '" +
                           k.name + "': " + why});
    }
    return k;
  }
  throw ConfigError({"tuning.controller: '" + c.tuning.controller +
                     "' is not a closed-loop controller of this config"});
}

}  // namespace rrr
