#include <filesystem>
#include <fstream>

#include "config_faults.hpp"
#include "rrr/control/reference.hpp"
#include "rrr/io/config.hpp"
#include "rrr/io/csv.hpp"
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

TEST_CASE("Every fault of a file is reported together", "[config]") {
  const auto errors = errors_of("manipulator:\n  l1: -1\n  l2: 0\nsimulation:\n  rtol: -1\n");
  REQUIRE(errors.size() == 3);
  CHECK(errors[0].find("manipulator.l1") != std::string::npos);
  CHECK(errors[1].find("manipulator.l2") != std::string::npos);
  CHECK(errors[2].find("simulation.rtol") != std::string::npos);
}

TEST_CASE("Overrides by dotted path (--set) are validated like the file", "[config]") {
  const Config c =
      load_default_config({"trajectory.duration=3", "controllers.0.kp=12",
                           "simulation.integrator=cvode-bdf", "manipulator.gravity=[0, -9.81]"});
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
  CHECK(first_error({"manipulator.l1=-2"}) ==
        "--set manipulator.l1=-2: manipulator.l1 must be > 0 (got -2)");
  CHECK(first_error({"controllers.5.kp=1"}).find("'5' is not an index of the 2-element list") !=
        std::string::npos);
  CHECK(first_error({"simulation.rtoll=1"}).find("(did you mean 'rtol'?)") != std::string::npos);
  CHECK(first_error({"novalue"}) == "--set novalue: expected KEY=VALUE");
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
  CHECK(b.tuning.scenarios[0].trajectory.type == "line");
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
            .find("times must increase strictly (row 3") != std::string::npos);
  write_temp("nan.csv", "t,x,y,phi\n0,0.5,nan,0\n");
  CHECK(errors_of("trajectory: {type: csv, file: " + std::string(TEST_TMP_DIR) + "/nan.csv}\n")
            .front()
            .find("nan.csv:2: 'nan' is not a finite number") != std::string::npos);
}

TEST_CASE("Every shipped config loads", "[config]") {
  for (const auto& entry :
       std::filesystem::directory_iterator(std::string(RRR_SOURCE_DIR) + "/configs")) {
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
