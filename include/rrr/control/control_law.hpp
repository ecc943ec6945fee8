// SPDX-License-Identifier: BSD-3-Clause
// The control law of the three actuators (model.md 5 and 5c): it forms the errors, asks each
// actuator's controller for its feedback, adds the integral term (K_I z, or C_0 v of the
// parallel fuzzy PID) and the model-based terms (computed torque, gravity compensation or the
// inverse-dynamics feedforward, from the controller's own model), clamps the total to the
// torque limit and decides the anti-windup hold. The simulator calls only evaluate.
#pragma once

#include <array>
#include <memory>

#include "rrr/control/controllers.hpp"
#include "rrr/control/reference.hpp"
#include "rrr/model/manipulator.hpp"

namespace rrr {

/// Everything a control law reports for one evaluation.
struct ControlOutput {
  Vec3 tau = Vec3::Zero();  ///< applied (after the torque limit)
  Vec3 e = Vec3::Zero();
  Vec3 de = Vec3::Zero();
  std::array<FuzzyTrace, 3> fuzzy;
  Vec3 z = Vec3::Zero();         ///< the integral state this torque used (z, or v under c0)
  Vec3 dz = Vec3::Zero();        ///< its rate: the integrand, 0 where anti-windup holds it
  std::array<bool, 3> windup{};  ///< the hold test at this evaluation (model.md 5c)
};

/// The integral term of model.md 5c: what is integrated and its gain.
struct IntegralTerm {
  enum class Integrand {
    None,         ///< no integral state at all
    Error,        ///< dz/dt = e, term K_I z (pid; fuzzy PD + I)
    FuzzyOutput,  ///< dv/dt = U (the FIS's output u_hat), term C_0 v (parallel fuzzy PID)
    FisInput,     ///< dz/dt = e, no term: a FIS input reads z (model.md 5c `inputs`)
    Scheduled     ///< dw/dt = K_I,eff e, term w (fis_pid: the integral after the gain)
  };
  Integrand integrand = Integrand::None;
  double gain = 0.0;        ///< K_I [N m/(rad s)] or C_0 [N m/s]
  bool anti_windup = true;  ///< conditional integration under a torque limit
};

/// The model-based part of a law (model.md 5c); hats are the controller's own model.
enum class ModelTerm {
  None,
  ComputedTorque,  ///< tau = M^(q) (ddq_d + feedback) + h^(q, dq)
  Gravity,         ///< tau = feedback + G^(q)
  Feedforward      ///< tau = feedback + M^(q_d) ddq_d + h^(q_d, dq_d)
};

/// What the law is given at one evaluation besides (t, q, dq): the desired motion, the
/// integral state, and (for computed torque and gravity) the model's configuration at q.
struct ControlContext {
  const JointReference& ref;
  Vec3 z = Vec3::Zero();
  const Configuration* at_q = nullptr;
};

class ControlLaw {
 public:
  /// torque_limit <= 0 means none.
  ControlLaw(std::array<std::unique_ptr<ActuatorController>, 3> axes, double torque_limit);

  /// Adds the integral term (Integrand::None: none).
  void set_integral(const IntegralTerm& term) { integral_ = term; }
  /// Adds a model-based term from `model`, the controller's own model of the manipulator.
  void set_model_term(ModelTerm term, const Manipulator& model);

  /// The law at (t, q, dq) with the desired motion, integral state and configuration of ctx.
  /// hold: the anti-windup hold of each integral (continuous control: decided at the start
  /// of the step); null decides it from this evaluation (sampled control). Allocates nothing.
  ControlOutput evaluate(double t, const Vec3& q, const Vec3& dq, const ControlContext& ctx,
                         const std::array<bool, 3>* hold = nullptr) const {
    ControlOutput out;
    evaluate(t, q, dq, ctx, hold, out);
    return out;
  }
  /// The same into out (every field written): the right-hand side's, without a copy.
  void evaluate(double t, const Vec3& q, const Vec3& dq, const ControlContext& ctx,
                const std::array<bool, 3>* hold, ControlOutput& out) const;
  /// The feedback alone from the desired joints (no integral state, no model terms): the
  /// surface of a controller, for tests and exports.
  ControlOutput evaluate(double t, const Vec3& q, const Vec3& dq, const Vec3& q_d,
                         const Vec3& dq_d) const;

  bool has_integral() const { return integral_.integrand != IntegralTerm::Integrand::None; }
  /// The integral state's letter in the files: w for the integral after the gain (fis_pid),
  /// z otherwise.
  char integral_symbol() const {
    return integral_.integrand == IntegralTerm::Integrand::Scheduled ? 'w' : 'z';
  }
  /// Whether the hold can ever act: an integral, clamping, and a torque limit or a FIS
  /// input that reads the integral (held at the edge of its range).
  bool anti_windup() const {
    return has_integral() && integral_.anti_windup &&
           (torque_limit_ > 0.0 || integral_.integrand == IntegralTerm::Integrand::FisInput);
  }
  ModelTerm model_term() const { return model_term_; }
  /// Whether evaluate needs the model's configuration at q (ControlContext::at_q).
  bool needs_configuration() const {
    return model_term_ == ModelTerm::ComputedTorque || model_term_ == ModelTerm::Gravity;
  }
  /// Whether evaluate needs ddq_d in the reference.
  bool needs_acceleration() const {
    return model_term_ == ModelTerm::ComputedTorque || model_term_ == ModelTerm::Feedforward;
  }
  /// The controller's model (meaningful when model_term() is not None).
  const Manipulator& model() const { return model_; }

 private:
  std::array<std::unique_ptr<ActuatorController>, 3> axes_;
  double torque_limit_;
  IntegralTerm integral_;
  ModelTerm model_term_ = ModelTerm::None;
  Manipulator model_;
};

/// The control law of one fuzzy system on every actuator (each its own FuzzyController).
ControlLaw fuzzy_control_law(FuzzyScaling scaling, const InferenceSystem& fis, double torque_limit);

}  // namespace rrr
