// SPDX-License-Identifier: BSD-3-Clause
// The rrr-sim process as other programs see it: its JSON and YAML read back by Python's
// parsers, tune --progress into a pipe, the shared libraries it loads.
#include <chrono>
#include <filesystem>
#include <sstream>

#include "support.hpp"
#include "support/process.hpp"

namespace fs = std::filesystem;

namespace {

using namespace rrr::test;

std::string tmp(const std::string& name) {
  return rrr::test::scratch_path("cli", name);
}

}  // namespace

TEST_CASE("Every written JSON and YAML reads back in Python's parsers", "[cli][peers]") {
  if (sh("/usr/bin/python3 -c 'import json, yaml'").status != 0) {
    rrr::test::missing_peer("python3-yaml not installed: written files not checked in Python");
    return;
  }
  const std::string dir = tmp("python");
  fs::remove_all(dir);
  // Names that look like numbers, kd = 0 with scaling: auto (sce = 0), a torque limit.
  const Outcome o =
      rrr_sim("run -q -o " + dir +
              " --set trajectory.duration=0.05 --set 'controllers=[{name: \"007\", type: pd, "
              "torque_limit: 2}, {name: \"1e5\", type: fuzzy_pd, kp: 10, kd: 0, scaling: auto}, "
              "{name: .5, type: pd}]'");
  INFO(o.err);
  REQUIRE(o.status == 0);
  const Outcome py =
      sh("/usr/bin/python3 -c \"import json, yaml, sys; d = sys.argv[1]; "
         "j = json.load(open(d + '/summary.json')); y = yaml.safe_load(open(d + '/config.yaml')); "
         "assert [c['controller'] for c in j['controllers']] == ['007', '1e5', '.5'], j; "
         "assert [c['name'] for c in j['config']['controllers']] == ['007', '1e5', '.5']; "
         "assert [c['name'] for c in y['controllers']] == ['007', '1e5', '.5']; "
         "assert isinstance(y['simulation']['rtol'], float), y['simulation']; "
         "assert isinstance(y['simulation']['atol'], float); "
         "assert y['controllers'][0]['torque_limit'] == 2; "
         "assert y['controllers'][1]['scaling']['sce'] == 0; "
         "assert j['config']['controllers'][0]['torque_limit'] == 2\" " +
         dir);
  INFO(py.err);
  CHECK(py.status == 0);
  // And rrr-sim reads its own config.yaml back.
  CHECK(rrr_sim("run -q " + dir + "/config.yaml -o " + tmp("python-again")).status == 0);

  // A tune's tuned.yaml: Python reads its numbers as numbers, and rrr-sim's run of it repeats
  // the tune's rows (the tuned controller under its config name), but for wall_s.
  const std::string tuned = tmp("python-tune"), rerun = tmp("python-rerun");
  fs::remove_all(tuned);
  fs::remove_all(rerun);
  REQUIRE(
      rrr_sim("tune -q --set trajectory.duration=0.4 --population 4 --generations 1 -o " + tuned)
          .status == 0);
  const Outcome ty =
      sh("/usr/bin/python3 -c \"import yaml, sys; y = yaml.safe_load(open(sys.argv[1])); "
         "f = [c for c in y['controllers'] if c['name'] == y['tuning']['controller']][0]; "
         "num = lambda v: isinstance(v, (int, float)) and not isinstance(v, bool); "
         "assert all(num(v) for v in f['breakpoints']['error'] + f['breakpoints']['rate']), f; "
         "assert all(num(f['scaling'][k]) for k in ('se', 'sce', 'su')), f; "
         "assert num(f['kp']) and num(f['kd']) and num(y['tuning']['population']); "
         "assert num(y['simulation']['rtol']) and num(y['manipulator']['l1'])\" " +
         tuned + "/tuned.yaml");
  INFO(ty.err);
  CHECK(ty.status == 0);
  REQUIRE(rrr_sim("run -q " + tuned + "/tuned.yaml -o " + rerun).status == 0);
  const std::string tune_rows = rrr::test::without_column(slurp(tuned + "/summary.csv"), "wall_s");
  const std::string run_rows = rrr::test::without_column(slurp(rerun + "/summary.csv"), "wall_s");
  auto row = [](const std::string& csv, const std::string& name) {
    const size_t at = csv.find("\n" + name + ",");
    return at == std::string::npos
               ? std::string("(none)")
               : csv.substr(at + name.size() + 1, csv.find('\n', at + 1) - at - name.size() - 1);
  };
  CHECK(row(run_rows, "pd") == row(tune_rows, "pd"));
  // tuned.yaml names the tuned controller <name>_tuned (interface.md).
  CHECK(row(run_rows, "fuzzy_pd_tuned") == row(tune_rows, "fuzzy_pd_tuned"));
  CHECK(row(run_rows, "fuzzy_pd_tuned") != "(none)");
}

namespace {

/// The progress lines of tune --progress in a stream: (generation, seconds since the start).
std::vector<std::pair<int, double>> progress_lines(const std::string& err, const std::string& tag) {
  std::vector<std::pair<int, double>> lines;
  std::istringstream in(err);
  for (std::string l; std::getline(in, l);) {
    const size_t at = l.find(tag + "generation ");
    if (l.rfind("[ga] ", 0) != 0 || at == std::string::npos) continue;
    int g = 0, planned = 0;
    double s = -1;
    REQUIRE(std::sscanf(l.c_str() + at + tag.size(), "generation %d/%d", &g, &planned) == 2);
    const size_t comma = l.rfind(" s, ");
    REQUIRE(comma != std::string::npos);
    const size_t from = l.rfind("  ", comma);
    REQUIRE(std::sscanf(l.c_str() + from, "%lf", &s) == 1);
    lines.emplace_back(g, s);
  }
  return lines;
}

/// Every line at least a second after the one before (printed to 0.1 s), generations rising.
void check_spacing(const std::vector<std::pair<int, double>>& lines) {
  for (size_t k = 1; k < lines.size(); ++k) {
    INFO("line " << k << ": generation " << lines[k].first << " at " << lines[k].second << " s");
    CHECK(lines[k].first > lines[k - 1].first);
    CHECK(lines[k].second - lines[k - 1].second >= 0.9);
  }
}

}  // namespace

TEST_CASE("tune --progress writes progress lines to a pipe, at most one a second", "[cli]") {
  // stderr into a pipe (cat), stdout away: no terminal anywhere.
  const std::string dir = tmp("progress");
  const std::string tune = std::string(RRR_SIM_BINARY) + " tune -o " + dir +
                           " --set trajectory.duration=0.4 --population 12 --generations 40"
                           " --threads 2";
  const auto start = std::chrono::steady_clock::now();
  // In a subshell: sh() redirects the stdin of the last command (here cat) from /dev/null.
  const Outcome piped = sh("(" + tune + " --progress 2>&1 >/dev/null | cat)");  // cat: out
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  REQUIRE(piped.status == 0);
  const std::string err = piped.out;
  INFO(err);
  CHECK(err.find('\r') == std::string::npos);  // lines, not a terminal's rewritten line
  const auto lines = progress_lines(err, "");
  REQUIRE(!lines.empty());
  CHECK(double(lines.size()) <= wall + 1.0);
  check_spacing(lines);
  // Without --progress and without a terminal: none (as before), and -q with it is refused.
  CHECK(progress_lines(rrr_sim("tune -o " + tmp("progress-none") +
                               " --set trajectory.duration=0.2 --population 4 --generations 2")
                           .err,
                       "")
            .empty());
  CHECK(rrr_sim("tune -q --progress -o " + tmp("progress-q")).status == 2);
  // A Pareto front: the lines name the point.
  const Outcome front = sh(std::string(RRR_SIM_BINARY) + " tune -o " + tmp("progress-front") +
                           " --set trajectory.duration=0.4 --population 12 --generations 25"
                           " --pareto 2 --progress");
  REQUIRE(front.status == 0);
  INFO(front.err);
  // Every line names its point. The first point solved (the loosest, 1) has its first line at
  // once; whether the other gets one depends on the machine's speed (the one-a-second limit is
  // the process's).
  const auto first = progress_lines(front.err, "point 1 of 2: ");
  const auto second = progress_lines(front.err, "point 0 of 2: ");
  CHECK(!first.empty());
  CHECK(front.err.find("[ga] generation") == std::string::npos);  // no line without its point
  check_spacing(first);
  check_spacing(second);
}

TEST_CASE("rrr-sim loads the shared libraries of its build and no others", "[cli]") {
  // The dynamic loader's work is paid by every process before it starts (docs/performance.md):
  // by default SUNDIALS, yaml-cpp and the C++ runtime are linked in, only C libraries stay
  // shared; the sanitizer builds keep the shared C++ runtime, RRR_STATIC_DEPS=OFF all shared.
  const Outcome ldd = sh(std::string("ldd ") + RRR_SIM_BINARY);
  REQUIRE(ldd.status == 0);
  INFO(ldd.out);
  CHECK(ldd.out.find("libc.so") != std::string::npos);  // ldd did list the shared libraries
  CHECK(ldd.out.find("libnlopt") != std::string::npos);
#ifdef RRR_STATIC_DEPS
  const bool static_deps = true;
#else
  const bool static_deps = false;
#endif
#ifdef RRR_STATIC_RUNTIME
  const bool static_runtime = true;
#else
  const bool static_runtime = false;
#endif
  for (const char* dep : {"libsundials", "libyaml-cpp"}) {
    INFO(dep);
    CHECK((ldd.out.find(dep) == std::string::npos) == static_deps);
  }
  for (const char* runtime : {"libstdc++", "libgcc_s"}) {
    INFO(runtime);
    CHECK((ldd.out.find(runtime) == std::string::npos) == static_runtime);
  }
  const Outcome version = sh(std::string(RRR_SIM_BINARY) + " --version");
  CHECK(version.status == 0);
}
