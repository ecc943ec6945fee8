// SPDX-License-Identifier: BSD-3-Clause
// The `mf` genes' column names (history.csv's best_mf_..., pareto.csv's): one name per
// parameter, unique however the file names its sets (names differing only in characters a
// CSV header does not keep plainly, repeated or empty names), and tuning.mf's variable names
// refused where one is a variable's own name and another's alias.
#include <algorithm>
#include <set>

#include "rrr/control/fis.hpp"
#include "rrr/tuning/fis_genes.hpp"
#include "rrr/tuning/tuned_genes.hpp"
#include "support.hpp"

using namespace rrr;

namespace {

FisDescription paper() {
  return fuzzy_pd_description(kTable3Error, kTable3Rate, Inference::MinMax, "paper");
}

/// Every `mf` gene's name of d, all sets chosen.
std::vector<std::string> names_of(const FisDescription& d) {
  std::vector<SetRef> all;
  REQUIRE(select_sets(d, {}, all).empty());
  std::vector<std::string> names;
  for (const MfGene& g : mf_genes(d, all)) names.push_back(g.name);
  return names;
}

bool unique(std::vector<std::string> names) {
  std::sort(names.begin(), names.end());
  return std::adjacent_find(names.begin(), names.end()) == names.end();
}

}  // namespace

TEST_CASE("mf gene names are unique whatever the sets are called", "[tuning][genes][mf]") {
  const FisDescription plain = paper();
  const std::vector<std::string> before = names_of(plain);
  REQUIRE(unique(before));
  CHECK(before.front() == "mf_in1_E11_1");  // distinct plain names: the set's own
  struct Case {
    const char* what;
    std::vector<std::string> names;  // input 1's first three sets
  };
  for (const Case& c : {Case{"differing only in replaced characters", {"N-B", "N_B", "N.B"}},
                        Case{"repeated", {"MF1", "MF1", "MF2"}}, Case{"empty", {"", "A", "B"}},
                        Case{"non-ASCII", {"\xc3\xa9", "\xc3\xa8", "x"}}}) {
    INFO(c.what);
    FisDescription d = plain;
    for (size_t k = 0; k < c.names.size(); ++k) d.inputs[0].sets[k].name = c.names[k];
    const std::vector<std::string> names = names_of(d);
    CHECK(names.size() == before.size());
    CHECK(unique(names));
    // That variable's sets named by position, the other variables' as before.
    CHECK(names.front().rfind("mf_in1_s1_", 0) == 0);
    CHECK(std::any_of(names.begin(), names.end(),
                      [](const std::string& n) { return n.rfind("mf_in1_s2_", 0) == 0; }));
    CHECK(names.back() == before.back());
  }
  // A set named like another's position name does not collide with it.
  FisDescription d = plain;
  d.inputs[0].sets[0].name = "s2_E12";
  d.inputs[0].sets[1].name = "E12";
  d.inputs[0].sets[2].name = "E12";
  CHECK(unique(names_of(d)));
}

TEST_CASE("tuning.mf: a variable's own name that is another's alias is refused",
          "[tuning][genes][mf]") {
  std::vector<SetRef> sets;
  FisDescription d = paper();
  d.inputs[0].name = "rate";  // input 1 reads the error; "rate" is input 2's alias
  CHECK_THAT(select_sets(d, {"rate.E11"}, sets),
             Catch::Contains("'rate' is the name of input 1 and the alias of input 2"));
  CHECK(select_sets(d, {"error.E11", "de_hat.E21"}, sets).empty());
  CHECK(sets.size() == 2);
  d = paper();
  d.outputs[0].name = "error";
  CHECK_THAT(select_sets(d, {"error.U1"}, sets),
             Catch::Contains("'error' is the name of output 1 and the alias of input 1"));
  CHECK(select_sets(d, {"output1.U1"}, sets).empty());
  // A name that is a variable's own and its own alias means that variable.
  d = paper();
  d.inputs[0].name = "error";
  CHECK(select_sets(d, {"error.E11"}, sets).empty());
}
