// SPDX-License-Identifier: BSD-3-Clause
#include "rrr/control/controllers.hpp"

#include <algorithm>

namespace rrr {

namespace {

// fis_input_values' body, inlined into FuzzyController::torque (the hot path) and kept whole
// for the other callers.
inline void input_values(const FuzzyScaling& scaling, const FisInputs& inputs,
                         const InferenceSystem& fis, const ActuatorSignal& s, double* x,
                         FuzzyTrace& trace) {
  const auto& in = fis.description().inputs;
  for (int j = 0; j < inputs.count; ++j) {
    const double lo = in[size_t(j)].lo, hi = in[size_t(j)].hi;
    switch (inputs.signal[size_t(j)]) {
      case FisSignal::Error:
        x[j] = trace.e_hat = std::clamp(scaling.se * s.e, lo, hi);
        break;
      case FisSignal::Rate:
        x[j] = trace.de_hat = std::clamp(scaling.sce * s.de, lo, hi);
        break;
      case FisSignal::Integral: {
        const double v = scaling.si * s.z;
        x[j] = trace.z_hat = std::clamp(v, lo, hi);
        // Integrating on would only push S_i z further past the range the FIS sees.
        trace.integral_at_edge = (v >= hi && s.e > 0.0) || (v <= lo && s.e < 0.0);
        break;
      }
    }
  }
}

}  // namespace

void fis_input_values(const FuzzyScaling& scaling, const FisInputs& inputs,
                      const InferenceSystem& fis, const ActuatorSignal& s, double* x,
                      FuzzyTrace& trace) {
  input_values(scaling, inputs, fis, s, x, trace);
}

double FuzzyController::torque(const ActuatorSignal& s, FuzzyTrace& trace) const {
  double x[kMaxFuzzyInputs];
  input_values(scaling_, inputs_, fis_, s, x, trace);
  trace.u_hat = fis_.evaluate_one(x, 0);
  return scaling_.su * trace.u_hat;
}

double SineTorque::torque(const ActuatorSignal& s, FuzzyTrace&) const {
  return offset_ + amplitude_ * std::sin(2.0 * kPi * frequency_ * s.t + phase_);
}

double TabulatedTorque::torque(const ActuatorSignal& s, FuzzyTrace&) const {
  if (s.t <= t_.front()) return tau_.front();
  if (s.t >= t_.back()) return tau_.back();
  const size_t k = size_t(std::upper_bound(t_.begin(), t_.end(), s.t) - t_.begin()) - 1;
  const double w = (s.t - t_[k]) / (t_[k + 1] - t_[k]);
  return (1.0 - w) * tau_[k] + w * tau_[k + 1];
}

}  // namespace rrr
