// SPDX-License-Identifier: BSD-3-Clause
// The actuators' control laws (model.md section 5): one ActuatorController per actuator, combined
// by a ControlLaw (control_law.hpp).
#pragma once

#include <memory>
#include <vector>

#include "rrr/control/fis.hpp"
#include "rrr/model/enum_names.hpp"
#include "rrr/model/types.hpp"

namespace rrr {

/// What one actuator's controller sees: time [s], error e = wrap(q_d - q) [rad], its rate
/// de = dq_d - dq [rad/s] and its integral z [rad s] (0 without an integral, model.md 5c).
struct ActuatorSignal {
  double t = 0.0, e = 0.0, de = 0.0, z = 0.0;
};

/// The normalised signals of a fuzzy controller (zero for other controllers and for the
/// signals it does not read), and what the control law needs of it for the integral.
struct FuzzyTrace {
  double e_hat = 0.0, de_hat = 0.0, z_hat = 0.0, u_hat = 0.0;
  /// fis_pid: the scheduled gains K_P,eff, K_I,eff, K_D,eff (model.md 5c; dw/dt = K_I,eff e).
  double kp_eff = 0.0, ki_eff = 0.0, kd_eff = 0.0;
  /// A FIS's integral input sits at the edge of its range and e pushes it further out: the
  /// integral is held ("Round-4 decisions").
  bool integral_at_edge = false;
};

class ActuatorController {
 public:
  virtual ~ActuatorController() = default;
  /// Torque [N m]; a fuzzy controller also fills trace. Allocates nothing.
  virtual double torque(const ActuatorSignal& s, FuzzyTrace& trace) const = 0;
};

/// tau = K_P e + K_D de (paper Eq. 14).
class PdController final : public ActuatorController {
 public:
  PdController(double kp, double kd) : kp_(kp), kd_(kd) {}
  double torque(const ActuatorSignal& s, FuzzyTrace&) const override {
    return kp_ * s.e + kd_ * s.de;
  }

 private:
  double kp_, kd_;
};

/// Scaling factors of a fuzzy controller, by signal (model.md 5c): S_e scales the error,
/// S_ce its rate, S_i its integral, wherever they stand among the FIS's inputs.
struct FuzzyScaling {
  double se = 10.0;  ///< S_e [1/rad]
  double sce = 1.0;  ///< S_ce [s/rad]
  double su = 2.0;   ///< S_u [N m]
  double si = 1.0;   ///< S_i [1/(rad s)], used only by a FIS that reads the integral
};

/// What a FIS input reads (model.md 5c `inputs`).
enum class FisSignal { Error, Rate, Integral };
template <>
struct EnumNames<FisSignal> {
  static constexpr std::array<std::pair<FisSignal, const char*>, 3> table{
      {{FisSignal::Error, "error"}, {FisSignal::Rate, "rate"}, {FisSignal::Integral, "integral"}}};
};

/// The signals of a FIS's inputs in order (count 1 to 3).
struct FisInputs {
  std::array<FisSignal, kMaxFuzzyInputs> signal{FisSignal::Error, FisSignal::Rate,
                                                FisSignal::Integral};
  int count = 2;
  /// The defaults by count: [error], [error, rate], [error, rate, integral].
  static FisInputs defaults(int count) {
    FisInputs in;
    in.count = count;
    return in;
  }
  bool reads(FisSignal s) const {
    for (int j = 0; j < count; ++j)
      if (signal[size_t(j)] == s) return true;
    return false;
  }
};

/// The scaled, clamped inputs of a FIS (model.md 5c): input j is S(signal_j) signal_j clamped
/// to input j's range; fills trace's e_hat, de_hat, z_hat and the integral's edge test.
void fis_input_values(const FuzzyScaling& scaling, const FisInputs& inputs,
                      const InferenceSystem& fis, const ActuatorSignal& s, double* x,
                      FuzzyTrace& trace);

/// A fuzzy controller in direct-action form, the paper's fuzzy PD or an imported system
/// (model.md 5, 5c, 6b): its inputs as fis_input_values gives them, tau = S_u u(x), u the
/// system's first output.
class FuzzyController final : public ActuatorController {
 public:
  FuzzyController(FuzzyScaling scaling, InferenceSystem fis, FisInputs inputs = {})
      : scaling_(scaling), fis_(std::move(fis)), inputs_(inputs) {}
  double torque(const ActuatorSignal& s, FuzzyTrace& trace) const override;

 private:
  FuzzyScaling scaling_;
  InferenceSystem fis_;
  FisInputs inputs_;
};

/// tau = offset + amplitude sin(2 pi frequency t + phase), frequency in Hz.
class SineTorque final : public ActuatorController {
 public:
  SineTorque(double offset, double amplitude, double frequency, double phase)
      : offset_(offset), amplitude_(amplitude), frequency_(frequency), phase_(phase) {}
  double torque(const ActuatorSignal& s, FuzzyTrace&) const override;

 private:
  double offset_, amplitude_, frequency_, phase_;
};

/// A torque table (t, tau) interpolated linearly, held before its first and after its last row.
class TabulatedTorque final : public ActuatorController {
 public:
  TabulatedTorque(std::vector<double> t, std::vector<double> tau)
      : t_(std::move(t)), tau_(std::move(tau)) {}
  double torque(const ActuatorSignal& s, FuzzyTrace&) const override;

 private:
  std::vector<double> t_, tau_;
};

}  // namespace rrr
