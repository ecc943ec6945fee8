// The figures of a run (the paper's Table 4 and the tracking errors), gathered sample by
// sample so that a run need not keep its samples (as in tuning).
#pragma once

#include "rrr/sim/sample.hpp"

namespace rrr {

struct RunMetrics {
  double max_e_xy = 0.0;            ///< max |P_d - P| [m]
  double rms_e_xy = 0.0;            ///< RMS of |P_d - P| over the samples [m]
  Vec3 max_abs_e_q = Vec3::Zero();  ///< per actuator max |e_i| [rad]
  Vec3 max_abs_tau = Vec3::Zero();  ///< per motor max |tau_i| [N m]
  double max_abs_tau_all = 0.0;     ///< over all motors [N m]
  double e_max = 0.0;               ///< max over samples and actuators of |e_i| (level 1)
  long samples = 0;
};

class MetricsAccumulator {
 public:
  void add(const Sample& s);
  RunMetrics result() const;

 private:
  RunMetrics m_;
  double sum_sq_ = 0.0;
};

}  // namespace rrr
