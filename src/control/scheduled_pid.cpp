// SPDX-License-Identifier: BSD-3-Clause
#include "rrr/control/scheduled_pid.hpp"

#include <stdexcept>

namespace rrr {

ScheduledPid::ScheduledPid(const GainSchedule& gains, FuzzyScaling scaling, InferenceSystem fis)
    : g_(gains), scaling_(scaling), fis_(std::move(fis)) {
  if (fis_.input_count() != 2)
    throw std::invalid_argument("ScheduledPid: the schedule's FIS reads (e_hat, de_hat)");
  for (int o : {g_.dkp, g_.dki, g_.dkd})
    if (o >= fis_.output_count())
      throw std::invalid_argument("ScheduledPid: no such output of the schedule's FIS");
}

double ScheduledPid::torque(const ActuatorSignal& s, FuzzyTrace& trace) const {
  double x[kMaxFuzzyInputs], y[InferenceSystem::kMaxOutputs];
  fis_input_values(scaling_, FisInputs::defaults(2), fis_, s, x, trace);
  fis_.evaluate(x, y);
  auto effective = [&](double k, int o, double gain) { return o < 0 ? k : k + gain * y[o]; };
  trace.kp_eff = effective(g_.kp, g_.dkp, g_.gp);
  trace.kd_eff = effective(g_.kd, g_.dkd, g_.gd);
  trace.ki_eff = effective(g_.ki, g_.dki, g_.gi);
  trace.u_hat = y[0];
  return trace.kp_eff * s.e + trace.kd_eff * s.de;
}

}  // namespace rrr
