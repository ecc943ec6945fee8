// SPDX-License-Identifier: BSD-3-Clause
#include <filesystem>
#include <fstream>
#include <random>

#include "config_faults.hpp"
#include "rrr/control/reference.hpp"
#include "rrr/io/config.hpp"
#include "rrr/io/csv.hpp"
#include "support.hpp"
#include "support/config_errors.hpp"
#include "support/controllers.hpp"

using namespace rrr;
using rrr::test::errors_of;

namespace {

std::string write_temp(const std::string& name, const std::string& content) {
  const std::string path = std::string(TEST_TMP_DIR) + "/" + name;
  std::ofstream(path) << content;
  return path;
}

}  // namespace

TEST_CASE("Bad configs are refused with file, line, column and key", "[config]") {
  const auto& faults = rrr::test::config_faults();
  for (const rrr::test::ConfigFault& f : faults) {
    const auto errors = errors_of(f.yaml);
    INFO("config:\n" << f.yaml);
    REQUIRE(errors.size() >= 1);
    INFO("got: " << errors.front());
    CHECK(errors.front().rfind(std::string(f.where) + ": ", 0) == 0);
    CHECK(errors.front().find(f.says) != std::string::npos);
  }
}

TEST_CASE("tune refuses a config whose tuned.yaml could not be loaded, a run accepts it",
          "[config]") {
  // The tuned controller's `<name>_tuned` (tuned.yaml): another controller's name, or too
  // long. A run (and so tuned.yaml itself, loaded by `run DIR/tuned.yaml` and by a Pareto
  // point's reproduction) loads it: only the tune derives that name.
  for (const rrr::test::ConfigFault& f : rrr::test::tune_config_faults()) {
    INFO("config:\n" << f.yaml);
    CHECK(errors_of(f.yaml).empty());
    std::vector<std::string> errors;
    try {
      parse_config(f.yaml, "x.yaml", ".", {}, ConfigUse::Tune);
    } catch (const ConfigError& e) {
      errors = e.errors();
    }
    REQUIRE(errors.size() == 1);
    INFO("got: " << errors.front());
    CHECK(errors.front().rfind(std::string(f.where) + ": ", 0) == 0);
    CHECK(errors.front().find(f.says) != std::string::npos);
  }
  // 94 characters give a tuned name of exactly 100: accepted.
  const std::string name(94, 'b');
  CHECK_NOTHROW(parse_config("controllers:\n  - {name: " + name +
                                 ", type: fuzzy_pd}\ntuning:\n  controller: " + name + "\n",
                             "x.yaml", ".", {}, ConfigUse::Tune));
}

TEST_CASE("Every fault of a file is reported together", "[config]") {
  const auto errors = errors_of("manipulator:\n  l1: -1\n  l2: 0\nsimulation:\n  rtol: -1\n");
  REQUIRE(errors.size() == 3);
  CHECK(errors[0].find("manipulator.l1") != std::string::npos);
  CHECK(errors[1].find("manipulator.l2") != std::string::npos);
  CHECK(errors[2].find("simulation.rtol") != std::string::npos);
}

TEST_CASE("The resolved config reloads to the same config", "[config]") {
  Config a =
      load_default_config({"controllers.1.breakpoints.error=[0.1, 0.7]",
                           "tuning.scenarios=[{name: s1, payload: {mass: 0.1}, "
                           "trajectory: {type: line, from: [0.5, 0.3, 0], to: [0.52, 0.3, 0]}}]",
                           "tuning.monte_carlo={count: 2, length_error: 0.01}",
                           "manipulator.working_modes=[1, -1, 1]", "trajectory.center=[0.5, 0.3]"});
  const std::string yaml = resolved_config_yaml(a);
  const Config b = parse_config(yaml, "resolved", ".", {});
  REQUIRE(resolved_config_yaml(b) == yaml);
  CHECK(b.controllers[1].error.s1 == 0.1);
  CHECK(b.manipulator.working_modes[1] == -1);
  CHECK(b.manipulator.proximal.inertia == 0.0026666666666666666);
  REQUIRE(b.tuning.scenarios.size() == 1);
  CHECK(b.tuning.scenarios[0].trajectory.type == TrajectoryType::Line);
  CHECK(b.tuning.monte_carlo.count == 2);
}

TEST_CASE("The embedded default is configs/paper.yaml", "[config]") {
  std::ifstream in(std::string(RRR_SOURCE_DIR) + "/configs/paper.yaml");
  const std::string file((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  REQUIRE(file == embedded_config_text());
}

TEST_CASE("CSV trajectories and torques are read relative to the config", "[config]") {
  write_temp("poses.csv", "t,x,y,phi\n0,0.5,0.29,0\n0.5,0.52,0.3,0.05\n1,0.5,0.29,0\n");
  write_temp("torques.csv", "t,tau1,tau2,tau3\n0,0,0,0\n1,0.1,0.2,0.3\n");
  const std::string cfg = write_temp(
      "csv.yaml",
      "trajectory: {type: csv, duration: 1, file: poses.csv}\n"
      "controllers:\n  - {name: ol, type: open_loop, torque: {type: csv, file: torques.csv}}\n");
  const Config c = load_config_file(cfg, {});
  REQUIRE(c.trajectory.times.size() == 3);
  REQUIRE(c.trajectory.poses[1].z() == 0.05);
  REQUIRE(c.controllers[0].torque.torques[1].y() == 0.2);

  write_temp("bad.csv", "t,x,y\n0,0.5,0.29\n");
  const std::string bad = write_temp("bad.yaml", "trajectory: {type: csv, file: bad.csv}\n");
  try {
    load_config_file(bad, {});
    FAIL("a CSV without phi loaded");
  } catch (const ConfigError& e) {
    INFO(e.errors().front());
    CHECK(e.errors().front().find("has no column 'phi'") != std::string::npos);
    CHECK(e.errors().front().rfind(bad + ":1:31: trajectory.file", 0) == 0);
  }
  write_temp("unsorted.csv", "t,x,y,phi\n0,0.5,0.29,0\n0.5,0.5,0.29,0\n0.5,0.5,0.29,0\n");
  CHECK(errors_of("trajectory: {type: csv, file: " + std::string(TEST_TMP_DIR) + "/unsorted.csv}\n")
            .front()
            .find("unsorted.csv' line 4: times must increase strictly (0.5 after 0.5)") !=
        std::string::npos);
  write_temp("nan.csv", "t,x,y,phi\n0,0.5,nan,0\n");
  CHECK(errors_of("trajectory: {type: csv, file: " + std::string(TEST_TMP_DIR) + "/nan.csv}\n")
            .front()
            .find("nan.csv:2: 'nan' is not a finite number") != std::string::npos);
}

TEST_CASE("Every shipped config loads", "[config]") {
  for (const auto& entry :
       std::filesystem::directory_iterator(std::string(RRR_SOURCE_DIR) + "/configs")) {
    if (entry.path().extension() != ".yaml") continue;  // an imported controller's .fis
    INFO(entry.path());
    const Config c = load_config_file(entry.path().string(), {});
    CHECK(!c.controllers.empty());
  }
}

TEST_CASE("A path near a singularity loads with a warning", "[config]") {
  CHECK(load_default_config({}).warnings.empty());  // the paper's circle keeps 0.65 and 2.0
  // Towards x = 1.5 the line meets a singularity; end it a little before the refusal.
  const Manipulator m;
  const LineTrajectory far(1.0, Pose(0.5, 0.29, 0.0), Pose(1.5, 0.29, 0.0));
  const TrajectoryCheck refused = check_trajectory(m, far, 1e-3);
  REQUIRE_FALSE(refused.ok);
  const Pose end = far.at(refused.t - 2e-3).p;
  const Config c =
      load_default_config({"trajectory={type: line, duration: 1, from: [0.5, 0.29, 0], to: [" +
                           format_number(end(0)) + ", " + format_number(end(1)) + ", 0]}"});
  REQUIRE(c.warnings.size() == 1);
  CHECK(c.warnings[0].rfind("trajectory comes near a singularity (min |sin(beta_i - theta_i)| = ",
                            0) == 0);
}

// ---- configs: the faults of a file ----

TEST_CASE("One fault gives one message", "[config]") {
  CHECK(errors_of("tuning:\n  monte_carlo: {count: 3, length_error: -0.1}\n").size() == 1);
  CHECK(errors_of("tuning:\n  monte_carlo: {count: 3, mass_error: 0.9}\n").size() == 1);
}

TEST_CASE("Commands check only the parts of a config they use", "[config]") {
  const std::string unreachable = "trajectory:\n  center: [5, 5]\n  radius: -1\n";
  CHECK_THROWS_AS(parse_config(unreachable, "x.yaml", ".", {}), ConfigError);
  CHECK_NOTHROW(parse_config(unreachable, "x.yaml", ".", {}, ConfigUse::Manipulator));
  CHECK_NOTHROW(parse_config(unreachable + "manipulator:\n  l1: -1\n", "x.yaml", ".", {},
                             ConfigUse::Controllers));
  // Structure and types are always checked.
  CHECK_THROWS_AS(
      parse_config("trajectory:\n  radus: 1\n", "x.yaml", ".", {}, ConfigUse::Manipulator),
      ConfigError);
  CHECK_THROWS_AS(
      parse_config("trajectory:\n  radius: abc\n", "x.yaml", ".", {}, ConfigUse::Controllers),
      ConfigError);
  CHECK_THROWS_AS(
      parse_config("manipulator:\n  l1: -1\n", "x.yaml", ".", {}, ConfigUse::Manipulator),
      ConfigError);
}

namespace {

/// Faults in the sections that neither ik, fk, workspace (the manipulator) nor fis (the
/// controllers) use, one of each kind a config can have.
const char* const kStructureFaults[] = {
    "simulation:\n  rtoll: 1\n",            // not a known key
    "simulation:\n  rtol: 1\n  rtol: 2\n",  // given twice
    "tuning:\n  penalty: 3\n",              // must be a mapping
    "simulation:\n  rtol: abc\n",           // must be a number
    "tuning:\n  seed: 1.5\n",               // must be an integer
    "sensing:\n  seed: abc\n",              // an integer from 0 to 2^64 - 1
    "tuning:\n  monte_carlo: {count: 2, vary_noise_seed: maybe}\n",  // must be true or false
    "output:\n  dir: [a]\n",                                         // must be a string
    "simulation:\n  integrator: euler\n",                            // must be one of
    "trajectory:\n  type: line\n  to: [0.5, 0.3, 0]\n",              // is required
    "trajectory:\n  center: [0.5]\n",                                // a list of 2 numbers
    "trajectory: {type: waypoints, points: []}\n",                   // a non-empty list
    "trajectory: {type: waypoints, points: [[0, 1]]}\n",             // [t, x, y, phi]
    "tuning:\n  scenarios: 3\n",                                     // a list of scenarios
    "trajectory:\n  type: circle\n  from: [0.5, 0.3, 0]\n",          // does not apply
};
const char* const kValueFaults[] = {
    "trajectory:\n  duration: 0\n",                                   // > 0
    "simulation:\n  control_dt: -1\n",                                // >= 0
    "simulation:\n  rtol: .nan\n",                                    // finite
    "sensing: {}\n",                                                  // needs sampled control
    "sensing: {delay_samples: 99}\n",                                 // <= 32
    "sensing: {angle_noise: -1}\n",                                   // >= 0
    "simulation: {control_dt: 1e-3}\nsensing: {rate_cutoff: 50}\n",   // a rule across keys
    "trajectory: {type: waypoints, points: [[0.2, 0.5, 0.3, 0]]}\n",  // starts at t = 0
    "trajectory: {type: csv, file: /nonexistent/poses.csv}\n",        // a file it names
    "tuning:\n  elite: 100\n",                                        // against the population
    "trajectory:\n  center: [5, 5]\n",                                // out of reach
};

bool refused(const std::string& yaml, ConfigUse use) {
  try {
    parse_config(yaml, "x.yaml", ".", {}, use);
  } catch (const ConfigError&) {
    return true;
  }
  return false;
}

}  // namespace

TEST_CASE("A command refuses every structural fault and no value fault of a part it does not use",
          "[config]") {
  for (const ConfigUse use : {ConfigUse::Manipulator, ConfigUse::Controllers}) {
    for (const char* yaml : kStructureFaults) {
      INFO("structure:\n" << yaml);
      REQUIRE(refused(yaml, ConfigUse::Everything));
      CHECK(refused(yaml, use));
    }
    for (const char* yaml : kValueFaults) {
      INFO("value:\n" << yaml);
      REQUIRE(refused(yaml, ConfigUse::Everything));
      CHECK_FALSE(refused(yaml, use));
    }
  }
  // Each command's own part: fis checks the controllers' values, ik the manipulator's.
  const std::string breakpoints =
      "controllers:\n  - {name: a, type: fuzzy_pd, breakpoints: {error: [0.5, 0.2]}}\n";
  CHECK(refused(breakpoints, ConfigUse::Controllers));
  CHECK_FALSE(refused(breakpoints, ConfigUse::Manipulator));
  const std::string scaling = "controllers:\n  - {name: a, type: fuzzy_pd, scaling: manual}\n";
  CHECK(refused(scaling, ConfigUse::Manipulator));  // 'auto' or a mapping: a type
  CHECK(refused("manipulator:\n  working_modes: [1, 2, 1]\n", ConfigUse::Manipulator));
  CHECK_FALSE(refused("manipulator:\n  working_modes: [1, 2, 1]\n", ConfigUse::Controllers));
}

TEST_CASE("A CSV with a byte-order mark loads, one end-time rule for waypoints and CSV",
          "[config]") {
  const std::string poses =
      write_temp("bom.csv", "\xEF\xBB\xBFt,x,y,phi\n0,0.5,0.28,0\n1,0.52,0.3,0\n");
  const std::string cfg = "trajectory: {type: csv, file: " + poses + ", duration: 2}\n";
  CHECK(errors_of(cfg).empty());
  const auto late = errors_of("trajectory: {type: csv, file: " + poses + ", duration: 0.5}\n");
  REQUIRE(late.size() == 1);
  CHECK(late[0].find("trajectory.file last time 1 s is after the duration 0.5 s") !=
        std::string::npos);
  const auto folder =
      errors_of("trajectory: {type: csv, file: " + std::string(TEST_TMP_DIR) + "}\n");
  REQUIRE(folder.size() == 1);
  CHECK(folder[0].find("is a directory") != std::string::npos);
}

TEST_CASE("A directory or an empty file is not a config", "[config]") {
  try {
    load_config_file(TEST_TMP_DIR, {});
    FAIL("a directory loaded");
  } catch (const ConfigError& e) {
    CHECK(e.errors()[0] == std::string(TEST_TMP_DIR) + ": is a directory, not a config file");
  }
  try {
    load_config_file("/dev/null", {});
    FAIL("/dev/null loaded");
  } catch (const ConfigError& e) {
    CHECK(e.errors()[0] ==
          "/dev/null: the config is empty; `rrr-sim config` prints a complete one");
  }
}

namespace {

/// A random valid config: the paper's manipulator and circle varied, random controllers of
/// every kind (kd = 0 and scaling: auto among them), every integrator; short runs.
std::vector<std::string> random_overrides(std::mt19937& rng) {
  auto pick = [&](double lo, double hi) {
    return std::uniform_real_distribution<double>(lo, hi)(rng);
  };
  auto coin = [&] { return std::uniform_int_distribution<int>(0, 1)(rng) == 1; };
  auto num = [](double v) { return format_number(v); };
  std::vector<std::string> o = {"trajectory.duration=" + num(pick(0.02, 0.08)),
                                "trajectory.radius=" + num(pick(0.01, 0.1)),
                                "manipulator.platform.mass=" + num(pick(0.1, 1.0)),
                                "simulation.rtol=" + num(std::pow(10.0, -pick(5, 9))),
                                "simulation.output_dt=" + num(pick(1e-3, 5e-3))};
  const char* integrators[] = {"rkf45", "cvode-adams", "cvode-bdf", "rk4"};
  o.push_back(std::string("simulation.integrator=") + integrators[rng() % 4]);
  std::string list = "controllers=[";
  const int n = 1 + int(rng() % 3);
  for (int k = 0; k < n; ++k) {
    const std::string name = k == 0 && coin() ? "007" : "c" + std::to_string(k) + "e5";
    const double kd = coin() ? 0.0 : pick(0.1, 2.0);
    std::string c = "{name: " + name + ", kp: " + num(pick(1, 20)) + ", kd: " + num(kd);
    if (coin()) {
      const double s1 = pick(0.05, 0.4), s2 = pick(s1 + 0.05, 0.95);
      c += ", type: fuzzy_pd, breakpoints: {error: [" + num(s1) + ", " + num(s2) + "]}";
      c += coin() ? ", scaling: auto" : ", scaling: {se: 10, sce: " + num(kd) + ", su: 2}";
      c += std::string(", inference: {method: ") + (coin() ? "product-sum" : "min-max") +
           ", samples: " + (coin() ? "0" : "11") + "}";
    } else {
      c += ", type: pd";
    }
    if (coin()) c += ", torque_limit: " + num(pick(0.5, 3.0));
    list += (k ? ", " : "") + c + "}";
  }
  o.push_back(list + "]");
  if (coin()) o.push_back("tuning.torque_bound=" + num(pick(0.5, 2.0)));
  return o;
}

}  // namespace

TEST_CASE("Property: every written config of many random valid configs reloads to the same run",
          "[config][property]") {
  std::mt19937 rng(12);
  constexpr int kConfigs = 30;
  for (int k = 0; k < kConfigs; ++k) {
    const auto overrides = random_overrides(rng);
    std::string shown;
    for (const auto& o : overrides) shown += " --set '" + o + "'";
    INFO("config " << k << ":" << shown);
    Config a = load_default_config(overrides);
    const auto runs_a =
        test::run_every_controller(a);  // resolves scaling: auto, as rrr-sim run writes it
    const std::string yaml = resolved_config_yaml(a);
    Config b = parse_config(yaml, "config.yaml", ".", {});
    CHECK(resolved_config_yaml(b) == yaml);
    const auto runs_b = test::run_every_controller(b);
    REQUIRE(runs_a.size() == runs_b.size());
    for (size_t r = 0; r < runs_a.size(); ++r) {
      const RunMetrics &x = runs_a[r].result.metrics, &y = runs_b[r].result.metrics;
      CHECK(runs_a[r].name == runs_b[r].name);
      CHECK(x.max_e_xy == y.max_e_xy);
      CHECK(x.max_abs_tau_all == y.max_abs_tau_all);
      CHECK(runs_a[r].result.status == runs_b[r].result.status);
    }
  }
}

// ---- end of the faults of a file ----
