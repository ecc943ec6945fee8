// SPDX-License-Identifier: BSD-3-Clause
// `fis export --format c` of a gain schedule (model.md 5c `fis_pid`): its FIS's outputs by
// name, compiled with strict flags, return rrr-sim's evaluation of that FIS bit for bit, and
// the header says what the outputs are (the gains they enter), how each input is scaled (S_i
// for a FIS reading the integral) and which defuzzification runs.
#include <filesystem>
#include <fstream>
#include <random>

#include "rrr/app/assembly.hpp"
#include "rrr/io/c_export.hpp"
#include "rrr/io/config.hpp"
#include "rrr/io/fis_import.hpp"
#include "support.hpp"
#include "support/compiled_c.hpp"

namespace fs = std::filesystem;
using namespace rrr;
using namespace rrr::test;

namespace {

const std::string kData = std::string(RRR_SOURCE_DIR) + "/tests/data/fis/";

std::string scratch(const std::string& name) {
  const std::string d = scratch_path("cschedule", name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

}  // namespace

TEST_CASE("The C export of a fis_pid is its schedule's FIS, named outputs, bit for bit",
          "[c_export][fis_pid]") {
  const std::string dir = scratch("sched");
  std::ofstream(dir + "/c.yaml")
      << "controllers:\n  - {name: sched, type: fis_pid, file: " << kData
      << "gains_mamdani.fis, schedule: {kp: dKp, ki: dKi, kd: dKd}, schedule_gains: {kd: 0.5},"
         " kp: 10, ki: 2, kd: 1, scaling: {se: 4, sce: 0.25}, torque_limit: 3}\n";
  const Outcome ex = rrr_sim("fis export " + dir + "/c.yaml --format c -o " + dir + "/sched.c");
  INFO(ex.err);
  REQUIRE(ex.status == 0);
  const std::string h = slurp(dir + "/sched.h");
  CHECK_THAT(h,
             Catch::Contains("enum { sched_OUT_dKp = 0, sched_OUT_dKi = 1, sched_OUT_dKd = 2 }"));
  CHECK_THAT(h, Catch::Contains("u[0] dKp, u[1] dKi, u[2] dKd"));
  CHECK_THAT(h, Catch::Contains("K_P,eff = 10.0 + 1.0 u[0], K_I,eff = 2.0 + 1.0 u[1], "
                                "K_D,eff = 1.0 + 0.5 u[2]"));
  CHECK_THAT(h, Catch::Contains("e_hat ('e') = S_e e, S_e = 4.0 1/rad; de_hat ('de') = S_ce de, "
                                "S_ce = 0.25 s/rad"));
  CHECK_THAT(h, Catch::Contains("torque limit 3.0 N m"));

  const CompiledC c(dir, "sched");
  CHECK(!c.symbol("sched_tau"));  // the PID and its integral are the caller's
  using Fn = void (*)(const double*, double*);
  const auto outputs = reinterpret_cast<Fn>(c.symbol("sched_outputs"));
  REQUIRE(outputs);
  // rrr-sim's evaluation of the schedule's FIS, as the fis_pid runs it.
  const Config config = load_config_file(dir + "/c.yaml", {});
  const InferenceSystem f = make_inference_system(config.controllers[0]);
  REQUIRE(f.output_count() == 3);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> X(-1.3, 1.3);  // beyond the ranges: clamped
  int differ = 0, varied = 0;
  double first[3] = {0, 0, 0};
  for (int k = 0; k < 3000; ++k) {
    const double x[2] = {X(rng), X(rng)};
    double ours[3], theirs[3];
    f.evaluate(x, ours);
    outputs(x, theirs);
    for (int o = 0; o < 3; ++o) {
      differ += !(ours[o] == theirs[o]);
      if (k == 0) first[o] = ours[o];
      varied += ours[o] != first[o];
    }
  }
  CHECK(differ == 0);
  CHECK(varied > 3000);  // the outputs move over the inputs: the comparison means something
}

TEST_CASE("The C header names each input's signal and factor and the defuzzification once",
          "[c_export]") {
  // A three-input FIS reading [error, rate, integral]: S_i is in the header with S_e, S_ce.
  const InferenceSystem three(read_fis_file(kData + "linear_pid3.fis", ""),
                              {CentroidRule::Discrete, 101});
  FuzzyScaling s;
  s.se = 2, s.sce = 0.5, s.si = 4, s.su = 10;
  const CController c3 = c_controller(three, {s, 0.0, FisInputs::defaults(3)}, "pid3");
  CHECK_THAT(c3.header, Catch::Contains("x1 ('x1') = S_e e, S_e = 2.0 1/rad; x2 ('x2') = S_ce "
                                        "de, S_ce = 0.5 s/rad; x3 ('x3') = S_i z, S_i = 4.0 "
                                        "1/(rad s), z the integral of e"));
  CHECK_THAT(c3.header, Catch::Contains("System: Sugeno, weighted average."));
  CHECK_THAT(c3.header, Catch::Contains("No torque entry"));
  // The inputs in another order: each named by its own signal.
  FisInputs order = FisInputs::defaults(3);
  order.signal = {FisSignal::Integral, FisSignal::Error, FisSignal::Rate};
  CHECK_THAT(c_controller(three, {s, 0.0, order}, "pid3").header,
             Catch::Contains("x1 ('x1') = S_i z, S_i = 4.0"));

  // A Mamdani system's defuzzification said once, exact or sampled.
  const InferenceSystem::Description mamdani = read_fis_file(kData + "mamdani_sets.fis", "");
  const CController sampled =
      c_controller(InferenceSystem(mamdani, {CentroidRule::Discrete, 101}), {}, 1.5, "ctl");
  CHECK_THAT(sampled.header, Catch::Contains(", centroid on 101 samples of the output range "
                                             "(matlab's rule)."));
  CHECK_THAT(sampled.header, Catch::Contains("tau = S_u u, S_u = 2.0 N m, u the first output; "
                                             "torque limit 1.5 N m."));
  CHECK_THAT(sampled.header, Catch::Contains("ctl_tau(e, de) is that controller."));
  const CController exact = c_controller(
      InferenceSystem(read_fis_file(kData + "gains_mamdani.fis", ""), {}), {}, 0.0, "gains");
  CHECK_THAT(exact.header, Catch::Contains("System: Mamdani, AND min, implication min, "
                                           "aggregation max, exact centroid."));
  for (const CController* c : {&c3, &sampled, &exact})
    CHECK_THAT(c->header, !Catch::Contains("centroid centroid"));
}
