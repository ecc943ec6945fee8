// SPDX-License-Identifier: BSD-3-Clause
// rrr-sim report: the page's data against the folder it shows (the frames are trajectory.csv's
// poses with the mechanism closed at each, the decimation keeps the peak error), the size
// budget, the errors of a folder that is not a result (the page as an rrr-sim file:
// test_report_files.cpp).
#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <string>

#include "rrr/app/report.hpp"
#include "rrr/app/report/pages.hpp"
#include "rrr/io/csv.hpp"
#include "rrr/io/report_folder.hpp"
#include "support.hpp"
#include "support/files.hpp"
#include "support/process.hpp"

namespace fs = std::filesystem;

namespace {

using namespace rrr::test;

std::string tmp(const std::string& name) {
  return scratch_path("report", name);
}

/// Six significant digits: a value rounded to them is within a relative 5e-6 (and a little
/// for the CSV's own 17 digits read back).
constexpr double kSixDigits = 5.001e-6;

/// The page's coordinates have 7 significant digits (json_number): 1e-7 of a 1 m mechanism.
constexpr double kCoordinateDigits = 2e-7;

double distance(const YAML::Node& joints, size_t a, size_t b) {
  return std::hypot(joints[a].as<double>() - joints[b].as<double>(),
                    joints[a + 1].as<double>() - joints[b + 1].as<double>());
}

/// Every frame of every run: |E_i - O_i| = l1 and |C_i - E_i| = l2 of the run's plant (the
/// loop closes), and P is the centre of C_1 C_2 C_3.
void check_closed(const YAML::Node& run, double l1, double l2) {
  const YAML::Node J = run["joints"], base = run["base"];
  const size_t frames = run["t"].size();
  REQUIRE(J.size() == 12 * frames);
  for (size_t k = 0; k < frames; ++k) {
    for (size_t i = 0; i < 3; ++i) {
      const double ex = J[12 * k + 2 * i].as<double>(), ey = J[12 * k + 2 * i + 1].as<double>();
      CHECK(std::hypot(ex - base[i][0].as<double>(), ey - base[i][1].as<double>()) ==
            Approx(l1).margin(kCoordinateDigits * 4));
      CHECK(distance(J, 12 * k + 6 + 2 * i, 12 * k + 2 * i) ==
            Approx(l2).margin(kCoordinateDigits * 4));
    }
    double cx = 0, cy = 0;
    for (size_t i = 0; i < 3; ++i) {
      cx += J[12 * k + 6 + 2 * i].as<double>() / 3;
      cy += J[12 * k + 7 + 2 * i].as<double>() / 3;
    }
    CHECK(cx == Approx(run["x"][k].as<double>()).margin(kCoordinateDigits * 4));
    CHECK(cy == Approx(run["y"][k].as<double>()).margin(kCoordinateDigits * 4));
  }
}

}  // namespace

TEST_CASE("report: a run's frames are trajectory.csv's rows, the mechanism closed at each",
          "[report]") {
  const std::string dir = tmp("paper");
  REQUIRE(rrr_sim("run -q -o " + dir).status == 0);
  rrr::ReportOutcome out;
  const YAML::Node d = YAML::Load(rrr::report_data(dir, &out));
  CHECK(d["kind"].as<std::string>() == "run");
  REQUIRE(d["runs"].size() == 2);
  // 2001 output rows in at most 1000 frames: buckets of several rows each.
  CHECK(out.decimation > 2);
  for (const YAML::Node& run : d["runs"]) {
    const std::string name = run["name"].as<std::string>();
    INFO(name);
    const rrr::CsvTable t = rrr::read_csv(dir + "/" + name + "/trajectory.csv");
    CHECK(run["rows"].as<size_t>() == t.rows.size());
    const int ct = t.column("t"), cx = t.column("x"), ce = t.column("e_xy");
    CHECK(run["t"].size() <= size_t(rrr::kReportFrames));
    // Each frame is one of the file's rows (its t, x and e_xy), the first and last among them.
    size_t row = 0;
    double peak = 0;
    for (size_t k = 0; k < run["t"].size(); ++k) {
      const double tk = run["t"][k].as<double>();
      while (row < t.rows.size() && std::abs(t.rows[row][size_t(ct)] - tk) > 1e-9) ++row;
      REQUIRE(row < t.rows.size());
      CHECK(run["x"][k].as<double>() == Approx(t.rows[row][size_t(cx)]).margin(1e-7));
      peak = std::max(peak, run["e_xy"][k].as<double>());
    }
    CHECK(run["t"][0].as<double>() == 0.0);
    CHECK(row == t.rows.size() - 1);
    // The decimation keeps each bucket's largest error: the plotted peak is the table's, to
    // the page's six significant digits (docs/guide.md): a relative 5e-6, and slack for the
    // CSV's own rounding.
    double max_e = 0;
    for (const auto& r : t.rows) max_e = std::max(max_e, r[size_t(ce)]);
    CHECK(peak == Approx(max_e).epsilon(kSixDigits));
    // And each torque's smallest and largest value (min/max decimation): the drawn peak
    // torque is the table's max_abs_tau_i, to the page's 6 digits.
    for (int i = 0; i < 3; ++i) {
      const int c = t.column(("tau" + std::to_string(i + 1)).c_str());
      double lo = INFINITY, hi = -INFINITY, shown_lo = INFINITY, shown_hi = -INFINITY;
      for (const auto& r : t.rows) lo = std::min(lo, r[size_t(c)]), hi = std::max(hi, r[size_t(c)]);
      for (const YAML::Node& v : run["tau"][i]) {
        shown_lo = std::min(shown_lo, v.as<double>());
        shown_hi = std::max(shown_hi, v.as<double>());
      }
      CHECK(shown_lo == Approx(lo).epsilon(kSixDigits));
      CHECK(shown_hi == Approx(hi).epsilon(kSixDigits));
    }
    check_closed(run, 0.4, 0.4);
  }
}

TEST_CASE("report: a run --scenarios folder draws each run on its own plant", "[report]") {
  const std::string dir = tmp("scenarios");
  REQUIRE(rrr_sim("run -q " + std::string(RRR_SOURCE_DIR) +
                  "/configs/robust.yaml --scenarios --set trajectory.duration=0.2 -o " + dir)
              .status == 0);
  const YAML::Node d = YAML::Load(rrr::report_data(dir));
  bool seen = false;
  for (const YAML::Node& run : d["runs"]) {
    if (run["name"].as<std::string>() != "pd@long_links") continue;
    seen = true;
    CHECK(run["controller"].as<std::string>() == "pd");
    CHECK(run["scenario"].as<std::string>() == "long_links");
    check_closed(run, 0.4 * 1.02, 0.4 * 1.02);
  }
  CHECK(seen);
}

TEST_CASE("report: the paper's run's page is self-contained and under 3 MB", "[report][cli]") {
  const std::string dir = tmp("page");
  REQUIRE(rrr_sim("run -q -o " + dir).status == 0);
  const Outcome o = rrr_sim("report " + dir);
  INFO(o.err);
  REQUIRE(o.status == 0);
  const std::string page = slurp(dir + "/report.html");
  CHECK(page.size() < 3000000);
  CHECK(page.find("<table id=\"summary\"") != std::string::npos);
  CHECK(page.find("<svg id=\"mechanism\"") != std::string::npos);
  CHECK(page.find("<input id=\"time\"") != std::string::npos);
  // Nothing to fetch: no external script, style, font or image.
  for (const char* s : {"<script src", "<link", "@import", "url(http", "url(//", "src=\"http",
                        "href=\"http", "src=\"//", "href=\"//"})
    CHECK(page.find(s) == std::string::npos);
  // No temporary left beside it.
  for (const auto& e : fs::directory_iterator(dir))
    CHECK(e.path().filename().string().find(".tmp-") == std::string::npos);
  // The page is rrr-sim's own file: a rerun into the folder is allowed.
  CHECK(rrr_sim("run -q --set trajectory.duration=0.1 -o " + dir).status == 0);
}

TEST_CASE("report: a folder that is not a result, and a bad -o, exit 2 with nothing written",
          "[report][cli]") {
  const std::string dir = tmp("not-a-result");
  fs::create_directories(dir);
  Outcome o = rrr_sim("report " + dir);
  CHECK(o.status == 2);
  CHECK(o.err == "error: " + dir +
                     ": not a result folder of rrr-sim run or tune (no summary.csv with "
                     "config.yaml, no history.csv, no pareto.csv)\n");
  CHECK(fs::is_empty(dir));
  o = rrr_sim("report " + dir + "/missing");
  CHECK(o.status == 2);
  CHECK(o.err == "error: " + dir + "/missing: not a folder\n");
  const std::string run = tmp("bad-output");
  REQUIRE(rrr_sim("run -q --set trajectory.duration=0.1 -o " + run).status == 0);
  o = rrr_sim("report " + run + " -o " + run + "/no/such/page.html");
  CHECK(o.status == 2);
  CHECK(o.err.find("does not exist") != std::string::npos);
  CHECK(!fs::exists(run + "/report.html"));
}

TEST_CASE("report: summary.csv's quoted status stays one cell", "[report]") {
  const std::string path = tmp("quoted.csv");
  fs::create_directories(fs::path(path).parent_path());
  {
    std::ofstream f(path);
    f << "controller,max_e_xy,status\npd,0.001,ok\n"
         "fuzzy_pd,0.5,\"singular at t=1 s (q=(1, 2, 3), pose=(0.5, 0.2, 0)); solver: "
         "\"\"x\"\"\"\n";
  }
  const rrr::TextTable t = rrr::read_text_csv(path);
  REQUIRE(t.rows.size() == 2);
  CHECK(t.rows[1][2] == "singular at t=1 s (q=(1, 2, 3), pose=(0.5, 0.2, 0)); solver: \"x\"");
  CHECK(t.column("status") == 2);
}

TEST_CASE("report: many runs keep to the page's total of frames", "[report][cli]") {
  // 128 runs (60 Monte Carlo draws and the named scenarios, two controllers) of 301 rows: the
  // total of kReportTotalFrames gives each under 100 frames, fewer than a run's rows.
  const std::string dir = tmp("many-runs");
  REQUIRE(rrr_sim("run -q " + std::string(RRR_SOURCE_DIR) +
                  "/configs/robust.yaml --scenarios --set tuning.monte_carlo.count=60 "
                  "--set trajectory.duration=0.3 -o " +
                  dir)
              .status == 0);
  rrr::ReportOutcome out;
  const YAML::Node d = YAML::Load(rrr::report_data(dir, &out));
  REQUIRE(d["runs"].size() == 128);
  size_t frames = 0;
  for (const YAML::Node& run : d["runs"]) {
    frames += run["t"].size();
    CHECK(run["t"].size() < run["rows"].as<size_t>());  // decimated, the last row kept
    CHECK(run["t"][run["t"].size() - 1].as<double>() == Approx(0.3));
  }
  CHECK(frames <= size_t(rrr::kReportTotalFrames));
}

namespace {

/// Every run of a tune's page against summary.csv's row of the same name: the peak e_xy.
void check_rows_as_tuned(const std::string& dir) {
  const YAML::Node d = YAML::Load(rrr::report_data(dir));
  const rrr::TextTable summary = rrr::read_text_csv(dir + "/summary.csv");
  const int ce = summary.column("max_e_xy"), cn = summary.column("controller");
  REQUIRE(d["runs"].size() == summary.rows.size());
  for (size_t r = 0; r < summary.rows.size(); ++r) {
    const YAML::Node run = d["runs"][r];
    const std::string name = summary.rows[r][size_t(cn)];
    INFO(name);
    REQUIRE(run["name"].as<std::string>() == name);
    double peak = 0;
    for (const YAML::Node& e : run["e_xy"]) peak = std::max(peak, e.as<double>());
    CHECK(peak == Approx(std::stod(summary.rows[r][size_t(ce)])).epsilon(kSixDigits));
  }
}

}  // namespace

TEST_CASE("report: a scaling tune's rows are re-simulated as the tune ran them",
          "[report][genes]") {
  // With tuning.genes: scaling, tuned.yaml's scaling is the tuned one: the comparison rows
  // (the PD, the uniform and the paper's fuzzy PD) ran at level 1's, and so must the page's.
  const std::string dir = tmp("scaling-tune");
  REQUIRE(rrr_sim("tune -q --set trajectory.duration=1.0 --set simulation.output_dt=2e-3 "
                  "--set tuning.genes=scaling --population 8 --generations 3 -o " +
                  dir)
              .status == 0);
  check_rows_as_tuned(dir);
}

TEST_CASE("report: an mf tune's paper rows are fuzzy PDs again, not the tuned system",
          "[report][genes]") {
  // A tune of the fuzzy PD's sets writes the tuned controller as a fis on tuned.fis; the
  // uniform and the paper's rows are still the built-in fuzzy PD with their breakpoints. At
  // level 1's scaling (auto): at the configured 10, 1, 2 this fast circle meets a singularity.
  const std::string dir = tmp("mf-tune");
  REQUIRE(rrr_sim("tune -q --set trajectory.duration=1.0 --set simulation.output_dt=2e-3 "
                  "--set tuning.genes=mf --set 'tuning.mf=[error.*]' --population 4 "
                  "--set controllers.1.scaling=auto --generations 1 -o " +
                  dir)
              .status == 0);
  check_rows_as_tuned(dir);
}

TEST_CASE("report: an mf tune of an imported controller draws its untuned rows from the source",
          "[report][genes]") {
  // tuned.yaml keeps the untuned my_flc beside my_flc_tuned: the page's my_flc_level1 (level
  // 1's scaling) and my_flc (its configured scaling) rows are the file's own sets, not the
  // tuned system's, as the tune ran them.
  const std::string dir = tmp("fis-mf-tune");
  REQUIRE(rrr_sim("tune -q " + std::string(RRR_SOURCE_DIR) +
                  "/configs/my_flc.yaml --set trajectory.duration=1.0 --set "
                  "simulation.output_dt=2e-3 --set tuning.genes=mf --set 'tuning.mf=[e_hat.*]' "
                  "--population 6 --generations 2 -o " +
                  dir)
              .status == 0);
  const rrr::TextTable s = rrr::read_text_csv(dir + "/summary.csv");
  // The test means something only when the tuned system is not the source's.
  REQUIRE(rrr::cell_number(s, "my_flc_tuned", "max_e_xy") !=
          rrr::cell_number(s, "my_flc", "max_e_xy"));
  check_rows_as_tuned(dir);
}
