#include <iostream>

#include "commands.hpp"

namespace rrr::cli {

void setup_config(CLI::App& app, Action& action) {
  CLI::App* cmd = app.add_subcommand(
      "config", "Print the embedded default config (the paper's case, configs/paper.yaml)");
  cmd->callback([&action] {
    action = [] {
      std::cout << embedded_config_text();
      return 0;
    };
  });
}

}  // namespace rrr::cli
