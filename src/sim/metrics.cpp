#include "rrr/sim/metrics.hpp"

#include <cmath>

namespace rrr {

void MetricsAccumulator::add(const Sample& s) {
  const double e_xy = (s.p_d.head<2>() - s.p.head<2>()).norm();
  m_.max_e_xy = std::max(m_.max_e_xy, e_xy);
  sum_sq_ += e_xy * e_xy;
  m_.max_abs_e_q = m_.max_abs_e_q.cwiseMax(s.control.e.cwiseAbs());
  m_.max_abs_tau = m_.max_abs_tau.cwiseMax(s.control.tau.cwiseAbs());
  ++m_.samples;
}

RunMetrics MetricsAccumulator::result() const {
  RunMetrics m = m_;
  if (m.samples > 0) m.rms_e_xy = std::sqrt(sum_sq_ / double(m.samples));
  m.max_abs_tau_all = m.max_abs_tau.maxCoeff();
  m.e_max = m.max_abs_e_q.maxCoeff();
  return m;
}

}  // namespace rrr
