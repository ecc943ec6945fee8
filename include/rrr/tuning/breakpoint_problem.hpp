// Level 2 of the two-level tuning (model.md section 6): the four breakpoints
// x = (S1_error, S2_error, S1_rate, S2_rate), 0 < S1_w < S2_w < 1, minimising the largest
// Cartesian error of the platform centre subject to max |tau| <= torque_bound.
#pragma once

#include "rrr/control/controllers.hpp"
#include "rrr/control/trajectory.hpp"
#include "rrr/sim/simulator.hpp"
#include "rrr/tuning/ga.hpp"
#include "rrr/tuning/scenario.hpp"

namespace rrr {

struct BreakpointProblem {
  const Manipulator& model;         ///< the controller's (nominal) model
  std::vector<Scenario> scenarios;  ///< the nominal case first; robust tuning adds more
  bool mean_fitness = false;        ///< false: the worst case over the scenarios
  FuzzyScaling scaling;             ///< from level 1
  Inference inference = Inference::MinMax;
  Defuzzifier defuzzifier;
  double torque_limit = 0.0;
  double torque_bound = 0.0;  ///< [N m]

  /// Bounds and ordering: each breakpoint in [delta, 1 - delta] and S2_w - S1_w >= delta,
  /// with delta = 2^-bits (one grid step) or 1e-3 for real-coded genes.
  ga::Problem search_space(int bits) const;
  /// One scenario: objective = max e_xy [m]; violation = max(0, max |tau| / torque_bound - 1).
  /// A run that fails (a singularity) is infeasible: objective 1 m, violation 1.
  ga::Evaluation evaluate(const ga::Genes& x, const Scenario& s) const;
  /// Over all scenarios: the worst (or mean) objective, the worst violation; any failed run
  /// makes the candidate infeasible.
  ga::Evaluation evaluate(const ga::Genes& x) const;
};

/// The fuzzy PD control law for breakpoints x.
ControlLaw fuzzy_pd_law(FuzzyScaling scaling, Breakpoints error, Breakpoints rate,
                        Inference inference, Defuzzifier defuzzifier, double torque_limit);

}  // namespace rrr
