// SPDX-License-Identifier: BSD-3-Clause
// A tune of a controller with one FIS per actuator (model.md "Round-4 decisions": genes are per
// file): each file's own scaling and `mf` genes, named by actuator in history.csv; tuned.1.fis,
// tuned.2.fis and tuned.3.fis beside tuned.yaml, listed in the manifest; a run of tuned.yaml
// reproduces the tuned row; tuning.mf's "aN." prefix names one file's sets alone.
#include <filesystem>
#include <set>

#include "rrr/io/actuator_config.hpp"
#include "rrr/io/config.hpp"
#include "support.hpp"
#include "support/process.hpp"

namespace fs = std::filesystem;
using namespace rrr::test;

namespace {

/// summary.csv's row of a controller, as text cells.
std::vector<std::string> summary_row(const std::string& path, const std::string& name) {
  for (const std::vector<std::string>& r : text_rows(path))
    if (!r.empty() && r[0] == name) return r;
  FAIL("no row " << name << " in " << path);
  return {};
}

}  // namespace

TEST_CASE("A tune of three files tunes each file's genes and writes tuned.1..3 that reproduce it",
          "[per_actuator][tuning]") {
  const std::string dir = scratch_path("per_actuator", "tune");
  fs::remove_all(dir);
  const Outcome t = rrr_sim(
      "tune -q " + std::string(RRR_SOURCE_DIR) + "/configs/per_actuator.yaml -o " + dir +
      "/t --set trajectory.duration=0.2 --set tuning.population=6 --set tuning.generations=2 "
      "--set 'tuning.genes=[scaling, mf]' --set 'tuning.mf=[error.ZE, a2.de_hat.PB]'");
  INFO(t.err);
  REQUIRE(t.status == 0);
  // The genes: each actuator's three scaling genes and its ZE set's two (actuator 2: PB's of
  // its rate input too), each name once.
  const std::vector<std::string> header = text_rows(dir + "/t/history.csv").front();
  const std::set<std::string> unique(header.begin(), header.end());
  CHECK(unique.size() == header.size());
  for (const char* gene : {"best_a1_g_se", "best_a2_g_se", "best_a3_g_su"})
    CHECK(unique.count(gene) == 1);
  size_t mf[3] = {0, 0, 0};
  for (const std::string& h : header)
    for (int i = 0; i < 3; ++i)
      if (h.rfind("best_a" + std::to_string(i + 1) + "_mf", 0) == 0) ++mf[i];
  CHECK(mf[0] == 2);
  CHECK(mf[1] == 4);
  CHECK(mf[2] == 2);
  // tuned.yaml's controller reads the three tuned files, listed in the manifest.
  const rrr::Config tuned = rrr::load_config_file(dir + "/t/tuned.yaml", {});
  const rrr::ControllerConfig* k = nullptr;
  for (const rrr::ControllerConfig& c : tuned.controllers)
    if (c.name == "joints_tuned") k = &c;
  REQUIRE(k);
  REQUIRE(rrr::has_actuator_files(*k));
  const std::string manifest = slurp(dir + "/t/.rrr-sim");
  for (int i = 0; i < 3; ++i) {
    const std::string file = "tuned." + std::to_string(i + 1) + ".fis";
    CHECK(rrr::actuator_file(*k, i) == fs::weakly_canonical(dir + "/t/" + file).string());
    CHECK(manifest.find("\n" + file + "\n") != std::string::npos);
  }
  // Each actuator has its own scaling (actuator 2's file is twice as wide: level 1's S_e
  // doubles, and the genes move each apart).
  CHECK(rrr::actuator_scaling(*k, 1).se != rrr::actuator_scaling(*k, 0).se);
  // A run of tuned.yaml reproduces the tuned row.
  const Outcome r = rrr_sim("run -q " + dir + "/t/tuned.yaml -o " + dir + "/r");
  INFO(r.err);
  REQUIRE(r.status == 0);
  const std::vector<std::string> a = summary_row(dir + "/t/summary.csv", "joints_tuned"),
                                 b = summary_row(dir + "/r/summary.csv", "joints_tuned");
  REQUIRE(a.size() > 9);
  REQUIRE(b.size() > 9);
  CHECK(a[1] == b[1]);  // max_e_xy
  CHECK(a[9] == b[9]);  // max |tau|
}

TEST_CASE(
    "A tune of three files at a configured scaling list shows each file's level 1 and the "
    "untuned list",
    "[per_actuator][tuning]") {
  // Its `joints_level1` row is the three files each at its own level-1 scaling (a run with
  // scaling: auto), its `joints` row the configured list (a run of it), not a mix of the two.
  const std::string dir = scratch_path("per_actuator", "configured");
  fs::remove_all(dir);
  const std::string config = std::string(RRR_SOURCE_DIR) + "/configs/per_actuator.yaml";
  const std::string list =
      " --set 'controllers.1.scaling=[{se: 12, sce: 1, su: 2}, {se: 20, sce: 2, su: 2},"
      " {se: 8, sce: 1, su: 2}]'";
  const std::string shorter = " --set trajectory.duration=0.2";
  const Outcome t = rrr_sim("tune -q " + config + " -o " + dir + "/t" + shorter + list +
                            " --set tuning.population=4 --set tuning.generations=1");
  INFO(t.err);
  REQUIRE(t.status == 0);
  const Outcome auto_run = rrr_sim("run -q " + config + " -o " + dir + "/auto" + shorter);
  const Outcome list_run = rrr_sim("run -q " + config + " -o " + dir + "/list" + shorter + list);
  REQUIRE(auto_run.status == 0);
  REQUIRE(list_run.status == 0);
  const std::vector<std::string> level1 = summary_row(dir + "/t/summary.csv", "joints_level1"),
                                 untuned = summary_row(dir + "/t/summary.csv", "joints"),
                                 at_auto = summary_row(dir + "/auto/summary.csv", "joints"),
                                 at_list = summary_row(dir + "/list/summary.csv", "joints");
  CHECK(level1[1] == at_auto[1]);  // max_e_xy
  CHECK(level1[9] == at_auto[9]);  // max |tau|
  CHECK(untuned[1] == at_list[1]);
  CHECK(untuned[9] == at_list[9]);
}

TEST_CASE("A fuzzy_pd with a scaling per actuator is not tuned: exit 2, nothing written",
          "[per_actuator][tuning]") {
  const std::string dir = scratch_path("per_actuator", "fuzzy_pd_list");
  fs::remove_all(dir);
  const Outcome t =
      rrr_sim("tune -q -o " + dir +
              " --set 'controllers.1.scaling=[{se: 10, sce: 1, su: 2}, {se: 12, sce: 1, su: 2},"
              " {se: 8, sce: 1, su: 2}]'");
  CHECK(t.status == 2);
  CHECK_THAT(t.err, Catch::Contains("tuning.controller") && Catch::Contains("per actuator"));
  CHECK_FALSE(fs::exists(dir));
}
