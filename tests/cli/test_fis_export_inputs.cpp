// SPDX-License-Identifier: BSD-3-Clause
// `fis export` of the fuzzy systems of model.md 5c: a three-input FIS and a gain schedule's
// FIS write every input and output in .fis and .fll and read back to the same surface (a
// .fll reads back its first output alone, as its reader documents). The C export of a
// schedule is test_c_export_schedule.cpp's.
#include <algorithm>
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "rrr/io/fis_import.hpp"
#include "support/closed_loop.hpp"
#include "support/process.hpp"

using namespace rrr;
using rrr::test::Outcome;
using rrr::test::rrr_sim;
using test::data;

namespace {

/// A config of one controller (YAML flow mapping) and its path.
std::string config(const std::string& name, const std::string& controller) {
  const std::string path = test::scratch_path("fis-export-inputs", name + ".yaml");
  std::ofstream(path) << "controllers:\n  - " << controller << "\n";
  return path;
}

/// Every output of a and b at points spread over the inputs' ranges agrees to 1e-12.
void require_same_surface(const InferenceSystem& a, const InferenceSystem& b) {
  REQUIRE(a.input_count() == b.input_count());
  REQUIRE(a.output_count() == b.output_count());
  const auto& in = a.description().inputs;
  double x[3] = {0, 0, 0}, ya[8], yb[8];
  for (int k = 0; k < 200; ++k) {
    for (int j = 0; j < a.input_count(); ++j)  // a low-discrepancy walk over the box
      x[j] = in[size_t(j)].lo +
             (in[size_t(j)].hi - in[size_t(j)].lo) * std::fmod(0.5 + k * (0.618034 + 0.1 * j), 1.0);
    a.evaluate(x, ya);
    b.evaluate(x, yb);
    for (int o = 0; o < a.output_count(); ++o) REQUIRE(ya[o] == Approx(yb[o]).margin(1e-12));
  }
}

}  // namespace

TEST_CASE("fis export writes a three-input FIS and a schedule's FIS whole", "[cli][fis_inputs]") {
  const Defuzzifier exact{CentroidRule::Exact, 0};
  struct Case {
    std::string name, controller, file;
  };
  const std::vector<Case> cases = {
      {"pid3", "{name: pid3, type: fis, file: " + data("three_inputs.fis") + "}",
       data("three_inputs.fis")},
      {"sched",
       "{name: sched, type: fis_pid, file: " + data("gains_const.fis") +
           ", schedule: {kp: dKp, kd: dKd}}",
       data("gains_const.fis")}};
  for (const Case& c : cases)
    for (const char* format : {"fis", "fll"}) {
      INFO(c.name << " as ." << format);
      const std::string out =
          test::scratch_path("fis-export-inputs", c.name + "." + std::string(format));
      const Outcome o = rrr_sim("fis export " + config(c.name, c.controller) + " --format " +
                                format + " -o " + out);
      REQUIRE(o.status == 0);
      InferenceSystem::Description original = read_fis_file(c.file, "");
      // Every output is written (a .fll reads back its first alone: its outputs may differ
      // in kind, aggregation and rule block, which one description cannot hold).
      std::ifstream in(out);
      const std::string text((std::istreambuf_iterator<char>(in)), {});
      for (const FuzzyVariable& v : original.outputs)
        CHECK_THAT(text,
                   Catch::Contains(std::string(format) == "fis" ? "Name='" + v.name + "'"
                                                                : "OutputVariable: " + v.name));
      InferenceSystem::Description back = read_fis_file(out, "");
      if (std::string(format) == "fll") {
        REQUIRE(back.outputs.size() == 1);
        original = read_fis_file(c.file, original.outputs[0].name);
        original.outputs.resize(1);
        for (FuzzyRule& r : original.rules) r.consequent.resize(1);
        original.rules.erase(std::remove_if(original.rules.begin(), original.rules.end(),
                                            [](const FuzzyRule& r) { return r.consequent[0] < 0; }),
                             original.rules.end());
      }
      REQUIRE(back.outputs.size() == original.outputs.size());
      for (size_t k = 0; k < back.outputs.size(); ++k)
        CHECK(back.outputs[k].name == original.outputs[k].name);
      // Sampled centroids differ between the tools' rules; the exact one (or a Sugeno's
      // weighted average) is the surface itself.
      const bool sugeno = original.kind == SystemKind::Sugeno;
      const Defuzzifier z = sugeno ? Defuzzifier{CentroidRule::Discrete, 101} : exact;
      if (!sugeno && !InferenceSystem::exact_centroid_refusal(original).empty()) continue;
      require_same_surface(InferenceSystem(original, z), InferenceSystem(back, z));
    }
}

TEST_CASE("fis export --format c of a controller with an integral writes no NAME_tau",
          "[cli][c_export][integral]") {
  // A fuzzy PD + I, a parallel fuzzy PID, a FIS reading the integral: the integral's state
  // (and its anti-windup) is the caller's, a NAME_tau(e, de) would be the controller without
  // it. The header says how the term enters.
  struct Case {
    std::string name, controller, term;
  };
  const std::vector<Case> cases = {
      {"plain", "{name: plain, type: fuzzy_pd, scaling: {se: 10, sce: 1, su: 2}}", ""},
      {"pdi", "{name: pdi, type: fuzzy_pd, scaling: {se: 10, sce: 1, su: 2}, ki: 2}",
       "tau = S_u u + K_I z, K_I = 2.0 N m/(rad s)"},
      {"fpar", "{name: fpar, type: fuzzy_pd, scaling: {se: 10, sce: 1, su: 2}, c0: 20}",
       "tau = S_u u + C_0 v, C_0 = 20.0 N m/s"},
      {"pid3", "{name: pid3, type: fis, file: " + data("three_inputs.fis") + "}",
       "The integral z and its anti-windup are the caller's"}};
  for (const Case& c : cases) {
    INFO(c.name);
    // DIR/NAME.c, NAME a C identifier.
    const std::string dir = test::scratch_path("fis-export-inputs", "c");
    std::filesystem::create_directories(dir);
    const std::string out = dir + "/" + c.name + ".c";
    const Outcome o =
        rrr_sim("fis export " + config(c.name, c.controller) + " --format c -o " + out);
    REQUIRE(o.status == 0);
    std::ifstream in(out.substr(0, out.size() - 1) + "h");
    const std::string header((std::istreambuf_iterator<char>(in)), {});
    const bool tau = header.find(c.name + "_tau(") != std::string::npos;
    CHECK(tau == c.term.empty());
    if (!c.term.empty()) CHECK_THAT(header, Catch::Contains(c.term));
  }
}
