// SPDX-License-Identifier: BSD-3-Clause
// tuning.genes' mf, rules and weights and tuning.mf, tuning.integer in a config (interface.md
// round 4): read and written back, and refused at load with the key named (exit 2, nothing
// written): genes a controller does not have, a tuning.mf entry naming no set, tuning.mf
// without mf genes, breakpoints with mf, milxpm.
#include <filesystem>
#include <fstream>

#include "rrr/io/config.hpp"
#include "rrr/io/tuned_parameters.hpp"
#include "support.hpp"
#include "support/files.hpp"
#include "support/gene_config.hpp"

namespace fs = std::filesystem;
using namespace rrr;

namespace {

std::string config_text(const std::string& controller, const std::string& genes,
                        const std::string& extra = "") {
  return test::genes_config_text(
      "  - {name: pd, type: pd, kp: 10, kd: 1}\n"
      "  - {name: pid, type: pid, kp: 10, ki: 2, kd: 1}\n"
      "  - {name: fuzzy_pd, type: fuzzy_pd, scaling: auto, kp: 10, "
      "kd: 1}\n",
      controller, genes, extra);
}

Config parsed(const std::string& controller, const std::string& genes,
              const std::string& extra = "") {
  return parse_config(config_text(controller, genes, extra), "c.yaml", ".", {}, ConfigUse::Tune);
}

}  // namespace

TEST_CASE("tuning.mf and tuning.genes' mf, rules, weights read and written back",
          "[tuning][genes][config]") {
  const Config c = parsed("fuzzy_pd", "[weights, mf, rules]", "  mf: [error.E11, u_hat.*]\n");
  CHECK(c.tuning.genes == GeneGroups{GeneGroup::Mf, GeneGroup::Rules, GeneGroup::Weights});
  CHECK(c.tuning.mf == std::vector<std::string>{"error.E11", "u_hat.*"});
  const std::string yaml = resolved_config_yaml(c);
  CHECK(yaml.find("genes: [mf, rules, weights]") != std::string::npos);
  const Config again = parse_config(yaml, "again.yaml", ".", {}, ConfigUse::Tune);
  CHECK(again.tuning.mf == c.tuning.mf);
  // The layout: E11's three positions and the 13 output sets', 49 rules, 49 weights.
  const GeneLayout l = gene_layout(c.tuning, c.controllers[2], {1.0, 1.0, 1.0});
  CHECK(l.dimension() == 3 + 39 + 49 + 49);
  // One name alone reads as a list of one.
  CHECK(parsed("fuzzy_pd", "mf", "  mf: rate.*\n").tuning.mf == std::vector<std::string>{"rate.*"});
}

TEST_CASE("mf, rules and weights refused at load where they do not apply, the key named",
          "[tuning][genes][config]") {
  test::require_refused(
      {
          {"pd", "mf", "", "c.yaml:7:10: tuning.genes ",
           "names mf, which 'pd' (pd) does not have: a pd controller has no fuzzy system"},
          {"pid", "rules", "", "c.yaml:7:10: tuning.genes ",
           "names rules, which 'pid' (pid) does not have: a pid controller has no fuzzy system"},
          {"pd", "weights", "", "c.yaml:7:10: tuning.genes ", "names weights"},
          {"fuzzy_pd", "mf", "  mf: [error.E11, error.NB]\n", "c.yaml:8:7: tuning.mf ",
           "'error.NB': variable 'e_hat' has no set 'NB'"},
          {"fuzzy_pd", "mf", "  mf: torque.*\n", "c.yaml:8:7: tuning.mf ",
           "the system has no variable 'torque'"},
          {"fuzzy_pd", "scaling", "  mf: error.*\n", "c.yaml:8:7: tuning.mf ",
           "chooses the sets of the mf genes, which tuning.genes does not list"},
          {"fuzzy_pd", "[breakpoints, mf]", "", "c.yaml:7:10: tuning.genes ",
           "names both breakpoints and mf"},
          {"fuzzy_pd", "rules", "  integer: milxpm\n", "c.yaml:8:12: tuning.integer ",
           "milxpm (MATLAB's mixed-integer operators) is not available"},
          {"fuzzy_pd", "mf", "  mf: []\n", "c.yaml:8:7: tuning.mf ", "lists no name"},
      },
      parsed);
}

TEST_CASE("tune refuses a tuning.mf naming no set with exit 2, writing nothing",
          "[tuning][genes][cli]") {
  const std::string d = test::scratch_path("fis-genes", "refused");
  fs::remove_all(d);
  fs::create_directories(d);
  test::require_tune_refused(d, config_text("fuzzy_pd", "mf", "  mf: [output1.U14]\n"),
                             "8:7: tuning.mf ");
}

TEST_CASE("tuning.mf's aliases error, rate follow the controller's inputs, not positions",
          "[tuning][genes][config][mf]") {
  // model.md 6c: `error` names the input that reads the error wherever `inputs` puts it.
  const std::string fis = std::string(RRR_SOURCE_DIR) + "/configs/my_flc.fis";
  auto layout = [&](const std::string& inputs, const std::string& mf) {
    const Config c = parse_config(
        "controllers:\n  - {name: pd, type: pd, kp: 10, kd: 1}\n"
        "  - {name: f, type: fis, file: '" +
            fis + "', inputs: " + inputs +
            ", scaling: {se: 10, sce: 1, su: 2}}\n"
            "tuning: {controller: f, genes: mf, mf: [" +
            mf + "]}\n",
        "c.yaml", ".", {}, ConfigUse::Tune);
    return gene_layout(c.tuning, c.controllers[1], c.controllers[1].scaling);
  };
  for (const auto& [inputs, error_input] :
       std::vector<std::pair<std::string, int>>{{"[error, rate]", 0}, {"[rate, error]", 1}}) {
    INFO(inputs);
    const GeneLayout error = layout(inputs, "error.*"), rate = layout(inputs, "rate.*");
    REQUIRE(!error.mf.empty());
    REQUIRE(!rate.mf.empty());
    for (const MfGene& g : error.mf) CHECK((!g.set.output && g.set.variable == error_input));
    for (const MfGene& g : rate.mf) CHECK((!g.set.output && g.set.variable == 1 - error_input));
  }
}
