// SPDX-License-Identifier: BSD-3-Clause
#include "rrr/app/level1.hpp"

#include <stdexcept>

#include "rrr/app/run_controller.hpp"
#include "rrr/control/fis_ranges.hpp"
#include "rrr/io/actuator_config.hpp"
#include "rrr/io/csv.hpp"
#include "rrr/tuning/level1.hpp"

namespace rrr {
namespace {

/// Level 1 for any FIS ("Round-4 decisions"): with hw_j the half-widths of the inputs, hw_u
/// the output's outermost set centre and n inputs, S_e = hw_e / e_max, S_ce = (K_D / K_P) S_e
/// hw_ce / hw_e and S_u = n K_P e_max / hw_u, so that a linear-like FIS over any ranges has
/// the level-1 PD's gains. A fis_pid's torque is its PID's: only its inputs are scaled. The
/// paper's fuzzy PD (hw = 1, n = 2) is level1_scaling's, bit for bit.
FuzzyScaling scaling_from(const ControllerConfig& c, const ControllerConfig& pd, double e_max) {
  if (c.type == ControllerType::FuzzyPd) return level1_scaling(pd.kp, pd.kd, e_max);
  if (!c.fis) throw std::logic_error("level 1: " + c.name + " has no inference system");
  const InferenceSystem::Description& d = *c.fis;
  const FisInputs in = fis_inputs(c);
  double hw_e = 0.0, hw_ce = 0.0;
  for (int j = 0; j < in.count; ++j) {
    if (in.signal[size_t(j)] == FisSignal::Error) hw_e = half_width(d.inputs[size_t(j)]);
    if (in.signal[size_t(j)] == FisSignal::Rate) hw_ce = half_width(d.inputs[size_t(j)]);
  }
  if (!(e_max > 0.0) || !(pd.kp > 0.0) || !(hw_e > 0.0))
    throw std::invalid_argument(
        "level 1 needs kp > 0, an error input and a PD run with a non-zero error");
  FuzzyScaling s = c.scaling;
  s.se = hw_e / e_max;
  if (in.reads(FisSignal::Rate)) s.sce = pd.kd * s.se / pd.kp * (hw_ce / hw_e);
  if (c.type != ControllerType::FisPid)
    s.su = double(in.count) * pd.kp * e_max / output_half_width(d, 0);
  return s;
}

/// The PD run and, when it completes, the scaling from its e_max.
Level1 run_level1(const Assembly& a, const ControllerConfig& fuzzy) {
  Level1 l;
  l.pd = level1_pd(fuzzy);
  l.pd_run = run_controller(a, l.pd, nullptr, false);
  if (!l.pd_run.result.complete) return l;
  // One PD run; each actuator's file gets its own S from its own ranges (model.md 5c,
  // "Level 1 for any FIS").
  const double e_max = l.pd_run.result.metrics.e_max;
  l.scaling = scaling_from(actuator_config(fuzzy, 0), l.pd, e_max);
  if (has_actuator_files(fuzzy))
    for (int i = 1; i < 3; ++i)
      l.other_scalings.push_back(scaling_from(actuator_config(fuzzy, i), l.pd, e_max));
  return l;
}

/// Why level 1 failed: the PD run (with its gains) and what stopped it.
std::string failure(const Level1& l) {
  return "the PD run (kp = " + format_number(l.pd.kp) + ", kd = " + format_number(l.pd.kd) +
         ") failed: " + l.pd_run.result.status;
}

}  // namespace

Level1 level1(const Assembly& a, const ControllerConfig& fuzzy, const std::string& what) {
  Level1 l = run_level1(a, fuzzy);
  if (!l.pd_run.result.complete) throw std::runtime_error(what + ": " + failure(l));
  return l;
}

std::map<std::string, std::string> resolve_auto_scaling(Assembly& a) {
  std::map<std::string, std::string> failed;
  for (ControllerConfig& c : a.config.controllers) {
    const bool scaled = c.type == ControllerType::FuzzyPd || c.type == ControllerType::Fis ||
                        c.type == ControllerType::FisPid;
    if (!scaled || !c.scaling_auto) continue;
    const Level1 l = run_level1(a, c);
    if (!l.pd_run.result.complete) {
      failed[c.name] = "level 1 (scaling: auto): " + failure(l);
      continue;
    }
    c.scaling = l.scaling;
    c.other_scalings = l.other_scalings;
    c.scaling_auto = false;
  }
  return failed;
}

}  // namespace rrr
