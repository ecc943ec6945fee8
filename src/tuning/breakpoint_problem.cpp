#include "rrr/tuning/breakpoint_problem.hpp"

#include <cmath>

namespace rrr {

ControlLaw fuzzy_pd_law(FuzzyScaling scaling, Breakpoints error, Breakpoints rate,
                        Inference inference, Defuzzifier defuzzifier, double torque_limit) {
  std::array<std::unique_ptr<ActuatorController>, 3> axes;
  for (auto& a : axes)
    a = std::make_unique<FuzzyPdController>(scaling,
                                            make_fuzzy_pd_fis(error, rate, inference, defuzzifier));
  return ControlLaw(std::move(axes), torque_limit, true);
}

ga::Problem BreakpointProblem::search_space(int bits) const {
  const double delta = bits > 0 ? std::ldexp(1.0, -bits) : 1e-3;
  ga::Problem p;
  p.lower.assign(4, delta);
  p.upper.assign(4, 1.0 - delta);
  p.linear.push_back({{1.0, -1.0, 0.0, 0.0}, -delta});  // S1_error - S2_error <= -delta
  p.linear.push_back({{0.0, 0.0, 1.0, -1.0}, -delta});  // S1_rate - S2_rate <= -delta
  return p;
}

ga::Evaluation BreakpointProblem::evaluate(const ga::Genes& x, const Scenario& s) const {
  SimulationSettings quiet = s.simulation;
  quiet.keep_samples = false;
  const ControlLaw law =
      fuzzy_pd_law(scaling, {x[0], x[1]}, {x[2], x[3]}, inference, defuzzifier, torque_limit);
  const SimulationResult r = simulate_mismatched(s.plant, model, *s.trajectory, law, quiet);
  if (!r.complete) return {1.0, 1.0};
  return {r.metrics.max_e_xy, std::max(0.0, r.metrics.max_abs_tau_all / torque_bound - 1.0)};
}

ga::Evaluation BreakpointProblem::evaluate(const ga::Genes& x) const {
  ga::Evaluation all{0.0, 0.0};
  for (const Scenario& s : scenarios) {
    const ga::Evaluation e = evaluate(x, s);
    all.objective = mean_fitness ? all.objective + e.objective / double(scenarios.size())
                                 : std::max(all.objective, e.objective);
    all.violation = std::max(all.violation, e.violation);
  }
  return all;
}

}  // namespace rrr
