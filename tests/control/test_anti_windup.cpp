// SPDX-License-Identifier: BSD-3-Clause
// Conditional integration under a torque limit (model.md 5c): the integral is held only while
// the torque is saturated and the integrand would drive it further into saturation; with the
// error of the sign that leads out of saturation it integrates. Both cases are built at one
// evaluation of the law and followed in a sampled closed loop, where z_(k+1) - z_k says
// which one each step took.
#include "rrr/control/control_law.hpp"
#include "support.hpp"
#include "support/closed_loop.hpp"

using namespace rrr;

namespace {

constexpr double kKp = 10.0, kKi = 5.0, kLimit = 1.0;

/// A PD (K_P = 10, K_D = 0) on every actuator with K_I z and a torque limit of 1 N m.
ControlLaw pid_law(bool anti_windup) {
  std::array<std::unique_ptr<ActuatorController>, 3> axes;
  for (auto& a : axes) a = std::make_unique<PdController>(kKp, 0.0);
  ControlLaw law(std::move(axes), kLimit);
  law.set_integral({IntegralTerm::Integrand::Error, kKi, anti_windup});
  return law;
}

/// The law at q = 0, dq = 0 with q_d = e (so the error is e) and the integral z.
ControlOutput at(const ControlLaw& law, const Vec3& e, const Vec3& z) {
  JointReference ref;
  ref.q_d = e;
  return law.evaluate(0.0, Vec3::Zero(), Vec3::Zero(), ControlContext{ref, z});
}

}  // namespace

TEST_CASE("Anti-windup holds the integral only while the error drives the torque further out",
          "[control][integral]") {
  const ControlLaw law = pid_law(true);
  // Actuator 1: saturated high (K_P e + K_I z = 2.5), e > 0 pushes it higher: held.
  // Actuator 2: saturated high (-0.5 + 5 = 4.5), e < 0 leads out of saturation: integrates.
  // Actuator 3: saturated low (-2 - 2.5 = -4.5), e > 0 leads out: integrates.
  const Vec3 e(0.2, -0.05, 0.2), z(0.1, 1.0, -0.9);
  const ControlOutput out = at(law, e, z);
  for (int i = 0; i < 3; ++i) {
    INFO("actuator " << i + 1);
    REQUIRE(std::abs(kKp * e(i) + kKi * z(i)) > kLimit);  // each one saturated
    CHECK(std::abs(out.tau(i)) == kLimit);
  }
  CHECK(out.windup == std::array<bool, 3>{true, false, false});
  CHECK(out.dz(0) == 0.0);
  CHECK(out.dz(1) == e(1));
  CHECK(out.dz(2) == e(2));
  CHECK(out.z == z);

  // Saturated low with e < 0 (further out): held; and below the limit nothing is held.
  const ControlOutput low = at(law, Vec3(-0.2, 0.01, -0.01), Vec3(-0.1, 0.0, 0.0));
  CHECK(low.windup == std::array<bool, 3>{true, false, false});
  CHECK(low.dz == Vec3(0.0, 0.01, -0.01));

  // Without anti-windup the same saturated states integrate the error in every case.
  const ControlOutput none = at(pid_law(false), e, z);
  CHECK(none.dz == e);
  CHECK(none.tau == out.tau);
}

TEST_CASE("Under a torque limit a sampled integral steps by dt e except where it is held",
          "[control][integral]") {
  // A fast move under a tight limit (the closed-loop anti-windup test's) with zero-order
  // hold: each step of z is 0 when the applied torque sits at the limit with the error of
  // its sign, else control_dt e. The run must show both, on the way out and on the way back.
  const Config c = test::config_with(
      "[{name: aw, type: pid, kp: 40, ki: 100, kd: 4, torque_limit: 0.4}]",
      {"trajectory={type: waypoints, duration: 2, points: [[0, 0.5, 0.28867513459481287, 0], "
       "[0.3, 0.58, 0.3, 0.1]]}",
       "simulation.control_dt=0.001", "simulation.output_dt=0.001"});
  const SimulationResult r = test::run(c, 0);
  REQUIRE(r.complete);
  int held = 0, leaving = 0;  // steps held; saturated steps that integrate (error leads out)
  for (size_t k = 1; k < r.samples.size(); ++k) {
    const ControlOutput &a = r.samples[k - 1].control, &b = r.samples[k].control;
    for (int i = 0; i < 3; ++i) {
      const bool saturated = std::abs(a.tau(i)) == 0.4;
      const bool outward = saturated && (a.tau(i) > 0.0) == (a.e(i) > 0.0) && a.e(i) != 0.0;
      INFO("row " << k << ", actuator " << i + 1);
      REQUIRE(b.z(i) == (outward ? a.z(i) : a.z(i) + 0.001 * a.e(i)));
      held += outward;
      leaving += saturated && !outward;
    }
  }
  CHECK(held > 10);
  CHECK(leaving > 0);
}
