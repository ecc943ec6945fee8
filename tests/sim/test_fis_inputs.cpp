// SPDX-License-Identifier: BSD-3-Clause
// FIS controllers of one and three inputs in closed loop (model.md 5c `inputs`): a uniform
// one-input partition is a P controller, a linear three-input FIS is the PID it interpolates
// (whatever order its inputs read the signals in), and the integral input is held at the
// edge of its range.
#include <catch2/catch.hpp>

#include "rrr/app/assembly.hpp"
#include "rrr/app/level1.hpp"
#include "support.hpp"
#include "support/closed_loop.hpp"

using namespace rrr;
using test::config_with;
using test::data;
using test::run;

namespace {

/// A fixed-step integrator: two runs whose torques agree to rounding take the same steps.
const char* kFixedSteps[] = {"simulation.integrator=rk4", "simulation.step=1e-3"};

/// The largest difference of the joint angles and of the torques between two runs.
std::pair<double, double> difference(const SimulationResult& a, const SimulationResult& b) {
  REQUIRE(a.samples.size() == b.samples.size());
  double dq = 0.0, dtau = 0.0;
  for (size_t k = 0; k < a.samples.size(); ++k) {
    dq = std::max(dq, (a.samples[k].q - b.samples[k].q).cwiseAbs().maxCoeff());
    dtau =
        std::max(dtau, (a.samples[k].control.tau - b.samples[k].control.tau).cwiseAbs().maxCoeff());
  }
  return {dq, dtau};
}

}  // namespace

TEST_CASE("A one-input uniform partition is a P controller", "[control][fis_inputs]") {
  // Product-sum over a uniform partition with full output sets: u_hat = e_hat exactly
  // (rounding aside), so tau = S_u S_e e, the P of gain S_u S_e = 20 (no clamping: S_e
  // |e| stays below 1 on the circle, e_max 0.1 rad).
  const Config c = config_with("[{name: p, type: fis, file: " + data("fuzzy_p_uniform.fis") +
                                   ", scaling: {se: 5, su: 4}, inference: {centroid: exact}},"
                                   " {name: pd, type: pd, kp: 20, kd: 0}]",
                               {kFixedSteps[0], kFixedSteps[1]});
  const InferenceSystem fis = make_inference_system(c.controllers[0]);
  for (double x = -1.0; x <= 1.0; x += 0.01) {
    const double in[1] = {x};
    REQUIRE(fis.evaluate_one(in, 0) == Approx(x).margin(1e-14));
  }
  const SimulationResult p = run(c, 0), pd = run(c, 1);
  REQUIRE(p.complete);
  REQUIRE(pd.complete);
  CHECK_FALSE(p.integral);
  const auto [dq, dtau] = difference(p, pd);
  // The surface agrees to rounding, and so (on fixed steps) does the motion.
  CHECK(dq < 1e-11);
  CHECK(dtau < 1e-10);
  // Different gains would show: the test can fail.
  const Config other =
      config_with("[{name: pd, type: pd, kp: 20.2, kd: 0}]", {kFixedSteps[0], kFixedSteps[1]});
  CHECK(difference(p, run(other, 0)).first > 1e-4);

  SECTION("level 1 of a one-input FIS gives it the P's gain: S_u S_e = K_P") {
    Config a = config_with("[{name: p, type: fis, file: " + data("fuzzy_p_uniform.fis") +
                           ", kp: 20, kd: 0, scaling: auto, inference: {centroid: exact}}]");
    const Assembly assembly = assemble(a, AssemblyScope::NominalOnly);
    const Level1 l = level1(assembly, a.controllers[0]);
    CHECK(l.pd.kd == 0.0);  // the matching linear law: the P
    CHECK(l.scaling.se * l.scaling.su == Approx(20.0).epsilon(1e-14));  // S_u = K_P e_max / hw_u
    CHECK(l.scaling.se == 1.0 / l.pd_run.result.metrics.e_max);         // S_e = hw_e / e_max
  }
}

TEST_CASE("A three-input FIS reads error, rate and integral by signal: a fuzzy PID",
          "[control][fis_inputs][integral]") {
  // linear_pid3's u = 0.5 x1 + 0.3 x2 + 0.2 x3 on [-1, 1]^3; with x = (S_e e, S_ce de, S_i z)
  // that is the PID K_P = 0.5 S_u S_e, K_D = 0.3 S_u S_ce, K_I = 0.2 S_u S_i.
  const std::string fis = "{file: " + data("linear_pid3.fis") + ", type: fis, name: f";
  const Config c = config_with(
      "[" + fis +
          ", scaling: {se: 2, sce: 0.5, si: 4, su: 10}},"
          " {name: pid, type: pid, kp: 10, kd: 1.5, ki: 8},"
          " " +
          fis +
          "2, inputs: [integral, error, rate], scaling: {se: 2, sce: 0.5, si: 4, su: 10}},"
          " {name: pid2, type: pid, kp: 6, kd: 1, ki: 20}]",
      {kFixedSteps[0], kFixedSteps[1]});
  const SimulationResult f = run(c, 0), pid = run(c, 1), g = run(c, 2), pid2 = run(c, 3);
  for (const SimulationResult* r : {&f, &pid, &g, &pid2}) REQUIRE(r->complete);
  CHECK(f.integral);
  const auto [dq, dtau] = difference(f, pid);
  CHECK(dq < 1e-11);
  CHECK(dtau < 1e-10);
  // The integral state is the PID's z (the same ODE state, the same integrand e).
  for (size_t k = 0; k < f.samples.size(); k += 100)
    REQUIRE((f.samples[k].control.z - pid.samples[k].control.z).cwiseAbs().maxCoeff() < 1e-12);
  // Read in another order, the factors stay with their signals: x1 = S_i z, x2 = S_e e,
  // x3 = S_ce de gives K_I = 0.5 S_u S_i, K_P = 0.3 S_u S_e, K_D = 0.2 S_u S_ce.
  CHECK(difference(g, pid2).first < 1e-11);
  CHECK(difference(g, pid).first > 1e-5);
}

TEST_CASE("A FIS's integral input is held at the edge of its range",
          "[control][fis_inputs][integral]") {
  // Under gravity at rest the error keeps its sign, so z grows until S_i z reaches the
  // input's edge 1: there the integral is held (anti_windup: clamping, no torque limit
  // needed), without the hold it winds on past what the FIS can see.
  const std::string fis = "{type: fis, file: " + data("linear_pid3.fis") +
                          ", scaling: {se: 2, sce: 0.5, si: 200, su: 10}";
  const Config c =
      config_with("[" + fis + ", name: held}, " + fis + ", name: free, anti_windup: none}]",
                  {"manipulator.gravity=[0, -9.81]",
                   "trajectory={type: line, duration: 3, from: [0.5, 0.28867513459481287, 0], "
                   "to: [0.5, 0.28867513459481287, 0]}"});
  const SimulationResult held = run(c, 0), free = run(c, 1);
  REQUIRE(held.complete);
  REQUIRE(free.complete);
  double z_held = 0.0, z_free = 0.0;
  for (const Sample& x : held.samples) z_held = std::max(z_held, x.control.z.cwiseAbs().maxCoeff());
  for (const Sample& x : free.samples) z_free = std::max(z_free, x.control.z.cwiseAbs().maxCoeff());
  const double edge = 1.0 / 200.0;
  CHECK(z_free > 2.0 * edge);
  // Held from the first step that starts at the edge: at most one step's growth past it.
  CHECK(z_held <= edge * (1.0 + 1e-2));
  CHECK(z_held >= edge * (1.0 - 1e-2));
}
