// SPDX-License-Identifier: BSD-3-Clause
// The hot path allocates nothing: a replaced global operator new counts the allocations made
// while the right-hand side, the controllers and a whole simulation run.
#include <atomic>
#include <chrono>
#include <cstdlib>
#include <new>
#include <thread>
#include <vector>

#include "rrr/app/assembly.hpp"
#include "rrr/io/config.hpp"
#include "rrr/io/fis_import.hpp"
#include "rrr/model/dynamics.hpp"
#include "rrr/sim/right_hand_side.hpp"
#include "rrr/tuning/threaded_evaluator.hpp"
#include "support.hpp"

namespace {
std::atomic<long> g_allocations{0};
thread_local long t_allocations = 0;  ///< this thread's alone
}  // namespace

// AddressSanitizer brings its own operator new and checks that allocations and releases
// pair up; there the counting replacement stays out and the tests below say so.
#if defined(__SANITIZE_ADDRESS__)
#define RRR_COUNTING_NEW 0
#else
#define RRR_COUNTING_NEW 1
void* operator new(std::size_t n) {
  ++g_allocations;
  ++t_allocations;
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n) {
  return operator new(n);
}
void operator delete(void* p) noexcept {
  std::free(p);
}
void operator delete(void* p, std::size_t) noexcept {
  std::free(p);
}
void operator delete[](void* p) noexcept {
  std::free(p);
}
void operator delete[](void* p, std::size_t) noexcept {
  std::free(p);
}
#endif

using namespace rrr;

namespace {
/// Deletes what it is given, out of the optimiser's sight.
void benchmark_sink(std::vector<int>* v) {
  static std::vector<int>* volatile keep = nullptr;
  keep = v;
  delete keep;
}

/// Allocations made by f.
template <typename F>
long allocations_of(F&& f) {
  const long before = g_allocations;
  f();
  return g_allocations - before;
}

/// Allocations of one simulation of the default config's fuzzy PD, `duration` long, with the
/// `--set` assignments `sets`, keeping no samples (kept samples grow with the run by design).
long simulation_allocations(double duration, std::vector<std::string> sets) {
  sets.push_back("trajectory.duration=" + std::to_string(duration));
  Config c = load_default_config(sets);
  c.simulation.keep_samples = false;
  const auto trajectory = make_trajectory(c.trajectory);
  const ControlLaw law = make_control_law(c.controllers[1]);
  return allocations_of([&] {
    const SimulationResult r = simulate(c.manipulator, *trajectory, law, c.simulation);
    REQUIRE(r.complete);
  });
}
}  // namespace

TEST_CASE("The right-hand side and the controllers allocate nothing", "[allocation]") {
  if (!RRR_COUNTING_NEW) {
    WARN("sanitizer build: allocations are counted in the plain build only");
    return;
  }
  // The counter sees allocations (else this test could not fail).
  REQUIRE(allocations_of([] { benchmark_sink(new std::vector<int>(10)); }) == 2);
  const Config c = load_default_config({});
  const auto trajectory = make_trajectory(c.trajectory);
  std::vector<ControllerConfig> controllers = c.controllers;
  // Imported controllers (model.md 6b): Mamdani with every set type, Sugeno, a chosen output.
  const std::string data = std::string(RRR_SOURCE_DIR) + "/tests/data/fis/";
  for (const auto& [file, output] : std::vector<std::pair<std::string, std::string>>{
           {"mamdani_sets.fis", ""}, {"sugeno_linear.fis", ""}, {"two_outputs.fll", "u"}}) {
    ControllerConfig k;
    k.name = file + " " + output;
    k.type = ControllerType::Fis;
    k.fis =
        std::make_shared<const InferenceSystem::Description>(read_fis_file(data + file, output));
    controllers.push_back(k);
  }
  // The integral and model-based laws (model.md 5c), each model-based one with a wrong model;
  // the PIDs' integral is continuous (three more ODE states), with and without the hold; a
  // three-input FIS reading the integral (Mamdani, with NOT, OR and weighted rules) and a
  // gain schedule (its FIS's three outputs on the PID's gains).
  const Config terms =
      load_default_config({"controllers=[{name: pid, type: pid, ki: 5, torque_limit: 1},"
                           " {name: pid_free, type: pid, ki: 5},"
                           " {name: fis3, type: fis, file: " +
                           data +
                           "three_inputs.fis,"
                           " torque_limit: 1, scaling: {se: 10, sce: 1, si: 20, su: 2}},"
                           " {name: sched, type: fis_pid, file: " +
                           data +
                           "gains_const.fis,"
                           " schedule: {kp: dKp, ki: dKi, kd: dKd}, kp: 10, ki: 2, kd: 1,"
                           " torque_limit: 1},"
                           " {name: ct, type: computed_torque, model: {platform: {mass: 0.6}}},"
                           " {name: pdg, type: pd_gravity, model: {gravity: [0, -9.81]}},"
                           " {name: ff, type: fuzzy_pd, c0: 3, feedforward: inverse_dynamics,"
                           " model: {platform: {mass: 0.6}}}]"});
  controllers.insert(controllers.end(), terms.controllers.begin(), terms.controllers.end());
  for (const ControllerConfig& k : controllers) {
    const ControlLaw law = make_control_law(k, c.manipulator);
    INFO(k.name);
    // The integral laws run with z as ODE states (y[6..8] read and written).
    for (const char* name : {"pid", "pid_free", "fis3", "sched"})
      if (k.name == name) REQUIRE(law.has_integral());
    const InitialState x0 = rest_at_start(c.manipulator, *trajectory);
    RightHandSide f(c.manipulator, c.manipulator, *trajectory, law, x0.q, x0.p);
    double y[9] = {x0.q(0), x0.q(1), x0.q(2), 0.01, -0.02, 0.015, 1e-3, -1e-3, 2e-3}, ydot[9];
    const long n = allocations_of([&] {
      for (int i = 0; i < 1000; ++i) {
        REQUIRE(f.evaluate(0.3 + 1e-4 * i, y, ydot) == 0);
        y[0] += 1e-6;
      }
    });
    CHECK(n == 0);
  }
}

TEST_CASE("A simulation's allocations do not grow with its length", "[allocation]") {
  if (!RRR_COUNTING_NEW) {
    WARN("sanitizer build: allocations are counted in the plain build only");
    return;
  }
  // Set-up (SUNDIALS' memory, the integrator) allocates; the steps must not. Without kept
  // samples, a run 4 times longer makes exactly as many allocations.
  for (const char* integrator : {"rkf45", "cvode-bdf", "rk4"}) {
    const std::vector<std::string> sets = {std::string("simulation.integrator=") + integrator};
    INFO(integrator);
    CHECK(simulation_allocations(0.5, sets) == simulation_allocations(2.0, sets));
  }
}

TEST_CASE("Sensing and the delay line allocate nothing", "[allocation][sensing]") {
  if (!RRR_COUNTING_NEW) {
    WARN("sanitizer build: allocations are counted in the plain build only");
    return;
  }
  SensingSettings s;
  s.present = true;
  s.encoder_counts = 4096;
  s.angle_noise = 1e-4;
  s.velocity = SensingSettings::Rate::Difference;
  s.rate_cutoff = 20.0;
  s.delay_samples = kMaxDelaySamples;
  Sensing sensing(s, 1e-3);
  ControlOutput out;
  double applied = 0.0;
  const long n = allocations_of([&] {
    for (long k = 0; k < 1000; ++k) {
      const Measurement m = sensing.measure(k, Vec3::Constant(1e-3 * k), Vec3::Zero());
      out.tau = m.q_m;
      applied += sensing.delay(out).tau(0);
    }
  });
  CHECK(n == 0);
  CHECK(applied > 0.0);  // the loop's work was used (and the line did deliver)
  // A sampled run with sensing: its allocations do not grow with its length either.
  const std::vector<std::string> sets = {"simulation.control_dt=1e-3",
                                         "sensing.encoder_counts=4096",
                                         "sensing.velocity=difference", "sensing.delay_samples=1"};
  CHECK(simulation_allocations(0.5, sets) == simulation_allocations(2.0, sets));
}

namespace {
/// What a worker thread allocated from the throw of its candidate's exception to its end (the
/// evaluator's handler), stored when the thread's own copy is destroyed at its exit.
std::atomic<long> g_after_throw{-1};
struct AfterThrow {
  long at_throw = -1;
  ~AfterThrow() {
    if (at_throw >= 0) g_after_throw = t_allocations - at_throw;
  }
};
thread_local AfterThrow t_after_throw;
/// Thrown without allocating (its object is the runtime's, not operator new's).
struct Fault {};
}  // namespace

TEST_CASE("A worker thread's exception handler allocates nothing", "[allocation][tuning]") {
  if (!RRR_COUNTING_NEW) {
    WARN("sanitizer build: allocations are counted in the plain build only");
    return;
  }
  // The calling thread takes candidates slowly, the other thread throws on its first one: the
  // handler that keeps the exception runs on the worker (a bad_alloc thrown there would end
  // the process).
  const std::thread::id caller = std::this_thread::get_id();
  ThreadedEvaluator ev(
      [caller](const ga::Genes& x) -> ga::Evaluation {
        if (std::this_thread::get_id() == caller) {
          std::this_thread::sleep_for(std::chrono::milliseconds(5));
          return {x[0], 0.0};
        }
        t_after_throw.at_throw = t_allocations;
        throw Fault{};
      },
      2);
  std::vector<ga::Genes> xs;  // four genes, as the tune's: their text is longer than a string
  for (int k = 0; k < 8; ++k) xs.push_back({double(k), 0.25, 0.5, 0.75});  // holds inline
  g_after_throw = -1;
  REQUIRE_THROWS_WITH(ev.evaluate(xs), Catch::Contains("an unknown exception"));
  CHECK(g_after_throw == 0);
}
