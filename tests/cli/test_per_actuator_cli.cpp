// SPDX-License-Identifier: BSD-3-Clause
// One FIS per actuator at the command line (model.md 5c, "Round-4 decisions"): `file` and
// `scaling` lists refused with one line naming the file, line and key (exit 2, nothing
// written); a run's config.yaml writes the lists back and runs again the same; `fis eval`,
// `fis export` and `fis describe --actuator N` are that file's alone; a single file serves
// every actuator.
#include <filesystem>
#include <fstream>

#include "support.hpp"
#include "support/process.hpp"

namespace fs = std::filesystem;
using namespace rrr::test;

namespace {

const std::string kConfigs = std::string(RRR_SOURCE_DIR) + "/configs/";
const std::string kData = std::string(RRR_SOURCE_DIR) + "/tests/data/fis/";

std::string scratch(const std::string& name) {
  const std::string d = scratch_path("per_actuator", name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

void write(const std::string& path, const std::string& text) {
  std::ofstream(path) << text;
}

/// A config of one `fis` controller whose `file:` line is `file` (line 5 of the config).
std::string config_text(const std::string& file, const std::string& scaling,
                        const std::string& type = "fis", const std::string& extra = "") {
  return "trajectory: {type: circle, duration: 0.2}\n"
         "controllers:\n"
         "  - name: mine\n"
         "    type: " +
         type +
         "\n"
         "    file: " +
         file + "\n    scaling: " + scaling + "\n    kp: 10\n    kd: 1\n" + extra;
}

/// Runs `rrr-sim run` on the config text; a refusal must be one line, exit 2, nothing written.
Outcome refused_run(const std::string& dir, const std::string& text) {
  write(dir + "/c.yaml", text);
  const Outcome o = rrr_sim("run -q " + dir + "/c.yaml -o " + dir + "/out");
  CHECK(o.status == 2);
  CHECK(std::count(o.err.begin(), o.err.end(), '\n') == 1);
  CHECK(!fs::exists(dir + "/out"));
  return o;
}

}  // namespace

TEST_CASE("Lists of the wrong length and files that do not match are refused, naming the key",
          "[per_actuator][cli]") {
  const std::string dir = scratch("refused");
  const std::string f = kConfigs + "my_flc.fis";
  const std::string s = "{se: 10, sce: 1, su: 2}";
  for (const std::string& list :
       {"[" + f + ", " + f + "]", "[" + f + ", " + f + ", " + f + ", " + f + "]"}) {
    const Outcome o = refused_run(dir, config_text(list, s));
    CHECK(o.err.find(dir + "/c.yaml:5:11: controllers.0.file must be one file or a list of three, "
                           "one per actuator (got a list of ") != std::string::npos);
  }
  // A scaling list of two.
  const Outcome two = refused_run(dir, config_text(f, "[" + s + ", " + s + "]"));
  CHECK(two.err.find("c.yaml:6:14: controllers.0.scaling must be one mapping or a list of three, "
                     "one per actuator (got a list of 2)") != std::string::npos);
  // A second file of another input count than the first.
  const Outcome count =
      refused_run(dir, config_text("[" + f + ", " + kData + "one_input.fis, " + f + "]", s));
  CHECK(count.err.find("controllers.0.file.1 '" + kData + "one_input.fis' has 1 inputs but '" + f +
                       "' (actuator 1's) has 2") != std::string::npos);
  // A schedule naming an output that the third file lacks.
  std::string renamed = slurp(kData + "gains_zero.fis");
  renamed.replace(renamed.find("Name='dKd'"), 10, "Name='dD'");
  write(dir + "/renamed.fis", renamed);
  const std::string g = kData + "gains_zero.fis";
  const Outcome schedule =
      refused_run(dir, config_text("[" + g + ", " + g + ", renamed.fis]", "{se: 10, sce: 1}",
                                   "fis_pid", "    ki: 0\n    schedule: {kd: dKd}\n"));
  CHECK(schedule.err.find("controllers.0.schedule.kd '" + dir +
                          "/renamed.fis' has no output named 'dKd'") != std::string::npos);
  // Files of two tools without a centroid named: their defaults differ.
  const Outcome tools =
      refused_run(dir, config_text("[" + f + ", " + kData + "two_outputs.fll, " + f + "]", s));
  CHECK(tools.err.find("controllers.0.file.1 '" + kData + "two_outputs.fll' and '" + f +
                       "' are files of two tools") != std::string::npos);
}

TEST_CASE("A run writes the lists to config.yaml, which runs again the same",
          "[per_actuator][cli]") {
  const std::string dir = scratch("written");
  const Outcome a = rrr_sim("run -q " + kConfigs + "per_actuator.yaml -o " + dir + "/a");
  INFO(a.err);
  REQUIRE(a.status == 0);
  const std::string written = slurp(dir + "/a/config.yaml");
  CHECK(written.find("per_actuator_2.fis") != std::string::npos);
  const Outcome b = rrr_sim("run -q " + dir + "/a/config.yaml -o " + dir + "/b");
  INFO(b.err);
  REQUIRE(b.status == 0);
  CHECK(slurp(dir + "/a/joints/trajectory.csv") == slurp(dir + "/b/joints/trajectory.csv"));
}

TEST_CASE("fis eval, export and describe --actuator N are that actuator's file alone",
          "[per_actuator][cli]") {
  const std::string dir = scratch("eval");
  const std::string s = "{se: 10, sce: 1, su: 2}";
  const std::string inference = "    inference: {centroid: matlab}\n";
  write(dir + "/three.yaml",
        config_text("[" + kConfigs + "per_actuator_1.fis, " + kConfigs + "per_actuator_3.fis, " +
                        kConfigs + "per_actuator_2.fis]",
                    s, "fis", inference));
  write(dir + "/alone.yaml", config_text(kConfigs + "per_actuator_3.fis", s, "fis", inference));
  for (const std::string& cmd :
       std::vector<std::string>{"eval --grid 5", "export --format fll", "describe --grid 5"}) {
    INFO(cmd);
    const Outcome two = rrr_sim("fis " + cmd + " " + dir + "/three.yaml --actuator 2 -o -");
    const Outcome alone = rrr_sim("fis " + cmd + " " + dir + "/alone.yaml -o -");
    const Outcome first = rrr_sim("fis " + cmd + " " + dir + "/three.yaml -o -");
    INFO(two.err << alone.err);
    REQUIRE(two.status == 0);
    REQUIRE(alone.status == 0);
    if (cmd.rfind("describe", 0) == 0) {
      // The picture says whose system it draws.
      CHECK(two.out.find(",\"actuator\":2,\"actuators\":3}") != std::string::npos);
      CHECK(two.out.substr(0, two.out.find(",\"actuator\":")) ==
            alone.out.substr(0, alone.out.size() - 2));
    } else {
      CHECK(two.out == alone.out);
    }
    CHECK(first.out != two.out);
    // One file serves all three actuators: --actuator 3 of it is the same system.
    const Outcome three = rrr_sim("fis " + cmd + " " + dir + "/alone.yaml --actuator 3 -o -");
    CHECK(three.status == 0);
    CHECK(three.out == alone.out);
  }
  // The C export of actuator 2 is its file with its scaling (the same name in two folders).
  fs::create_directories(dir + "/two");
  fs::create_directories(dir + "/alone");
  REQUIRE(
      rrr_sim("fis export " + dir + "/three.yaml --actuator 2 --format c -o " + dir + "/two/ctl.c")
          .status == 0);
  REQUIRE(
      rrr_sim("fis export " + dir + "/alone.yaml --format c -o " + dir + "/alone/ctl.c").status ==
      0);
  CHECK(slurp(dir + "/two/ctl.c") == slurp(dir + "/alone/ctl.c"));
  CHECK(slurp(dir + "/two/ctl.h") == slurp(dir + "/alone/ctl.h"));
  // No actuator 4 (nor 0): exit 2, nothing written.
  for (const char* n : {"0", "4"}) {
    const Outcome o =
        rrr_sim("fis eval " + dir + "/three.yaml --actuator " + n + " -o " + dir + "/e.csv");
    CHECK(o.status == 2);
    CHECK(o.err.find("--actuator") != std::string::npos);
    CHECK(!fs::exists(dir + "/e.csv"));
  }
}
