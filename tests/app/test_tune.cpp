// SPDX-License-Identifier: BSD-3-Clause
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "rrr/app/pareto.hpp"
#include "rrr/app/run_controller.hpp"
#include "rrr/app/tune.hpp"
#include "rrr/io/config.hpp"
#include "rrr/io/csv.hpp"
#include "rrr/tuning/breakpoint_problem.hpp"
#include "rrr/tuning/nlopt_search.hpp"
#include "rrr/tuning/threaded_evaluator.hpp"
#include "support.hpp"
#include "support/controllers.hpp"
#include "support/files.hpp"
#include "support/tune_cli.hpp"

namespace fs = std::filesystem;
using namespace rrr;

using namespace rrr::test::tune_case;
using test::slurp;

TEST_CASE("Tuning is bit-identical for 1 and 2 threads", "[tuning]") {
  TuneOptions one, two;
  one.dir = dir("one");
  two.dir = dir("two");
  tune(short_case(1), one);
  tune(short_case(2), two);
  CHECK(slurp(one.dir + "/tuned.yaml") == slurp(two.dir + "/tuned.yaml"));
  CHECK(slurp(one.dir + "/history.csv") == slurp(two.dir + "/history.csv"));
  // Generations 0..5, then the hybrid's polls (at least one), numbered on.
  const std::vector<std::vector<double>> rows = rrr::read_csv(one.dir + "/history.csv").rows;
  REQUIRE(rows.size() >= 7);
  for (size_t k = 0; k < rows.size(); ++k) CHECK(rows[k][0] == double(k));
}

TEST_CASE("A tune interrupted and resumed equals an uninterrupted one", "[tuning]") {
  TuneOptions whole, part;
  whole.dir = dir("whole");
  part.dir = dir("part");
  tune(short_case(2), whole);

  // Interrupt as soon as two generations are in the history (any boundary would do).
  std::atomic<bool> stop{false};
  part.stop = &stop;
  std::thread watcher([&] {
    for (int k = 0; k < 20000 && !stop; ++k) {
      std::ifstream in(part.dir + "/history.csv");
      int lines = 0;
      for (std::string l; std::getline(in, l);) ++lines;
      if (lines >= 3) stop = true;
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    stop = true;
  });
  const TuneOutcome cut = tune(short_case(2), part);
  watcher.join();
  REQUIRE(cut.interrupted);
  REQUIRE(cut.generations < 5);
  REQUIRE(fs::exists(part.dir + "/tuned.yaml"));
  load_config_file(part.dir + "/tuned.yaml", {});  // a valid config of the best so far

  TuneOptions resume = part;
  resume.stop = nullptr;
  resume.resume = true;
  const TuneOutcome rest = tune(short_case(1), resume);  // the thread count may change
  CHECK_FALSE(rest.interrupted);
  CHECK(slurp(resume.dir + "/tuned.yaml") == slurp(whole.dir + "/tuned.yaml"));
  CHECK(slurp(resume.dir + "/history.csv") == slurp(whole.dir + "/history.csv"));
  // The same summary but for the time each run took.
  CHECK(test::without_column(slurp(resume.dir + "/summary.csv"), "wall_s") ==
        test::without_column(slurp(whole.dir + "/summary.csv"), "wall_s"));
  CHECK(test::without_column(slurp(resume.dir + "/summary.csv"), "wall_s") !=
        slurp(resume.dir + "/summary.csv"));

  // A checkpoint of another config is refused.
  Config other = short_case(1);
  other.controllers[0].kp = 11.0;
  CHECK_THROWS_WITH(tune(other, resume), Catch::Contains("different config"));
}

TEST_CASE("history.csv is appended, never rewritten, the checkpoint does not grow with it",
          "[tuning]") {
  // No quadratic I/O: a generation appends its row to history.csv (the same
  // file, its earlier bytes untouched) and rewrites only the checkpoint, which holds the
  // population and where the history ends, not the history. Stopped after a few generations
  // and resumed to the end: the stopped tune's history is a prefix of the whole, in the same
  // inode at every generation, and the checkpoint is as long as it was.
  const Config c = load_default_config({"trajectory.duration=0.3", "tuning.population=4",
                                        "tuning.generations=30", "tuning.threads=1",
                                        "simulation.output_dt=2e-3"});
  TuneOptions t;
  t.dir = dir("appended");
  const std::string history = t.dir + "/history.csv", checkpoint = t.dir + "/checkpoint.txt";
  auto inode = [](const std::string& path) {
    struct stat st {};
    return ::stat(path.c_str(), &st) == 0 ? st.st_ino : ino_t(0);
  };
  // The inode of history.csv once it exists, and whether it ever changed (watched each ms).
  std::atomic<bool> stop{false}, done{false}, changed{false};
  std::atomic<ino_t> first{0};
  auto watch = [&](int stop_at_lines) {
    return std::thread([&, stop_at_lines] {
      for (int k = 0; k < 20000 && !done; ++k) {
        const ino_t now = inode(history);
        if (now != 0 && first == 0) first = now;
        if (now != 0 && now != first) changed = true;
        std::ifstream in(history);
        int lines = 0;
        for (std::string l; std::getline(in, l);) ++lines;
        if (stop_at_lines > 0 && lines >= stop_at_lines) stop = true;
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
      }
    });
  };
  t.stop = &stop;
  std::thread watcher = watch(4);  // the header and generations 0..2
  const TuneOutcome cut = tune(c, t);
  done = true;
  watcher.join();
  REQUIRE(cut.interrupted);
  REQUIRE(cut.generations >= 2);
  REQUIRE(cut.generations < 20);
  const std::string before = slurp(history);
  const auto checkpoint_bytes = fs::file_size(checkpoint);
  const ino_t at_stop = inode(history);
  CHECK(at_stop == first);

  done = false;
  stop = false;
  t.resume = true;
  watcher = watch(0);
  const TuneOutcome rest = tune(c, t);
  done = true;
  watcher.join();
  CHECK_FALSE(rest.interrupted);
  const std::string after = slurp(history);
  CHECK(after.size() > before.size());
  CHECK(after.compare(0, before.size(), before) == 0);  // the earlier bytes, a prefix
  CHECK(inode(history) == at_stop);
  CHECK_FALSE(changed);
  // Generations 0..30, then the hybrid's polls (at least one), numbered on.
  const std::vector<std::vector<double>> rows = rrr::read_csv(history).rows;
  CHECK(rows.size() >= 32);
  for (size_t k = 0; k < rows.size(); ++k) CHECK(rows[k][0] == double(k));
  // The checkpoint of generation 30 is as long as the stopped one but for its hexadecimal
  // numbers' digits (about 150 bytes either way here), though the history grew by more than
  // ten rows of some 80 bytes.
  const auto grown = after.size() - before.size();
  CHECK(grown > 800);
  CHECK(fs::file_size(checkpoint) < checkpoint_bytes + 300);
}

TEST_CASE("The tuned fuzzy PD beats the uniform LLFLC within the PD's torque", "[tuning]") {
  TuneOptions t;
  t.dir = dir("beats");
  tune(short_case(2), t);
  // summary.csv: controller,max_e_xy,...,max_abs_tau (column 10),...,status
  const std::vector<std::vector<std::string>> rows = test::text_rows(t.dir + "/summary.csv");
  REQUIRE(rows.size() == 5);
  REQUIRE(rows[0][1] == "max_e_xy");
  REQUIRE(rows[0][9] == "max_abs_tau");
  CHECK(rows[1][0] == "pd");
  CHECK(rows[2][0] == "fuzzy_pd_uniform");
  CHECK(rows[3][0] == "fuzzy_pd_paper");
  CHECK(rows[4][0] == "fuzzy_pd_tuned");
  auto num = [&](int r, int c) { return std::stod(rows[size_t(r)][size_t(c)]); };
  CHECK(num(4, 1) <= num(2, 1));
  CHECK(num(4, 9) <= num(1, 9) * (1.0 + 1e-12));
  // tuned.yaml reproduces the tuned row when run.
  const Config c = load_config_file(t.dir + "/tuned.yaml", {});
  CHECK(c.controllers[1].scaling_auto == false);
  const ControllerRun again = test::run_on_nominal(c, c.controllers[1]);
  CHECK(again.result.metrics.max_e_xy == num(4, 1));
  CHECK(again.result.metrics.max_abs_tau_all == num(4, 9));
}

TEST_CASE("Each NLopt algorithm finds a known constrained optimum", "[tuning]") {
  // Minimise (x0 - 0.3)^2 + (x1 - 0.6)^2 + (x2 - 0.2)^2 + (x3 - 0.9)^2 on [0.01, 0.99]^4 with
  // x0 <= x1 - 0.01, x2 <= x3 - 0.01 and the "torque" constraint x1 + x3 <= 1.3: the optimum
  // moves x1, x3 down by 0.1 each to (0.3, 0.5, 0.2, 0.8), f = 0.02.
  ga::Problem p;
  p.lower.assign(4, 0.01);
  p.upper.assign(4, 0.99);
  p.linear.push_back({{1, -1, 0, 0}, -0.01});
  p.linear.push_back({{0, 0, 1, -1}, -0.01});
  ThreadedEvaluator ev(
      [](const ga::Genes& x) {
        const double f = std::pow(x[0] - 0.3, 2) + std::pow(x[1] - 0.6, 2) +
                         std::pow(x[2] - 0.2, 2) + std::pow(x[3] - 0.9, 2);
        return ga::Evaluation{f, std::max(0.0, x[1] + x[3] - 1.3)};
      },
      1);
  for (const char* algorithm : {"isres", "esch", "crs2", "direct-l", "direct", "mlsl"}) {
    NloptOptions o;
    REQUIRE(parse_enum(algorithm, o.algorithm));
    o.polish = Polish::Cobyla;
    o.budget = 4000;
    o.population = 40;
    int rows = 0;
    const NloptResult r = nlopt_search(
        p, ev, o, [&](const ga::Report&) { ++rows; }, nullptr);
    INFO(algorithm << ": " << r.status << ", f = " << r.best.e.objective);
    CHECK(r.best.e.violation <= 1e-9);
    CHECK(r.best.e.objective == Approx(0.02).margin(1e-4));
    CHECK(rows >= 1);
  }
}
