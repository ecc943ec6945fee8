// SPDX-License-Identifier: BSD-3-Clause
// `type: fis` controllers (model.md 6b) in run, fis eval and tune: the paper's fuzzy PD
// exported to .fis and imported back runs the built-in one's trajectory bit for bit; the file
// is found relative to the config; a fault in it is one line naming the config key and the
// file's own line; level 2 tunes an imported controller's scaling (tuning.genes: scaling) as
// it tunes the built-in one's, and refuses to tune its breakpoints.
#include <filesystem>
#include <fstream>

#include "rrr/app/assembly.hpp"
#include "rrr/io/config.hpp"
#include "rrr/io/fis_export.hpp"
#include "rrr/io/fis_import.hpp"
#include "rrr/sim/simulator.hpp"
#include "support.hpp"
#include "support/process.hpp"

namespace fs = std::filesystem;
using namespace rrr::test;

namespace {

std::string scratch(const std::string& name) {
  const std::string d = scratch_path("imported", name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

void write(const std::string& path, const std::string& text) {
  std::ofstream(path) << text;
}

/// A config of the paper's case whose second controller reads `file` (relative to it).
std::string imported_config(const std::string& file, const std::string& extra = "") {
  return "trajectory: {type: circle, duration: 0.3}\n"
         "controllers:\n"
         "  - name: mine\n"
         "    type: fis\n"
         "    file: " +
         file +
         "\n"
         "    scaling: {se: 10, sce: 1, su: 2}\n" +
         extra;
}

/// history.csv's rows without its four breakpoint columns (best_s1_error .. best_s2_rate),
/// which the built-in controller fills with its fixed breakpoints and an imported one leaves
/// empty; those cells are returned in `breakpoints`.
std::vector<std::vector<std::string>> history_but_breakpoints(
    const std::string& path, std::vector<std::vector<std::string>>* breakpoints = nullptr) {
  std::vector<std::vector<std::string>> rows = text_rows(path);
  REQUIRE(rows.size() >= 2);
  REQUIRE(rows[0].size() == 12);
  REQUIRE(rows[0][4] == "best_s1_error");
  REQUIRE(rows[0][7] == "best_s2_rate");
  for (auto& r : rows) {
    REQUIRE(r.size() == 12);
    if (breakpoints) breakpoints->push_back({r.begin() + 4, r.begin() + 8});
    r.erase(r.begin() + 4, r.begin() + 8);
  }
  return rows;
}

/// The paper's fuzzy PD tuned twice under `common` (a config up to the controller's type):
/// built in (dir/a) and exported to .fis and imported (dir/b), with MATLAB's centroid on 101
/// samples, the one the exported .fis carries.
void tune_built_in_and_imported(const std::string& dir, const std::string& common) {
  write(dir + "/built_in.yaml",
        common + "    type: fuzzy_pd\n    inference: {method: min-max, samples: 101}\n");
  REQUIRE(rrr_sim("fis export " + dir + "/built_in.yaml --format fis -o " + dir + "/fuzzy_pd.fis")
              .status == 0);
  write(dir + "/imported.yaml", common + "    type: fis\n    file: fuzzy_pd.fis\n");
  const Outcome a = rrr_sim("tune -q " + dir + "/built_in.yaml -o " + dir + "/a");
  const Outcome b = rrr_sim("tune -q " + dir + "/imported.yaml -o " + dir + "/b");
  INFO(a.err << b.err);
  REQUIRE(a.status == 0);
  REQUIRE(b.status == 0);
}

}  // namespace

TEST_CASE("The paper's fuzzy PD exported to .fis and imported runs the same trajectory",
          "[imported][simulation]") {
  // MATLAB's 101-point centroid (the exported .fis's own), and the exact one: the built-in's
  // default, `inference.centroid: exact` for the imported controller (model.md 6b).
  for (const int samples : {101, 0}) {
    INFO("samples " << samples);
    const rrr::Config c =
        rrr::load_default_config({"controllers.1.inference.samples=" + std::to_string(samples)});
    const rrr::ControllerConfig& built_in = c.controllers[1];
    rrr::ControllerConfig imported = built_in;
    imported.type = rrr::ControllerType::Fis;
    imported.fis = std::make_shared<const rrr::InferenceSystem::Description>(
        rrr::parse_fis_text(rrr::fis_text(rrr::describe(built_in)), "fuzzy_pd.fis", false, ""));
    imported.centroid = samples ? rrr::ImportedCentroid::Matlab : rrr::ImportedCentroid::Exact;
    // The surfaces to 1e-12 (model.md 6b), here to the bit.
    const rrr::InferenceSystem f = rrr::make_inference_system(built_in),
                               g = rrr::make_inference_system(imported);
    double gap = 0.0;
    for (int i = 0; i <= 100; ++i)
      for (int j = 0; j <= 100; ++j) {
        const double e = -1.1 + 2.2 * i / 100, de = -1.1 + 2.2 * j / 100;
        gap = std::max(gap, std::abs(f.evaluate(e, de) - g.evaluate(e, de)));
      }
    CHECK(gap == 0.0);
    const auto trajectory = rrr::make_trajectory(c.trajectory);
    const rrr::SimulationResult a =
        rrr::simulate(c.manipulator, *trajectory, rrr::make_control_law(built_in), c.simulation);
    const rrr::SimulationResult b =
        rrr::simulate(c.manipulator, *trajectory, rrr::make_control_law(imported), c.simulation);
    REQUIRE(a.complete);
    REQUIRE(b.complete);
    REQUIRE(a.samples.size() == b.samples.size());
    CHECK(a.rhs_evals == b.rhs_evals);
    double worst = 0.0;
    for (size_t k = 0; k < a.samples.size(); ++k)
      worst =
          std::max({worst, (a.samples[k].q - b.samples[k].q).cwiseAbs().maxCoeff(),
                    (a.samples[k].control.tau - b.samples[k].control.tau).cwiseAbs().maxCoeff()});
    CHECK(worst == 0.0);
  }
}

TEST_CASE("run with centroid: exact writes the built-in fuzzy PD's trajectory.csv byte for byte",
          "[imported][cli]") {
  const std::string dir = scratch("exact");
  REQUIRE(rrr_sim("fis export --format fis -o " + dir + "/fuzzy_pd.fis").status == 0);
  REQUIRE(rrr_sim("run -q -o " + dir + "/a").status == 0);
  write(dir + "/c.yaml",
        "controllers:\n  - name: mine\n    type: fis\n    file: fuzzy_pd.fis\n"
        "    scaling: {se: 10, sce: 1, su: 2}\n    inference: {centroid: exact}\n");
  const Outcome b = rrr_sim("run -q " + dir + "/c.yaml -o " + dir + "/b");
  INFO(b.err);
  REQUIRE(b.status == 0);
  CHECK(slurp(dir + "/a/fuzzy_pd/trajectory.csv") == slurp(dir + "/b/mine/trajectory.csv"));
  CHECK(slurp(dir + "/a/fuzzy_pd/torques.csv") == slurp(dir + "/b/mine/torques.csv"));
  // An exact centroid the file's sets do not allow is refused, naming the key and the reason.
  write(dir + "/g.yaml",
        imported_config(std::string(RRR_SOURCE_DIR) + "/tests/data/fis/mamdani_sets.fis",
                        "    inference: {centroid: exact}\n"));
  const Outcome g = rrr_sim("run -q " + dir + "/g.yaml -o " + dir + "/g");
  CHECK(g.status == 2);
  CHECK(g.err.find("inference.centroid") != std::string::npos);
  CHECK(g.err.find("not trimf or trapmf") != std::string::npos);
  CHECK(!fs::exists(dir + "/g"));
}

TEST_CASE("run and fis eval read a type: fis controller's file relative to the config",
          "[imported][cli]") {
  const std::string dir = scratch("run");
  fs::create_directories(dir + "/sub");
  // A controller that controls (configs/my_flc.fis, the guide's 5 x 5 Gaussian fuzzy PD).
  fs::copy_file(std::string(RRR_SOURCE_DIR) + "/configs/my_flc.fis", dir + "/sub/mine.fis");
  write(dir + "/sub/c.yaml",
        imported_config("mine.fis", "    inference: {centroid: fuzzylite, samples: 50}\n"));
  const Outcome run = rrr_sim("run -q " + dir + "/sub/c.yaml -o " + dir + "/out");
  INFO(run.err);
  REQUIRE(run.status == 0);
  // The written config names the file and loads again.
  const std::string written = slurp(dir + "/out/config.yaml");
  CHECK(written.find("mine.fis") != std::string::npos);
  CHECK(written.find("centroid: fuzzylite") != std::string::npos);
  CHECK(rrr_sim("run -q " + dir + "/out/config.yaml -o " + dir + "/again").status == 0);
  CHECK(slurp(dir + "/out/mine/trajectory.csv") == slurp(dir + "/again/mine/trajectory.csv"));
  // fis eval samples the file's own ranges: e over [-1, 1], de over [-2, 2].
  write(dir + "/e.yaml",
        imported_config(std::string(RRR_SOURCE_DIR) + "/tests/data/fis/mamdani_sets.fis"));
  const Outcome ev = rrr_sim("fis eval " + dir + "/e.yaml --grid 3 -o -");
  INFO(ev.err);
  REQUIRE(ev.status == 0);
  CHECK(ev.out.rfind("e_hat,de_hat,u_hat\n-1,-2,", 0) == 0);
  CHECK(ev.out.find("\n1,2,") != std::string::npos);
}

TEST_CASE("A fault in an imported file is one line: the config's key, the file and its line",
          "[imported][cli]") {
  const std::string dir = scratch("fault");
  std::string text = slurp(std::string(RRR_SOURCE_DIR) + "/tests/data/fis/mamdani_sets.fis");
  text.replace(text.find("4 2, 4 (1) : 2"), 14, "4 2.5, 4 (1) : 2");
  write(dir + "/hedged.fis", text);
  write(dir + "/c.yaml", imported_config("hedged.fis"));
  const Outcome o = rrr_sim("run -q " + dir + "/c.yaml -o " + dir + "/out");
  CHECK(o.status == 2);
  CHECK(o.err == "error: " + dir + "/c.yaml:5:11: controllers.0.file " + dir +
                     "/hedged.fis:51: rule: fractional index 2.5 is a hedge (MATLAB/Octave and "
                     "fuzzylite disagree on hedges; not supported)\n");
  CHECK(!fs::exists(dir + "/out"));
  // A missing output name, and a missing file.
  write(dir + "/c2.yaml",
        imported_config(std::string(RRR_SOURCE_DIR) + "/tests/data/fis/two_outputs.fll",
                        "    output: w\n"));
  const Outcome w = rrr_sim("fis eval " + dir + "/c2.yaml -o -");
  CHECK(w.status == 2);
  CHECK(w.err.find("two_outputs.fll:16: no output named 'w' (outputs: u, v)") != std::string::npos);
  write(dir + "/c3.yaml", imported_config("nothing.fis"));
  const Outcome n = rrr_sim("run -q " + dir + "/c3.yaml -o " + dir + "/out3");
  CHECK(n.status == 2);
  CHECK(n.err.find("nothing.fis: cannot be read") != std::string::npos);
}

TEST_CASE("tune refuses to tune the breakpoints of an imported controller, saying why",
          "[imported][cli][genes]") {
  const std::string dir = scratch("tune");
  const std::string file = std::string(RRR_SOURCE_DIR) + "/tests/data/fis/mamdani_sets.fis";
  // Without tuning.genes an imported controller tunes its scaling (model.md 6c's default).
  write(dir + "/c.yaml",
        imported_config(file, "tuning: {controller: mine, population: 4, generations: 1}\n"));
  const Outcome o = rrr_sim("tune -q " + dir + "/c.yaml -o " + dir + "/out");
  INFO(o.err);
  CHECK(o.status == 0);
  CHECK(text_rows(dir + "/out/history.csv")[0].back() == "best_g_su");
  for (const std::string genes : {"breakpoints", "both"}) {
    INFO(genes);
    write(dir + "/g.yaml",
          imported_config(file, "tuning:\n  controller: mine\n  genes: " + genes + "\n"));
    const Outcome g = rrr_sim("tune -q " + dir + "/g.yaml -o " + dir + "/out-" + genes);
    CHECK(g.status == 2);
    CHECK(g.err.find("g.yaml:9") != std::string::npos);
    CHECK(g.err.find("tuning.genes names breakpoints, which 'mine' (fis) does not have: its sets "
                     "are the file's own") != std::string::npos);
    CHECK(g.err.find(genes == "both" ? "(got [breakpoints, scaling])" : "(got breakpoints)") !=
          std::string::npos);
    CHECK_FALSE(fs::exists(dir + "/out-" + genes));
    // The same config is refused by run too: it is a fault of the config, not of the command.
    CHECK(rrr_sim("run -q " + dir + "/g.yaml -o " + dir + "/out").status == 2);
  }
}

TEST_CASE(
    "An imported controller's scaling tunes as the built-in one's: the paper's fuzzy PD "
    "exported to .fis gives the same level 2 bit for bit",
    "[imported][cli][genes]") {
  const std::string dir = scratch("tune-scaling");
  const std::string common =
      "trajectory: {type: circle, duration: 1.0}\n"
      "simulation: {output_dt: 2.0e-3}\n"
      "tuning: {genes: scaling, population: 8, generations: 3, threads: 2}\n"
      "controllers:\n"
      "  - name: fuzzy_pd\n"
      "    scaling: auto\n"
      "    kp: 10\n"
      "    kd: 1\n";
  tune_built_in_and_imported(dir, common);
  // The same surface, the same trajectories: the same objectives, the same search. Neither
  // tunes breakpoints: the breakpoint columns are empty in both.
  std::vector<std::vector<std::string>> ba, bb;
  CHECK(history_but_breakpoints(dir + "/a/history.csv", &ba) ==
        history_but_breakpoints(dir + "/b/history.csv", &bb));
  REQUIRE(ba.size() >= 6);  // the header, generations 0..3, then the hybrid's polls
  for (size_t r = 1; r < ba.size(); ++r)
    for (size_t k = 0; k < 4; ++k) {
      INFO(r << " " << k);
      CHECK(ba[r][k].empty());
      CHECK(bb[r][k].empty());
    }
  const std::vector<std::vector<std::string>> ra = text_rows(dir + "/a/summary.csv"),
                                              rb = text_rows(dir + "/b/summary.csv");
  REQUIRE(ra.back()[0] == "fuzzy_pd_tuned");
  REQUIRE(rb.back()[0] == "fuzzy_pd_tuned");
  REQUIRE(rb[2][0] == "fuzzy_pd_level1");  // the imported controller at level 1's scaling
  const std::vector<std::string> header = ra[0];
  for (size_t k = 0; k < header.size(); ++k)
    if (header[k] != "wall_s") {
      INFO(header[k]);
      CHECK(ra.back()[k] == rb.back()[k]);
    }
  // Its tuned.yaml runs what the tune found, beside the untuned controller it keeps.
  const Outcome again = rrr_sim("run -q " + dir + "/b/tuned.yaml -o " + dir + "/again");
  REQUIRE(again.status == 0);
  const std::vector<std::vector<std::string>> run = text_rows(dir + "/again/summary.csv");
  REQUIRE(run.size() == 3);
  CHECK(run[1][0] == "fuzzy_pd_tuned");
  CHECK(run[1][1] == rb.back()[1]);
  CHECK(run[2][0] == "fuzzy_pd");
  CHECK(run[2][1] == rb[2][1]);  // at level 1's scaling (scaling: auto): the level-1 row
}

TEST_CASE("An imported controller's summary rows and tuned.yaml carry its own name",
          "[imported][cli]") {
  const std::string dir = scratch("own-name");
  const std::string config = std::string(RRR_SOURCE_DIR) + "/configs/my_flc.yaml";
  const Outcome tune = rrr_sim("tune -q " + config +
                               " --population 4 --generations 1 --set "
                               "trajectory.duration=0.3 -o " +
                               dir + "/t");
  INFO(tune.err);
  REQUIRE(tune.status == 0);
  // The untuned controller at its configured scaling (the tune's S_ref) beside level 1's.
  const std::vector<std::vector<std::string>> rows = text_rows(dir + "/t/summary.csv");
  REQUIRE(rows.size() == 5);
  CHECK(rows[1][0] == "pd");
  CHECK(rows[2][0] == "my_flc_level1");
  CHECK(rows[3][0] == "my_flc");
  CHECK(rows[4][0] == "my_flc_tuned");
  // tuned.yaml's run: the same rows, by the same names.
  REQUIRE(rrr_sim("run -q " + dir + "/t/tuned.yaml -o " + dir + "/run").status == 0);
  const std::vector<std::vector<std::string>> run = text_rows(dir + "/run/summary.csv");
  REQUIRE(run.size() == 5);  // pd, fuzzy_pd, my_flc_tuned, my_flc
  CHECK(run[3][0] == "my_flc_tuned");
  CHECK(run[3][1] == rows[4][1]);
  CHECK(run[4][0] == "my_flc");
  CHECK(run[4][1] == rows[3][1]);
}

TEST_CASE("scaling: auto gives an imported controller level 1's scaling, as for fuzzy_pd",
          "[imported][cli]") {
  const std::string dir = scratch("auto");
  std::string cfg = imported_config(std::string(RRR_SOURCE_DIR) + "/configs/my_flc.fis");
  cfg.replace(cfg.find("{se: 10, sce: 1, su: 2}"), 23, "auto");
  write(dir + "/c.yaml", cfg + "    kp: 10\n    kd: 1\n");
  write(dir + "/f.yaml",
        "trajectory: {type: circle, duration: 0.3}\ncontrollers:\n"
        "  - {name: f, type: fuzzy_pd, scaling: auto, kp: 10, kd: 1}\n");
  REQUIRE(rrr_sim("run -q " + dir + "/c.yaml -o " + dir + "/out").status == 0);
  REQUIRE(rrr_sim("run -q " + dir + "/f.yaml -o " + dir + "/fout").status == 0);
  // The resolved scaling of both: the same level 1 (S_e = 1/e_max of the same PD run).
  const std::string a = slurp(dir + "/out/config.yaml"), b = slurp(dir + "/fout/config.yaml");
  const auto scaling = [](const std::string& s) { return s.substr(s.find("scaling:"), 60); };
  CHECK(scaling(a).substr(0, scaling(a).find('}')) == scaling(b).substr(0, scaling(b).find('}')));
}

TEST_CASE(
    "An imported controller tunes as the built-in one under scenarios, Monte Carlo draws, "
    "sampled control and sensing, and on MPI as threaded",
    "[imported][cli][genes][mpi]") {
  const std::string dir = scratch("tune-robust");
  // Everything a fuzzy_pd is tuned under at once: a listed scenario, two Monte Carlo draws,
  // a zero-order hold at 1 kHz and quantised encoders.
  const std::string common =
      "trajectory: {type: circle, duration: 1.0}\n"
      "simulation: {output_dt: 2.0e-3, control_dt: 1.0e-3}\n"
      "sensing: {encoder_counts: 4096}\n"
      "tuning:\n"
      "  genes: scaling\n"
      "  population: 8\n"
      "  generations: 2\n"
      "  threads: 2\n"
      "  scenarios: [{name: payload, payload: {mass: 0.3, inertia: 0.0006}}]\n"
      "  monte_carlo: {count: 2, seed: 7, length_error: 0.01, mass_error: 0.1}\n"
      "controllers:\n"
      "  - name: fuzzy_pd\n"
      "    scaling: auto\n"
      "    kp: 10\n"
      "    kd: 1\n";
  tune_built_in_and_imported(dir, common);
  // The same search (the breakpoint columns: the built-in's own, the imported one's empty).
  CHECK(history_but_breakpoints(dir + "/a/history.csv") ==
        history_but_breakpoints(dir + "/b/history.csv"));
  // The scenarios' runs of the tuned controller: the same rows, every column but the time.
  const std::vector<std::vector<std::string>> ra = text_rows(dir + "/a/summary.csv"),
                                              rb = text_rows(dir + "/b/summary.csv");
  auto tuned_rows = [](const std::vector<std::vector<std::string>>& rows) {
    std::vector<std::vector<std::string>> out;
    for (const auto& r : rows)
      if (r[0].rfind("fuzzy_pd_tuned", 0) == 0) out.push_back(r);
    return out;
  };
  const auto ta = tuned_rows(ra), tb = tuned_rows(rb);
  REQUIRE(ta.size() == 4);  // nominal, payload, mc1, mc2
  REQUIRE(tb.size() == ta.size());
  for (size_t r = 0; r < ta.size(); ++r)
    for (size_t k = 0; k < ra[0].size(); ++k)
      if (ra[0][k] != "wall_s") {
        INFO(ta[r][0] << " " << ra[0][k]);
        CHECK(ta[r][k] == tb[r][k]);
      }
#ifdef RRR_HAVE_MPI
  // The imported controller on two MPI ranks: the threaded run's search exactly.
  if (!rrr::test::have("mpirun")) {
    rrr::test::missing_peer("mpirun not installed: the MPI backend is not checked");
    return;
  }
  const Outcome m =
      sh("OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 ASAN_OPTIONS=detect_leaks=0 "
         "timeout 120 mpirun --oversubscribe -np 2 " +
         std::string(RRR_SIM_BINARY) + " tune -q --threads 1 " + dir + "/imported.yaml -o " + dir +
         "/mpi");
  INFO(m.err);
  REQUIRE(m.status == 0);
  CHECK(slurp(dir + "/mpi/history.csv") == slurp(dir + "/b/history.csv"));
  CHECK(slurp(dir + "/mpi/tuned.yaml") == slurp(dir + "/b/tuned.yaml"));
#endif
}
