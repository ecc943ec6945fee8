// SPDX-License-Identifier: BSD-3-Clause
// The gain-scheduled PID (model.md 5c `fis_pid`) in closed loop: a schedule whose outputs are
// 0 is the PID, a constant one the PID of gains K + G dK, and its integral w is taken after
// the gain (trajectory.csv's w columns).
#include <catch2/catch.hpp>

#include "rrr/app/assembly.hpp"
#include "rrr/io/results.hpp"
#include "support.hpp"
#include "support/closed_loop.hpp"

using namespace rrr;
using test::config_with;
using test::data;
using test::run;

namespace {

void require_identical(const SimulationResult& a, const SimulationResult& b) {
  REQUIRE(a.samples.size() == b.samples.size());
  for (size_t k = 0; k < a.samples.size(); ++k) {
    REQUIRE(a.samples[k].q == b.samples[k].q);
    REQUIRE(a.samples[k].control.tau == b.samples[k].control.tau);
  }
  REQUIRE(a.rhs_evals == b.rhs_evals);
}

const char* kGravity = "manipulator.gravity=[0, -9.81]";

}  // namespace

TEST_CASE("A gain schedule whose outputs are 0 is the PID", "[control][fis_pid]") {
  const std::string sched = "{name: s, type: fis_pid, file: " + data("gains_zero.fis") +
                            ", schedule: {kp: dKp, ki: dKi, kd: dKd}, kd: 1, kp: 10";
  SECTION("K_I = 1: w = z, bit for bit") {
    // K_P + 1 * 0 = K_P exactly, and w' = 1 * e = z': the same operations in the same order.
    const Config c = config_with(
        "[" + sched + ", ki: 1}, {name: pid, type: pid, kp: 10, ki: 1, kd: 1}]", {kGravity});
    const SimulationResult s = run(c, 0), pid = run(c, 1);
    REQUIRE(s.complete);
    CHECK(s.integral);
    CHECK(s.integral_symbol == 'w');
    CHECK(pid.integral_symbol == 'z');
    require_identical(s, pid);
  }
  SECTION("K_I = 0 and nothing scheduled on it: no integral, the PD bit for bit") {
    const Config c = config_with("[{name: s, type: fis_pid, file: " + data("gains_zero.fis") +
                                 ", schedule: {kp: dKp, kd: dKd}, kp: 10, ki: 0, kd: 1},"
                                 " {name: pd, type: pd, kp: 10, kd: 1}]");
    const SimulationResult s = run(c, 0), pd = run(c, 1);
    CHECK_FALSE(s.integral);
    require_identical(s, pd);
  }
  SECTION("K_I = 8, sampled: w = K_I z to rounding, the motion to 1e-12") {
    // Under a zero-order hold neither integral is an ODE state, so the steps are the same
    // and only the rounding of w_k+1 = w_k + dt K_I e_k against K_I (z_k + dt e_k) differs.
    const Config c =
        config_with("[" + sched + ", ki: 8}, {name: pid, type: pid, kp: 10, ki: 8, kd: 1}]",
                    {"simulation.control_dt=1e-3"});
    const SimulationResult s = run(c, 0), pid = run(c, 1);
    REQUIRE(s.complete);
    REQUIRE(s.samples.size() == pid.samples.size());
    double dq = 0.0, dw = 0.0;
    for (size_t k = 0; k < s.samples.size(); ++k) {
      dq = std::max(dq, (s.samples[k].q - pid.samples[k].q).cwiseAbs().maxCoeff());
      dw = std::max(
          dw, (s.samples[k].control.z - 8.0 * pid.samples[k].control.z).cwiseAbs().maxCoeff());
    }
    CHECK(dq < 1e-12);
    CHECK(dw < 1e-12);
    CHECK(s.samples.back().control.z.norm() > 1e-3);  // the integral did something
  }
}

TEST_CASE("A constant schedule is the PID of gains K + G dK", "[control][fis_pid]") {
  // gains_const: dKp = 5, dKi = 3, dKd = 0.5; G = (2, 1, 4): K_eff = (20, 3, 3).
  const Config c = config_with("[{name: s, type: fis_pid, file: " + data("gains_const.fis") +
                                   ", kp: 10, ki: 0, kd: 1, schedule: {kp: dKp, ki: dKi, kd: dKd},"
                                   " schedule_gains: {kp: 2, ki: 1, kd: 4}},"
                                   " {name: pid, type: pid, kp: 20, ki: 3, kd: 3},"
                                   " {name: fixed, type: fis_pid, file: " +
                                   data("gains_const.fis") +
                                   ", kp: 10, ki: 1, kd: 1, schedule: {kd: dKd}}, {name: pid2, "
                                   "type: pid, kp: 10, ki: 1, kd: 1.5}]",
                               {kGravity});
  const SimulationResult s = run(c, 0), pid = run(c, 1);
  REQUIRE(s.complete);
  // w' = 3 e against z' = e, z * 3: the same motion up to the adaptive steps' response.
  REQUIRE(s.samples.size() == pid.samples.size());
  double dq = 0.0;
  for (size_t k = 0; k < s.samples.size(); ++k)
    dq = std::max(dq, (s.samples[k].q - pid.samples[k].q).cwiseAbs().maxCoeff());
  CHECK(dq < 1e-7);
  // An unscheduled gain stays fixed: only K_D changes (1 + 1 * 0.5), K_I = 1 keeps w = z.
  require_identical(run(c, 2), run(c, 3));

  SECTION("trajectory.csv writes the integral after the gain as w1, w2, w3") {
    const std::string csv = trajectory_csv(s);
    const std::string header = csv.substr(0, csv.find('\n'));
    CHECK_THAT(header, Catch::EndsWith(",w1,w2,w3"));
    CHECK_THAT(trajectory_csv(pid).substr(0, csv.find('\n')), Catch::Contains(",z1,z2,z3"));
  }
}
