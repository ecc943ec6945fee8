// SPDX-License-Identifier: BSD-3-Clause
// tuning.genes as a group or a list of groups (model.md 6c): the layout of several groups
// (offsets, names, decoding, search space), the `gains` group's K = K_ref 2^g, the config's
// reading of a list (any order, `both`), and the refusals at load: a group the tuned
// controller does not have, an empty list, a group twice, a zero gain, G off the grid.
#include <cmath>
#include <filesystem>
#include <fstream>

#include "rrr/app/assembly.hpp"
#include "rrr/io/config.hpp"
#include "rrr/io/tuned_parameters.hpp"
#include "rrr/tuning/tuned_genes.hpp"
#include "support.hpp"
#include "support/files.hpp"
#include "support/gene_config.hpp"

namespace fs = std::filesystem;
using namespace rrr;

namespace {

const FuzzyScaling kReference{12.5, 0.75, 3.0};

/// A config of the paper's case tuning `controller` with these genes (YAML, "" = not given).
std::string config_text(const std::string& controller, const std::string& genes,
                        const std::string& extra = "") {
  return test::genes_config_text(
      "  - {name: pd, type: pd, kp: 10, kd: 1}\n"
      "  - {name: fuzzy_pd, type: fuzzy_pd, scaling: auto, kp: 10, kd: 1}\n"
      "  - {name: pd0, type: pd, kp: 10, kd: 0}\n"
      "  - name: push\n"
      "    type: open_loop\n"
      "    torque: {type: sine, amplitude: [0.1, 0.1, 0.1], frequency: [1, 1, 1]}\n",
      controller, genes, extra);
}

Config parsed(const std::string& controller, const std::string& genes,
              const std::string& extra = "") {
  return parse_config(config_text(controller, genes, extra), "c.yaml", ".", {}, ConfigUse::Tune);
}

}  // namespace

TEST_CASE("A layout of several groups: breakpoints, then scaling, then gains, each decoded",
          "[tuning][genes]") {
  const GeneLayout all{{GeneGroup::Breakpoints, GeneGroup::Scaling, GeneGroup::Gains},
                       kReference,
                       {0.25, 0.5},
                       {0.125, 0.75},
                       {{"kp", 10.0}, {"kd", 1.5}},
                       3.0};
  REQUIRE(all.dimension() == 9);
  CHECK(all.offset(GeneGroup::Breakpoints) == 0);
  CHECK(all.offset(GeneGroup::Scaling) == 4);
  CHECK(all.offset(GeneGroup::Gains) == 7);
  CHECK(all.names() == std::vector<std::string>{"s1_error", "s2_error", "s1_rate", "s2_rate",
                                                "g_se", "g_sce", "g_su", "g_kp", "g_kd"});
  const Candidate c = all.decode({0.1, 0.2, 0.3, 0.4, 1.0, 0.0, -1.0, 3.0, -2.0});
  CHECK(c.error.s1 == 0.1);
  CHECK(c.rate.s2 == 0.4);
  CHECK(c.scaling.se == 2.0 * kReference.se);
  CHECK(c.scaling.sce == kReference.sce);
  CHECK(c.scaling.su == kReference.su / 2.0);
  // K = K_ref 2^g, exact at integer g.
  REQUIRE(c.gains.size() == 2);
  CHECK(c.gains[0] == 80.0);
  CHECK(c.gains[1] == 1.5 / 4.0);
  CHECK(all.start() == ga::Genes{0.25, 0.5, 0.125, 0.75, 0.0, 0.0, 0.0, 0.0, 0.0});
  // The start decodes to the reference controller exactly.
  const Candidate start = all.decode(all.start());
  CHECK(start.gains == std::vector<double>{10.0, 1.5});
  CHECK(start.scaling.se == kReference.se);

  const ga::Problem p = all.search_space(6);
  REQUIRE(p.dimension() == 9);
  REQUIRE(p.linear.size() == 2);
  CHECK(p.linear[0].a == std::vector<double>{1, -1, 0, 0, 0, 0, 0, 0, 0});
  CHECK(p.linear[1].a == std::vector<double>{0, 0, 1, -1, 0, 0, 0, 0, 0});
  for (size_t k = 4; k < 7; ++k) CHECK((p.lower[k] == -2.0 && p.upper[k] == 2.0));
  for (size_t k = 7; k < 9; ++k) CHECK((p.lower[k] == -3.0 && p.upper[k] == 3.0));
  // The unit box onto the space: every point feasible, the gains linear in u, and back.
  for (double u : {0.0, 0.25, 0.5, 1.0}) {
    INFO(u);
    const ga::Genes x = p.from_unit_box(ga::Genes(9, u));
    REQUIRE(p.feasible(x));
    CHECK(x[7] == -3.0 + 6.0 * u);
    const ga::Genes back = p.to_unit_box(x);
    CHECK(back[8] == u);
  }
}

TEST_CASE("The gains alone: a PD's kp and kd, G from tuning.gain_octaves", "[tuning][genes]") {
  const Config c = parsed("pd", "gains", "  gain_octaves: 2\n");
  CHECK(c.tuning.genes == GeneGroups{GeneGroup::Gains});
  const ControllerConfig& pd = c.controllers[0];
  const GeneLayout l = gene_layout(c.tuning, pd, {});
  REQUIRE(l.dimension() == 2);
  CHECK(l.names() == std::vector<std::string>{"g_kp", "g_kd"});
  const ga::Problem p = l.search_space(6);
  CHECK(p.lower == std::vector<double>{-2.0, -2.0});
  CHECK(p.upper == std::vector<double>{2.0, 2.0});
  CHECK(p.linear.empty());
  // The candidate applied to the controller's config: its gains, nothing else.
  const ControllerConfig k = with_candidate(pd, "pd_x", l.decode({1.0, -0.5}));
  CHECK(k.name == "pd_x");
  CHECK(k.type == ControllerType::Pd);
  CHECK(k.kp == 20.0);
  CHECK(k.kd == std::exp2(-0.5));
  // Without tuning.genes, each type's default: gains for a PD, breakpoints for a fuzzy PD.
  CHECK(genes_of(parsed("pd", "").tuning, pd) == GeneGroups{GeneGroup::Gains});
  const Config f = parsed("fuzzy_pd", "");
  CHECK(genes_of(f.tuning, f.controllers[1]) == GeneGroups{GeneGroup::Breakpoints});
}

TEST_CASE("tuning.genes reads a list in any order, `both` as breakpoints and scaling",
          "[tuning][genes][config]") {
  const GeneGroups two{GeneGroup::Breakpoints, GeneGroup::Scaling};
  CHECK(parsed("fuzzy_pd", "[scaling, breakpoints]").tuning.genes == two);
  CHECK(parsed("fuzzy_pd", "both").tuning.genes == two);
  CHECK(parsed("fuzzy_pd", "[both]").tuning.genes == two);
  // Written as a list that reads back the same; one group as its word; the default not at all.
  const Config c = parsed("fuzzy_pd", "[scaling, breakpoints]");
  const std::string yaml = resolved_config_yaml(c);
  CHECK(yaml.find("genes: [breakpoints, scaling]") != std::string::npos);
  CHECK(parse_config(yaml, "again.yaml", ".", {}).tuning.genes == two);
  CHECK(resolved_config_yaml(parsed("pd", "gains")).find("genes: gains") != std::string::npos);
  CHECK(resolved_config_yaml(parsed("pd", "")).find("genes") == std::string::npos);
  CHECK(resolved_config_yaml(parsed("pd", "", "  gain_octaves: 8\n")).find("gain_octaves: 8") !=
        std::string::npos);
}

TEST_CASE("tuning.genes refused at load: a group the controller lacks, an empty or repeated list",
          "[tuning][genes][config]") {
  test::require_refused(
      {
          {"pd", "breakpoints", "", "c.yaml:10:10: tuning.genes ",
           "names breakpoints, which 'pd' (pd) does not have: a pd controller has no fuzzy sets"},
          {"pd", "[gains, scaling]", "", "c.yaml:10:10: tuning.genes ",
           "names scaling, which 'pd' (pd) does not have: a pd controller has no scaling factors"},
          {"pd", "[]", "", "c.yaml:10:10: tuning.genes ", "lists no group"},
          {"pd", "[gains, gains]", "", "c.yaml:10:10: tuning.genes ", "lists gains twice"},
          {"fuzzy_pd", "[both, scaling]", "", "c.yaml:10:10: tuning.genes ", "lists scaling twice"},
          {"pd", "[gains, mass]", "", "c.yaml:10:18: tuning.genes ", "must be one of breakpoints"},
          {"fuzzy_pd", "gains", "", "c.yaml:10:10: tuning.genes ",
           "names gains, which 'fuzzy_pd' (fuzzy_pd) does not have: a fuzzy_pd controller has no "
           "gain of its own to tune (its kp and kd feed level 1"},
          {"pd0", "", "", "c.yaml:9:15: tuning.controller ",
           "'pd0' (pd) tunes gains by default, but its kd is 0, which K = K_ref 2^g cannot move"},
          {"pd", "gains", "  gain_octaves: 0.3\n", "c.yaml:11:17: tuning.gain_octaves ",
           "must be a multiple of the genes' grid step 2^-6 (got 0.3)"},
      },
      parsed);
  // An open-loop controller is no tuning.controller: the tune refuses it before anything runs.
  CHECK_THROWS_WITH(tuning_controller(parsed("push", "")),
                    Catch::Contains("tuning.controller: 'push' is not a closed-loop controller"));
}

TEST_CASE("tune refuses genes the controller lacks with exit 2, writing nothing",
          "[tuning][genes][cli]") {
  const std::string d = test::scratch_path("genes", "refused");
  fs::remove_all(d);
  fs::create_directories(d);
  for (const std::string genes : {"breakpoints", "[]"}) {
    INFO(genes);
    test::require_tune_refused(d, config_text("pd", genes), "10:10: tuning.genes ");
  }
  // The same by --set: the --set named.
  const test::Outcome s = test::rrr_sim(
      "tune -q --set tuning.controller=pd --set tuning.genes=scaling -o " + d + "/o2");
  CHECK(s.status == 2);
  CHECK(s.err.find("--set tuning.genes=scaling") != std::string::npos);
  CHECK_FALSE(fs::exists(d + "/o2"));
}
