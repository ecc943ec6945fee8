// SPDX-License-Identifier: BSD-3-Clause
// The simulation core off the happy path: branch continuity of the direct
// kinematics, recoverable failures retried, output samples from the interpolant, zero-order
// hold restarts, and failure messages that carry the state where they happened.
#include <cstdio>
#include <cstring>

#include "rrr/app/assembly.hpp"
#include "rrr/control/reference.hpp"
#include "rrr/io/config.hpp"
#include "rrr/sim/integrators.hpp"
#include "rrr/sim/right_hand_side.hpp"
#include "rrr/sim/simulator.hpp"
#include "support.hpp"

using namespace rrr;
using namespace rrr::test;

namespace {

const Config& paper() {
  static const Config c = load_default_config({});
  return c;
}
ControlLaw paper_law(const std::string& type) {
  for (const auto& k : paper().controllers)
    if (enum_name(k.type) == type) return make_control_law(k);
  throw std::logic_error("no " + type);
}
SimulationResult paper_run(const std::string& type, const SimulationSettings& s) {
  const auto trajectory = make_trajectory(paper().trajectory);
  return simulate(paper().manipulator, *trajectory, paper_law(type), s);
}

/// The q=(...) of a failure message.
Vec3 reported_q(const std::string& status) {
  Vec3 q = Vec3::Constant(std::nan(""));
  const size_t at = status.find("q=(");
  if (at != std::string::npos)
    std::sscanf(status.c_str() + at, "q=(%lf, %lf, %lf)", &q(0), &q(1), &q(2));
  return q;
}

/// Calls the simulator's right-hand side, but refuses (recoverably) its n-th call once.
struct FailOnce {
  RightHandSide* f;
  long n;
  long calls = 0;
  static int rhs(double t, const double* y, double* ydot, void* self) {
    auto* s = static_cast<FailOnce*>(self);
    if (++s->calls == s->n) return 1;
    return RightHandSide::callback(t, y, ydot, s->f);
  }
  static int accept(double t, const double* y, void* self) {
    return RightHandSide::accept_callback(t, y, static_cast<FailOnce*>(self)->f);
  }
};

}  // namespace

TEST_CASE("The warm start stays on the accepted assembly mode where the old one jumped",
          "[branch]") {
  const Manipulator m;
  // An accepted pose 0.0205 from a type II singularity (|det J_x| / l3; paths are accepted
  // down to 0.01) and a trial stage 0.02 rad away in q2 and q3 (a 0.02 s step at 1 rad/s).
  const Pose p_a(0.838, 0.28, 0.0);
  const Vec3 q_a = inverse_kinematics(m, p_a).q;
  const Vec3 q = q_a + 0.02 * Vec3(0.0, -1.0, -1.0).normalized();
  const double det_a = type2_measure(m, configuration(m, q_a, p_a));
  REQUIRE(det_a > 0.0);
  // fk's all-modes solutions at q: two, (0.80060, 0.30693, 0.26887) with det J_x / l3 =
  // +0.283 (the accepted mode, continued) and (0.39795, 0.67496, -0.53923) with -1.047.
  const std::vector<Pose> modes = forward_kinematics_all(m, q);
  REQUIRE(modes.size() == 2);
  // The old warm start (Newton from the previous pose) lands on the other mode, 0.47 m away.
  const NewtonResult old = forward_kinematics_newton(m, q, p_a);
  REQUIRE(old.converged);
  REQUIRE(type2_measure(m, configuration(m, q, old.p)) < 0.0);

  const auto hold = LineTrajectory(1.0, p_a, p_a);
  const ControlLaw law = sine_law(Vec3::Zero(), Vec3::Zero(), Vec3::Zero(), Vec3::Zero());
  RightHandSide f(m, m, hold, law, q_a, p_a);
  // The new one either finds the continued mode or refuses the stage (the prediction,
  // linearised 0.02 from a singularity, is too poor for the step: retried smaller)...
  Pose p;
  const int code = f.pose(0.01, q, p);
  if (code == 0) {
    REQUIRE(type2_measure(m, configuration(m, q, p)) > 0.0);
  } else {
    REQUIRE(code == 1);
    REQUIRE(f.last_refusal().why == "assembly mode lost");
  }
  // ... and at the smaller steps of the retries (the first, 1/4, can still be refused: the
  // solution is 0.5 of the predicted motion off) it is on the start's mode, one of
  // fk's all-modes solutions.
  for (double fraction : {0.0625, 0.015625}) {
    const Vec3 q_s = q_a + fraction * (q - q_a);
    REQUIRE(f.pose(0.01, q_s, p) == 0);
    REQUIRE(type2_measure(m, configuration(m, q_s, p)) > 0.0);
    bool among = false;
    for (const Pose& s : forward_kinematics_all(m, q_s))
      among = among || ((s.head<2>() - p.head<2>()).norm() < 1e-9 && angle_gap(s(2), p(2)) < 1e-9);
    REQUIRE(among);
  }

  // Straight through the singularity (all three joints down by 0.0115 rad each) Newton from
  // either guess finds a pose with det J_x of the other sign: refused, not followed.
  const Vec3 q_through = q_a - 0.02 * Vec3::Ones().normalized();
  double y[6] = {q_through(0), q_through(1), q_through(2), 0.0, 0.0, 0.0}, ydot[6];
  REQUIRE(f.evaluate(0.01, y, ydot) == 1);
  REQUIRE(f.last_refusal().why == "assembly mode lost");
  REQUIRE_NEAR(f.last_refusal().q, q_through, 0.0);
  // The refusal is forgotten once a step is accepted (no stale cause for a later failure).
  const double y_a[6] = {q_a(0), q_a(1), q_a(2), 0.0, 0.0, 0.0};
  REQUIRE(f.accept(0.01, y_a) == 0);
  REQUIRE(f.last_refusal().why.empty());
}

TEST_CASE("A run pushed through a type II singularity stops instead of changing mode", "[branch]") {
  const Manipulator m;
  // Waypoints to 0.0775 from the singularity near (0.84, 0.28, 0): the PD overshoots into
  // it. With a 0.05 s max_step the stages reach far; whatever happens, the samples stay on
  // the start's assembly mode (det J_x keeps its sign) and a stop says why.
  const WaypointTrajectory path(1.2, {0.0, 0.2}, {Pose(0.5, 0.2887, 0.0), Pose(0.83, 0.28, 0.0)});
  std::array<std::unique_ptr<ActuatorController>, 3> axes;
  for (auto& a : axes) a = std::make_unique<PdController>(10.0, 1.0);
  const ControlLaw law(std::move(axes), 0.0);
  SimulationSettings s;
  s.max_step = 0.05;
  const SimulationResult r = simulate(m, path, law, s);
  INFO(r.status);
  REQUIRE(r.samples.size() > 100);
  for (const Sample& x : r.samples) REQUIRE(type2_measure(m, configuration(m, x.q, x.p)) > 0.0);
  if (!r.complete) {
    const bool named = r.status.find("assembly mode lost at t=") != std::string::npos ||
                       r.status.find("type II singularity at t=") != std::string::npos;
    REQUIRE(named);
    REQUIRE_NEAR(reported_q(r.status), r.samples.back().q, 0.05);
  }
}

TEST_CASE("A recoverable refusal in one trial stage is retried smaller", "[recovery]") {
  const Manipulator m;
  const LineTrajectory line(0.5, Pose(0.5, 0.2887, 0.0), Pose(0.55, 0.2887, 0.0));
  for (IntegratorKind kind :
       {IntegratorKind::Rkf45, IntegratorKind::CvodeAdams, IntegratorKind::Rk4}) {
    const ControlLaw law = paper_law("pd");
    const InitialState x0 = rest_at_start(m, line);
    SimulationSettings s;
    s.integrator = kind;
    auto run = [&](long fail_at, double* y, long* retries) {
      RightHandSide f(m, m, line, law, x0.q, x0.p);
      FailOnce hook{&f, fail_at};
      for (int i = 0; i < 3; ++i) y[i] = x0.q(i), y[3 + i] = 0.0;
      auto integ = make_integrator(s, 6, &FailOnce::rhs, &FailOnce::accept, &hook, 0.0, y);
      double t = 0.0;
      while (t < 0.5 - 1e-12) {
        const int flag = integ->step(0.5, y, &t);
        if (flag < 0) return flag;
      }
      *retries = integ->retries();
      return 0;
    };
    double y_ref[6], y[6];
    long retries_ref = 0, retries = 0;
    REQUIRE(run(0, y_ref, &retries_ref) == 0);
    REQUIRE(run(20, y, &retries) == 0);  // the 20th right-hand side: a stage of the 4th step
    REQUIRE(retries_ref == 0);
    if (kind != IntegratorKind::CvodeAdams) REQUIRE(retries == 1);  // CVODE retries itself
    // The same motion, to the tolerance of a run that took other steps.
    for (int i = 0; i < 6; ++i) REQUIRE(y[i] == Approx(y_ref[i]).margin(1e-6));
  }
}

namespace {

/// The paper's PD run with its own settings and with `change` made to them; both complete.
template <typename Change>
std::pair<SimulationResult, SimulationResult> pd_runs_before_after(Change change) {
  SimulationSettings s = paper().simulation;
  SimulationResult before = paper_run("pd", s);
  change(s);
  SimulationResult after = paper_run("pd", s);
  REQUIRE(before.complete);
  REQUIRE(after.complete);
  return {std::move(before), std::move(after)};
}

}  // namespace

TEST_CASE("Output samples cost no right-hand sides and lose no accuracy", "[interpolation]") {
  const auto [coarse, fine] =
      pd_runs_before_after([](SimulationSettings& s) { s.output_dt = 2.5e-4; });
  REQUIRE(fine.samples.size() == 4 * (coarse.samples.size() - 1) + 1);
  REQUIRE(fine.rhs_evals == coarse.rhs_evals);
  REQUIRE(fine.steps == coarse.steps);
  // Against a tight-tolerance run (rtol 1e-12, max_step 1e-3): the cubic Hermite samples
  // agree with it far below the printed digits (0.042744 m).
  SimulationSettings t = paper().simulation;
  t.rtol = 1e-12;
  t.atol = 1e-14;
  t.max_step = 1e-3;
  const SimulationResult tight = paper_run("pd", t);
  REQUIRE(tight.complete);
  REQUIRE(coarse.metrics.max_e_xy == Approx(tight.metrics.max_e_xy).margin(1e-9));
  REQUIRE(coarse.metrics.max_abs_tau_all == Approx(tight.metrics.max_abs_tau_all).margin(1e-8));
  double max_dq = 0.0;
  for (size_t k = 0; k < coarse.samples.size(); ++k)
    max_dq = std::max(max_dq, (coarse.samples[k].q - tight.samples[k].q).cwiseAbs().maxCoeff());
  REQUIRE(max_dq < 1e-8);
}

TEST_CASE("Zero-order hold restarts with the steps it was taking, not the first one", "[zoh]") {
  const auto [continuous, held] =
      pd_runs_before_after([](SimulationSettings& s) { s.control_dt = 1e-3; });
  INFO(continuous.rhs_evals << " vs " << held.rhs_evals << " in " << held.steps << " steps");
  // The torque jumps at every control instant, so no step may span one: at least one step of
  // six stages per period. A restart at the 1e-5 s first step took ~10 steps per period; now
  // each period is one step, and no step is rejected: six stages and the restart's own
  // f(t_k, y_k). (The 2x of continuous control cannot be met by any restart: the
  // continuous run takes 5e-3 s steps, five times fewer.)
  const long periods = 2000;
  REQUIRE(held.steps <= periods + 1);
  REQUIRE(held.rejected_steps == 0);
  REQUIRE(held.rhs_evals <= 7 * (periods + 1));
}

TEST_CASE("A desired pose out of reach inside the run stops it with the leg and the time",
          "[failure]") {
  const Manipulator m;
  // Not checked beforehand: the desired line leaves the workspace on the right while the
  // unactuated manipulator stays at rest at its start (clear of any singularity).
  const LineTrajectory line(1.0, Pose(0.5, 0.2887, 0.0), Pose(1.5, 0.2887, 0.0));
  const ControlLaw idle = sine_law(Vec3::Zero(), Vec3::Zero(), Vec3::Zero(), Vec3::Zero());
  const SimulationResult r = simulate(m, line, idle, SimulationSettings{});
  INFO(r.status);
  REQUIRE_FALSE(r.complete);
  REQUIRE(r.status.find("cannot reach the desired pose at t=") != std::string::npos);
  REQUIRE(r.status.find("leg ") == 0);
  double t_fail = 0.0;
  REQUIRE(std::sscanf(r.status.c_str() + r.status.find("t="), "t=%lf", &t_fail) == 1);
  REQUIRE(!inverse_kinematics(m, line.at(t_fail).p).ok());
  REQUIRE(inverse_kinematics(m, line.at(r.samples.back().t).p).ok());
  REQUIRE(r.samples.back().t <= t_fail);
  REQUIRE(r.samples.size() > 100);  // kept
  REQUIRE_NEAR(reported_q(r.status), r.samples.back().q, 0.05);
}

TEST_CASE("A CSV trajectory that starts moving runs under rkf45", "[failure]") {
  const Manipulator m;
  // 0.3 m/s from t = 0: the spline's velocity at its first row is its own, not a held 0.
  const SplineTrajectory move(0.4, {0.0, 0.4}, {Pose(0.6, 0.2887, 0.0), Pose(0.6, 0.4087, 0.0)});
  REQUIRE_NEAR(move.at(0.0).dp, move.at(1e-9).dp, 1e-12);
  REQUIRE(move.at(0.0).dp(1) == Approx(0.3));
  for (const char* type : {"pd", "fuzzy_pd"}) {
    const SimulationResult r = simulate(m, move, paper_law(type), SimulationSettings{});
    INFO(r.status);
    REQUIRE(r.complete);
    REQUIRE(r.samples.size() == 401);
  }
}

TEST_CASE("A solver failure without a refusal reports the last accepted state", "[failure]") {
  SimulationSettings s = paper().simulation;
  s.rtol = 1e-30;  // ARKODE: too much accuracy requested, at the first step
  s.atol = 1e-40;
  const SimulationResult r = paper_run("pd", s);
  INFO(r.status);
  REQUIRE_FALSE(r.complete);
  REQUIRE(r.status.find("integration failed at t=") == 0);
  const Vec3 q0 = rest_at_start(paper().manipulator, *make_trajectory(paper().trajectory)).q;
  REQUIRE_NEAR(reported_q(r.status), q0, 1e-5);  // (1.36, 3.64, -0.25), not zeros
}

TEST_CASE("A run's statistics add up", "[statistics]") {
  const SimulationResult r = paper_run("pd", paper().simulation);
  REQUIRE(r.complete);
  // Fehlberg 6(4)5: six stages per attempt (a rejected attempt reuses its first stage), and
  // nothing for the 2001 output samples.
  const long attempts = r.steps + r.rejected_steps;
  REQUIRE(r.rhs_evals >= 5 * attempts);
  REQUIRE(r.rhs_evals <= 6 * attempts + 1);
  REQUIRE(r.newton_iterations >= r.rhs_evals);
  // From the first-order prediction Newton needs two or three steps, one polishing step
  // and the pass that sees the closure (forward_kinematics_newton counts passes).
  REQUIRE(r.newton_iterations <= 6 * r.rhs_evals);
}

TEST_CASE("An accept at the state of the last evaluation reuses its pose solve bit for bit",
          "[branch]") {
  // ERKStep evaluates f at the end of each step (the interpolant's derivative) just before
  // that state is accepted: the pose there depends on q and the accepted history alone, so
  // the accept needs no second Newton solve, and gets the same bits as a fresh one.
  const Manipulator m;
  const Pose p_a(0.5, 0.2887, 0.0);
  const Vec3 q_a = inverse_kinematics(m, p_a).q;
  const auto line = LineTrajectory(1.0, p_a, Pose(0.6, 0.3, 0.1));
  const ControlLaw law = sine_law(Vec3::Zero(), Vec3::Zero(), Vec3::Zero(), Vec3::Zero());
  const Vec3 q = q_a + Vec3(0.01, -0.02, 0.015);
  const double y[6] = {q(0), q(1), q(2), 0.1, -0.2, 0.3};
  double ydot[6];

  RightHandSide fresh(m, m, line, law, q_a, p_a);
  REQUIRE(fresh.accept(0.01, y) == 0);
  const long newton_alone = fresh.newton_iterations();
  REQUIRE(newton_alone > 0);

  RightHandSide f(m, m, line, law, q_a, p_a);
  REQUIRE(f.evaluate(0.01, y, ydot) == 0);
  const long newton_evaluate = f.newton_iterations();
  REQUIRE(newton_evaluate == newton_alone);  // the same solve
  REQUIRE(f.accept(0.01, y) == 0);
  CHECK(f.newton_iterations() == newton_evaluate);  // the accept reused it
  CHECK(std::memcmp(f.accepted_pose().data(), fresh.accepted_pose().data(), sizeof(Pose)) == 0);
  // After the accept the history is new: the same q is solved again from the new warm start.
  Pose p;
  REQUIRE(f.pose(0.01, q, p) == 0);
  CHECK(f.newton_iterations() > newton_evaluate);
  // A different q since the accept is solved, not taken from the memo.
  const Vec3 q2 = q + Vec3(1e-3, 0.0, 0.0);
  const long before = f.newton_iterations();
  REQUIRE(f.pose(0.011, q2, p) == 0);
  CHECK(f.newton_iterations() > before);
  CHECK_FALSE(std::memcmp(p.data(), f.accepted_pose().data(), sizeof(Pose)) == 0);
}
