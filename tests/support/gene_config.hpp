// SPDX-License-Identifier: BSD-3-Clause
// Shared test support for the tuning.genes config tests (tests/tuning/test_gene_groups.cpp,
// test_fis_genes_config.cpp): a config of some controllers tuning one of them, its refusals
// at load, and the tune's refusal on the command line.
#pragma once

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "rrr/io/config.hpp"
#include "support/process.hpp"

namespace rrr::test {

/// A config of `controllers` (YAML list items, each "  - ...\n") tuning `controller` with
/// these genes ("" = not given) and the `extra` lines of the tuning section.
inline std::string genes_config_text(const std::string& controllers, const std::string& controller,
                                     const std::string& genes, const std::string& extra = "") {
  return "controllers:\n" + controllers + "tuning:\n  controller: " + controller + "\n" +
         (genes.empty() ? "" : "  genes: " + genes + "\n") + extra;
}

/// A config refused at load: the tuned controller, its genes and extra tuning lines, the
/// message's start ("c.yaml:LINE:COL: KEY ") and what it says.
struct GenesRefusal {
  std::string controller, genes, extra, key, says;
};

/// Each case, parsed by parse(controller, genes, extra), throws a ConfigError that names its
/// key and says its words.
template <typename Parse>
void require_refused(const std::vector<GenesRefusal>& cases, Parse parse) {
  for (const GenesRefusal& k : cases) {
    INFO(k.controller << " " << k.genes << " " << k.extra);
    try {
      parse(k.controller, k.genes, k.extra);
      FAIL("accepted");
    } catch (const ConfigError& e) {
      INFO(e.what());
      CHECK(std::string(e.what()).find(k.key) != std::string::npos);
      CHECK(std::string(e.what()).find(k.says) != std::string::npos);
    }
  }
}

/// `rrr-sim tune` of DIR/c.yaml holding `text`: exit 2, one line starting "error:
/// DIR/c.yaml:" + where, and no output folder.
inline void require_tune_refused(const std::string& dir, const std::string& text,
                                 const std::string& where) {
  std::ofstream(dir + "/c.yaml") << text;
  const Outcome o = rrr_sim("tune -q " + dir + "/c.yaml -o " + dir + "/out");
  INFO(o.err);
  CHECK(o.status == 2);
  CHECK(o.err.find("error: " + dir + "/c.yaml:" + where) == 0);
  CHECK(o.err.find('\n') == o.err.size() - 1);  // one line
  CHECK_FALSE(std::filesystem::exists(dir + "/out"));
}

}  // namespace rrr::test
