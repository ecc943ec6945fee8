#include <fstream>

#include "rrr/io/config.hpp"
#include "support.hpp"

using namespace rrr;

namespace {

/// The errors parse_config reports for a text (empty if it loads).
std::vector<std::string> errors_of(const std::string& text,
                                   const std::vector<std::string>& overrides = {}) {
  try {
    parse_config(text, "x.yaml", ".", overrides);
  } catch (const ConfigError& e) {
    return e.errors();
  }
  return {};
}

std::string write_temp(const std::string& name, const std::string& content) {
  const std::string path = std::string(TEST_TMP_DIR) + "/" + name;
  std::ofstream(path) << content;
  return path;
}

}  // namespace

TEST_CASE("Bad configs are refused with file, line, column and key", "[config]") {
  struct Fault {
    const char* yaml;
    const char* where;  // expected prefix: "x.yaml:LINE:COL"
    const char* says;   // expected part of the message
  };
  const std::vector<Fault> faults = {
      {"manipulator:\n  l1: -0.4\n", "x.yaml:2:7", "manipulator.l1 must be > 0 (got -0.4)"},
      {"manipulator:\n  lenght: 1\n", "x.yaml:2:3", "manipulator.lenght is not a known key"},
      {"manipulator:\n  l_1: 1\n", "x.yaml:2:3", "(did you mean 'l1'?)"},
      {"manipulator:\n  l2: abc\n", "x.yaml:2:7", "manipulator.l2 must be a number (got abc)"},
      {"manipulator:\n  l3: .nan\n", "x.yaml:2:7", "manipulator.l3 must be finite"},
      {"manipulator:\n  base_side: 0\n", "x.yaml:2:14", "manipulator.base_side must be > 0"},
      {"manipulator:\n  working_modes: [1, 2, 1]\n", "x.yaml:2:22",
       "manipulator.working_modes.1 must be 1 or -1"},
      {"manipulator:\n  working_modes: [1, 1]\n", "x.yaml:2:18", "must be a list of 3 numbers"},
      {"manipulator:\n  proximal: {mass: 0}\n", "x.yaml:2:20", "manipulator.proximal.mass must be > 0"},
      {"manipulator:\n  distal: {inertia: -1}\n", "x.yaml:2:21", "manipulator.distal.inertia must be >= 0"},
      {"manipulator:\n  platform: {mass: -2}\n", "x.yaml:2:20", "manipulator.platform.mass must be > 0"},
      {"manipulator:\n  motor: {damping: -0.1}\n", "x.yaml:2:20", "manipulator.motor.damping must be >= 0"},
      {"manipulator:\n  gravity: [0, inf]\n", "x.yaml:2:16", "manipulator.gravity.1 must be a number (got inf)"},
      {"manipulator: 3\n", "x.yaml:1:14", "manipulator must be a mapping"},
      {"trajectory:\n  type: spiral\n", "x.yaml:2:9", "trajectory.type must be one of circle | line | waypoints | csv"},
      {"trajectory:\n  duration: 0\n", "x.yaml:2:13", "trajectory.duration must be > 0"},
      {"trajectory:\n  radius: -0.1\n", "x.yaml:2:11", "trajectory.radius must be > 0"},
      {"trajectory:\n  type: line\n  to: [0.5, 0.3, 0]\n", "x.yaml:2:3", "trajectory.from is required"},
      {"trajectory:\n  type: line\n  from: [0.5, 0.3, 0]\n  to: [0.5, 0.3]\n", "x.yaml:4:7", "trajectory.to must be a list of 3 numbers"},
      {"trajectory:\n  type: circle\n  from: [0.5, 0.3, 0]\n", "x.yaml:3:9", "trajectory.from does not apply to a circle trajectory"},
      {"trajectory:\n  type: waypoints\n  points: []\n", "x.yaml:3:11", "must be a non-empty list"},
      {"trajectory:\n  type: waypoints\n  points: [[0, 0.5, 0.3, 0], [0.5, 0.5, 0.3]]\n", "x.yaml:3:30", "must be [t, x, y, phi]"},
      {"trajectory:\n  type: waypoints\n  points: [[0, 0.5, 0.3, 0], [1, 0.5, 0.3, 0], [0.5, 0.5, 0.3, 0]]\n", "x.yaml:3:11", "times must increase strictly"},
      {"trajectory:\n  type: waypoints\n  points: [[0.2, 0.5, 0.3, 0]]\n", "x.yaml:3:11", "must start at t = 0"},
      {"trajectory:\n  type: waypoints\n  duration: 1\n  points: [[0, 0.5, 0.3, 0], [2, 0.5, 0.3, 0]]\n", "x.yaml:4:11", "is after the duration"},
      {"trajectory:\n  type: csv\n  file: /nonexistent/poses.csv\n", "x.yaml:3:9", "cannot be read"},
      {"trajectory:\n  center: [1.5, 0.3]\n", "x.yaml:2:3", "trajectory at t=0 s, pose (1.6, 0.3, 0): leg 1 out of reach"},
      {"simulation:\n  integrator: euler\n", "x.yaml:2:15", "simulation.integrator must be one of rkf45 | cvode-adams | cvode-bdf | rk4"},
      {"simulation:\n  rtol: 0\n", "x.yaml:2:9", "simulation.rtol must be > 0"},
      {"simulation:\n  control_dt: -1e-3\n", "x.yaml:2:15", "simulation.control_dt must be >= 0"},
      {"simulation:\n  output_dt: 5\n", "x.yaml:2:14", "simulation.output_dt is longer than the trajectory's duration"},
      {"simulation:\n  max_step: 0\n", "x.yaml:2:13", "simulation.max_step must be > 0"},
      {"controllers: {name: pd}\n", "x.yaml:1:14", "controllers must be a list"},
      {"controllers:\n  - name: pd\n", "x.yaml:2:5", "controllers.0.type is required"},
      {"controllers:\n  - type: pd\n", "x.yaml:2:5", "controllers.0.name is required"},
      {"controllers:\n  - {name: a, type: pid}\n", "x.yaml:2:21", "controllers.0.type must be one of pd | fuzzy_pd | open_loop"},
      {"controllers:\n  - {name: a, type: pd}\n  - {name: a, type: pd}\n", "x.yaml:3:12", "controllers.1.name repeats the name 'a'"},
      {"controllers:\n  - {name: a/b, type: pd}\n", "x.yaml:2:12", "controllers.0.name must be letters"},
      {"controllers:\n  - {name: a, type: pd, breakpoints: {error: [0.1, 0.2]}}\n", "x.yaml:2:25", "controllers.0.breakpoints is not a known key"},
      {"controllers:\n  - {name: a, type: fuzzy_pd, breakpoints: {error: [0.5, 0.2]}}\n", "x.yaml:2:52", "must satisfy 0 < S1 < S2 < 1 (got [0.5, 0.2])"},
      {"controllers:\n  - {name: a, type: fuzzy_pd, breakpoints: {rate: [0.2, 1.0]}}\n", "x.yaml:2:51", "controllers.0.breakpoints.rate must satisfy"},
      {"controllers:\n  - {name: a, type: fuzzy_pd, scaling: {se: 0}}\n", "x.yaml:2:45", "controllers.0.scaling.se must be > 0"},
      {"controllers:\n  - {name: a, type: fuzzy_pd, scaling: manual}\n", "x.yaml:2:40", "must be 'auto' or {se, sce, su}"},
      {"controllers:\n  - {name: a, type: fuzzy_pd, inference: {method: max-min}}\n", "x.yaml:2:51", "must be one of min-max | product-sum"},
      {"controllers:\n  - {name: a, type: fuzzy_pd, inference: {samples: 1}}\n", "x.yaml:2:52", "must be 0 (exact) or >= 2"},
      {"controllers:\n  - {name: a, type: fuzzy_pd, inference: {samples: 2.5}}\n", "x.yaml:2:52", "must be an integer"},
      {"controllers:\n  - {name: a, type: open_loop}\n", "x.yaml:2:5", "controllers.0.torque is required"},
      {"controllers:\n  - {name: a, type: open_loop, torque: {type: sine, amplitude: [1, 1]}}\n", "x.yaml:2:64", "must be a list of 3 numbers"},
      {"controllers:\n  - {name: a, type: open_loop, torque: {type: csv, file: /nonexistent.csv}}\n", "x.yaml:2:58", "cannot be read"},
      {"controllers:\n  - {name: a, type: pd, torque_limit: -1}\n", "x.yaml:2:39", "must be >= 0"},
      {"tuning:\n  population: 1\n", "x.yaml:2:15", "tuning.population must be >= 2"},
      {"tuning:\n  algorithm: simplex\n", "x.yaml:2:14", "tuning.algorithm must be one of"},
      {"tuning:\n  torque_bound: -1\n", "x.yaml:2:17", "tuning.torque_bound must be > 0"},
      {"tuning:\n  elite: 100\n", "x.yaml:2:10", "tuning.elite must be smaller than the population"},
      {"output:\n  folder: x\n", "x.yaml:2:3", "output.folder is not a known key"},
      {"manipulator:\n  l1: [0.4\n", "x.yaml:3:1", "not valid YAML"},
  };
  for (const Fault& f : faults) {
    const auto errors = errors_of(f.yaml);
    INFO("config:\n" << f.yaml);
    REQUIRE(errors.size() >= 1);
    INFO("got: " << errors.front());
    CHECK(errors.front().rfind(std::string(f.where) + ": ", 0) == 0);
    CHECK(errors.front().find(f.says) != std::string::npos);
  }
}

TEST_CASE("Every fault of a file is reported together", "[config]") {
  const auto errors = errors_of("manipulator:\n  l1: -1\n  l2: 0\nsimulation:\n  rtol: -1\n");
  REQUIRE(errors.size() == 3);
  CHECK(errors[0].find("manipulator.l1") != std::string::npos);
  CHECK(errors[1].find("manipulator.l2") != std::string::npos);
  CHECK(errors[2].find("simulation.rtol") != std::string::npos);
}

TEST_CASE("Overrides by dotted path (--set) are validated like the file", "[config]") {
  const Config c = load_default_config({"trajectory.duration=3", "controllers.0.kp=12",
                                        "simulation.integrator=cvode-bdf",
                                        "manipulator.gravity=[0, -9.81]"});
  CHECK(c.trajectory.duration == 3.0);
  CHECK(c.controllers[0].kp == 12.0);
  CHECK(c.simulation.integrator == IntegratorKind::CvodeBdf);
  CHECK(c.manipulator.gravity.y() == -9.81);

  auto first_error = [](std::vector<std::string> sets) {
    try {
      load_default_config(sets);
    } catch (const ConfigError& e) {
      return e.errors().front();
    }
    return std::string();
  };
  CHECK(first_error({"manipulator.l1=-2"}) == "--set manipulator.l1=-2: manipulator.l1 must be > 0 (got -2)");
  CHECK(first_error({"controllers.5.kp=1"}).find("'5' is not an index of the 2-element list") != std::string::npos);
  CHECK(first_error({"simulation.rtoll=1"}).find("(did you mean 'rtol'?)") != std::string::npos);
  CHECK(first_error({"novalue"}) == "--set novalue: expected KEY=VALUE");
}

TEST_CASE("The resolved config reloads to the same config", "[config]") {
  Config a = load_default_config({"controllers.1.breakpoints.error=[0.1, 0.7]",
                                  "manipulator.working_modes=[1, -1, 1]",
                                  "trajectory.center=[0.5, 0.3]"});
  const std::string yaml = resolved_config_yaml(a);
  const Config b = parse_config(yaml, "resolved", ".", {});
  REQUIRE(resolved_config_yaml(b) == yaml);
  CHECK(b.controllers[1].error.s1 == 0.1);
  CHECK(b.manipulator.working_modes[1] == -1);
  CHECK(b.manipulator.proximal.inertia == 0.0026666666666666666);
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
  CHECK(errors_of("trajectory: {type: csv, file: " + std::string(TEST_TMP_DIR) +
                  "/unsorted.csv}\n")
            .front()
            .find("times must increase strictly (row 3") != std::string::npos);
  write_temp("nan.csv", "t,x,y,phi\n0,0.5,nan,0\n");
  CHECK(errors_of("trajectory: {type: csv, file: " + std::string(TEST_TMP_DIR) + "/nan.csv}\n")
            .front()
            .find("nan.csv:2: 'nan' is not a finite number") != std::string::npos);
}
