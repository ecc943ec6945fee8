// SPDX-License-Identifier: BSD-3-Clause
// plot.py (headless): every figure drawn, its refusals in one line, what it needs said and
// installed, rrr-sim found on PATH.
#include <cstdio>
#include <map>
#include <sstream>

#include "scripts_support.hpp"

using namespace rrr::test::scripts;

TEST_CASE("plot.py draws every figure of a run and a tune as PNG and SVG", "[scripts]") {
  if (!have_matplotlib()) return;
  const std::string run = tmp("run"), tune = tmp("tune");
  REQUIRE(sh(kBin + " run -q -o " + run + " --set trajectory.duration=0.5") == 0);
  REQUIRE(sh(kBin + " tune -q -o " + tune +
             " --set trajectory.duration=0.4 --population 8 --generations 3") == 0);
  REQUIRE(sh(kScripts + "/plot.py " + run + " --rrr-sim " + kBin + " > /dev/null") == 0);
  REQUIRE(sh(kScripts + "/plot.py " + tune + " --rrr-sim " + kBin + " > /dev/null") == 0);
  const std::vector<std::tuple<std::string, unsigned, unsigned>> figures = {
      {run + "/plots/fig5_paths", 1210, 505}, {run + "/plots/fig6_torques", 990, 825},
      {run + "/plots/manipulator", 715, 660}, {run + "/plots/fis_surface", 770, 605},
      {run + "/plots/fis_sets", 770, 825},    {run + "/plots/workspace", 1210, 528},
      {tune + "/plots/convergence", 880, 605}};
  for (const auto& [base, w, h] : figures) {
    INFO(base);
    CHECK(png_size(base + ".png") == std::make_pair(w, h));  // figsize x 110 dpi
    CHECK(fs::file_size(base + ".svg") > 1000);
  }
  // The Pareto front (tune --pareto), its own figure.
  const std::string front = tmp("front");
  REQUIRE(sh(kBin + " tune -q -o " + front +
             " --set trajectory.duration=0.4 --population 8 --generations 2 --pareto 2") == 0);
  REQUIRE(sh(kScripts + "/plot.py " + front + " --rrr-sim " + kBin + " > /dev/null") == 0);
  CHECK(png_size(front + "/plots/pareto.png") == std::make_pair(1320u, 528u));
  // Bad usage exits 2, as rrr-sim's: a missing folder, a folder that is no result.
  CHECK(sh(kScripts + "/plot.py " + tmp("nothing") + " --rrr-sim " + kBin + " 2>/dev/null") == 2);
  const std::string plain = tmp("plot-plain");
  fs::create_directories(plain);
  CHECK(sh(kScripts + "/plot.py " + plain + " --rrr-sim " + kBin + " 2>/dev/null") == 2);
}

TEST_CASE("plot.py of a --pareto point: into it refused, naming its Pareto folder", "[scripts]") {
  if (!have_matplotlib()) return;
  // P/pareto/k has no manifest of its own (P's lists it): its plots/ would be P's to list.
  const std::string front = tmp("point-front"), point = front + "/pareto/0";
  fs::remove_all(front);
  REQUIRE(sh(kBin + " tune -q -o " + front +
             " --set trajectory.duration=0.2 --population 4 --generations 1 --pareto 2") == 0);
  const std::string manifest = rrr::test::slurp(front + "/.rrr-sim");
  CHECK(sh(kScripts + "/plot.py " + point + " --rrr-sim " + kBin + " 2>" + front + ".err") == 2);
  CHECK(rrr::test::slurp(front + ".err") ==
        "error: " + point + ": inside the pareto folder " + front + " (its .rrr-sim manifest " +
            "lists it; " + point + " has none of its own): plot the whole folder with " +
            "scripts/plot.py " + front + ", or this one alone with --out outside " + front + "\n");
  CHECK(rrr::test::slurp(front + "/.rrr-sim") == manifest);
  CHECK_FALSE(fs::exists(point + "/plots"));
  // Both ways it names work.
  CHECK(sh(kScripts + "/plot.py " + point + " --rrr-sim " + kBin + " --out " + front +
           "-plots > /dev/null") == 0);
  CHECK(fs::exists(front + "-plots/convergence.png"));
  CHECK(sh(kScripts + "/plot.py " + front + " --rrr-sim " + kBin + " > /dev/null") == 0);
}

TEST_CASE("plot.py's Pareto figure of an imported controller draws that tune's comparison rows",
          "[scripts]") {
  if (!have_matplotlib()) return;
  const std::string front = tmp("flc-front");
  fs::remove_all(front);
  REQUIRE(sh(kBin + " tune -q " + RRR_SOURCE_DIR + "/configs/my_flc.yaml -o " + front +
             " --set trajectory.duration=0.2 --population 4 --generations 1 --pareto 2") == 0);
  REQUIRE(sh(kScripts + "/plot.py " + front + " --rrr-sim " + kBin + " > /dev/null") == 0);
  // The SVG keeps each text as a comment: the legend names every row of the first point's
  // summary.csv but the tuned one (level 1's PD as "PD", the file's system at level 1's
  // scaling, my_flc_level1, and at its configured scaling, my_flc).
  const std::string svg = rrr::test::slurp(front + "/plots/pareto.svg");
  std::istringstream summary(rrr::test::slurp(front + "/pareto/0/summary.csv"));
  std::string line;
  std::getline(summary, line);
  REQUIRE(line.rfind("controller,", 0) == 0);
  std::vector<std::string> rows;
  while (std::getline(summary, line)) rows.push_back(line.substr(0, line.find(',')));
  CHECK(rows == std::vector<std::string>{"pd", "my_flc_level1", "my_flc", "my_flc_tuned"});
  for (const std::string& r : rows) {
    INFO(r);
    const bool drawn = svg.find("<!-- " + (r == "pd" ? "PD" : r) + " -->") != std::string::npos;
    CHECK(drawn == (r != "my_flc_tuned"));
  }
}

TEST_CASE("plot.py on a tune that found nothing says so, without a traceback", "[scripts]") {
  if (!have_matplotlib()) return;
  // A tune under a torque bound no candidate meets: history.csv's best_* cells are empty.
  const std::string dir = tmp("nothing-found");
  fs::remove_all(dir);
  REQUIRE(sh(kBin + " tune -q -o " + dir +
             " --set trajectory.duration=0.3 --set tuning.torque_bound=1e-3 --population 4"
             " --generations 1 2>/dev/null") == 1);
  REQUIRE(rrr::test::slurp(dir + "/history.csv").find("\n0,4,,,") != std::string::npos);
  CHECK(sh(kScripts + "/plot.py " + dir + " --rrr-sim " + kBin + " 2>" + dir + ".err") == 0);
  const std::string said = rrr::test::slurp(dir + ".err");
  INFO(said);
  CHECK(said.find("no generation has a feasible candidate") != std::string::npos);
  CHECK(said.find("Traceback") == std::string::npos);
  CHECK_FALSE(fs::exists(dir + "/plots/convergence.png"));
}

TEST_CASE("plot.py on a tune's history of the header alone says so, without a traceback",
          "[scripts]") {
  if (!have_matplotlib()) return;
  // An NLopt tune writes history.csv's header at its start: one killed before its first batch
  // leaves the header alone. Here a finished tune's history cut back to that.
  const std::string dir = tmp("header-only");
  REQUIRE(sh(kBin + " tune -q -o " + dir +
             " --set trajectory.duration=0.3 --population 4 --generations 1 2>/dev/null") == 0);
  const std::string history = rrr::test::slurp(dir + "/history.csv");
  std::ofstream(dir + "/history.csv") << history.substr(0, history.find('\n') + 1);
  CHECK(sh(kScripts + "/plot.py " + dir + " --rrr-sim " + kBin + " 2>" + dir + ".err") == 0);
  const std::string said = rrr::test::slurp(dir + ".err");
  INFO(said);
  CHECK(said.find("no generation yet") != std::string::npos);
  CHECK(said.find("Traceback") == std::string::npos);
  CHECK_FALSE(fs::exists(dir + "/plots/convergence.png"));
}

namespace {
/// The words of setup.sh's base package list: its first `packages=(...)`, comments left out
/// (what the plain set-up installs, before --test or --bench add theirs).
std::vector<std::string> setup_base_packages() {
  const std::string text = rrr::test::slurp(kScripts + "/setup.sh");
  const size_t from = text.find("\npackages=(");
  const size_t to = text.find(')', from);
  std::vector<std::string> words;
  if (from == std::string::npos || to == std::string::npos) return words;
  std::istringstream list(text.substr(from + 11, to - from - 11));
  for (std::string line; std::getline(list, line);) {
    std::istringstream w(line.substr(0, line.find('#')));
    for (std::string word; w >> word;) words.push_back(word);
  }
  return words;
}

/// Every line a command prints on stdout.
std::vector<std::string> lines_of(const std::string& command) {
  std::vector<std::string> lines;
  if (FILE* p = ::popen(command.c_str(), "r")) {
    char buf[512];
    while (std::fgets(buf, sizeof buf, p)) {
      std::string l(buf);
      if (!l.empty() && l.back() == '\n') l.pop_back();
      lines.push_back(l);
    }
    ::pclose(p);
  }
  return lines;
}
}  // namespace

TEST_CASE(
    "every module plot.py imports is installed by the plain set-up and recommended by the "
    ".deb",
    "[scripts]") {
  // Python modules outside the standard library -> the Debian package that provides them.
  const std::map<std::string, std::string> provider = {{"matplotlib", "python3-matplotlib"},
                                                       {"numpy", "python3-numpy"},
                                                       {"PIL", "python3-pil"},
                                                       {"yaml", "python3-yaml"}};
  const auto modules = lines_of("/usr/bin/python3 " + std::string(RRR_SOURCE_DIR) +
                                "/tests/scripts/plot_imports.py " + kScripts + "/plot.py");
  REQUIRE(modules.size() >= 3);  // numpy, matplotlib, PIL at least: the scan works
  const auto base = setup_base_packages();
  REQUIRE(std::find(base.begin(), base.end(), "cmake") != base.end());
  const std::string install =
      rrr::test::slurp(std::string(RRR_SOURCE_DIR) + "/cmake/install.cmake");
  const size_t at = install.find("CPACK_DEBIAN_PACKAGE_RECOMMENDS");
  REQUIRE(at != std::string::npos);
  const std::string recommends = install.substr(at, install.find('\n', at) - at);
  for (const auto& m : modules) {
    INFO("plot.py imports " << m);
    REQUIRE(provider.count(m));  // a new module: add it here, to setup.sh and to the .deb
    const std::string& package = provider.at(m);
    INFO("provided by " << package);
    CHECK(std::find(base.begin(), base.end(), package) != base.end());
    CHECK(recommends.find(package) != std::string::npos);
  }
}

TEST_CASE("plot.py on a tune folder without python3-yaml says what to install, exit 2",
          "[scripts]") {
  if (!have_matplotlib()) return;
  // A module yaml first on the path that fails to import as a missing one does: the
  // convergence plot's axis would be the wrong objective's without PyYAML, so it is needed.
  const std::string dir = tmp("no-yaml"), fake = dir + "-python";
  fs::create_directories(fake + "/yaml");
  std::ofstream(fake + "/yaml/__init__.py")
      << "raise ImportError('No module named yaml', name='yaml')\n";
  REQUIRE(sh(kBin + " tune -q -o " + dir +
             " --set trajectory.duration=0.3 --set tuning.objective=rms_e_xy --population 4"
             " --generations 1 > /dev/null 2>&1") == 0);
  CHECK(sh("PYTHONPATH=" + fake + " " + kScripts + "/plot.py " + dir + " --rrr-sim " + kBin +
           " 2>" + dir + ".err") == 2);
  const std::string said = rrr::test::slurp(dir + ".err");
  INFO(said);
  CHECK(said.find("install python3-yaml") != std::string::npos);
  CHECK(std::count(said.begin(), said.end(), '\n') == 1);
  CHECK_FALSE(fs::exists(dir + "/plots"));
  // With PyYAML the axis is the tune's objective, also once tuned.yaml is gone (a tune
  // stopped before its first point): the checkpoint's config says it.
  fs::remove(dir + "/tuned.yaml");
  REQUIRE(sh(kScripts + "/plot.py " + dir + " --rrr-sim " + kBin + " > /dev/null") == 0);
  CHECK(rrr::test::slurp(dir + "/plots/convergence.svg").find("rms_e_xy") != std::string::npos);
}

TEST_CASE("plot.py without --rrr-sim and without a build beside it uses rrr-sim on PATH",
          "[scripts]") {
  if (!have_matplotlib()) return;
  // plot.py copied where no ../build/rrr-sim lies beside it; on PATH an rrr-sim that notes
  // each call and hands it to the real one.
  const std::string where = tmp("path"), run = where + "/run";
  fs::create_directories(where + "/scripts");
  fs::create_directories(where + "/bin");
  fs::copy_file(kScripts + "/plot.py", where + "/scripts/plot.py");
  fs::copy(kScripts + "/rrr_plot", where + "/scripts/rrr_plot");  // its figures' package
  std::ofstream(where + "/bin/rrr-sim")
      << "#!/bin/sh\necho \"$*\" >> " << where << "/calls.txt\nexec " << kBin << " \"$@\"\n";
  fs::permissions(where + "/bin/rrr-sim", fs::perms::owner_all, fs::perm_options::add);
  REQUIRE(sh(kBin + " run -q -o " + run + " --set trajectory.duration=0.3 > /dev/null") == 0);
  // Without it on PATH: a one-line error, exit 2 (as a missing Python module's), no figures.
  CHECK(sh("PATH=/usr/bin:/bin python3 " + where + "/scripts/plot.py " + run + " 2>/dev/null") ==
        2);
  CHECK_FALSE(fs::exists(where + "/calls.txt"));
  REQUIRE(sh("PATH=" + where + "/bin:/usr/bin:/bin python3 " + where + "/scripts/plot.py " + run +
             " > /dev/null") == 0);
  std::ifstream in(where + "/calls.txt");
  std::vector<std::string> calls;
  for (std::string l; std::getline(in, l);) calls.push_back(l);
  CHECK(std::any_of(calls.begin(), calls.end(),
                    [](const std::string& c) { return c.rfind("fis describe ", 0) == 0; }));
  CHECK(std::any_of(calls.begin(), calls.end(),
                    [](const std::string& c) { return c.rfind("workspace ", 0) == 0; }));
  CHECK(png_size(run + "/plots/fis_surface.png").first > 0);
  CHECK(png_size(run + "/plots/workspace.png").first > 0);
}
