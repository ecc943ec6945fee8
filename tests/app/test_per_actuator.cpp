// SPDX-License-Identifier: BSD-3-Clause
// One FIS per actuator (model.md 5c): a list of three copies of one file is the single file bit
// for bit; a different second file changes actuator 2's torque alone; level 1 scales each file
// by its own ranges ("Level 1 for any FIS"); a file twice as wide under its own level-1 scaling
// is the same law (an independent cross-check of the formula); a scaling list scales each
// actuator by its own mapping.
#include <filesystem>
#include <fstream>

#include "rrr/app/assembly.hpp"
#include "rrr/app/level1.hpp"
#include "rrr/app/run_controller.hpp"
#include "rrr/io/actuator_config.hpp"
#include "rrr/io/config.hpp"
#include "rrr/io/results.hpp"
#include "rrr/io/text_sink.hpp"
#include "support.hpp"

namespace fs = std::filesystem;

namespace {

const std::string kConfigs = std::string(RRR_SOURCE_DIR) + "/configs/";

/// A short circle run of one `fis` controller reading `file` (one path or a YAML list).
rrr::Config per_actuator_config(const std::string& file, const std::string& scaling) {
  return rrr::parse_config(
      "trajectory: {type: circle, duration: 0.3}\n"
      "controllers:\n"
      "  - name: mine\n"
      "    type: fis\n"
      "    file: " +
          file + "\n    scaling: " + scaling +
          "\n    kp: 10\n    kd: 1\n"
          "    inference: {centroid: matlab, samples: 101}\n",
      "test.yaml", kConfigs, {});
}

std::string trajectory_text(const rrr::Config& c) {
  rrr::Assembly a = rrr::assemble(c, rrr::AssemblyScope::NominalOnly);
  REQUIRE(rrr::resolve_auto_scaling(a).empty());
  const rrr::ControllerRun r = rrr::run_controller(a, a.config.controllers[0]);
  REQUIRE(r.result.complete);
  std::string text;
  rrr::StringSink out(text);
  rrr::write_trajectory_csv(out, r.result);
  rrr::write_torques_csv(out, r.result, rrr::fuzzy_columns(a.config, "mine"));
  return text;
}

/// The law's torques at the first instant (q = dq = 0) for errors e and rates de.
rrr::Vec3 first_torques(const rrr::ControllerConfig& c, const rrr::Vec3& e, const rrr::Vec3& de) {
  const rrr::Vec3 zero = rrr::Vec3::Zero();
  return rrr::make_control_law(c).evaluate(0.0, zero, zero, e, de).tau;
}

}  // namespace

TEST_CASE("A list of three copies of one file runs the single file's trajectory bit for bit",
          "[per_actuator][simulation]") {
  const std::string f = "my_flc.fis";
  for (const char* scaling : {"{se: 10, sce: 1, su: 2}", "auto"}) {
    INFO(scaling);
    const rrr::Config one = per_actuator_config(f, scaling);
    const rrr::Config three = per_actuator_config("[" + f + ", " + f + ", " + f + "]", scaling);
    REQUIRE(rrr::has_actuator_files(three.controllers[0]));
    CHECK(trajectory_text(one) == trajectory_text(three));
  }
}

TEST_CASE("A different second file changes actuator 2's torque and not actuators 1 and 3's",
          "[per_actuator]") {
  const rrr::ControllerConfig one =
      per_actuator_config("my_flc.fis", "{se: 10, sce: 1, su: 2}").controllers[0];
  const rrr::ControllerConfig mixed =
      per_actuator_config("[my_flc.fis, per_actuator_3.fis, my_flc.fis]", "{se: 10, sce: 1, su: 2}")
          .controllers[0];
  // Errors where the narrower sets of per_actuator_3.fis give another output.
  const rrr::Vec3 e(0.03, 0.03, 0.03), de(0.05, 0.05, 0.05);
  const rrr::Vec3 a = first_torques(one, e, de), b = first_torques(mixed, e, de);
  CHECK(b(0) == a(0));
  CHECK(b(2) == a(2));
  CHECK(std::abs(b(1) - a(1)) > 1e-3 * std::abs(a(1)));
  // Actuator 2's torque is its file's alone: the single-file controller of that file.
  const rrr::ControllerConfig second = rrr::actuator_config(mixed, 1);
  CHECK(second.file == kConfigs + "per_actuator_3.fis");
  CHECK(first_torques(second, e, de)(1) == b(1));
  CHECK(first_torques(rrr::actuator_config(mixed, 2), e, de)(2) == a(2));
}

TEST_CASE("Level 1 gives each actuator's file its own scaling from its own ranges",
          "[per_actuator][level1]") {
  // per_actuator_2.fis is per_actuator_1.fis with every range and parameter doubled (half-width
  // 2 for the inputs and for the output's outermost set centre).
  const rrr::Config c =
      per_actuator_config("[per_actuator_1.fis, per_actuator_2.fis, per_actuator_3.fis]", "auto");
  const rrr::Assembly a = rrr::assemble(c, rrr::AssemblyScope::NominalOnly);
  const rrr::Level1 l = rrr::level1(a, c.controllers[0]);
  REQUIRE(l.other_scalings.size() == 2);
  const double e_max = l.pd_run.result.metrics.e_max, kp = 10.0, kd = 1.0;
  REQUIRE(e_max > 0.0);
  // "Level 1 for any FIS": S_e = hw_e / e_max, S_ce = (K_D / K_P) S_e hw_ce / hw_e,
  // S_u = n K_P e_max / hw_u with n = 2 inputs.
  auto expect = [&](const rrr::FuzzyScaling& s, double hw_in, double hw_u) {
    CHECK(s.se == Approx(hw_in / e_max).epsilon(1e-15));
    CHECK(s.sce == Approx(kd / kp * (hw_in / e_max)).epsilon(1e-15));
    CHECK(s.su == Approx(2.0 * kp * e_max / hw_u).epsilon(1e-15));
  };
  expect(l.scaling, 1.0, 1.0);
  expect(l.other_scalings[0], 2.0, 2.0);
  expect(l.other_scalings[1], 1.0, 1.0);  // narrower sets, the same ranges
  // resolve_auto_scaling puts them into the config, actuator by actuator.
  rrr::Assembly resolved = rrr::assemble(c, rrr::AssemblyScope::NominalOnly);
  REQUIRE(rrr::resolve_auto_scaling(resolved).empty());
  const rrr::ControllerConfig& k = resolved.config.controllers[0];
  CHECK(rrr::actuator_scaling(k, 1).se == l.other_scalings[0].se);
  CHECK(rrr::actuator_scaling(k, 2).su == l.other_scalings[1].su);
  // The doubled file under its own S is actuator 1's law (u_2(2 x) = 2 u_1(x) for sets and a
  // sampled centroid doubled): the torques of actuators 1 and 2 agree to rounding.
  for (const double err : {-0.08, -0.01, 0.004, 0.05}) {
    const rrr::Vec3 tau = first_torques(k, rrr::Vec3::Constant(err), rrr::Vec3::Constant(0.1));
    CHECK(tau(1) == Approx(tau(0)).epsilon(1e-12).margin(1e-15));
  }
}

TEST_CASE("A scaling list scales each actuator by its own mapping", "[per_actuator]") {
  const rrr::Config c = per_actuator_config(
      "my_flc.fis", "[{se: 10, sce: 1, su: 2}, {se: 10, sce: 1, su: 4}, {se: 10, sce: 1, su: 2}]");
  const rrr::ControllerConfig& k = c.controllers[0];
  REQUIRE(!rrr::has_actuator_files(k));
  REQUIRE(rrr::per_actuator(k));
  const rrr::Vec3 tau = first_torques(k, rrr::Vec3::Constant(0.02), rrr::Vec3::Constant(0.1));
  // u is the same system's at the same inputs: S_u = 4 doubles actuator 2's torque exactly.
  CHECK(tau(1) == 2.0 * tau(0));
  CHECK(tau(2) == tau(0));
}
