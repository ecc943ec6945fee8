#include "rrr/sim/integrators.hpp"

#include <arkode/arkode_erkstep.h>
#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>
#include <sunnonlinsol/sunnonlinsol_fixedpoint.h>

#include <cmath>
#include <cstdlib>
#include <stdexcept>

namespace rrr {
namespace {

constexpr int kN = 6;

/// Throws on a SUNDIALS set-up failure (a broken invariant of ours, not a user error).
void check(int flag, const char* what) {
  if (flag < 0) throw std::runtime_error(std::string("SUNDIALS: ") + what + " failed");
}

/// SUNDIALS would print its errors to stderr; the simulator reports them itself, once.
void quiet(int, const char*, const char*, char*, void*) {}

/// Owns the SUNDIALS context and the state vector.
class SundialsBase : public Integrator {
 protected:
  SundialsBase(RhsFunction f, void* user, const double* y0) : f_(f), user_(user) {
    check(SUNContext_Create(nullptr, &ctx_), "SUNContext_Create");
    y_ = N_VNew_Serial(kN, ctx_);
    std::copy(y0, y0 + kN, N_VGetArrayPointer(y_));
  }
  ~SundialsBase() override {
    N_VDestroy(y_);
    SUNContext_Free(&ctx_);
  }
  static int rhs(realtype t, N_Vector y, N_Vector ydot, void* self) {
    auto* s = static_cast<SundialsBase*>(self);
    return s->f_(t, N_VGetArrayPointer(y), N_VGetArrayPointer(ydot), s->user_);
  }
  void load(const double* y) { std::copy(y, y + kN, N_VGetArrayPointer(y_)); }
  void store(double* y) const {
    const double* p = N_VGetArrayPointer(y_);
    std::copy(p, p + kN, y);
  }

  SUNContext ctx_ = nullptr;
  N_Vector y_ = nullptr;
  RhsFunction f_;
  void* user_;
};

class ErkIntegrator final : public SundialsBase {
 public:
  ErkIntegrator(const SimulationSettings& s, RhsFunction f, void* user, double t0, const double* y0)
      : SundialsBase(f, user, y0) {
    mem_ = ERKStepCreate(&SundialsBase::rhs, t0, y_, ctx_);
    if (!mem_) throw std::runtime_error("SUNDIALS: ERKStepCreate failed");
    check(ERKStepSetUserData(mem_, this), "ERKStepSetUserData");
    check(ERKStepSetErrHandlerFn(mem_, quiet, nullptr), "ERKStepSetErrHandlerFn");
    check(ERKStepSetTableNum(mem_, ARKODE_FEHLBERG_6_4_5), "ERKStepSetTableNum");
    check(ERKStepSStolerances(mem_, s.rtol, s.atol), "ERKStepSStolerances");
    check(ERKStepSetMaxStep(mem_, s.max_step), "ERKStepSetMaxStep");
    check(ERKStepSetInitStep(mem_, s.initial_step), "ERKStepSetInitStep");
    check(ERKStepSetMaxNumSteps(mem_, 1000000), "ERKStepSetMaxNumSteps");
    initial_step_ = s.initial_step;
  }
  ~ErkIntegrator() override { ERKStepFree(&mem_); }

  int advance(double t_out, double t_stop, double* y) override {
    load(y);
    check(ERKStepSetStopTime(mem_, t_stop), "ERKStepSetStopTime");
    double t = 0.0;
    const int flag = ERKStepEvolve(mem_, t_out, y_, &t, ARK_NORMAL);
    store(y);
    return flag < 0 ? flag : 0;
  }
  void restart(double t, const double* y) override {
    load(y);
    check(ERKStepReset(mem_, t, y_), "ERKStepReset");
    check(ERKStepSetInitStep(mem_, initial_step_), "ERKStepSetInitStep");
  }
  std::string describe(int code) const override {
    char* name = ERKStepGetReturnFlagName(code);
    std::string s = name ? name : "unknown";
    std::free(name);
    return s;
  }

 private:
  void* mem_ = nullptr;
  double initial_step_;
};

class CvodeIntegrator final : public SundialsBase {
 public:
  CvodeIntegrator(const SimulationSettings& s, bool bdf, RhsFunction f, void* user, double t0,
                  const double* y0)
      : SundialsBase(f, user, y0) {
    mem_ = CVodeCreate(bdf ? CV_BDF : CV_ADAMS, ctx_);
    if (!mem_) throw std::runtime_error("SUNDIALS: CVodeCreate failed");
    check(CVodeInit(mem_, &SundialsBase::rhs, t0, y_), "CVodeInit");
    check(CVodeSetUserData(mem_, this), "CVodeSetUserData");
    check(CVodeSetErrHandlerFn(mem_, quiet, nullptr), "CVodeSetErrHandlerFn");
    check(CVodeSStolerances(mem_, s.rtol, s.atol), "CVodeSStolerances");
    check(CVodeSetMaxStep(mem_, s.max_step), "CVodeSetMaxStep");
    check(CVodeSetInitStep(mem_, s.initial_step), "CVodeSetInitStep");
    check(CVodeSetMaxNumSteps(mem_, 1000000), "CVodeSetMaxNumSteps");
    if (bdf) {
      A_ = SUNDenseMatrix(kN, kN, ctx_);
      LS_ = SUNLinSol_Dense(y_, A_, ctx_);
      check(CVodeSetLinearSolver(mem_, LS_, A_), "CVodeSetLinearSolver");
    } else {
      NLS_ = SUNNonlinSol_FixedPoint(y_, 0, ctx_);
      check(CVodeSetNonlinearSolver(mem_, NLS_), "CVodeSetNonlinearSolver");
    }
  }
  ~CvodeIntegrator() override {
    CVodeFree(&mem_);
    if (LS_) SUNLinSolFree(LS_);
    if (A_) SUNMatDestroy(A_);
    if (NLS_) SUNNonlinSolFree(NLS_);
  }

  int advance(double t_out, double t_stop, double* y) override {
    load(y);
    check(CVodeSetStopTime(mem_, t_stop), "CVodeSetStopTime");
    double t = 0.0;
    const int flag = CVode(mem_, t_out, y_, &t, CV_NORMAL);
    store(y);
    return flag < 0 ? flag : 0;
  }
  void restart(double t, const double* y) override {
    load(y);
    check(CVodeReInit(mem_, t, y_), "CVodeReInit");
  }
  std::string describe(int code) const override {
    char* name = CVodeGetReturnFlagName(code);
    std::string s = name ? name : "unknown";
    std::free(name);
    return s;
  }

 private:
  void* mem_ = nullptr;
  SUNMatrix A_ = nullptr;
  SUNLinearSolver LS_ = nullptr;
  SUNNonlinearSolver NLS_ = nullptr;
};

/// Classical RK4. Each advance is split into equal steps no longer than `step`, so that output
/// and control times are hit exactly.
class Rk4Integrator final : public Integrator {
 public:
  Rk4Integrator(double step, RhsFunction f, void* user, double t0)
      : step_(step), f_(f), user_(user), t_(t0) {}

  int advance(double t_out, double, double* y) override {
    const int n = std::max(1, int(std::ceil((t_out - t_) / step_ - 1e-9)));
    const double h = (t_out - t_) / n;
    double k1[kN], k2[kN], k3[kN], k4[kN], tmp[kN];
    for (int s = 0; s < n; ++s) {
      const double t = t_ + s * h;
      if (f_(t, y, k1, user_)) return kFailure;
      for (int i = 0; i < kN; ++i) tmp[i] = y[i] + 0.5 * h * k1[i];
      if (f_(t + 0.5 * h, tmp, k2, user_)) return kFailure;
      for (int i = 0; i < kN; ++i) tmp[i] = y[i] + 0.5 * h * k2[i];
      if (f_(t + 0.5 * h, tmp, k3, user_)) return kFailure;
      for (int i = 0; i < kN; ++i) tmp[i] = y[i] + h * k3[i];
      if (f_(t + h, tmp, k4, user_)) return kFailure;
      for (int i = 0; i < kN; ++i) y[i] += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
    }
    t_ = t_out;
    return 0;
  }
  void restart(double t, const double*) override { t_ = t; }
  std::string describe(int) const override { return "right-hand side failed in a fixed step"; }

 private:
  static constexpr int kFailure = -1;
  double step_;
  RhsFunction f_;
  void* user_;
  double t_;
};

}  // namespace

std::unique_ptr<Integrator> make_integrator(const SimulationSettings& s, RhsFunction f, void* user,
                                            double t0, const double* y0) {
  switch (s.integrator) {
    case IntegratorKind::Rkf45:
      return std::make_unique<ErkIntegrator>(s, f, user, t0, y0);
    case IntegratorKind::CvodeAdams:
      return std::make_unique<CvodeIntegrator>(s, false, f, user, t0, y0);
    case IntegratorKind::CvodeBdf:
      return std::make_unique<CvodeIntegrator>(s, true, f, user, t0, y0);
    case IntegratorKind::Rk4:
      return std::make_unique<Rk4Integrator>(s.step, f, user, t0);
  }
  throw std::logic_error("unknown integrator");
}

}  // namespace rrr
