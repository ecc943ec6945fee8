// SPDX-License-Identifier: BSD-3-Clause
// Proof by exhaustion (model.md 6): on the 2^-bits grid with bits 3 the breakpoint problem has
// 21 x 21 = 441 ordered sets (tuning.genes: scaling at bits 2: 17^3 = 4913 scaling triples);
// every one is simulated through the `run` path (run_controller), independent of the tune's
// evaluation, and the tune must return the best feasible one. Three cases of different
// character (the paper's, the sensing example, configs/gravity.yaml: gravity with other
// geometry, a payload and friction): short (0.5 s each) in the suite, in full and at bits 6
// under the hidden tag [exhaustive] (ctest label `slow`, `scripts/bench.sh exhaustive`).
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <thread>

#include "rrr/app/level1.hpp"
#include "rrr/app/run_controller.hpp"
#include "rrr/app/tune.hpp"
#include "rrr/io/config.hpp"
#include "rrr/tuning/breakpoint_problem.hpp"
#include "support.hpp"
#include "support/files.hpp"

namespace {

using rrr::test::text_rows;

struct GridOptimum {
  rrr::ga::Genes x;  ///< (S1_error, S2_error, S1_rate, S2_rate); empty when none is feasible
  double f = 0.0;    ///< its max_e_xy [m]
  long sets = 0;     ///< sets simulated
};

/// Every ordered pair (k/q, l/q), 1 <= k < l <= q - 1, q = 2^bits: the grid of the search
/// space with delta = one grid step.
std::vector<rrr::Breakpoints> ordered_pairs(int bits) {
  const int q = 1 << bits;
  std::vector<rrr::Breakpoints> out;
  for (int k = 1; k < q; ++k)
    for (int l = k + 1; l < q; ++l) out.push_back({double(k) / q, double(l) / q});
  return out;
}

/// The least max_e_xy over candidate genes within the torque bound (ties to the first), each
/// simulated as the controller `as_controller(fuzzy, level-1 scaling, genes)`.
template <class AsController>
GridOptimum best_of(const rrr::Config& c, const std::vector<rrr::ga::Genes>& sets,
                    AsController as_controller) {
  const rrr::Assembly a = rrr::assemble(c);
  const rrr::ControllerConfig& fuzzy = rrr::tuning_controller(a.config);
  const rrr::Level1 l1 = rrr::level1(a, fuzzy);
  const double bound =
      c.tuning.torque_bound_pd ? l1.pd_run.result.metrics.max_abs_tau_all : c.tuning.torque_bound;
  std::vector<double> f(sets.size(), INFINITY);
  auto work = [&](size_t from) {
    for (size_t k = from; k < sets.size(); k += 2) {
      const rrr::ControllerRun run =
          rrr::run_controller(a, as_controller(fuzzy, l1.scaling, sets[k]), nullptr, false);
      if (run.result.complete && run.result.metrics.max_abs_tau_all <= bound)
        f[k] = run.result.metrics.max_e_xy;
    }
  };
  std::thread other(work, 1);
  work(0);
  other.join();
  GridOptimum g;
  g.sets = long(sets.size());
  for (size_t k = 0; k < sets.size(); ++k)
    if (f[k] < INFINITY && (g.x.empty() || f[k] < g.f)) {
      g.f = f[k];
      g.x = sets[k];
    }
  return g;
}

/// The least max_e_xy over the grid's breakpoint sets within the torque bound (ties to the
/// first in lexicographic order); tied_only: only sets with equal error and rate breakpoints.
GridOptimum exhaustive(const rrr::Config& c, int bits, bool tied_only) {
  const std::vector<rrr::Breakpoints> pairs = ordered_pairs(bits);
  std::vector<rrr::ga::Genes> sets;
  for (const auto& e : pairs)
    for (const auto& r : pairs)
      if (!tied_only || (e.s1 == r.s1 && e.s2 == r.s2)) sets.push_back({e.s1, e.s2, r.s1, r.s2});
  return best_of(c, sets,
                 [](const rrr::ControllerConfig& fuzzy, const rrr::FuzzyScaling& level1,
                    const rrr::ga::Genes& x) {
                   return rrr::fuzzy_pd_with(fuzzy, "grid", level1, {x[0], x[1]}, {x[2], x[3]});
                 });
}

/// The least max_e_xy over every scaling-gene triple on the 2^-bits grid of [-2, 2]
/// ((4 2^bits + 1)^3 sets), the controller's own breakpoints kept: S = S_ref 2^g computed
/// here from the genes, apart from the tune's decoding; S_ref the configured scaling, which
/// these configs give as numbers (model.md "Round-4 decisions").
GridOptimum exhaustive_scaling(const rrr::Config& c, int bits) {
  const int q = 1 << bits;
  std::vector<rrr::ga::Genes> sets;
  for (int i = -2 * q; i <= 2 * q; ++i)
    for (int j = -2 * q; j <= 2 * q; ++j)
      for (int k = -2 * q; k <= 2 * q; ++k)
        sets.push_back({double(i) / q, double(j) / q, double(k) / q});
  return best_of(
      c, sets,
      [](const rrr::ControllerConfig& fuzzy, const rrr::FuzzyScaling&, const rrr::ga::Genes& g) {
        REQUIRE_FALSE(fuzzy.scaling_auto);
        const rrr::FuzzyScaling s{fuzzy.scaling.se * std::exp2(g[0]),
                                  fuzzy.scaling.sce * std::exp2(g[1]),
                                  fuzzy.scaling.su * std::exp2(g[2])};
        return rrr::fuzzy_pd_with(fuzzy, "grid", s, fuzzy.error, fuzzy.rate);
      });
}

/// The tuned row's max_e_xy and max |tau| of a tune of c under extra overrides.
struct Tuned {
  rrr::ga::Genes x;
  double f = 0.0, tau = 0.0, bound = 0.0;
};

Tuned tune(const rrr::Config& c, const std::string& tag) {
  rrr::TuneOptions t;
  // Per process: CTest runs the test cases in parallel processes.
  t.dir = std::string(TEST_TMP_DIR) + "/exhaustive-" + std::to_string(::getpid()) + "-" + tag;
  std::filesystem::remove_all(t.dir);
  const rrr::TuneOutcome out = rrr::tune(c, t);
  const std::vector<std::vector<std::string>> s = text_rows(t.dir + "/summary.csv");
  REQUIRE(s[0][1] == "max_e_xy");
  REQUIRE(s[0][9] == "max_abs_tau");
  REQUIRE(s.back()[0] == "fuzzy_pd_tuned");
  return {out.best, std::stod(s.back()[1]), std::stod(s.back()[9]), out.torque_bound};
}

/// The default tune (both constraint handlings) returns the grid's optimum at bits 3, and
/// `--algorithm isres` (real-coded: a superset of the grid) is no worse than it.
void check_bits3(std::vector<std::string> overrides, const std::string& config_file,
                 const std::vector<std::string>& algorithms) {
  overrides.push_back("tuning.bits=3");
  overrides.push_back("tuning.threads=2");
  auto load = [&](std::vector<std::string> extra) {
    extra.insert(extra.begin(), overrides.begin(), overrides.end());
    return config_file.empty() ? rrr::load_default_config(extra)
                               : rrr::load_config_file(config_file, extra);
  };
  const GridOptimum g = exhaustive(load({}), 3, false);
  REQUIRE(g.sets == 441);
  REQUIRE(!g.x.empty());
  for (const std::string& algorithm : algorithms) {
    INFO(algorithm);
    if (algorithm == "isres") {
      const Tuned t = tune(load({"tuning.algorithm=isres"}), "isres");
      CHECK(t.tau <= t.bound);
      CHECK(t.f <= g.f);
      continue;
    }
    const Tuned t = tune(load({"tuning.constraint_handling=" + algorithm}), algorithm);
    CHECK(t.tau <= t.bound);
    CHECK(t.f == g.f);
    CHECK(t.x == g.x);
  }
}

const std::vector<std::string> kHandlings{"auglag", "penalty"};
const std::vector<std::string> kIsres{"isres"};

// The three cases: the paper's (the default config), the sensing example and gravity with
// other geometry, a payload and motor friction; ISRES (real-coded: 10000 single simulations,
// no cache hits) apart.
const std::string kSensing = std::string(RRR_SOURCE_DIR) + "/configs/sensing.yaml";
const std::string kGravity = std::string(RRR_SOURCE_DIR) + "/configs/gravity.yaml";
// The short forms: 0.5 s of each case, every set and both tunes in seconds.
const std::vector<std::string> kShort{"trajectory.duration=0.5", "simulation.output_dt=2e-3"};

}  // namespace

TEST_CASE("Exhaustion, short: the default tune returns the best of the 441 sets at bits 3",
          "[exhaustive-short]") {
  check_bits3(kShort, "", kHandlings);
}

TEST_CASE("Exhaustion, short: the sensing example's best of the 441 sets at bits 3",
          "[exhaustive-short]") {
  check_bits3(kShort, kSensing, kHandlings);
}

TEST_CASE("Exhaustion, short: gravity, payload and friction's best of the 441 sets at bits 3",
          "[exhaustive-short]") {
  check_bits3(kShort, kGravity, kHandlings);
}

/// The tune of the scaling genes (both constraint handlings) returns the grid's optimum, on
/// config_file (empty: the default config) under the overrides; returns that optimum.
GridOptimum check_scaling(int bits, long sets, std::vector<std::string> o,
                          const std::string& config_file = "") {
  o.insert(o.end(),
           {"tuning.genes=scaling", "tuning.bits=" + std::to_string(bits), "tuning.threads=2"});
  auto load = [&](const std::vector<std::string>& with) {
    return config_file.empty() ? rrr::load_default_config(with)
                               : rrr::load_config_file(config_file, with);
  };
  const GridOptimum g = exhaustive_scaling(load(o), bits);
  REQUIRE(g.sets == sets);
  REQUIRE(!g.x.empty());
  for (const std::string& handling : kHandlings) {
    INFO(handling);
    std::vector<std::string> with = o;
    with.push_back("tuning.constraint_handling=" + handling);
    const Tuned t = tune(load(with), "scaling-" + handling);
    CHECK(t.tau <= t.bound);
    CHECK(t.f == g.f);
    CHECK(t.x == g.x);
  }
  return g;
}

// The paper's case over 1 s (at 0.5 s most scalings meet a singularity); the breakpoints are
// Table 3's (the config's own).
const std::vector<std::string> kPaperScaling{"trajectory.duration=1.0",
                                             "simulation.output_dt=2e-3"};

TEST_CASE("Exhaustion, scaling genes, short: the tune returns the best of the 729 sets at bits 1",
          "[exhaustive-short][genes]") {
  check_scaling(1, 729, kPaperScaling);
}

TEST_CASE("Exhaustion, scaling genes: the tune returns the best of the 4913 sets at bits 2",
          "[.][exhaustive][genes]") {
  check_scaling(2, 4913, kPaperScaling);
}

TEST_CASE("Exhaustion, scaling genes: the sensing example's optimum is inside the grid",
          "[.][exhaustive][genes]") {
  // The paper's optimum is the grid's corner g = (2, 2, 2): a search that only pushes every
  // gene to its bound would pass there. The sensing example's is inside: the tune must find
  // a point that is not on the boundary.
  const GridOptimum g =
      check_scaling(1, 729, {}, std::string(RRR_SOURCE_DIR) + "/configs/sensing.yaml");
  INFO(g.x[0] << " " << g.x[1] << " " << g.x[2]);
  bool inside = true;
  for (double v : g.x) inside = inside && std::abs(v) < rrr::kScalingGeneBound;
  REQUIRE(inside);
}

TEST_CASE("Exhaustion: the paper's case at bits 3", "[.][exhaustive]") {
  check_bits3({}, "", kHandlings);
}

TEST_CASE("Exhaustion: the sensing example at bits 3", "[.][exhaustive]") {
  check_bits3({}, kSensing, kHandlings);
}

TEST_CASE("Exhaustion: gravity, other geometry, a payload and friction at bits 3",
          "[.][exhaustive]") {
  check_bits3({}, kGravity, kHandlings);
}

TEST_CASE("Exhaustion: ISRES no worse than the grid's optimum on the three cases",
          "[.][exhaustive][isres]") {
  check_bits3({}, "", kIsres);
  check_bits3({}, kSensing, kIsres);
  check_bits3({}, kGravity, kIsres);
}

/// At bits 6 (the default) both constraint handlings' tunes are no worse than the best of the
/// 1953 sets with equal error and rate breakpoints (the 4-gene grid's 3.8 million sets are
/// beyond exhaustion).
void check_bits6(std::vector<std::string> overrides, const std::string& config_file) {
  overrides.push_back("tuning.threads=2");
  auto load = [&](std::vector<std::string> extra) {
    extra.insert(extra.begin(), overrides.begin(), overrides.end());
    return config_file.empty() ? rrr::load_default_config(extra)
                               : rrr::load_config_file(config_file, extra);
  };
  const GridOptimum g = exhaustive(load({}), 6, true);
  REQUIRE(g.sets == 1953);
  REQUIRE(!g.x.empty());
  for (const std::string& handling : kHandlings) {
    INFO(handling);
    const Tuned t = tune(load({"tuning.constraint_handling=" + handling}), "bits6-" + handling);
    CHECK(t.tau <= t.bound);
    CHECK(t.f <= g.f);
  }
}

TEST_CASE("Exhaustion at bits 6: the paper's tune is no worse than the best tied set",
          "[.][exhaustive]") {
  check_bits6({}, "");
}

TEST_CASE("Exhaustion at bits 6: the sensing example's tune is no worse than the best tied set",
          "[.][exhaustive]") {
  check_bits6({}, kSensing);
}

TEST_CASE("Exhaustion at bits 6: gravity's tune is no worse than the best tied set",
          "[.][exhaustive]") {
  check_bits6({}, kGravity);
}

TEST_CASE("The breakpoint problem's unit box maps every point to an ordered pair, and back",
          "[tuning]") {
  const rrr::Config c = rrr::load_default_config({});
  const rrr::Assembly a = rrr::assemble(c);
  const rrr::BreakpointProblem problem{a.model(), a.scenarios, false, {}, {}, {}, 0.0, 1.0};
  for (int bits : {0, 3, 6}) {
    const rrr::ga::Problem p = problem.search_space(bits);
    REQUIRE(p.from_unit_box);
    const int n = 5;  // a 5^4 lattice of the box, corners included
    for (int i = 0; i < n * n * n * n; ++i) {
      rrr::ga::Genes u(4);
      for (int d = 0, r = i; d < 4; ++d, r /= n) u[size_t(d)] = double(r % n) / (n - 1);
      const rrr::ga::Genes x = p.from_unit_box(u);
      INFO(bits << " " << u[0] << " " << u[1] << " " << u[2] << " " << u[3]);
      REQUIRE(p.feasible(x));
      const rrr::ga::Genes back = p.to_unit_box(x);
      // At u = 1 (S1 at its top) the pair's S2 is fixed: t is lost there, and 0 comes back.
      for (size_t d = 0; d < 4; ++d)
        CHECK(back[d] == Approx(d % 2 == 1 && u[d - 1] == 1.0 ? 0.0 : u[d]).margin(1e-12));
    }
  }
}

TEST_CASE("The tune's result has no better neighbour on the 2^-6 grid (the hybrid function)",
          "[exhaustive-short][hybrid]") {
  // A small budget leaves the GA short of a local optimum of the grid; the pattern search
  // after it must end where no neighbour (each breakpoint one step either way, or a pair
  // moved together) is better: every neighbour is simulated here through the run path.
  const double h = 1.0 / 64;
  for (const std::string& file : {std::string(), kSensing, kGravity}) {
    INFO(file);
    std::vector<std::string> o = kShort;
    o.insert(o.end(), {"tuning.population=10", "tuning.generations=20", "tuning.threads=2"});
    const rrr::Config c =
        file.empty() ? rrr::load_default_config(o) : rrr::load_config_file(file, o);
    const Tuned t = tune(c, "neighbours");
    REQUIRE(t.x.size() == 4);
    std::vector<rrr::ga::Genes> around;
    auto add = [&](rrr::ga::Genes y) {
      const bool inside =
          std::all_of(y.begin(), y.end(), [&](double v) { return v >= h && v <= 1.0 - h; });
      if (inside && y[0] < y[1] && y[2] < y[3]) around.push_back(y);
    };
    for (size_t i = 0; i < 4; ++i)
      for (double s : {h, -h}) {
        rrr::ga::Genes y = t.x;
        y[i] += s;
        add(y);
        if (i % 2 == 0) {  // the pair (S1, S2) moved together
          y[i + 1] += s;
          add(y);
        }
      }
    REQUIRE(around.size() >= 4);
    const GridOptimum g =
        best_of(c, around,
                [](const rrr::ControllerConfig& fuzzy, const rrr::FuzzyScaling& level1,
                   const rrr::ga::Genes& x) {
                  return rrr::fuzzy_pd_with(fuzzy, "grid", level1, {x[0], x[1]}, {x[2], x[3]});
                });
    CHECK(t.tau <= t.bound);
    if (!g.x.empty()) CHECK(g.f >= t.f);
  }
}
