#include "rrr/sim/right_hand_side.hpp"

#include "rrr/control/reference.hpp"
#include "rrr/model/dynamics.hpp"
#include "rrr/model/forward_kinematics.hpp"

namespace rrr {

namespace {
/// Below this |det J_x| / l3 the right-hand side refuses the state (type II singularity).
constexpr double kSingularDeterminant = 1e-6;
}  // namespace

RightHandSide::RightHandSide(const Manipulator& plant, const Manipulator& model,
                             const Trajectory& trajectory, const ControlLaw& law, const Pose& warm)
    : m_(plant), model_(model), trajectory_(trajectory), law_(law), warm_(warm) {}

void RightHandSide::refuse(double t, const char* why, const Vec3& q, const Pose& p) {
  refusal_.why = why;
  refusal_.t = t;
  refusal_.q = q;
  refusal_.p = p;
}

ControlOutput RightHandSide::control(double t, const Vec3& q, const Vec3& dq) const {
  const JointReference ref = joint_reference(model_, trajectory_.at(t));
  return law_.evaluate(t, q, dq, ref.q_d, ref.dq_d);
}

void RightHandSide::hold(const ControlOutput& sample) {
  holding_ = true;
  held_ = sample;
}

int RightHandSide::evaluate(double t, const double* y, double* ydot) {
  ++evaluations_;
  const Vec3 q(y[0], y[1], y[2]), dq(y[3], y[4], y[5]);
  if (!q.allFinite() || !dq.allFinite()) {
    refuse(t, "the state is not finite", q, warm_);
    return -1;
  }
  const NewtonResult fk = forward_kinematics_newton(m_, q, warm_);
  if (!fk.converged) {
    refuse(t, "direct kinematics did not converge", q, warm_);
    return 1;
  }
  const Configuration c = configuration(m_, q, fk.p);
  if (std::abs(type2_measure(m_, c)) < kSingularDeterminant) {
    refuse(t, "type II singularity", q, fk.p);
    return 1;
  }
  warm_ = fk.p;
  const Vec3 tau = holding_ ? held_.tau : control(t, q, dq).tau;
  const Vec3 ddq = direct_dynamics(m_, dynamics_terms(m_, c, dq), dq, tau);
  for (int i = 0; i < 3; ++i) {
    ydot[i] = dq(i);
    ydot[3 + i] = ddq(i);
  }
  return 0;
}

}  // namespace rrr
