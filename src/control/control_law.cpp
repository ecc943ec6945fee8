// SPDX-License-Identifier: BSD-3-Clause
#include "rrr/control/control_law.hpp"

#include <algorithm>
#include <stdexcept>

#include "rrr/model/dynamics.hpp"

namespace rrr {

namespace {

/// The total torque of model.md 5c from the feedback (and integral) part fb.
Vec3 with_model_term(ModelTerm term, const Manipulator& model, const Vec3& fb, const Vec3& dq,
                     const ControlContext& ctx) {
  switch (term) {
    case ModelTerm::None:
      return fb;
    case ModelTerm::ComputedTorque:
      // M^(q) (ddq_d + K_D de + K_P e) + h^(q, dq): h^ holds C^ dq, G^ and the friction.
      return inverse_dynamics(model, dynamics_terms(model, *ctx.at_q, dq), dq, ctx.ref.ddq_d + fb);
    case ModelTerm::Gravity:
      return fb + gravity_torques(model, *ctx.at_q);  // G^(q) = h^(q, 0)
    case ModelTerm::Feedforward:
      // The desired motion's inverse dynamics: no measurement in it.
      return fb + inverse_dynamics(model, dynamics_terms(model, ctx.ref.c_d, ctx.ref.dq_d),
                                   ctx.ref.dq_d, ctx.ref.ddq_d);
  }
  return fb;
}

double sign(double x) {
  return double(x > 0.0) - double(x < 0.0);
}

}  // namespace

ControlLaw::ControlLaw(std::array<std::unique_ptr<ActuatorController>, 3> axes, double torque_limit)
    : axes_(std::move(axes)), torque_limit_(torque_limit) {}

void ControlLaw::set_model_term(ModelTerm term, const Manipulator& model) {
  model_term_ = term;
  model_ = model;
}

void ControlLaw::evaluate(double t, const Vec3& q, const Vec3& dq, const ControlContext& ctx,
                          const std::array<bool, 3>* hold, ControlOutput& out) const {
  out.z = ctx.z;
  // Each actuator's feedback from its signals (model.md 5, 5c); the controllers fill the traces.
  Vec3 fb;
  for (int i = 0; i < 3; ++i) {
    const ActuatorSignal s{t, wrap_angle(ctx.ref.q_d(i) - q(i)), ctx.ref.dq_d(i) - dq(i), ctx.z(i)};
    out.e(i) = s.e;
    out.de(i) = s.de;
    out.fuzzy[size_t(i)] = FuzzyTrace{};
    fb(i) = axes_[size_t(i)]->torque(s, out.fuzzy[size_t(i)]);
  }
  if (integral_.integrand == IntegralTerm::Integrand::None && model_term_ == ModelTerm::None) {
    // Feedback alone (the paper's controllers): only the torque limit, nothing to integrate.
    for (int i = 0; i < 3; ++i) {
      out.tau(i) = torque_limit_ > 0.0 ? std::clamp(fb(i), -torque_limit_, torque_limit_) : fb(i);
      out.windup[size_t(i)] = false;  // no integral: a FIS cannot read one
      out.dz(i) = 0.0;
    }
    return;
  }
  // integrand: dz/dt; push: the integral term's sign of growth, for the hold test.
  Vec3 integrand = Vec3::Zero(), push = Vec3::Zero();
  for (int i = 0; i < 3; ++i) {
    const double e = out.e(i);
    const FuzzyTrace& trace = out.fuzzy[size_t(i)];
    switch (integral_.integrand) {
      case IntegralTerm::Integrand::None:
        break;
      case IntegralTerm::Integrand::Error:
        integrand(i) = e;
        push(i) = integral_.gain * e;
        fb(i) += integral_.gain * ctx.z(i);
        break;
      case IntegralTerm::Integrand::FuzzyOutput:
        integrand(i) = trace.u_hat;
        push(i) = integral_.gain * trace.u_hat;
        fb(i) += integral_.gain * ctx.z(i);
        break;
      case IntegralTerm::Integrand::FisInput:
        integrand(i) = e;
        push(i) = e;  // "Round-4 decisions": sign(e_i) for a FIS's integral input
        break;
      case IntegralTerm::Integrand::Scheduled:
        integrand(i) = trace.ki_eff * e;
        push(i) = integrand(i);
        fb(i) += ctx.z(i);  // w, the integral of K_I,eff e
        break;
    }
  }
  const Vec3 tau_u =
      model_term_ == ModelTerm::None ? fb : with_model_term(model_term_, model_, fb, dq, ctx);
  for (int i = 0; i < 3; ++i) {
    double tau = tau_u(i);
    out.windup[size_t(i)] = false;
    if (torque_limit_ > 0.0) {
      tau = std::clamp(tau, -torque_limit_, torque_limit_);
      // Conditional integration: the integral would push the saturated torque further out.
      out.windup[size_t(i)] = std::abs(tau_u(i)) > torque_limit_ && sign(tau_u(i)) == sign(push(i));
    }
    out.windup[size_t(i)] = out.windup[size_t(i)] || out.fuzzy[size_t(i)].integral_at_edge;
    out.tau(i) = tau;
    const bool held = anti_windup() && (hold ? (*hold)[size_t(i)] : out.windup[size_t(i)]);
    out.dz(i) = held ? 0.0 : integrand(i);
  }
}

ControlOutput ControlLaw::evaluate(double t, const Vec3& q, const Vec3& dq, const Vec3& q_d,
                                   const Vec3& dq_d) const {
  if (model_term_ != ModelTerm::None)
    throw std::logic_error("ControlLaw: a model-based law needs the whole desired motion");
  JointReference ref;
  ref.q_d = q_d;
  ref.dq_d = dq_d;
  return evaluate(t, q, dq, ControlContext{ref});
}

ControlLaw fuzzy_control_law(FuzzyScaling scaling, const InferenceSystem& fis,
                             double torque_limit) {
  std::array<std::unique_ptr<ActuatorController>, 3> axes;
  for (auto& a : axes) a = std::make_unique<FuzzyController>(scaling, fis);
  return ControlLaw(std::move(axes), torque_limit);
}

}  // namespace rrr
