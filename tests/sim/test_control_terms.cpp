// SPDX-License-Identifier: BSD-3-Clause
// The controllers of model.md 5c in closed loop: computed torque, PD + gravity, PID, the
// anti-windup, the fuzzy PD + I and the parallel fuzzy PID, each against what its equations
// say the motion or the torque must be.
#include <catch2/catch.hpp>

#include "rrr/app/assembly.hpp"
#include "rrr/model/dynamics.hpp"
#include "rrr/model/forward_kinematics.hpp"
#include "rrr/tuning/scenario.hpp"
#include "support.hpp"
#include "support/closed_loop.hpp"

using namespace rrr;
using test::config_with;
using test::run;

namespace {

constexpr const char* kGravity = "manipulator.gravity=[0, -9.81]";
/// The start pose held for the whole run (a line from it to itself).
constexpr const char* kRest =
    "trajectory={type: line, duration: 10, from: [0.5, 0.28867513459481287, 0], "
    "to: [0.5, 0.28867513459481287, 0]}";

/// Controllers 0 and 1 of c, each run to its end (the test stops where one does not).
std::pair<SimulationResult, SimulationResult> run_both(const Config& c) {
  std::pair<SimulationResult, SimulationResult> r{run(c, 0), run(c, 1)};
  REQUIRE(r.first.complete);
  REQUIRE(r.second.complete);
  return r;
}

double final_error(const SimulationResult& r) {
  const Sample& x = r.samples.back();
  return (x.p_d.head<2>() - x.p.head<2>()).norm();
}

/// The last time the Cartesian error exceeds `bound` [s].
double settling_time(const SimulationResult& r, double bound) {
  double t = 0.0;
  for (const Sample& x : r.samples)
    if ((x.p_d.head<2>() - x.p.head<2>()).norm() > bound) t = x.t;
  return t;
}

}  // namespace

TEST_CASE("Computed torque with the plant's model tracks the circle to 1e-9 m",
          "[control][model_based]") {
  // ddq_d exact and the model the plant's: the error obeys e'' + K_D e' + K_P e = 0 from
  // rest at zero, so what remains is the integrator's (rtol 1e-10).
  const Config c = config_with(
      "[{name: ct, type: computed_torque, kp: 100, kd: 20},"
      " {name: wrong, type: computed_torque, kp: 100, kd: 20, model: {platform: {mass: 0.6}}}]",
      {kGravity, "simulation.rtol=1e-10"});
  const auto [exact, wrong] = run_both(c);
  CHECK(exact.metrics.max_e_xy <= 1e-9);
  // A 20 % wrong platform mass is seen at once: the test can fail.
  CHECK(wrong.metrics.max_e_xy > 1e3 * exact.metrics.max_e_xy);
}

TEST_CASE("PD + gravity holds the vertical plant at rest where the PD sags",
          "[control][model_based]") {
  const Config c = config_with(
      "[{name: pd, type: pd, kp: 40, kd: 4}, {name: pdg, type: pd_gravity, kp: 40, kd: 4}]",
      {kGravity, kRest});
  const auto [pd, pdg] = run_both(c);
  // G^(q) is the plant's own G(q): the torques balance exactly, nothing moves.
  CHECK(pdg.metrics.max_e_xy < 1e-12);
  CHECK(final_error(pd) > 1e-2);  // the PD's steady offset K_P^-1 G, about 2 cm
  // Without gravity, PD + gravity is the PD bit for bit.
  const Config flat = config_with(
      "[{name: pd, type: pd, kp: 40, kd: 4}, {name: pdg, type: pd_gravity, kp: 40, kd: 4}]");
  const SimulationResult a = run(flat, 0), b = run(flat, 1);
  REQUIRE(a.samples.size() == b.samples.size());
  for (size_t k = 0; k < a.samples.size(); ++k) REQUIRE(a.samples[k].q == b.samples[k].q);
}

TEST_CASE("A PID reaches zero steady error under gravity where the PD keeps an offset",
          "[control][integral]") {
  const Config c = config_with(
      "[{name: pd, type: pd, kp: 40, kd: 4}, {name: pid, type: pid, kp: 40, ki: 40, kd: 4}]",
      {kGravity, kRest});
  const auto [pd, pid] = run_both(c);
  CHECK(pid.integral);
  CHECK_FALSE(pd.integral);
  CHECK(final_error(pid) < 1e-4 * final_error(pd));
  // At rest K_I z holds the gravity torque G(q_d) (K_P e is what is left of the transient).
  const Sample& x = pid.samples.back();
  const Vec3 G = gravity_torques(c.manipulator, configuration(c.manipulator, x.q_d, x.p_d));
  CHECK((40.0 * x.control.z - G).norm() <= 1e-3 * G.norm());
}

TEST_CASE("A PID with ki = 0 is the PD bit for bit", "[control][integral]") {
  const Config c = config_with(
      "[{name: pd, type: pd, kp: 10, kd: 1}, {name: pid, type: pid, kp: 10, ki: 0, kd: 1}]");
  const SimulationResult pd = run(c, 0), pid = run(c, 1);
  CHECK_FALSE(pid.integral);  // no integral in use: no integral state
  REQUIRE(pd.samples.size() == pid.samples.size());
  for (size_t k = 0; k < pd.samples.size(); ++k) {
    REQUIRE(pd.samples[k].q == pid.samples[k].q);
    REQUIRE(pd.samples[k].control.tau == pid.samples[k].control.tau);
  }
  CHECK(pd.rhs_evals == pid.rhs_evals);
}

TEST_CASE("Anti-windup recovers from saturation faster than without", "[control][integral]") {
  // A fast move under a tight torque limit: the torque saturates and, without the hold, the
  // integral winds up and overshoots on the way back.
  const std::string pid = "type: pid, kp: 40, ki: 100, kd: 4, torque_limit: 0.4";
  const Config c = config_with(
      "[{name: aw, " + pid + "}, {name: none, " + pid + ", anti_windup: none}]",
      {"trajectory={type: waypoints, duration: 4, points: [[0, 0.5, 0.28867513459481287, 0], "
       "[0.3, 0.58, 0.3, 0.1]]}"});
  const auto [aw, none] = run_both(c);
  double z_aw = 0.0, z_none = 0.0;
  for (const Sample& x : aw.samples) z_aw = std::max(z_aw, x.control.z.cwiseAbs().maxCoeff());
  for (const Sample& x : none.samples) z_none = std::max(z_none, x.control.z.cwiseAbs().maxCoeff());
  CHECK(z_aw < 0.5 * z_none);  // the hold kept the integral small
  CHECK(settling_time(aw, 1e-3) < 0.7 * settling_time(none, 1e-3));
  CHECK(final_error(aw) < 1e-4);
}

TEST_CASE("The integral state is the integral of the error, continuous and sampled",
          "[control][integral]") {
  SECTION("continuous: z is an ODE state, the trapezoid of e agrees") {
    const Config c = config_with("[{name: pid, type: pid, kp: 10, ki: 5, kd: 1}]");
    const SimulationResult r = run(c, 0);
    // Simpson's rule over pairs of rows (error O(dt^4), far below the integrator's).
    Vec3 simpson = Vec3::Zero();
    double worst = 0.0;
    for (size_t k = 2; k < r.samples.size(); k += 2) {
      const Sample &a = r.samples[k - 2], &m = r.samples[k - 1], &b = r.samples[k];
      simpson += (b.t - a.t) / 6.0 * (a.control.e + 4.0 * m.control.e + b.control.e);
      worst = std::max(worst, (b.control.z - simpson).cwiseAbs().maxCoeff());
    }
    const double size = r.samples.back().control.z.cwiseAbs().maxCoeff();
    CHECK(size > 1e-3);
    CHECK(worst <= 1e-7 * size);
  }
  SECTION("sampled: z_(k+1) = z_k + control_dt e_k exactly") {
    const Config c = config_with("[{name: pid, type: pid, kp: 10, ki: 5, kd: 1}]",
                                 {"simulation.control_dt=0.01", "simulation.output_dt=0.01"});
    const SimulationResult r = run(c, 0);
    REQUIRE(r.complete);
    for (size_t k = 1; k < r.samples.size(); ++k)
      REQUIRE(r.samples[k].control.z ==
              r.samples[k - 1].control.z + 0.01 * r.samples[k - 1].control.e);
  }
}

TEST_CASE("Fuzzy PD + I adds K_I z to the fuzzy PD, the parallel fuzzy PID adds C_0 v",
          "[control][integral]") {
  // Under product-sum the uniform partition is linear, U = (S_e e + S_ce de) / 2 (model.md
  // 5): the fuzzy PD + I is then the PID with K_P = S_u S_e / 2, K_D = S_u S_ce / 2 and the
  // same K_I, and the parallel fuzzy PID the PID with K_P = S_u S_e / 2 + C_0 S_ce / 2,
  // K_D = S_u S_ce / 2, K_I = C_0 S_e / 2 (v = (S_e z + S_ce e) / 2 from rest): one ODE in
  // other coordinates, so the motions agree to the integrator's tolerance.
  const std::string fuzzy =
      "type: fuzzy_pd, scaling: {se: 5, sce: 0.5, su: 8}, breakpoints: {error: "
      "[0.3333333333333333, "
      "0.6666666666666666], rate: [0.3333333333333333, 0.6666666666666666]}, "
      "inference: {method: product-sum}";
  const Config c = config_with("[{name: pdi, " + fuzzy + ", ki: 3}, {name: fpar, " + fuzzy +
                               ", c0: 4}, {name: pid_i, type: pid, kp: 20, ki: 3, kd: 2},"
                               " {name: pid_par, type: pid, kp: 21, ki: 10, kd: 2}]");
  const SimulationResult pdi = run(c, 0), fpar = run(c, 1), pid_i = run(c, 2), pid_par = run(c, 3);
  REQUIRE(pdi.complete);
  REQUIRE(fpar.complete);
  REQUIRE(pdi.samples.size() == pid_i.samples.size());
  REQUIRE(fpar.samples.size() == pid_par.samples.size());
  double gap_i = 0.0, gap_par = 0.0, e_max = 0.0;
  for (size_t k = 0; k < pdi.samples.size(); ++k) {
    const Sample &a = pdi.samples[k], &b = fpar.samples[k];
    for (int i = 0; i < 3; ++i) {
      // tau = S_u u + K_I z and tau = S_u U + C_0 v, U the FIS's output at the row.
      REQUIRE(a.control.tau(i) ==
              Approx(8.0 * a.control.fuzzy[i].u_hat + 3.0 * a.control.z(i)).margin(1e-14));
      REQUIRE(b.control.tau(i) ==
              Approx(8.0 * b.control.fuzzy[i].u_hat + 4.0 * b.control.z(i)).margin(1e-14));
    }
    gap_i = std::max(gap_i, (a.q - pid_i.samples[k].q).cwiseAbs().maxCoeff());
    gap_par = std::max(gap_par, (b.q - pid_par.samples[k].q).cwiseAbs().maxCoeff());
    e_max = std::max(e_max, b.control.e.cwiseAbs().maxCoeff());
  }
  CHECK(5.0 * e_max < 1.0);  // the inputs stayed inside [-1, 1]: no clamping
  CHECK(gap_i < 1e-7);
  CHECK(gap_par < 1e-7);
  // v is the integral of U, not of the error: (S_e z + S_ce e) / 2 with z the PID's.
  const Sample &v = fpar.samples.back(), &z = pid_par.samples.back();
  CHECK((v.control.z - 0.5 * (5.0 * z.control.z + 0.5 * z.control.e)).cwiseAbs().maxCoeff() < 1e-7);
}

TEST_CASE("Under sensing the model terms use the measured angle and rate",
          "[control][model_based]") {
  // Sampled at 2 ms with a 4096-count encoder and the differenced rate: at every sample
  // tau = K_P (q_d - q_m) + K_D (dq_d - dq_m) + G(q_m), G at the measured joints.
  const Config c =
      config_with("[{name: pdg, type: pd_gravity, kp: 40, kd: 4}]",
                  {kGravity, "simulation.control_dt=0.002", "simulation.output_dt=0.002",
                   "sensing={encoder_counts: 4096, velocity: difference}"});
  const SimulationResult r = run(c, 0);
  REQUIRE(r.complete);
  REQUIRE(r.sensed);
  const auto trajectory = make_trajectory(c.trajectory);
  double gap = 0.0, measured_off = 0.0;
  for (const Sample& x : r.samples) {
    const JointReference ref = joint_reference(c.manipulator, trajectory->at(x.t));
    const NewtonResult fk = forward_kinematics_newton(c.manipulator, x.q_m, x.p);
    REQUIRE(fk.converged);
    const Vec3 G = gravity_torques(c.manipulator, configuration(c.manipulator, x.q_m, fk.p));
    Vec3 tau;
    for (int i = 0; i < 3; ++i)
      tau(i) = 40.0 * wrap_angle(ref.q_d(i) - x.q_m(i)) + 4.0 * (ref.dq_d(i) - x.dq_m(i)) + G(i);
    gap = std::max(gap, (tau - x.control.tau).cwiseAbs().maxCoeff());
    measured_off = std::max(measured_off, (x.q_m - x.q).cwiseAbs().maxCoeff());
  }
  CHECK(measured_off > 1e-4);  // the encoder's rounding is there to be seen
  CHECK(gap < 1e-12);
}

TEST_CASE("A scenario varies the plant, never the controller's model", "[control][model_based]") {
  // The plant's links 1 % longer: computed torque keeps the nominal model (its own direct
  // kinematics in the nominal geometry) and so no longer tracks exactly.
  const Config c = config_with("[{name: ct, type: computed_torque, kp: 100, kd: 20}]",
                               {kGravity, "simulation.rtol=1e-10"});
  const auto trajectory = make_trajectory(c.trajectory);
  const ControlLaw law = make_control_law(c.controllers[0], c.manipulator);
  PlantVariation longer;
  longer.l1_scale = 1.01;
  const SimulationResult exact = simulate(c.manipulator, *trajectory, law, c.simulation);
  const SimulationResult varied = simulate_mismatched(vary(c.manipulator, longer), c.manipulator,
                                                      *trajectory, law, c.simulation);
  REQUIRE(exact.complete);
  REQUIRE(varied.complete);
  CHECK(exact.metrics.max_e_xy <= 1e-9);
  CHECK(varied.metrics.max_e_xy > 1e-5);
  CHECK(varied.metrics.max_e_xy < 1e-2);  // still a working controller
}
