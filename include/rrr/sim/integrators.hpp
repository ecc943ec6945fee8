// The ODE integrators behind one interface: SUNDIALS ARKODE (ERKStep, Fehlberg 6(4)5),
// CVODE (Adams, BDF) and a fixed-step RK4. State y has six components (q, dq).
#pragma once

#include <memory>
#include <string>

#include "rrr/sim/simulator.hpp"

namespace rrr {

/// SUNDIALS' callback contract: 0 = success, > 0 = recoverable (the solver retries with a
/// smaller step), < 0 = stop.
using RhsFunction = int (*)(double t, const double* y, double* ydot, void* user);

class Integrator {
 public:
  virtual ~Integrator() = default;
  /// Advances y to t_out without stepping past t_stop (t_out <= t_stop). Returns 0 or a
  /// negative solver code.
  virtual int advance(double t_out, double t_stop, double* y) = 0;
  /// Restarts the history at (t, y): the right-hand side changed discontinuously there.
  virtual void restart(double t, const double* y) = 0;
  /// The solver's name for a failure code.
  virtual std::string describe(int code) const = 0;
};

std::unique_ptr<Integrator> make_integrator(const SimulationSettings& settings, RhsFunction f,
                                            void* user, double t0, const double* y0);

}  // namespace rrr
