#include "rrr/sim/metrics.hpp"

#include <cmath>

namespace rrr {

RunMetrics compute_metrics(const SimulationResult& r) {
  RunMetrics m;
  double sum_sq = 0.0;
  for (const Sample& s : r.samples) {
    const double e_xy = (s.p_d.head<2>() - s.p.head<2>()).norm();
    m.max_e_xy = std::max(m.max_e_xy, e_xy);
    sum_sq += e_xy * e_xy;
    m.max_abs_e_q = m.max_abs_e_q.cwiseMax(s.control.e.cwiseAbs());
    m.max_abs_tau = m.max_abs_tau.cwiseMax(s.control.tau.cwiseAbs());
  }
  if (!r.samples.empty()) m.rms_e_xy = std::sqrt(sum_sq / double(r.samples.size()));
  m.max_abs_tau_all = m.max_abs_tau.maxCoeff();
  m.e_max = m.max_abs_e_q.maxCoeff();
  return m;
}

}  // namespace rrr
