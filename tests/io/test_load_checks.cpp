// SPDX-License-Identifier: BSD-3-Clause
// What the loader checks beyond one key's type and range, and where it puts the blame: the
// names of the run's folders, the work a config asks for, faults reported together, the
// --set that caused a fault, and what it reads back (one YAML document, CSV columns).
#include <fstream>

#include "rrr/io/config.hpp"
#include "rrr/io/config_keys.hpp"
#include "support.hpp"
#include "support/config_errors.hpp"
#include "support/process.hpp"

using namespace rrr;
using rrr::test::errors_of;

namespace {

/// The errors of loading the embedded paper config with these --set overrides.
std::vector<std::string> errors_with(const std::vector<std::string>& overrides) {
  try {
    load_default_config(overrides);
  } catch (const ConfigError& e) {
    return e.errors();
  }
  return {};
}

bool mentions(const std::vector<std::string>& errors, const std::string& text) {
  for (const std::string& e : errors)
    if (e.find(text) != std::string::npos) return true;
  return false;
}

}  // namespace

TEST_CASE("A scenario may take a Monte Carlo-like name that no draw has", "[config][names]") {
  // mc1 .. mc3 are the draws' folders; mc4 and mc01 are nobody's.
  for (const char* name : {"mc4", "mc01", "mcx", "nominal2"}) {
    INFO(name);
    CHECK(errors_of(std::string("tuning:\n  monte_carlo: {count: 3}\n  scenarios: [{name: ") +
                    name + "}]\n")
              .empty());
  }
  // Without draws, mc1 is free too.
  CHECK(errors_of("tuning:\n  scenarios: [{name: mc1}]\n").empty());
}

TEST_CASE("A fault a --set caused is placed at that --set", "[config][names]") {
  // Renaming the first controller to the second's name: the --set is at fault, not the
  // file's second controller (paper.yaml's line of controllers.1.name).
  auto e = errors_with({"controllers.0.name=fuzzy_pd"});
  REQUIRE(e.size() == 1);
  CHECK(e.front() ==
        "--set controllers.0.name=fuzzy_pd: controllers.0.name repeats the name 'fuzzy_pd' of "
        "controllers.1.name");
  // A duration shorter than the file's output_dt: the duration's --set is at fault.
  e = errors_with({"trajectory.duration=1e-300"});
  REQUIRE(!e.empty());
  CHECK(e.front().rfind("--set trajectory.duration=1e-300: trajectory.duration is shorter than "
                        "simulation.output_dt",
                        0) == 0);
  // A step the budget cannot pay: the --set that made it so.
  e = errors_with({"simulation.max_step=1e-10"});
  REQUIRE(e.size() == 1);
  CHECK(e.front().rfind("--set simulation.max_step=1e-10: simulation.max_step asks for", 0) == 0);
  e = errors_with({"simulation.max_steps=10"});
  REQUIRE(e.size() == 1);
  CHECK(e.front().rfind("--set simulation.max_steps=10: simulation.max_steps is below what "
                        "simulation.max_step asks for",
                        0) == 0);
}

TEST_CASE("Every fault of a waypoint list is reported, rows counted as the keys are", "[config]") {
  // Three malformed rows: each is reported, at its own 0-based key.
  auto e = errors_of(
      "trajectory:\n  type: waypoints\n  points: [[0, 0.5, 0.29, 0], [0.5, 0.5], "
      "[1, 0.5, 0.29, 0], [1.5, 0.5, 0.29], [2, x, 0.29, 0]]\n");
  INFO(e.size());
  REQUIRE(e.size() == 3);
  CHECK(e[0].find("trajectory.points.1 must be [t, x, y, phi]") != std::string::npos);
  CHECK(e[1].find("trajectory.points.3 must be [t, x, y, phi]") != std::string::npos);
  CHECK(e[2].find("trajectory.points.4 must be a number") != std::string::npos);
  // Two rows whose times do not increase: both, at their keys.
  e = errors_of(
      "trajectory:\n  type: waypoints\n  points: [[0, 0.5, 0.29, 0], [1, 0.5, 0.29, 0], "
      "[0.5, 0.5, 0.29, 0], [0.5, 0.5, 0.29, 0]]\n");
  REQUIRE(e.size() == 2);
  CHECK(e[0].find("trajectory.points.2 times must increase strictly (0.5 after 1)") !=
        std::string::npos);
  CHECK(e[1].find("trajectory.points.3 times must increase strictly (0.5 after 0.5)") !=
        std::string::npos);
}

TEST_CASE("A CSV with a repeated column is refused", "[config][csv]") {
  const std::string csv = rrr::test::scratch_path("load", "repeated.csv");
  // Two x columns: which one is the path would depend on the reader.
  std::ofstream(csv) << "t,x,y,phi,x\n0,0.5,0.29,0,0.6\n1,0.5,0.29,0,0.6\n";
  const auto e = errors_of("trajectory: {type: csv, file: " + csv + "}\n");
  REQUIRE(e.size() == 1);
  CHECK(e.front().find("repeated.csv:1: the column 'x' is repeated (columns 2 and 5)") !=
        std::string::npos);
  const std::string torques = rrr::test::scratch_path("load", "repeated-torques.csv");
  std::ofstream(torques) << "t,tau1,tau2,tau3,tau2\n0,0,0,0,0\n1,0,0,0,0\n";
  CHECK(mentions(errors_of("controllers:\n  - {name: a, type: open_loop, torque: {type: csv, "
                           "file: " +
                           torques + "}}\n"),
                 "the column 'tau2' is repeated (columns 3 and 5)"));
}

TEST_CASE("A file of several YAML documents is refused at the second one's line", "[config]") {
  // The first document with its own marker: the second marker is the second document.
  auto e = errors_of("---\nmanipulator:\n  l1: 0.4\n---\nmanipulator:\n  l1: 0.5\n");
  REQUIRE(e.size() == 1);
  CHECK(e.front().rfind("x.yaml:4: a second YAML document", 0) == 0);
  // One document with a start and an end marker is one document.
  CHECK(errors_of("---\nmanipulator:\n  l1: 0.4\n...\n").empty());
}

TEST_CASE("simulation.max_steps is a key of the schema: read, written, listed",
          "[config][budget]") {
  const Config c = parse_config("simulation: {max_steps: 5000}\n", "x.yaml", ".", {});
  CHECK(c.simulation.max_steps == 5000);
  const std::string written = resolved_config_yaml(c);
  CHECK(written.find("max_steps: 5000") != std::string::npos);
  CHECK(parse_config(written, "y.yaml", ".", {}).simulation.max_steps == 5000);
  const std::vector<std::string> keys = config_keys();
  CHECK(std::find(keys.begin(), keys.end(), "simulation.max_steps") != keys.end());
  // The default: 10^6 steps.
  CHECK(load_default_config({}).simulation.max_steps == 1000000);
}

TEST_CASE("A scenario's own circle with too many turns is blamed on its turns", "[config]") {
  // The turns alone ask for the steps (kMinStepsPerPeriod each, whatever the duration): the
  // scenario's duration, set beside them, is not at fault.
  const auto e = errors_of(
      "tuning:\n  scenarios:\n    - name: fast\n      trajectory: {type: circle, duration: 2, "
      "turns: 1000000}\n");
  REQUIRE(e.size() == 1);
  CHECK(e.front().find("tuning.scenarios.0.trajectory.turns asks for at least") !=
        std::string::npos);
  // The nominal simulation's max_step against the scenario's longer duration: the duration.
  const auto d = errors_of(
      "simulation: {max_step: 1e-5}\ntuning:\n  scenarios:\n    - name: long\n      trajectory: "
      "{type: circle, duration: 20}\n");
  REQUIRE(d.size() == 1);
  CHECK(d.front().find("tuning.scenarios.0.trajectory.duration asks for at least") !=
        std::string::npos);
}

TEST_CASE("rk4's up-front work counts whole steps per output interval", "[config]") {
  // A step of 0.6 output periods: each of the 2000 intervals takes two steps (4000), not the
  // 3334 of duration / step; a budget of 3500 cannot pay for them.
  const std::string sim = "simulation: {integrator: rk4, step: 6e-4, output_dt: 1e-3, ";
  const auto e = errors_of(sim + "max_steps: 3500}\n");
  REQUIRE(e.size() == 1);
  CHECK(e.front().find("simulation.step asks for at least 4000 integrator steps") !=
        std::string::npos);
  CHECK(errors_of(sim + "max_steps: 4000}\n").empty());
}

TEST_CASE("A CSV of many non-increasing times is a few faults, not one per row", "[config][csv]") {
  const std::string csv = rrr::test::scratch_path("load", "flat-times.csv");
  {
    std::ofstream out(csv);
    out << "t,x,y,phi\n";
    for (int r = 0; r < 10000; ++r) out << "0,0.5,0.29,0\n";  // every time 0
  }
  const auto e = errors_of("trajectory: {type: csv, file: " + csv + "}\n");
  INFO(e.size());
  REQUIRE(e.size() == 6);  // five rows one by one, then the rest at the first of them
  CHECK(e[0].find("line 3: times must increase strictly (0 after 0)") != std::string::npos);
  CHECK(e[5].find("line 8: times must increase strictly: 9994 more rows from here do not") !=
        std::string::npos);
}
