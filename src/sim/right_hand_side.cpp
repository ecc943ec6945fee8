// SPDX-License-Identifier: BSD-3-Clause
#include "rrr/sim/right_hand_side.hpp"

#include <Eigen/LU>  // determinant
#include <cstring>   // memcmp

#include "rrr/model/dynamics.hpp"
#include "rrr/model/forward_kinematics.hpp"
#include "rrr/model/solve3.hpp"

namespace rrr {

namespace {
/// Below this |det J_x| / l3 the right-hand side refuses the state (type II singularity).
constexpr double kSingularDeterminant = 1e-6;

/// A pose difference as a length [m]: the orientation weighted by l3, the platform's radius,
/// so that it measures how far the platform joints move.
double pose_distance(const Manipulator& m, const Pose& d) {
  return std::sqrt(d(0) * d(0) + d(1) * d(1) + m.l3 * m.l3 * d(2) * d(2));
}

/// Whether two manipulators have the same geometry (the configuration at a q is the same).
bool same_geometry(const Manipulator& a, const Manipulator& b) {
  return a.base_side == b.base_side && a.l1 == b.l1 && a.l2 == b.l2 && a.l3 == b.l3;
}
}  // namespace

RightHandSide::RightHandSide(const Manipulator& plant, const Manipulator& model,
                             const Trajectory& trajectory, const ControlLaw& law, const Vec3& q0,
                             const Pose& p0, bool sampled)
    : m_(plant),
      model_(model),
      trajectory_(trajectory),
      law_(law),
      continuous_integral_(law.has_integral() && !sampled),
      same_geometry_(same_geometry(plant, law.model())) {
  set_accepted(0.0, q0, configuration(m_, q0, p0));
}

void RightHandSide::refuse(double t, const char* why, const Vec3& q, const Pose& p) {
  refusal_.why = why;
  refusal_.t = t;
  refusal_.q = q;
  refusal_.p = p;
}

void RightHandSide::set_accepted(double t, const Vec3& q, const Configuration& c) {
  t_a_ = t;
  q_a_ = q;
  p_a_ = c.p;
  // model.md 2: J_x dp = J_q dq, so the pose moves by J_x^-1 J_q (q - q_a) to first order.
  const Mat3 Jx = jacobian_x(m_, c);
  prediction_ = PartialPivLu3(Jx).solve(Mat3(jacobian_q_diagonal(m_, c).asDiagonal()));
  det_sign_a_ = Jx.determinant() < 0.0 ? -1.0 : 1.0;
  last_solve_.valid = false;  // a new warm start: the next solve may land elsewhere
}

int RightHandSide::solve_pose(double t, const Vec3& q, Configuration& c) {
  // The pose is a function of q and the accepted history alone, so the same q (bit for bit)
  // since the last accepted step has the solution found last: ERKStep evaluates f at a step's
  // end (the Hermite interpolant's derivative) just before that state's accept, and an output
  // row at the accepted state comes just before the next step's first stage.
  if (last_solve_.valid && std::memcmp(last_solve_.q.data(), q.data(), sizeof(double) * 3) == 0) {
    c = last_solve_.c;
    return 0;
  }
  const Pose guess = p_a_ + prediction_ * (q - q_a_);
  const Elbows e = elbows(m_, q);  // shared by the Newton solve and the configuration
  const NewtonResult fk = forward_kinematics_newton(m_, e, guess);
  newton_iterations_ += fk.iterations;
  if (!fk.converged) {
    refuse(t, "direct kinematics did not converge", q, guess);
    return 1;
  }
  c = fk.directions_at_p ? configuration(m_, e, q, fk.p, fk.u_Phi) : configuration(m_, e, q, fk.p);
  const double det = type2_measure(m_, c);
  if (std::abs(det) < kSingularDeterminant) {
    refuse(t, "type II singularity", q, fk.p);
    return 1;
  }
  const double off = pose_distance(m_, fk.p - guess);
  if (det * det_sign_a_ < 0.0 ||
      off > kBranchJumpRatio * pose_distance(m_, guess - p_a_) + kBranchJumpFloor) {
    refuse(t, "assembly mode lost", q, fk.p);
    return 1;
  }
  last_solve_ = {true, q, c};
  return 0;
}

int RightHandSide::pose(double t, const Vec3& q, Pose& p) {
  Configuration c;
  const int r = solve_pose(t, q, c);
  if (r == 0) p = c.p;
  return r;
}

int RightHandSide::accept(double t, const double* y) {
  const Vec3 q(y[0], y[1], y[2]);
  Configuration c;
  const int r = solve_pose(t, q, c);
  if (r != 0) return r;
  set_accepted(t, q, c);
  refusal_.why.clear();
  return decide_hold(t, y, c) ? 0 : -1;
}

bool RightHandSide::decide_hold(double t, const double* y) {
  if (!continuous_integral_ || !law_.anti_windup()) return true;
  Configuration c;
  return solve_pose(t, Vec3(y[0], y[1], y[2]), c) == 0 && decide_hold(t, y, c);
}

bool RightHandSide::decide_hold(double t, const double* y, const Configuration& c) {
  if (!continuous_integral_ || !law_.anti_windup()) return true;
  ControlOutput out;
  if (!control(t, c.q, Vec3(y[3], y[4], y[5]), c.p, Vec3(y[6], y[7], y[8]), out, &c)) return false;
  hold_ = out.windup;
  return true;
}

const JointReference& RightHandSide::reference(double t) {
  if (!(t == t_ref_)) {
    joint_reference(model_, trajectory_.at(t), law_.needs_acceleration(), ref_);
    t_ref_ = t;
  }
  return ref_;
}

bool RightHandSide::control(double t, const Vec3& q, const Vec3& dq, const Pose& p, const Vec3& z,
                            ControlOutput& out, const Configuration* c) {
  const JointReference& ref = reference(t);
  if (ref.unreachable_leg >= 0) {
    // The trajectory was checked on a grid before the run; between its points (or for a
    // model that differs from the plant) the desired pose can still leave the workspace.
    static const char* const kWhy[3] = {"leg 1 cannot reach the desired pose",
                                        "leg 2 cannot reach the desired pose",
                                        "leg 3 cannot reach the desired pose"};
    refuse(t, kWhy[ref.unreachable_leg], q, p);
    return false;
  }
  ControlContext ctx{ref, z};
  if (law_.needs_configuration()) {
    // M^(q), h^(q, dq), G^(q) at the q the controller sees (the measured one under sensing):
    // the plant's configuration when it is the model's, else the model's own direct
    // kinematics from the actual pose.
    if (c && same_geometry_ && c->q == q) {
      ctx.at_q = c;
    } else {
      const Manipulator& mm = law_.model();
      const Elbows e = elbows(mm, q);
      const NewtonResult fk = forward_kinematics_newton(mm, e, p);
      if (!fk.converged) {
        refuse(t, "the controller's model does not assemble at the joints it sees", q, p);
        return false;
      }
      model_at_q_ = configuration(mm, e, q, fk.p);
      ctx.at_q = &model_at_q_;
    }
  }
  law_.evaluate(t, q, dq, ctx, continuous_integral_ ? &hold_ : nullptr, out);
  return true;
}

void RightHandSide::hold(const ControlOutput& sample) {
  holding_ = true;
  held_ = sample;
}

int RightHandSide::evaluate(double t, const double* y, double* ydot) {
  ++evaluations_;
  const Vec3 q(y[0], y[1], y[2]), dq(y[3], y[4], y[5]);
  const Vec3 z = continuous_integral_ ? Vec3(y[6], y[7], y[8]) : Vec3::Zero();
  if (!q.allFinite() || !dq.allFinite() || !z.allFinite()) {
    refuse(t, "the state is not finite", q, p_a_);
    return -1;
  }
  Configuration c;
  const int r = solve_pose(t, q, c);
  if (r != 0) return r;
  Vec3 tau;
  if (holding_) {
    tau = held_.tau;
  } else {
    ControlOutput out;
    if (!control(t, q, dq, c.p, z, out, &c)) return -1;
    tau = out.tau;
    if (continuous_integral_)
      for (int i = 0; i < 3; ++i) ydot[6 + i] = out.dz(i);
  }
  const Vec3 ddq = direct_dynamics(m_, dynamics_terms(m_, c, dq), dq, tau);
  for (int i = 0; i < 3; ++i) {
    ydot[i] = dq(i);
    ydot[3 + i] = ddq(i);
  }
  return 0;
}

}  // namespace rrr
