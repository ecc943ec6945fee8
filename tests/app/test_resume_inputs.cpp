// SPDX-License-Identifier: BSD-3-Clause
// tune --resume checks every input the tune read (interface.md round 4): the config file, the
// .fis/.fll, CSV trajectories and torques, each by a hash kept in the checkpoint. A changed
// file is refused (exit 2, naming it) with nothing touched; put back, the resume goes on.
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "rrr/app/tune/checkpoint.hpp"
#include "rrr/io/config.hpp"
#include "support.hpp"
#include "support/files.hpp"
#include "support/process.hpp"

namespace fs = std::filesystem;
using namespace rrr;

namespace {

using test::Outcome;
using test::sh;
using test::slurp;

void spit(const std::string& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

std::string tmp(const std::string& name) {
  const std::string d =
      std::string(TEST_TMP_DIR) + "/resume-inputs-" + std::to_string(::getpid()) + "-" + name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

const std::string kShort =
    " -q --set trajectory.duration=0.6 --set simulation.output_dt=2e-3 --population 4 ";

/// A tune of config into out, killed (SIGKILL) once its first checkpoint is on the disk.
void killed_tune(const std::string& config, const std::string& out) {
  const Outcome o =
      sh("(" + std::string(RRR_SIM_BINARY) + " tune" + kShort + "--generations 100000 -o " + out +
         " " + config + " & pid=$!; n=0; while [ ! -e " + out +
         "/checkpoint.txt ] && [ $n -lt 1200 ]; do sleep 0.05; n=$((n+1)); done; "
         "sleep 0.2; kill -KILL $pid; wait $pid)");
  REQUIRE(fs::exists(out + "/checkpoint.txt"));
}

/// A resume of config's tune in out, interrupted (SIGINT) after a second unless it ended first:
/// a search this small may exhaust its space (model.md 6b) before the second is up.
Outcome resume(const std::string& config, const std::string& out) {
  return sh("(" + std::string(RRR_SIM_BINARY) + " tune" + kShort +
            "--generations 100000 --resume -o " + out + " " + config +
            " & pid=$!; n=0; while kill -0 $pid 2>/dev/null && [ $n -lt 20 ]; do sleep 0.05; "
            "n=$((n+1)); done; kill -INT $pid 2>/dev/null; wait $pid)");
}

/// The resume went on with the search: interrupted in a later generation, or ended with the
/// tuned controller in its table.
bool search_went_on(const Outcome& o) {
  return o.err.find("interrupted after generation") != std::string::npos ||
         (o.status == 0 && o.out.find("_tuned") != std::string::npos);
}

/// Edits `file` between a killed tune of `config` and its resume: refused naming the file,
/// the output folder untouched; the file put back, the resume is accepted.
void check_edit_refused(const std::string& config, const std::string& file, const std::string& from,
                        const std::string& to) {
  const std::string out = fs::path(config).parent_path().string() + "/out";
  killed_tune(config, out);
  const std::string original = slurp(file);
  const size_t at = original.find(from);
  REQUIRE(at != std::string::npos);
  spit(file, original.substr(0, at) + to + original.substr(at + from.size()));
  const auto before = test::snapshot(out);
  const Outcome o = sh(std::string(RRR_SIM_BINARY) + " tune" + kShort +
                       "--generations 100000 --resume -o " + out + " " + config);
  INFO(o.err);
  CHECK(o.status == 2);
  CHECK(o.err.find("the input " + file + " differs from the one the checkpoint was made with") !=
        std::string::npos);
  CHECK(std::count(o.err.begin(), o.err.end(), '\n') == 1);
  CHECK(test::snapshot(out) == before);
  spit(file, original);
  const Outcome back = resume(config, out);
  INFO(back.err);
  CHECK(back.err.find("differs") == std::string::npos);
  CHECK(search_went_on(back));
}

}  // namespace

TEST_CASE("tune --resume refuses an edited .fis, naming it, and touches nothing",
          "[tuning][resume][cli]") {
  const std::string d = tmp("fis");
  fs::copy_file(std::string(RRR_SOURCE_DIR) + "/configs/my_flc.yaml", d + "/my_flc.yaml");
  fs::copy_file(std::string(RRR_SOURCE_DIR) + "/configs/my_flc.fis", d + "/my_flc.fis");
  // One set of the file moved (NS's centre -0.5 to -0.45): the file still loads.
  check_edit_refused(d + "/my_flc.yaml", d + "/my_flc.fis", "'NS':'gaussmf',[0.2123 -0.5]",
                     "'NS':'gaussmf',[0.2123 -0.45]");
}

TEST_CASE("tune --resume refuses an edited CSV trajectory, naming it, and touches nothing",
          "[tuning][resume][cli]") {
  const std::string d = tmp("csv");
  spit(d + "/poses.csv", "t,x,y,phi\n0,0.5,0.29,0\n0.3,0.52,0.3,0.02\n0.6,0.5,0.29,0\n");
  spit(d + "/case.yaml", "trajectory: {type: csv, duration: 0.6, file: poses.csv}\n");
  check_edit_refused(d + "/case.yaml", d + "/poses.csv", "0.52,0.3,", "0.521,0.3,");
}

TEST_CASE("tune --resume refuses an edited config file, naming it", "[tuning][resume][cli]") {
  const std::string d = tmp("config");
  spit(d + "/case.yaml", "trajectory: {type: circle, radius: 0.1}\n");
  // A comment: the same resolved config, another file.
  check_edit_refused(d + "/case.yaml", d + "/case.yaml", "radius: 0.1}", "radius: 0.1}  # edited");
}

TEST_CASE("The tune's input files: the config, CSV trajectories and torques, .fis/.fll",
          "[tuning][resume]") {
  const std::string d = tmp("list");
  spit(d + "/poses.csv", "t,x,y,phi\n0,0.5,0.29,0\n0.5,0.52,0.3,0.05\n1,0.5,0.29,0\n");
  spit(d + "/other.csv", "t,x,y,phi\n0,0.5,0.29,0\n1,0.51,0.29,0\n");
  spit(d + "/torques.csv", "t,tau1,tau2,tau3\n0,0,0,0\n1,0.1,0.2,0.3\n");
  fs::copy_file(std::string(RRR_SOURCE_DIR) + "/configs/my_flc.fis", d + "/my_flc.fis");
  spit(d + "/c.yaml",
       "trajectory: {type: csv, duration: 1, file: poses.csv}\n"
       "controllers:\n"
       "  - {name: ol, type: open_loop, torque: {type: csv, file: torques.csv}}\n"
       "  - {name: f, type: fis, file: my_flc.fis, scaling: {se: 10, sce: 1, su: 2}}\n"
       "tuning:\n  controller: f\n  genes: scaling\n"
       "  scenarios:\n    - {name: s, trajectory: {type: csv, duration: 1, file: other.csv}}\n");
  const Config c = load_config_file(d + "/c.yaml", {});
  const std::vector<std::string> files = tune_input_files(c, {d + "/c.yaml"});
  const std::vector<std::string> expected = {d + "/c.yaml", d + "/poses.csv", d + "/other.csv",
                                             d + "/torques.csv", d + "/my_flc.fis"};
  CHECK(files == expected);
  // Each hashed: one line per file, the hash changing with any byte.
  const std::string h = input_hashes(files);
  CHECK(std::count(h.begin(), h.end(), '\n') == 5);
  spit(d + "/torques.csv", "t,tau1,tau2,tau3\n0,0,0,0\n1,0.1,0.2,0.4\n");
  const std::string changed = input_hashes(files);
  std::istringstream was(h), is(changed);
  int line = 0;
  for (std::string a, b; std::getline(was, a) && std::getline(is, b); ++line)
    CHECK((a == b) == (line != 3));  // the torques' line alone
  CHECK_THROWS_WITH(input_hashes({d + "/missing.csv"}), Catch::Contains(d + "/missing.csv"));
}

TEST_CASE("The tune's input files hold a fis_pid's schedule and every actuator's file",
          "[tuning][resume]") {
  const std::string d = tmp("list_schedule");
  const std::string configs = std::string(RRR_SOURCE_DIR) + "/configs/";
  for (const char* f :
       {"baseline_gains.fis", "per_actuator_1.fis", "per_actuator_2.fis", "per_actuator_3.fis"})
    fs::copy_file(configs + f, d + "/" + f);
  spit(d + "/c.yaml",
       "controllers:\n"
       "  - {name: s, type: fis_pid, file: baseline_gains.fis, kp: 80, kd: 8,"
       " schedule: {kp: dKp, kd: dKd}, scaling: {se: 10, sce: 1}}\n"
       "  - {name: j, type: fis, file: [per_actuator_1.fis, per_actuator_2.fis,"
       " per_actuator_3.fis], scaling: {se: 10, sce: 1, su: 2}}\n"
       "tuning:\n  controller: s\n  genes: scaling\n");
  const Config c = load_config_file(d + "/c.yaml", {});
  const std::vector<std::string> expected = {d + "/c.yaml", d + "/baseline_gains.fis",
                                             d + "/per_actuator_1.fis", d + "/per_actuator_2.fis",
                                             d + "/per_actuator_3.fis"};
  CHECK(tune_input_files(c, {d + "/c.yaml"}) == expected);
}
