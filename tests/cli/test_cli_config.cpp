// SPDX-License-Identifier: BSD-3-Clause
// The rrr-sim executable's config on the command line: what each command reads of it (the
// parts it does not use ignored, their types still checked), --set on every command, the
// config and --choices printouts.
#include <fstream>

#include "rrr/io/config.hpp"
#include "rrr/io/config_keys.hpp"
#include "support.hpp"
#include "support/process.hpp"

namespace {

using namespace rrr::test;

std::string tmp(const std::string& name) {
  return rrr::test::scratch_path("cli", name);
}

}  // namespace

TEST_CASE("rrr-sim config prints configs/paper.yaml", "[cli]") {
  CHECK(rrr_sim("config").out == slurp(std::string(RRR_SOURCE_DIR) + "/configs/paper.yaml"));
}

TEST_CASE("ik, fk, workspace and fis ignore a trajectory they do not use", "[cli]") {
  const std::string cfg = tmp("far.yaml");
  std::ofstream(cfg) << "trajectory:\n  center: [5, 5]\n";
  CHECK(rrr_sim("run " + cfg + " -o " + tmp("far-out")).status == 2);
  CHECK(rrr_sim("ik 0.5 0.3 0 -c " + cfg).status == 0);
  CHECK(rrr_sim("fk 0.5 1.5 2.8 -c " + cfg).status == 0);
  CHECK(rrr_sim("workspace " + cfg + " --grid 3 -o -").status == 0);
  CHECK(rrr_sim("fis export " + cfg + " --format fll -o -").status == 0);
}

TEST_CASE("rrr-sim run --set switches a trajectory's type with a note", "[cli]") {
  const Outcome o =
      rrr_sim("run -o " + tmp("switch") +
              " --set trajectory.type=line --set 'trajectory.from=[0.5, 0.28, 0]' --set "
              "'trajectory.to=[0.51, 0.29, 0]' --set trajectory.duration=0.05");
  INFO(o.err);
  CHECK(o.status == 0);
  CHECK(o.err.find("warning: --set trajectory.type=line: dropped trajectory.center") !=
        std::string::npos);
}

TEST_CASE("ik, fk and fis refuse a wrong type in a part they do not use, not its values", "[cli]") {
  const std::string cfg = tmp("unused.yaml");
  auto status = [&](const std::string& yaml, const std::string& command) {
    std::ofstream(cfg) << yaml;
    const Outcome o = rrr_sim(command + " -c " + cfg);
    INFO(yaml << "--> " << o.err);
    return o.status;
  };
  const std::string ik = "ik 0.5 0.28 0", fk = "fk 0.5 1.5 2.8";
  // Values (a sensing block without sampled control, a delay or a noise out of range).
  CHECK(status("sensing: {}\n", ik) == 0);
  CHECK(status("sensing: {delay_samples: 99}\n", ik) == 0);
  CHECK(status("sensing: {angle_noise: -1}\n", fk) == 0);
  // Types, refused as `run` refuses them.
  CHECK(status("tuning: {monte_carlo: {count: 2, vary_noise_seed: maybe}}\n", ik) == 2);
  CHECK(status("trajectory: {type: waypoints, points: [[0, 1]]}\n", ik) == 2);
  CHECK(status("trajectory: {type: line, to: [0.5, 0.3, 0]}\n", fk) == 2);
  // fis export takes the config as its argument.
  std::ofstream(cfg) << "sensing: {delay_samples: 99}\n";
  CHECK(rrr_sim("fis export " + cfg + " --format fll -o -").status == 0);
}

TEST_CASE(
    "The --set option works on every command that reads a config, as the same value in a file",
    "[cli]") {
  // Each command's answer with --set is the answer with the value written into a config file,
  // and differs from the default's (so the --set was not ignored).
  const std::string file = tmp("set.yaml");
  std::ofstream(file) << "manipulator: {l1: 0.42}\n"
                         "controllers:\n  - {name: f, type: fuzzy_pd, breakpoints: "
                         "{error: [0.1, 0.3], rate: [0.2, 0.5]}}\n";
  const std::string sets =
      " --set manipulator.l1=0.42 --set 'controllers=[{name: f, type: fuzzy_pd}]'"
      " --set 'controllers.0.breakpoints={error: [0.1, 0.3], rate: [0.2, 0.5]}'";
  const std::vector<std::pair<std::string, std::string>> commands = {
      {"ik 0.5 0.3 0", " -c "},
      {"fk 1.4 3.6 -0.25", " -c "},
      {"workspace --grid 5 -o -", " "},
      {"fis eval --grid 7 -o -", " "},
      {"fis export --format fll -o -", " "}};
  for (const auto& [command, config_flag] : commands) {
    INFO(command);
    const Outcome by_set = rrr_sim(command + sets);
    const Outcome by_file = rrr_sim(command + config_flag + file);
    const Outcome by_default = rrr_sim(command);
    INFO(by_set.err);
    REQUIRE(by_set.status == 0);
    REQUIRE(by_file.status == 0);
    CHECK(by_set.out == by_file.out);
    CHECK(by_set.out != by_default.out);
    // The same rules: an unknown key and a malformed --set are refused alike (exit 2).
    const Outcome unknown = rrr_sim(command + " --set manipulator.l9=1");
    CHECK(unknown.status == 2);
    CHECK(unknown.err.find("l9") != std::string::npos);
    const Outcome malformed = rrr_sim(command + " --set manipulator.l1");
    CHECK(malformed.status == 2);
    CHECK(malformed.err == "error: --set manipulator.l1: expected KEY=VALUE\n");
  }
}

TEST_CASE("config --choices KEY prints the words of a choice key, for the completion", "[cli]") {
  for (const auto& [key, words] : rrr::config_choices()) {
    INFO(key);
    std::string expected;
    for (const std::string& w : words) expected += w + "\n";
    std::string typed = key;  // as a user types it, with list indices
    for (size_t n; (n = typed.find(".N")) != std::string::npos;) typed.replace(n, 2, ".1");
    CHECK(rrr_sim("config --choices " + typed).out == expected);
  }
  CHECK(rrr_sim("config --choices trajectory.type").out == "circle\nline\nwaypoints\ncsv\n");
  CHECK(rrr_sim("config --choices manipulator.l1").out.empty());  // a key, not a choice
  const Outcome o = rrr_sim("config --choices manipulator.l9");
  CHECK(o.status == 2);
  CHECK(o.err.find("not a config key") != std::string::npos);
}
