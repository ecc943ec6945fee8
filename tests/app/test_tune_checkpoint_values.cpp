// SPDX-License-Identifier: BSD-3-Clause
// Faults of the tune's checkpoint, value by value: every value a checkpoint holds is checked on
// --resume (exit 2 naming the line and the field), ALGA's multipliers one per constraint.
#include <fcntl.h>
#include <sys/file.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>

#include "config_faults.hpp"
#include "rrr/app/tune.hpp"
#include "rrr/app/tune/history.hpp"
#include "rrr/app/tune/search.hpp"
#include "rrr/io/config.hpp"
#include "rrr/tuning/caching_evaluator.hpp"
#include "rrr/tuning/ga.hpp"
#include "rrr/tuning/threaded_evaluator.hpp"
#include "support.hpp"
#include "support/files.hpp"
#include "support/process.hpp"
#include "support/tune_cli.hpp"

namespace fs = std::filesystem;
using namespace rrr;

using namespace rrr::test;

namespace {

/// A checkpoint's text with its state part replaced (its stated length made to match).
std::string with_state(const std::string& checkpoint, const std::string& state) {
  const size_t at = checkpoint.rfind("\nstate ") + 1;
  return checkpoint.substr(0, at) + "state " + std::to_string(state.size()) + "\n" + state;
}

/// The state part of a checkpoint's text.
std::string state_of(const std::string& checkpoint) {
  const size_t at = checkpoint.rfind("\nstate ") + 1;
  return checkpoint.substr(checkpoint.find('\n', at) + 1);
}

/// text with word `word` (0-based) of the line that starts at `line_at` replaced.
std::string with_word(const std::string& text, size_t line_at, size_t word, const std::string& to) {
  size_t begin = line_at;
  for (size_t w = 0; w < word; ++w) begin = text.find(' ', begin) + 1;
  const size_t end = text.find_first_of(" \n", begin);
  return text.substr(0, begin) + to + text.substr(end);
}

/// The 1-based line of the file at offset `at`.
size_t line_of(const std::string& text, size_t at) {
  return size_t(std::count(text.begin(), text.begin() + long(at), '\n')) + 1;
}

/// The offset of the line `n` lines after the one holding offset `at`.
size_t lines_after(const std::string& text, size_t at, int n) {
  size_t p = text.rfind('\n', at) + 1;
  for (int k = 0; k < n; ++k) p = text.find('\n', p) + 1;
  return p;
}

}  // namespace

TEST_CASE("Every value a checkpoint holds is checked on --resume: exit 2 naming line and field",
          "[tuning][faults][cli]") {
  // Both constraint handlings: the GA's state alone (penalty) and ALGA's around it.
  for (const std::string handling : {"penalty", "auglag"}) {
    INFO(handling);
    const std::string d = faults_tmp("values-" + handling);
    const std::string args =
        "--population 4 --generations 1 --set tuning.constraint_handling=" + handling + " -o " + d;
    const Outcome first = tune_cli(args);
    INFO(first.err);
    REQUIRE(first.status == 0);
    const std::string path = d + "/checkpoint.txt", good = slurp(path);
    const std::string state = state_of(good);
    const size_t state_at = good.size() - state.size();
    const size_t ga_at = state.find("ga-state");
    const size_t first_individual = lines_after(state, ga_at, 4);
    const size_t file_line = line_of(good, state_at + first_individual);
    struct Case {
      std::string what, state, says;
      size_t line;
    };
    std::vector<Case> cases = {
        {"gene nan", with_word(state, first_individual, 0, "nan"), "individual 1's gene 1 is nan",
         file_line},
        {"gene 8.0", with_word(state, first_individual, 1, "0x1p+3"),
         "individual 1's gene 2 is 8, outside [0.015625, 0.984375]", file_line},
        {"gene 0", with_word(state, first_individual, 2, "0x0p+0"),
         "individual 1's gene 3 is 0, outside [0.015625, 0.984375]", file_line},
        {"gene off the grid", with_word(state, first_individual, 3, "0x1.0000001p-2"),
         "individual 1's gene 4 is 0.25000000093132257, not on the 2^-6 grid", file_line},
        {"objective -8", with_word(state, first_individual, 4, "-0x1p+3"),
         "individual 1's objective is -8, below 0", file_line},
        {"violation inf", with_word(state, first_individual, 5, "inf"),
         "individual 1's violation is inf", file_line},
        {"penalty negative", with_word(state, lines_after(state, ga_at, 1), 2, "-0x1p+0"),
         "the penalty is -1", line_of(good, state_at + lines_after(state, ga_at, 1))},
    };
    // The random generator's state (the record's third line) in the one state it never leaves.
    const size_t rng_at = lines_after(state, ga_at, 2), rng_end = state.find('\n', rng_at);
    cases.push_back({"random state all zero",
                     state.substr(0, rng_at) + "0 0 0 0" + state.substr(rng_end),
                     "the random state is all zero (xoshiro256** never leaves it)",
                     line_of(good, state_at + rng_at)});
    // The GA record's best feasible individual (after the population and its flag line).
    const size_t ga_best = lines_after(state, ga_at, 4 + 4 + 1);
    REQUIRE(state.compare(lines_after(state, ga_at, 4 + 4), 16, "best_feasible 1\n") == 0);
    cases.push_back({"GA's best feasible with a violation", with_word(state, ga_best, 5, "0x1p-1"),
                     "the best feasible individual's violation is 0.5, not 0",
                     line_of(good, state_at + ga_best)});
    if (handling == "auglag") {
      const size_t rho_line = line_of(good, state_at) + 1;
      cases.push_back({"rho 0", with_word(state, lines_after(state, 0, 1), 0, "0x0p+0"),
                       "the penalty parameter rho is 0, not above 0", rho_line});
      cases.push_back({"multiplier negative",
                       with_word(state, lines_after(state, 0, 2), 1, "-0x1p-4"),
                       "multiplier lambda_1 is -0.0625, below 0", rho_line + 1});
      // The record's second line: rho, eta, the subproblem count, the feasibility flag.
      auto on_rho_line = [&](const char* name, int word, const char* value, const char* says) {
        cases.push_back(
            {name, with_word(state, lines_after(state, 0, 1), word, value), says, rho_line});
      };
      on_rho_line("eta nan", 1, "nan", "the feasibility eta is nan");
      on_rho_line("subproblem -1", 2, "-1", "the subproblem count is -1, below 0");
      // Beyond an int: named at its line too, not a "truncated auglag state".
      on_rho_line("subproblem 99999999999", 2, "99999999999",
                  "the subproblem count is 99999999999, above 2147483647");
      on_rho_line("subproblem -99999999999", 2, "-99999999999",
                  "the subproblem count is -99999999999, below 0");
      on_rho_line("subproblem x", 2, "x", "the subproblem count is 'x', not an integer");
      on_rho_line("outer feasibility flag 2", 3, "2",
                  "the last subproblem's feasibility flag is '2', not 0 or 1");
      on_rho_line("outer feasibility flag beyond an int", 3, "99999999999",
                  "the last subproblem's feasibility flag is '99999999999', not 0 or 1");
      // auglag-state's best feasible individual (has_best 1 here): genes, then objective and
      // violation on the next line, then its constraint values.
      REQUIRE(state.compare(lines_after(state, 0, 5), 2, "1\n") == 0);
      cases.push_back({"best-feasible flag 2", with_word(state, lines_after(state, 0, 5), 0, "2"),
                       "the best-feasible flag is '2', not 0 or 1", rho_line + 4});
      cases.push_back({"best-feasible flag beyond an int",
                       with_word(state, lines_after(state, 0, 5), 0, "99999999999"),
                       "the best-feasible flag is '99999999999', not 0 or 1", rho_line + 4});
      const size_t best_values = lines_after(state, 0, 7);
      cases.push_back({"best objective -8", with_word(state, best_values, 0, "-0x1p+3"),
                       "the best feasible individual's objective is -8, below 0", rho_line + 6});
      cases.push_back({"best violation 0.5", with_word(state, best_values, 1, "0x1p-1"),
                       "the best feasible individual's violation is 0.5, not 0", rho_line + 6});
      // One multiplier and one constraint value more everywhere, consistent with each other
      // but not with the problem's one constraint (no torque-variation bound).
      std::string more = state;
      for (int n : {2, 8, 9, 10, 11, 12}) {
        const size_t at = lines_after(more, 0, n), end = more.find('\n', at);
        const std::string line = more.substr(at, end - at);
        REQUIRE(line.rfind("1 ", 0) == 0);
        more = more.substr(0, at) + "2" + line.substr(1) + (n == 2 ? " 0x1p+0" : " -0x1p+0") +
               more.substr(end);
      }
      cases.push_back(
          {"two multipliers", more, "2 multipliers, not 1 (one per constraint)", rho_line + 1});
    }
    for (const Case& c : cases) {
      INFO(c.what);
      REQUIRE(c.state != state);
      spit(path, with_state(good, c.state));
      const Outcome o = tune_cli("--resume " + args);
      INFO(o.err);
      CHECK(o.status == 2);
      CHECK(o.err.rfind("error: " + path + ":" + std::to_string(c.line) + ": " + c.says, 0) == 0);
      CHECK(std::count(o.err.begin(), o.err.end(), '\n') == 1);
    }
    if (handling == "auglag") {
      // A list's count beyond what the record holds: refused before anything is allocated
      // (10^8 numbers took 787 MB and then failed elsewhere; 10^11 threw bad_alloc).
      spit(path, with_state(good, with_word(state, lines_after(state, 0, 4), 0, "100000000")));
      const Outcome huge = tune_cli("--resume " + args);
      INFO(huge.err);
      CHECK(huge.status == 2);
      CHECK(huge.err.find("a list of 100000000 numbers, more than the rest of the auglag state "
                          "holds") != std::string::npos);
      CHECK(std::count(huge.err.begin(), huge.err.end(), '\n') == 1);
    }
    // A kept least-torque candidate, which only a --pareto point keeps (this tune: none).
    const size_t kept_at = good.find("\nkept 0\n");
    REQUIRE(kept_at != std::string::npos);
    spit(path, good.substr(0, kept_at) + "\nkept 7\n0x0p+0\n" + good.substr(kept_at + 8));
    const Outcome kept = tune_cli("--resume " + args);
    INFO(kept.err);
    CHECK(kept.status == 2);
    CHECK(kept.err == "error: " + path +
                          ": holds a kept least-torque candidate, which only a --pareto point "
                          "keeps; run without --resume to start over\n");
    spit(path, good);  // and the good one still resumes
    CHECK(tune_cli("--resume " + args).status == 0);
  }
}

TEST_CASE(
    "ALGA's checkpoint holds one multiplier per constraint: two with a torque-variation "
    "bound",
    "[tuning][faults][cli]") {
  const std::string d = faults_tmp("two-constraints");
  const std::string args =
      "--population 4 --generations 1 --set tuning.constraint_handling=auglag --set "
      "tuning.torque_variation_bound=1000 -o " +
      d;
  const Outcome first = tune_cli(args);
  INFO(first.err);
  REQUIRE(first.status == 0);
  const std::string path = d + "/checkpoint.txt", good = slurp(path);
  const std::string state = state_of(good);
  const size_t rho_line = line_of(good, good.size() - state.size()) + 1;
  // The multipliers' line and every constraint line (the best feasible individual's, if any,
  // and the population's), each made one value shorter: consistent, but one constraint short.
  const bool has_best = state.compare(lines_after(state, 0, 5), 2, "1\n") == 0;
  std::vector<int> lines = {2};
  for (int n = has_best ? 8 : 6; n < (has_best ? 8 : 6) + 4 + (has_best ? 1 : 0); ++n)
    lines.push_back(n);
  std::string fewer = state;
  for (int n : lines) {
    const size_t at = lines_after(fewer, 0, n), end = fewer.find('\n', at);
    const std::string line = fewer.substr(at, end - at);
    REQUIRE(line.rfind("2 ", 0) == 0);
    fewer = fewer.substr(0, at) + "1" + line.substr(1, line.rfind(' ') - 1) + fewer.substr(end);
  }
  spit(path, with_state(good, fewer));
  const Outcome o = tune_cli("--resume " + args);
  INFO(o.err);
  CHECK(o.status == 2);
  CHECK(o.err == "error: " + path + ":" + std::to_string(rho_line + 1) +
                     ": 1 multipliers, not 2 (one per constraint); run without --resume to "
                     "start over\n");
  spit(path, good);
  CHECK(tune_cli("--resume " + args).status == 0);
}
