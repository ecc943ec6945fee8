// SPDX-License-Identifier: BSD-3-Clause
// The run files (io/results): the two large tables stream into their files with exactly the
// bytes of the string tables, and a run's files fail together: a write failing in the middle
// of a table leaves the earlier run's files and no temporary.
#include <unistd.h>

#include <catch2/catch.hpp>
#include <filesystem>
#include <string>

#include "rrr/io/config.hpp"
#include "rrr/io/results.hpp"
#include "support/controllers.hpp"
#include "support/files.hpp"
#include "support/process.hpp"

using namespace rrr;
namespace fs = std::filesystem;

namespace {

std::string tmp(const std::string& name) {
  return test::scratch_path("results", name);
}

/// The temporary name write_temporary gives path in this process.
std::string temporary_of(const std::string& path) {
  return path + ".tmp-" + std::to_string(::getpid());
}

}  // namespace

TEST_CASE("trajectory.csv and torques.csv stream into their files as the string tables", "[io]") {
  // Sensing and the fuzzy PD: every optional column; 0.5 s at 1 ms, several buffers per table.
  const Config c =
      load_default_config({"trajectory.duration=0.5", "simulation.output_dt=1e-3",
                           "simulation.control_dt=1e-3", "sensing.encoder_counts=4096"});
  const ControllerRun r = test::run_on_nominal(c, test::controller_named(c, "fuzzy_pd"));
  REQUIRE(r.result.sensed);
  const std::string trajectory = tmp("trajectory.csv"), torques = tmp("torques.csv");
  rename_into_place(
      write_temporary(trajectory, [&](TextSink& out) { write_trajectory_csv(out, r.result); }),
      trajectory);
  rename_into_place(
      write_temporary(torques, [&](TextSink& out) { write_torques_csv(out, r.result, kFuzzyPdColumns); }),
      torques);
  CHECK(trajectory_csv(r.result).size() > 3 * FileSink::kBufferBytes);
  CHECK(torques_csv(r.result, kFuzzyPdColumns).size() > 3 * FileSink::kBufferBytes);
  CHECK(test::slurp(trajectory) == trajectory_csv(r.result));
  CHECK(test::slurp(torques) == torques_csv(r.result, kFuzzyPdColumns));
}

TEST_CASE("A run's files written mid-table onto a full disk: the earlier files stay, no temporary",
          "[io]") {
  // 0.5 s at 1 ms: torques.csv is larger than the sink's buffer, so its writes fail mid-table.
  Config c = load_default_config({"trajectory.duration=0.5", "simulation.output_dt=1e-3",
                                  "controllers=[{name: pd, type: pd}]"});
  std::vector<ControllerRun> runs = test::run_every_controller(c);
  const std::string dir = tmp("run");
  fs::remove_all(dir);
  write_run_files(dir, c, runs);
  const std::string torques = dir + "/pd/torques.csv";
  REQUIRE(test::slurp(torques).size() > FileSink::kBufferBytes);
  std::vector<std::pair<std::string, std::string>> earlier;  // file, bytes
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file()) earlier.emplace_back(e.path().string(), test::slurp(e.path()));
  REQUIRE(earlier.size() == 5);

  // A shorter run whose torques.csv temporary is /dev/full (a link in its place): the write
  // fails with ENOSPC after trajectory.csv's temporary was staged.
  runs[0].result.samples.pop_back();
  fs::create_symlink("/dev/full", temporary_of(torques));
  CHECK_THROWS_WITH(write_run_files(dir, c, runs),
                    torques + ": cannot write (No space left on device)");
  for (const auto& [file, bytes] : earlier) CHECK(test::slurp(file) == bytes);
  for (const auto& e : fs::recursive_directory_iterator(dir))
    CHECK(e.path().string().find(".tmp-") == std::string::npos);
}
