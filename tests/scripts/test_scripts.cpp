// SPDX-License-Identifier: BSD-3-Clause
// The scripts a user runs around rrr-sim: plots (headless) and the batch sweep.
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "support.hpp"
#include "support/files.hpp"

namespace fs = std::filesystem;

namespace {

int sh(const std::string& command) {
  const int raw = std::system((command + " </dev/null").c_str());
  return WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
}

std::string tmp(const std::string& name) {
  const std::string d =
      std::string(TEST_TMP_DIR) + "/scripts-" + std::to_string(::getpid()) + "-" + name;
  fs::remove_all(d);
  return d;
}

/// Width and height of a PNG from its IHDR chunk, or (0, 0) if it is not one.
std::pair<unsigned, unsigned> png_size(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  unsigned char h[24] = {};
  in.read(reinterpret_cast<char*>(h), 24);
  const unsigned char sig[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  if (!in || !std::equal(sig, sig + 8, h) ||
      std::string(reinterpret_cast<char*>(h + 12), 4) != "IHDR")
    return {0, 0};
  auto be = [&](int o) {
    return unsigned(h[o]) << 24 | unsigned(h[o + 1]) << 16 | unsigned(h[o + 2]) << 8 | h[o + 3];
  };
  return {be(16), be(20)};
}

const std::string kBin = RRR_SIM_BINARY;
const std::string kScripts = std::string(RRR_SOURCE_DIR) + "/scripts";

}  // namespace

TEST_CASE("plot.py draws every figure of a run and a tune as PNG and SVG", "[scripts]") {
  if (sh("/usr/bin/python3 -c 'import matplotlib, numpy' 2>/dev/null") != 0) {
    rrr::test::missing_peer(
        "python3-matplotlib not installed: plots not checked (scripts/setup.sh --test)");
    return;
  }
  const std::string run = tmp("run"), tune = tmp("tune");
  REQUIRE(sh(kBin + " run -q -o " + run + " --set trajectory.duration=0.5") == 0);
  REQUIRE(sh(kBin + " tune -q -o " + tune +
             " --set trajectory.duration=0.4 --population 8 --generations 3") == 0);
  REQUIRE(sh(kScripts + "/plot.py " + run + " --rrr-sim " + kBin + " > /dev/null") == 0);
  REQUIRE(sh(kScripts + "/plot.py " + tune + " --rrr-sim " + kBin + " > /dev/null") == 0);
  const std::vector<std::tuple<std::string, unsigned, unsigned>> figures = {
      {run + "/plots/fig5_paths", 1210, 505}, {run + "/plots/fig6_torques", 990, 825},
      {run + "/plots/manipulator", 715, 660}, {run + "/plots/fis_surface", 770, 605},
      {run + "/plots/workspace", 1210, 528},  {tune + "/plots/convergence", 880, 495}};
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
  CHECK(png_size(front + "/plots/pareto.png") == std::make_pair(880u, 495u));
  CHECK(sh(kScripts + "/plot.py " + tmp("nothing") + " 2>/dev/null") != 0);
}

TEST_CASE("plot.py of a --pareto point: into it refused, naming its Pareto folder", "[scripts]") {
  if (sh("/usr/bin/python3 -c 'import matplotlib, numpy' 2>/dev/null") != 0) {
    rrr::test::missing_peer(
        "python3-matplotlib not installed: plots not checked (scripts/setup.sh --test)");
    return;
  }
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

TEST_CASE("plot.py on a tune that found nothing says so, without a traceback", "[scripts]") {
  if (sh("/usr/bin/python3 -c 'import matplotlib, numpy' 2>/dev/null") != 0) {
    rrr::test::missing_peer(
        "python3-matplotlib not installed: plots not checked (scripts/setup.sh --test)");
    return;
  }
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

TEST_CASE("plot.py without matplotlib and numpy says in one line what to install, exit 2",
          "[scripts]") {
  // python3 -S: the interpreter without its site packages (Debian's dist-packages), so the
  // imports fail as on a machine without python3-matplotlib and python3-numpy.
  const std::string dir = tmp("no-matplotlib");
  fs::create_directories(dir);
  REQUIRE(sh("/usr/bin/python3 -S -c 'import numpy' 2>/dev/null") != 0);
  CHECK(sh("/usr/bin/python3 -S " + kScripts + "/plot.py " + dir + " 2>" + dir + "/err.txt") == 2);
  std::ifstream in(dir + "/err.txt");
  std::vector<std::string> lines;
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  REQUIRE(lines.size() == 1);
  CHECK(lines[0].rfind("error: plot.py needs the Python module ", 0) == 0);
  CHECK(lines[0].find("install python3-matplotlib python3-numpy") != std::string::npos);
  CHECK_FALSE(fs::exists(dir + "/plots"));  // nothing written
}

TEST_CASE("plot.py without --rrr-sim and without a build beside it uses rrr-sim on PATH",
          "[scripts]") {
  if (sh("/usr/bin/python3 -c 'import matplotlib, numpy' 2>/dev/null") != 0) {
    rrr::test::missing_peer(
        "python3-matplotlib not installed: plots not checked (scripts/setup.sh --test)");
    return;
  }
  // plot.py copied where no ../build/rrr-sim lies beside it; on PATH an rrr-sim that notes
  // each call and hands it to the real one.
  const std::string where = tmp("path"), run = where + "/run";
  fs::create_directories(where + "/scripts");
  fs::create_directories(where + "/bin");
  fs::copy_file(kScripts + "/plot.py", where + "/scripts/plot.py");
  std::ofstream(where + "/bin/rrr-sim")
      << "#!/bin/sh\necho \"$*\" >> " << where << "/calls.txt\nexec " << kBin << " \"$@\"\n";
  fs::permissions(where + "/bin/rrr-sim", fs::perms::owner_all, fs::perm_options::add);
  REQUIRE(sh(kBin + " run -q -o " + run + " --set trajectory.duration=0.3 > /dev/null") == 0);
  // Without it on PATH: a one-line error, no figures.
  CHECK(sh("PATH=/usr/bin:/bin python3 " + where + "/scripts/plot.py " + run + " 2>/dev/null") ==
        1);
  CHECK_FALSE(fs::exists(where + "/calls.txt"));
  REQUIRE(sh("PATH=" + where + "/bin:/usr/bin:/bin python3 " + where + "/scripts/plot.py " + run +
             " > /dev/null") == 0);
  std::ifstream in(where + "/calls.txt");
  std::vector<std::string> calls;
  for (std::string l; std::getline(in, l);) calls.push_back(l);
  CHECK(std::any_of(calls.begin(), calls.end(),
                    [](const std::string& c) { return c.rfind("fis eval ", 0) == 0; }));
  CHECK(std::any_of(calls.begin(), calls.end(),
                    [](const std::string& c) { return c.rfind("workspace ", 0) == 0; }));
  CHECK(png_size(run + "/plots/fis_surface.png").first > 0);
  CHECK(png_size(run + "/plots/workspace.png").first > 0);
}

TEST_CASE("sweep.sh runs a 2 x 2 grid in parallel and gathers one table", "[scripts]") {
  const std::string dir = tmp("sweep");
  REQUIRE(sh("RRR_SIM=" + kBin + " " + kScripts + "/sweep.sh -o " + dir +
             " -j 2 '8 12' '0.5 1' -- --set trajectory.duration=0.3 2>/dev/null") == 0);
  std::ifstream in(dir + "/sweep.csv");
  std::vector<std::string> lines;
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  REQUIRE(lines.size() == 1 + 4 * 2);  // header, 4 cases x 2 controllers
  CHECK(lines[0].rfind("kp,kd,case,controller,max_e_xy,", 0) == 0);
  CHECK(lines[1].rfind("8,0.5,kp_8_kd_0.5,pd,", 0) == 0);
  CHECK(lines[8].rfind("12,1,kp_12_kd_1,fuzzy_pd,", 0) == 0);
  // A run argument with spaces reaches every case intact.
  const std::string spaced = tmp("sweep-spaces");
  REQUIRE(sh("RRR_SIM=" + kBin + " " + kScripts + "/sweep.sh -o " + spaced +
             " -j 2 '8' '0.5 1' -- --set trajectory.duration=0.3"
             " --set 'manipulator.gravity=[0, -9.81]' 2>/dev/null") == 0);
  for (const std::string c : {"/kp_8_kd_0.5", "/kp_8_kd_1"}) {
    INFO(c);
    std::ifstream config(spaced + c + "/config.yaml");
    const std::string text((std::istreambuf_iterator<char>(config)),
                           std::istreambuf_iterator<char>());
    CHECK(text.find("gravity: [0, -9.81]") != std::string::npos);
  }
  // A bad value makes its case refused and the sweep say so with its exit status (2, as
  // rrr-sim's for a bad config), the other case still gathered and every case counted.
  const std::string bad = tmp("bad");
  CHECK(sh("RRR_SIM=" + kBin + " " + kScripts + "/sweep.sh -o " + bad +
           " -- '-1 10 10' '1' --set trajectory.duration=0.3 2>" + bad + ".err") == 2);
  const std::string said = rrr::test::slurp(bad + ".err");
  INFO(said);
  CHECK(said.find("sweep: 2 cases: 1 completed, 0 stopped early, 1 refused") != std::string::npos);
  std::ifstream table(bad + "/sweep.csv");
  std::vector<std::string> rows;
  for (std::string l; std::getline(table, l);) rows.push_back(l);
  CHECK(rows.size() == 1 + 2);  // the header and kp = 10's two controllers, once
  // A case that stops early (past the work budget: rtol 1e-12 needs far more than 100 steps
  // over 0.3 s) is exit 1.
  const std::string early = tmp("early");
  CHECK(sh("RRR_SIM=" + kBin + " " + kScripts + "/sweep.sh -o " + early +
           " -- '10' '1' --set trajectory.duration=0.3 --set simulation.rtol=1e-12 --set "
           "simulation.atol=1e-14 --set simulation.max_steps=100 2>" +
           early + ".err") == 1);
  CHECK(rrr::test::slurp(early + ".err").find("1 stopped early") != std::string::npos);
}
