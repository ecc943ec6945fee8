// SPDX-License-Identifier: BSD-3-Clause
// rrr-sim report: the page's data against the folder it shows (the frames are trajectory.csv's
// poses with the mechanism closed at each, the decimation keeps the peak error), the size
// budget, the errors of a folder that is not a result, and the page as an rrr-sim file.
#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <string>

#include "rrr/app/report.hpp"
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

TEST_CASE("report: the page is listed in the folder's manifest, a user's report.html is kept",
          "[report][cli]") {
  const std::string dir = tmp("manifest");
  REQUIRE(rrr_sim("run -q --set trajectory.duration=0.1 -o " + dir).status == 0);
  REQUIRE(rrr_sim("report " + dir).status == 0);
  const std::string manifest = slurp(dir + "/.rrr-sim");
  CHECK(manifest.find("\nreport.html\n") != std::string::npos);
  // A later run replaces it with the rest (the page would show the old run).
  REQUIRE(rrr_sim("run -q --set trajectory.duration=0.1 -o " + dir).status == 0);
  CHECK(!fs::exists(dir + "/report.html"));
  // A report.html the manifest does not list is the user's: refused, untouched.
  {
    std::ofstream f(dir + "/report.html");
    f << "mine";
  }
  const Outcome o = rrr_sim("report " + dir);
  CHECK(o.status == 2);
  CHECK(o.err.find("report.html") != std::string::npos);
  CHECK(slurp(dir + "/report.html") == "mine");
  // Elsewhere with -o, the folder is not touched.
  const std::string page = tmp("elsewhere.html");
  CHECK(rrr_sim("report " + dir + " -o " + page).status == 0);
  CHECK(fs::file_size(page) > 10000);
}

TEST_CASE("report: a refused report leaves the folder as it was (manifest included)",
          "[report][cli]") {
  // The page's data is computed before the manifest lists the page: a folder whose data
  // cannot be read (a tune that kept no tuned.yaml) is refused with nothing touched.
  const std::string dir = tmp("refused-tune");
  REQUIRE(rrr_sim("tune -q --set trajectory.duration=0.2 --population 4 --generations 1 "
                  "--threads 1 -o " +
                  dir)
              .status == 0);
  fs::remove(dir + "/tuned.yaml");
  const std::string manifest = slurp(dir + "/.rrr-sim");
  const Outcome o = rrr_sim("report " + dir);
  CHECK(o.status == 2);
  CHECK(o.err.find("tuned.yaml") != std::string::npos);
  CHECK(slurp(dir + "/.rrr-sim") == manifest);
  CHECK(!fs::exists(dir + "/report.html"));
}

TEST_CASE("report: the folder is locked before it is read, a writer holding it refuses it",
          "[report][cli]") {
  // A command writing the folder (here this process, holding its lock as a run does) could
  // end between the reading and the page: report takes the lock first, so it refuses before
  // it reads anything, with the page inside the folder or elsewhere.
  const std::string dir = tmp("locked"), page = tmp("locked.html");
  fs::remove_all(dir);
  fs::remove(page);
  REQUIRE(rrr_sim("run -q --set trajectory.duration=0.1 -o " + dir).status == 0);
  const std::string manifest = slurp(dir + "/.rrr-sim");
  const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  REQUIRE(fd >= 0);
  REQUIRE(::flock(fd, LOCK_EX | LOCK_NB) == 0);
  Outcome o = rrr_sim("report " + dir + " -o " + page);
  CHECK(o.status == 2);
  CHECK(o.err.find(dir + ": another rrr-sim (process " + std::to_string(::getpid()) +
                   ") is writing this folder; wait for it to end\n") != std::string::npos);
  CHECK_FALSE(fs::exists(page));
  // A summary.csv that cannot be read: refused for the lock, so it was never read.
  std::ofstream(dir + "/summary.csv") << "controller,status\npd,\"unterminated\n";
  o = rrr_sim("report " + dir);
  INFO(o.err);
  CHECK(o.status == 2);
  CHECK(o.err.find("is writing this folder") != std::string::npos);
  CHECK(o.err.find("summary.csv") == std::string::npos);
  CHECK(slurp(dir + "/.rrr-sim") == manifest);
  CHECK_FALSE(fs::exists(dir + "/report.html"));
  ::close(fd);
  // Released: now the folder is read, and its bad file named.
  o = rrr_sim("report " + dir);
  CHECK(o.status == 2);
  CHECK(o.err.find("summary.csv") != std::string::npos);
  CHECK(slurp(dir + "/.rrr-sim") == manifest);
}

TEST_CASE("report of a --pareto point: into it refused, naming its Pareto folder, -o elsewhere",
          "[report][cli]") {
  // P/pareto/k has no manifest: P's lists it. A page inside it is P's to list, so report
  // refuses and says what to do; both ways it names work. Read elsewhere, it is read under
  // P's lock, which the Pareto run holds while it writes the point.
  const std::string front = tmp("front"), point = front + "/pareto/0", page = tmp("point.html");
  fs::remove_all(front);
  fs::remove(page);
  REQUIRE(rrr_sim("tune -q -o " + front +
                  " --set trajectory.duration=0.2 --population 4 --generations 1 --pareto 2")
              .status == 0);
  const std::string manifest = slurp(front + "/.rrr-sim");
  Outcome o = rrr_sim("report " + point);
  CHECK(o.status == 2);
  CHECK(o.err == "error: " + point + ": inside the pareto folder " + front +
                     " (its .rrr-sim manifest lists it; " + point +
                     " has none of its own): report the whole folder with `rrr-sim report " +
                     front + "`, or this one alone with -o outside " + front + "\n");
  CHECK(slurp(front + "/.rrr-sim") == manifest);
  CHECK_FALSE(fs::exists(point + "/report.html"));
  const int fd = ::open(front.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  REQUIRE(fd >= 0);
  REQUIRE(::flock(fd, LOCK_EX | LOCK_NB) == 0);
  o = rrr_sim("report " + point + " -o " + page);
  CHECK(o.status == 2);
  CHECK(o.err.find(front + ": another rrr-sim") != std::string::npos);
  CHECK_FALSE(fs::exists(page));
  ::close(fd);
  o = rrr_sim("report " + point + " -o " + page);
  INFO(o.err);
  CHECK(o.status == 0);
  CHECK(rrr::is_report_page(page));
  CHECK(rrr_sim("report " + front).status == 0);
  CHECK(rrr::is_report_page(front + "/report.html"));
}

TEST_CASE("report -o: a user's file is refused, an earlier page replaced", "[report][cli]") {
  const std::string dir = tmp("user-file");
  REQUIRE(rrr_sim("run -q --set trajectory.duration=0.1 -o " + dir).status == 0);
  const std::string notes = tmp("notes.html");
  {
    std::ofstream f(notes);
    f << "<html>my notes</html>\n";
  }
  Outcome o = rrr_sim("report " + dir + " -o " + notes);
  CHECK(o.status == 2);
  CHECK(o.err == "error: " + notes +
                     ": exists and is not a page rrr-sim report wrote; move it away or choose "
                     "another -o\n");
  CHECK(slurp(notes) == "<html>my notes</html>\n");
  // A page report wrote is replaced by the next one (a report made again).
  const std::string page = tmp("again.html");
  fs::remove(page);
  REQUIRE(rrr_sim("report " + dir + " -o " + page).status == 0);
  o = rrr_sim("report " + dir + " -o " + page);
  INFO(o.err);
  CHECK(o.status == 0);
  CHECK(rrr::is_report_page(page));
}

TEST_CASE("report -o inside the folder: only a page report wrote is replaced, never a run's file",
          "[report][cli]") {
  // The manifest lists the run's files: listed is not enough, the page's place must be
  // missing or hold a page report wrote, as outside the folder.
  const std::string dir = tmp("inside");
  fs::remove_all(dir);
  REQUIRE(rrr_sim("run -q --set trajectory.duration=0.1 -o " + dir).status == 0);
  const std::string trajectory = slurp(dir + "/pd/trajectory.csv");
  const std::string manifest = slurp(dir + "/.rrr-sim");
  Outcome o = rrr_sim("report " + dir + " -o " + dir + "/pd/trajectory.csv");
  CHECK(o.status == 2);
  CHECK(o.err == "error: " + dir +
                     "/pd/trajectory.csv: exists and is not a page rrr-sim report wrote; report "
                     "replaces only its own pages: choose another -o\n");
  CHECK(slurp(dir + "/pd/trajectory.csv") == trajectory);
  CHECK(slurp(dir + "/.rrr-sim") == manifest);
  // The default page, listed, then a user's file put in its place: kept.
  REQUIRE(rrr_sim("report " + dir).status == 0);
  REQUIRE(rrr_sim("report " + dir).status == 0);  // its own page: replaced
  const std::string listed = slurp(dir + "/.rrr-sim");
  std::ofstream(dir + "/report.html") << "my notes\n";
  o = rrr_sim("report " + dir);
  CHECK(o.status == 2);
  CHECK(o.err == "error: " + dir +
                     "/report.html: exists and is not a page rrr-sim report wrote; report "
                     "replaces only its own pages: choose another -o\n");
  CHECK(slurp(dir + "/report.html") == "my notes\n");
  CHECK(slurp(dir + "/.rrr-sim") == listed);
}

TEST_CASE("report -o into another result folder is refused, nothing written", "[report][cli]") {
  // The other folder's manifest would not list the page: its next command would refuse it.
  const std::string a = tmp("report-a"), b = tmp("report-b");
  fs::remove_all(a);
  fs::remove_all(b);
  REQUIRE(rrr_sim("run -q --set trajectory.duration=0.1 -o " + a).status == 0);
  REQUIRE(rrr_sim("run -q --set trajectory.duration=0.1 -o " + b).status == 0);
  const std::string manifest = slurp(b + "/.rrr-sim");
  for (const std::string& page : {b + "/a.html", b + "/pd/a.html"}) {
    INFO(page);
    const Outcome o = rrr_sim("report " + a + " -o " + page);
    CHECK(o.status == 2);
    CHECK(o.err.find(": inside the result folder ") != std::string::npos);
    CHECK(std::count(o.err.begin(), o.err.end(), '\n') == 1);
    CHECK_FALSE(fs::exists(page));
  }
  CHECK(slurp(b + "/.rrr-sim") == manifest);
  // So B's next run still takes its folder.
  CHECK(rrr_sim("run -q --set trajectory.duration=0.1 -o " + b).status == 0);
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

TEST_CASE("report: a scaling tune's rows are re-simulated as the tune ran them",
          "[report][genes]") {
  // With tuning.genes: scaling, tuned.yaml's scaling is the tuned one: the comparison rows
  // (the PD, the uniform and the paper's fuzzy PD) ran at level 1's, and so must the page's.
  const std::string dir = tmp("scaling-tune");
  REQUIRE(rrr_sim("tune -q --set trajectory.duration=1.0 --set simulation.output_dt=2e-3 "
                  "--set tuning.genes=scaling --population 8 --generations 3 -o " +
                  dir)
              .status == 0);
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
