// The ODE right-hand side of the closed chain in the active coordinates, y = (q, dq):
// warm-started Newton direct kinematics, the control law (or its held sample), then
// M ddq = tau - C dq - G - b_m dq. The hot path: it allocates nothing.
#pragma once

#include <string>

#include "rrr/control/controllers.hpp"
#include "rrr/control/trajectory.hpp"
#include "rrr/model/manipulator.hpp"

namespace rrr {

class RightHandSide {
 public:
  /// plant: the mechanism simulated; model: the one the controller believes in (its desired
  /// joints come from the model's inverse kinematics; the same object when they agree).
  /// warm: the platform pose matching the initial q (the first Newton guess).
  RightHandSide(const Manipulator& plant, const Manipulator& model, const Trajectory& trajectory,
                const ControlLaw& law, const Pose& warm);

  /// SUNDIALS' contract: 0 success, 1 recoverable (Newton failed or a type II singularity:
  /// a smaller step may help), -1 unrecoverable (a non-finite state).
  int evaluate(double t, const double* y, double* ydot);
  static int callback(double t, const double* y, double* ydot, void* self) {
    return static_cast<RightHandSide*>(self)->evaluate(t, y, ydot);
  }

  /// The control law's output at (t, q, dq), from the desired motion at t.
  ControlOutput control(double t, const Vec3& q, const Vec3& dq) const;
  /// Zero-order hold: from now on tau is this sample's.
  void hold(const ControlOutput& sample);
  const ControlOutput& held() const { return held_; }

  /// The latest warm start; set_warm after an external direct-kinematics solve.
  const Pose& warm() const { return warm_; }
  void set_warm(const Pose& p) { warm_ = p; }
  long evaluations() const { return evaluations_; }

  /// The last refused state, to explain a failed run.
  struct Refusal {
    std::string why;
    double t = 0.0;
    Vec3 q = Vec3::Zero();
    Pose p = Pose::Zero();
  };
  const Refusal& last_refusal() const { return refusal_; }
  void refuse(double t, const char* why, const Vec3& q, const Pose& p);

 private:
  const Manipulator& m_;
  const Manipulator& model_;
  const Trajectory& trajectory_;
  const ControlLaw& law_;
  bool holding_ = false;
  ControlOutput held_;
  Pose warm_;
  long evaluations_ = 0;
  Refusal refusal_;
};

}  // namespace rrr
