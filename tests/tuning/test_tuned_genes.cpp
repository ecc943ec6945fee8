// SPDX-License-Identifier: BSD-3-Clause
// tuning.genes (model.md 6, "Tuned genes"): the layouts' decoding (g = 0 is level 1's
// scaling, g = 1 doubles it), their search spaces, and tunes with each layout: the scaling's
// result never worse than level 1's controller (its start), history.csv's columns per gene,
// tuned.yaml carrying the tuned scaling, and --resume for every layout.
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <filesystem>
#include <fstream>
#include <thread>

#include "rrr/app/assembly.hpp"
#include "rrr/app/level1.hpp"
#include "rrr/app/tune.hpp"
#include "rrr/app/tune/checkpoint.hpp"
#include "rrr/io/config.hpp"
#include "rrr/io/config_keys.hpp"
#include "rrr/tuning/breakpoint_problem.hpp"
#include "rrr/tuning/tuned_genes.hpp"
#include "support.hpp"
#include "support/controllers.hpp"
#include "support/files.hpp"
#include "support/process.hpp"

namespace fs = std::filesystem;
using namespace rrr;

namespace {

using test::Outcome;
using test::rrr_sim;
using test::slurp;

/// history.csv's columns as interface.md specifies them (the default layout's whole header).
const std::string kSpecHistoryHeader =
    "generation,evaluations,best_fitness,mean_fitness,best_s1_error,best_s2_error,best_s1_rate,"
    "best_s2_rate,feasible_fraction";

const FuzzyScaling kLevel1{12.5, 0.75, 3.0};

/// The paper's case over `duration` with a small population, genes as given.
Config short_case(const std::string& genes, int threads = 2, const std::string& duration = "0.6") {
  return load_default_config({"trajectory.duration=" + duration, "tuning.population=12",
                              "tuning.generations=5", "tuning.threads=" + std::to_string(threads),
                              "simulation.output_dt=2e-3", "tuning.genes=" + genes});
}

std::string dir(const std::string& name) {
  const std::string d =
      std::string(TEST_TMP_DIR) + "/genes-" + std::to_string(::getpid()) + "-" + name;
  fs::remove_all(d);
  return d;
}

std::string first_line(const std::string& path) {
  std::ifstream in(path);
  std::string l;
  std::getline(in, l);
  return l;
}

/// The GA's population of generation 0 (the penalty handling: a plain GA state), read back
/// from the checkpoint of a tune of c stopped there.
std::vector<ga::Genes> generation0(const Config& c, const std::string& d) {
  TuneOptions t;
  t.dir = d;
  std::atomic<bool> stop{true};  // set before the start: the search ends after generation 0
  t.stop = &stop;
  REQUIRE(c.tuning.constraint_handling == ConstraintHandling::Penalty);
  REQUIRE(tune(c, t).interrupted);
  ga::State s;
  const size_t dimension = c.tuning.genes.size() == 2 ? 7 : 3;
  read_checkpoint(
      d + "/checkpoint.txt", input_hashes(tune_input_files(c, {})), fingerprint(c),
      size_t(c.tuning.population), dimension,
      [&](const std::string& text) -> const ga::State& {
        s = ga::deserialise(text);
        return s;
      },
      [&] { return s.generation; });
  REQUIRE(s.generation == 0);
  std::vector<ga::Genes> xs;
  for (const ga::Individual& i : s.population) xs.push_back(i.x);
  return xs;
}

bool holds(const std::vector<ga::Genes>& xs, const ga::Genes& x) {
  return std::find(xs.begin(), xs.end(), x) != xs.end();
}

}  // namespace

TEST_CASE("Scaling genes decode as S_level1 2^g: g = 0 is level 1 exactly, g = 1 doubles",
          "[tuning][genes]") {
  const GeneLayout scaling{{GeneGroup::Scaling}, kLevel1, {0.25, 0.5}, {0.125, 0.75}, {}};
  REQUIRE(scaling.dimension() == 3);
  const Candidate zero = scaling.decode({0.0, 0.0, 0.0});
  CHECK(zero.scaling.se == kLevel1.se);
  CHECK(zero.scaling.sce == kLevel1.sce);
  CHECK(zero.scaling.su == kLevel1.su);
  // The breakpoints not tuned are the controller's own.
  CHECK(zero.error.s1 == 0.25);
  CHECK(zero.error.s2 == 0.5);
  CHECK(zero.rate.s1 == 0.125);
  CHECK(zero.rate.s2 == 0.75);
  const Candidate mixed = scaling.decode({1.0, -2.0, 0.5});
  CHECK(mixed.scaling.se == 2.0 * kLevel1.se);
  CHECK(mixed.scaling.sce == kLevel1.sce / 4.0);
  CHECK(mixed.scaling.su == Approx(kLevel1.su * std::sqrt(2.0)).epsilon(1e-15));
  CHECK(scaling.start() == ga::Genes{0.0, 0.0, 0.0});
  CHECK(scaling.names() == std::vector<std::string>{"g_se", "g_sce", "g_su"});

  const GeneLayout both{
      {GeneGroup::Breakpoints, GeneGroup::Scaling}, kLevel1, {0.25, 0.5}, {0.125, 0.75}, {}};
  REQUIRE(both.dimension() == 7);
  const Candidate b = both.decode({0.1, 0.2, 0.3, 0.4, 0.0, 1.0, -1.0});
  CHECK(b.error.s1 == 0.1);
  CHECK(b.error.s2 == 0.2);
  CHECK(b.rate.s1 == 0.3);
  CHECK(b.rate.s2 == 0.4);
  CHECK(b.scaling.se == kLevel1.se);
  CHECK(b.scaling.sce == 2.0 * kLevel1.sce);
  CHECK(b.scaling.su == kLevel1.su / 2.0);
  CHECK(both.start() == ga::Genes{0.25, 0.5, 0.125, 0.75, 0.0, 0.0, 0.0});
  CHECK(both.names().size() == 7);

  const GeneLayout breakpoints{{GeneGroup::Breakpoints}, kLevel1, {}, {}, {}};
  REQUIRE(breakpoints.dimension() == 4);
  const Candidate p = breakpoints.decode({0.0625, 0.4375, 0.3594, 0.375});
  CHECK(p.scaling.se == kLevel1.se);
  CHECK(p.error.s2 == 0.4375);
  CHECK(p.rate.s1 == 0.3594);
  CHECK_THROWS(breakpoints.decode({0.0, 0.0, 0.0}));
}

TEST_CASE("The layouts' search spaces: [-2, 2] per scaling gene, the unit box onto them",
          "[tuning][genes]") {
  const Config c = load_default_config({});
  const Assembly a = assemble(c, AssemblyScope::NominalOnly);
  BreakpointProblem problem{a.model(), a.scenarios, false, kLevel1, {}, {}, 0.0, 1.0};
  for (const GeneGroups& genes :
       {GeneGroups{GeneGroup::Scaling}, GeneGroups{GeneGroup::Breakpoints, GeneGroup::Scaling}}) {
    problem.genes.groups = genes;
    const ga::Problem p = problem.search_space(6);
    const size_t first = genes.size() == 2 ? 4 : 0;
    REQUIRE(p.dimension() == first + 3);
    CHECK(p.linear.size() == (genes.size() == 2 ? 2u : 0u));
    for (size_t k = first; k < p.dimension(); ++k) {
      CHECK(p.lower[k] == -2.0);
      CHECK(p.upper[k] == 2.0);
    }
    for (double u : {0.0, 0.25, 0.5, 1.0}) {
      const ga::Genes x = p.from_unit_box(ga::Genes(p.dimension(), u));
      INFO(u);
      REQUIRE(p.feasible(x));
      for (size_t k = first; k < p.dimension(); ++k) CHECK(x[k] == -2.0 + 4.0 * u);
      const ga::Genes back = p.to_unit_box(x);
      for (size_t k = first; k < p.dimension(); ++k) CHECK(back[k] == u);
    }
  }
  // The breakpoints' layout is the paper's four, unchanged.
  problem.genes.groups = {GeneGroup::Breakpoints};
  const ga::Problem p = problem.search_space(6);
  REQUIRE(p.dimension() == 4);
  CHECK(p.linear[0].a == std::vector<double>{1.0, -1.0, 0.0, 0.0});
  CHECK(p.linear[1].a == std::vector<double>{0.0, 0.0, 1.0, -1.0});
}

TEST_CASE("A tune of the scaling is never worse than the configured controller, its start",
          "[tuning][genes]") {
  TuneOptions t;
  t.dir = dir("scaling");
  // Over 1 s: at 0.6 s level 1's controller meets a singularity (an infeasible start), and so
  // does Table 2's 10, 1, 2 over 1 s: a configured scaling near level 1's (se 3.65, sce 0.365,
  // su 5.48 here), the start.
  Config base = short_case("scaling", 2, "1.0");
  base.controllers[1].scaling = {4.0, 0.4, 5.0};
  const TuneOutcome out = tune(base, t);
  REQUIRE(out.best.size() == 3);
  const std::vector<std::vector<std::string>> rows = test::text_rows(t.dir + "/summary.csv");
  REQUIRE(rows.size() == 6);
  REQUIRE(rows[0][1] == "max_e_xy");
  REQUIRE(rows[0][9] == "max_abs_tau");
  REQUIRE(rows[3][0] == "fuzzy_pd_paper");  // level 1's scaling, the configured breakpoints
  REQUIRE(rows[4][0] == "fuzzy_pd");        // the start: the configured scaling (S_ref)
  REQUIRE(rows[5][0] == "fuzzy_pd_tuned");
  auto num = [&](int r, int col) { return std::stod(rows[size_t(r)][size_t(col)]); };
  // The start is feasible here (within the PD's torque), so the result is no worse.
  REQUIRE(rows[0][12] == "status");
  REQUIRE(rows[4][12] == "ok");
  REQUIRE(num(4, 9) <= out.torque_bound);
  CHECK(num(5, 1) <= num(4, 1));
  CHECK(num(5, 9) <= out.torque_bound);
  // history.csv: interface.md's columns, the four breakpoint columns empty (not tuned), then
  // a column per scaling gene.
  CHECK(first_line(t.dir + "/history.csv") ==
        kSpecHistoryHeader + ",best_g_se,best_g_sce,best_g_su");
  const std::vector<std::vector<std::string>> h = test::text_rows(t.dir + "/history.csv");
  // The header, generations 0..5, then the hybrid's polls (at least one), numbered on.
  REQUIRE(h.size() >= 8);
  for (size_t r = 1; r < h.size(); ++r) CHECK(h[r][0] == std::to_string(r - 1));
  for (size_t r = 1; r < h.size(); ++r) {
    INFO(r);
    REQUIRE(h[r].size() == 12);
    for (size_t k = 4; k < 8; ++k) CHECK(h[r][k].empty());
  }
  // The last row's scaling genes are the tune's result.
  CHECK(std::stod(h.back()[9]) == out.best[0]);
  CHECK(std::stod(h.back()[10]) == out.best[1]);
  CHECK(std::stod(h.back()[11]) == out.best[2]);
  // tuned.yaml carries the tuned scaling (S_config 2^g: the config gives Table 2's numbers),
  // the configured breakpoints, and reproduces the row.
  const Config c = load_config_file(t.dir + "/tuned.yaml", {});
  CHECK(c.tuning.genes == GeneGroups{GeneGroup::Scaling});
  const ControllerConfig& k = c.controllers[1];
  const ControllerConfig& configured = base.controllers[1];
  REQUIRE(k.name == "fuzzy_pd_tuned");
  CHECK(k.scaling.se == configured.scaling.se * std::exp2(out.best[0]));
  CHECK(k.scaling.sce == configured.scaling.sce * std::exp2(out.best[1]));
  CHECK(k.scaling.su == configured.scaling.su * std::exp2(out.best[2]));
  CHECK(k.error.s1 == configured.error.s1);
  CHECK(k.rate.s2 == configured.rate.s2);
  const ControllerRun again = test::run_on_nominal(c, k);
  CHECK(again.result.metrics.max_e_xy == num(5, 1));
  CHECK(again.result.metrics.max_abs_tau_all == num(5, 9));
}

TEST_CASE("genes: both tunes seven genes, history.csv has a column for each", "[tuning][genes]") {
  TuneOptions t;
  t.dir = dir("both");
  const TuneOutcome out = tune(short_case("both"), t);
  REQUIRE(out.best.size() == 7);
  // interface.md's columns in their order, the scaling genes' after them.
  CHECK(first_line(t.dir + "/history.csv") ==
        kSpecHistoryHeader + ",best_g_se,best_g_sce,best_g_su");
  const std::vector<std::vector<std::string>> h = test::text_rows(t.dir + "/history.csv");
  // The header, generations 0..5, then the hybrid's polls (at least one), numbered on.
  REQUIRE(h.size() >= 8);
  for (size_t r = 1; r < h.size(); ++r) CHECK(h[r][0] == std::to_string(r - 1));
  for (const auto& row : h) CHECK(row.size() == 12);
  CHECK(std::stod(h.back()[4]) == out.best[0]);
  CHECK(std::stod(h.back()[7]) == out.best[3]);
  CHECK(std::stod(h.back()[9]) == out.best[4]);
  CHECK(std::stod(h.back()[11]) == out.best[6]);
  const Config c = load_config_file(t.dir + "/tuned.yaml", {});
  CHECK(c.controllers[1].error.s1 == out.best[0]);
  CHECK(c.controllers[1].rate.s2 == out.best[3]);
  // NLopt's unit box covers the seven genes too.
  TuneOptions n;
  n.dir = dir("both-isres");
  const TuneOutcome isres =
      tune(load_default_config({"trajectory.duration=0.6", "tuning.population=8",
                                "tuning.generations=2", "tuning.threads=2", "tuning.genes=both",
                                "simulation.output_dt=2e-3", "tuning.algorithm=direct"}),
           n);
  CHECK_FALSE(isres.no_feasible_point);
  CHECK(isres.best.size() == 7);
}

TEST_CASE("A tune of each layout interrupted and resumed equals an uninterrupted one",
          "[tuning][genes]") {
  for (const std::string genes : {"breakpoints", "scaling", "both"}) {
    INFO(genes);
    TuneOptions whole, part;
    whole.dir = dir("whole-" + genes);
    part.dir = dir("part-" + genes);
    tune(short_case(genes), whole);
    // The default layout's file has exactly interface.md's columns.
    if (genes == "breakpoints") CHECK(first_line(whole.dir + "/history.csv") == kSpecHistoryHeader);
    // Interrupt once two generations are in the history.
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
    const TuneOutcome cut = tune(short_case(genes), part);
    watcher.join();
    REQUIRE(cut.interrupted);
    TuneOptions resume = part;
    resume.stop = nullptr;
    resume.resume = true;
    // Another layout's checkpoint is refused (its config differs), nothing changed.
    const std::string other = genes == "scaling" ? "both" : "scaling";
    CHECK_THROWS_WITH(tune(short_case(other, 1), resume), Catch::Contains("different config"));
    const TuneOutcome rest = tune(short_case(genes, 1), resume);
    CHECK_FALSE(rest.interrupted);
    CHECK(slurp(resume.dir + "/tuned.yaml") == slurp(whole.dir + "/tuned.yaml"));
    CHECK(slurp(resume.dir + "/history.csv") == slurp(whole.dir + "/history.csv"));
  }
}

TEST_CASE("tuning.genes is a config key with its choices, a bad one is refused at its line",
          "[tuning][genes][config]") {
  const std::vector<std::pair<std::string, std::vector<std::string>>> choices = config_choices();
  bool found = false;
  for (const auto& [key, values] : choices)
    if (key == "tuning.genes") {
      found = true;
      CHECK(values == std::vector<std::string>{"breakpoints", "scaling", "gains", "mf", "rules",
                                               "weights", "both"});
    }
  CHECK(found);
  // The default is not written: a default config's files are as before the key existed.
  CHECK(resolved_config_yaml(load_default_config({})).find("genes") == std::string::npos);
  // round 3's `both` is written as what it means.
  CHECK(resolved_config_yaml(load_default_config({"tuning.genes=both"}))
            .find("genes: [breakpoints, scaling]") != std::string::npos);
  CHECK_THROWS_WITH(parse_config("tuning:\n  genes: scales\n", "c.yaml", ".", {}),
                    Catch::Contains("c.yaml:2") && Catch::Contains("tuning.genes"));
}

TEST_CASE("The scaling's first generation holds level 1's controller, g = (0, 0, 0)",
          "[tuning][genes]") {
  // Generation 0 only: whatever the later generations find, the seed must be in the first.
  for (const std::string bits : {"0", "6"}) {
    INFO("bits " << bits);
    Config c = short_case("scaling");
    c.tuning.constraint_handling = ConstraintHandling::Penalty;
    c.tuning.bits = std::stoi(bits);
    const std::vector<ga::Genes> xs = generation0(c, dir("seed-scaling-" + bits));
    REQUIRE(xs.size() == 12);
    CHECK(holds(xs, {0.0, 0.0, 0.0}));
  }
}

TEST_CASE("genes: both starts from level 1's scaling with the breakpoints rounded to the grid",
          "[tuning][genes]") {
  // Breakpoints off the 2^-3 grid whose rounding stays ordered: the seed is them rounded.
  Config c = load_default_config(
      {"trajectory.duration=0.6", "tuning.population=12", "tuning.generations=5",
       "tuning.threads=2", "simulation.output_dt=2e-3", "tuning.genes=both", "tuning.bits=3",
       "tuning.constraint_handling=penalty", "controllers.1.breakpoints.error=[0.3, 0.6]",
       "controllers.1.breakpoints.rate=[0.2, 0.7]"});
  const std::vector<ga::Genes> xs = generation0(c, dir("seed-both"));
  CHECK(holds(xs, {0.25, 0.625, 0.25, 0.75, 0.0, 0.0, 0.0}));
  // Table 3's rate breakpoints (0.3594, 0.375) both round to 0.375 at 3 bits: no ordered
  // seed, the GA starts from random draws and says so on stderr.
  const std::string d = dir("seed-both-dropped");
  const Outcome o = rrr_sim(
      "tune -q --set trajectory.duration=0.6 --set simulation.output_dt=2e-3 --set "
      "tuning.genes=both --set tuning.bits=3 --population 4 --generations 1 -o " +
      d);
  INFO(o.err);
  REQUIRE(o.status == 0);
  CHECK(
      o.err.find(
          "note: tuning.genes: [breakpoints, scaling]: level 1's start (breakpoints error [0.0625, "
          "0.4375], rate [0.3594, 0.375] rounded to the 2^-3 grid: [0.125, 0.5], "
          "[0.375, 0.375]) is not ordered (0 < S1 < S2 < 1): the GA starts from random "
          "draws only") != std::string::npos);
  // The breakpoints rounded feasibly: no note.
  const Outcome quiet = rrr_sim(
      "tune -q --set trajectory.duration=0.6 --set simulation.output_dt=2e-3 --set "
      "tuning.genes=both --set tuning.bits=3 --population 4 --generations 1 --set "
      "'controllers.1.breakpoints.rate=[0.2, 0.7]' -o " +
      dir("seed-both-kept"));
  REQUIRE(quiet.status == 0);
  CHECK(quiet.err.find("note:") == std::string::npos);
}

TEST_CASE("NLopt's scaling tune starts at level 1's controller, g = (0, 0, 0)", "[tuning][genes]") {
  // ISRES takes the start as its population's first member (NLopt's isres.c); CRS2 evaluates
  // its random population before it heeds a stop, so it cannot show its first point here.
  for (const std::string algorithm : {"isres"}) {
    INFO(algorithm);
    Config c = short_case("scaling");
    parse_enum(algorithm, c.tuning.algorithm);
    TuneOptions t;
    t.dir = dir("nlopt-start-" + algorithm);
    // A stop request before the start: the search ends after its first evaluation, which is
    // then its best and history.csv's one row.
    std::atomic<bool> stop{true};
    t.stop = &stop;
    const TuneOutcome out = tune(c, t);
    CHECK(out.evaluations == 1);
    CHECK(out.best == ga::Genes{0.0, 0.0, 0.0});
    const std::vector<std::vector<std::string>> h = test::text_rows(t.dir + "/history.csv");
    REQUIRE(h.size() == 2);
    REQUIRE(h[1].size() == 12);
    CHECK(h[1][1] == "1");
    CHECK(h[1][9] == "0");
    CHECK(h[1][10] == "0");
    CHECK(h[1][11] == "0");
  }
}
