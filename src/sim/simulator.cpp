#include "rrr/sim/simulator.hpp"

#include <chrono>
#include <cstdio>
#include <stdexcept>

#include "rrr/control/reference.hpp"
#include "rrr/model/dynamics.hpp"
#include "rrr/model/forward_kinematics.hpp"
#include "rrr/sim/integrators.hpp"

namespace rrr {
namespace {

/// Below this |det J_x| / l3 the right-hand side refuses the state (type II singularity).
constexpr double kSingularDeterminant = 1e-6;

/// The right-hand side's mutable workspace: the warm start and the held control sample.
struct RhsContext {
  RhsContext(const Manipulator& m_, const Trajectory& t_, const ControlLaw& l_)
      : m(m_), trajectory(t_), law(l_) {}
  const Manipulator& m;
  const Trajectory& trajectory;
  const ControlLaw& law;
  bool hold = false;
  ControlOutput held;
  Pose warm = Pose::Zero();
  long evals = 0;
  // The last refusal, to explain a failed run.
  std::string failure;
  double failure_t = 0.0;
  Vec3 failure_q = Vec3::Zero();
  Pose failure_p = Pose::Zero();

  void refuse(double t, const char* why, const Vec3& q, const Pose& p) {
    failure = why;
    failure_t = t;
    failure_q = q;
    failure_p = p;
  }
};

ControlOutput control_at(const RhsContext& c, double t, const Vec3& q, const Vec3& dq) {
  const JointReference ref = joint_reference(c.m, c.trajectory.at(t));
  return c.law.evaluate(t, q, dq, ref.q_d, ref.dq_d);
}

int rhs(double t, const double* y, double* ydot, void* user) {
  auto& c = *static_cast<RhsContext*>(user);
  ++c.evals;
  const Vec3 q(y[0], y[1], y[2]), dq(y[3], y[4], y[5]);
  if (!q.allFinite() || !dq.allFinite()) {
    c.refuse(t, "the state is not finite", q, c.warm);
    return -1;
  }
  const NewtonResult fk = forward_kinematics_newton(c.m, q, c.warm);
  if (!fk.converged) {
    c.refuse(t, "direct kinematics did not converge", q, c.warm);
    return 1;
  }
  const Configuration cfg = configuration(c.m, q, fk.p);
  if (std::abs(type2_measure(c.m, cfg)) < kSingularDeterminant) {
    c.refuse(t, "type II singularity", q, fk.p);
    return 1;
  }
  c.warm = fk.p;
  const Vec3 tau = c.hold ? c.held.tau : control_at(c, t, q, dq).tau;
  const Vec3 ddq = direct_dynamics(c.m, dynamics_terms(c.m, cfg, dq), dq, tau);
  for (int i = 0; i < 3; ++i) {
    ydot[i] = dq(i);
    ydot[3 + i] = ddq(i);
  }
  return 0;
}

std::string format_failure(const RhsContext& c, const std::string& solver) {
  char buf[320];
  std::snprintf(buf, sizeof buf,
                "%s at t=%.6g s (q=(%.6g, %.6g, %.6g), pose=(%.6g, %.6g, %.6g)); solver: %s",
                c.failure.empty() ? "integration failed" : c.failure.c_str(), c.failure_t,
                c.failure_q(0), c.failure_q(1), c.failure_q(2), c.failure_p(0), c.failure_p(1),
                c.failure_p(2), solver.c_str());
  return buf;
}

}  // namespace

InitialState rest_at_start(const Manipulator& m, const Trajectory& trajectory) {
  const PoseSample s = trajectory.at(0.0);
  const InverseKinematics ik = inverse_kinematics(m, s.p);
  if (!ik.ok()) throw std::invalid_argument("the start pose is out of reach");
  return {ik.q, Vec3::Zero(), s.p};
}

SimulationResult simulate(const Manipulator& m, const Trajectory& trajectory,
                          const ControlLaw& law, const SimulationSettings& settings) {
  return simulate(m, trajectory, law, settings, rest_at_start(m, trajectory));
}

SimulationResult simulate(const Manipulator& m, const Trajectory& trajectory,
                          const ControlLaw& law, const SimulationSettings& settings,
                          const InitialState& initial) {
  const auto start = std::chrono::steady_clock::now();
  const double T = trajectory.duration();
  const double eps = 1e-9 * std::max(1.0, T);
  const bool hold = settings.control_dt > 0.0;

  RhsContext c(m, trajectory, law);
  c.hold = hold;
  c.warm = initial.p;
  double y[6] = {initial.q(0), initial.q(1), initial.q(2), initial.dq(0), initial.dq(1),
                 initial.dq(2)};

  SimulationResult result;
  result.samples.reserve(size_t(T / settings.output_dt) + 2);

  // Records the output row at t; false if the state is no longer a closed, finite chain.
  auto record = [&](double t) {
    Sample s;
    s.t = t;
    s.q = Vec3(y[0], y[1], y[2]);
    s.dq = Vec3(y[3], y[4], y[5]);
    const NewtonResult fk = forward_kinematics_newton(m, s.q, c.warm);
    if (!fk.converged || !s.dq.allFinite()) {
      c.refuse(t, "direct kinematics failed at an output sample", s.q, c.warm);
      return false;
    }
    c.warm = s.p = fk.p;
    const JointReference ref = joint_reference(m, trajectory.at(t));
    s.p_d = ref.pose.p;
    s.q_d = ref.q_d;
    s.control = law.evaluate(t, s.q, s.dq, ref.q_d, ref.dq_d);
    if (hold) {  // the applied torque is the held sample; e and de stay the actual ones
      s.control.tau = c.held.tau;
      s.control.fuzzy = c.held.fuzzy;
    }
    const Configuration cfg = configuration(m, s.q, s.p);
    s.kinetic_energy = kinetic_energy(m, cfg, s.dq);
    s.potential_energy = potential_energy(m, cfg);
    result.samples.push_back(s);
    return true;
  };

  auto next_multiple = [&](double dt, double t) {  // the first k dt > t (+ eps), capped at T
    const double k = std::floor((t + eps) / dt) + 1.0;
    return std::min(T, k * dt);
  };

  if (hold) c.held = control_at(c, 0.0, initial.q, initial.dq);
  std::unique_ptr<Integrator> integrator = make_integrator(settings, &rhs, &c, 0.0, y);
  bool ok = record(0.0);
  double t = 0.0;
  double next_output = next_multiple(settings.output_dt, 0.0);
  double next_control = hold ? next_multiple(settings.control_dt, 0.0) : T;
  while (ok && t < T - eps) {
    const double t_next = std::min(next_output, next_control);
    const int flag = integrator->advance(t_next, next_control, y);
    if (flag < 0) {
      ok = false;
      result.status = format_failure(c, integrator->describe(flag));
      break;
    }
    t = t_next;
    if (hold && std::abs(t - next_control) <= eps) {
      const NewtonResult fk = forward_kinematics_newton(m, Vec3(y[0], y[1], y[2]), c.warm);
      if (fk.converged) c.warm = fk.p;
      c.held = control_at(c, t, Vec3(y[0], y[1], y[2]), Vec3(y[3], y[4], y[5]));
      integrator->restart(t, y);
      next_control = next_multiple(settings.control_dt, t);
    }
    if (std::abs(t - next_output) <= eps) {
      ok = record(t);
      next_output = next_multiple(settings.output_dt, t);
    }
  }
  if (ok) {
    result.complete = true;
    result.status = "ok";
  } else if (result.status.empty()) {
    result.status = format_failure(c, "none");
  }
  result.rhs_evals = c.evals;
  result.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace rrr
