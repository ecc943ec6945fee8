// The subcommands of rrr-sim: each binds its options to a CLI11 subcommand and runs it.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>
#include <string>
#include <vector>

#include "rrr/io/config.hpp"

namespace rrr::cli {

/// A subcommand's action; returns the exit status.
using Action = std::function<int()>;

void setup_run(CLI::App& app, Action& action);
void setup_ik(CLI::App& app, Action& action);
void setup_fk(CLI::App& app, Action& action);
void setup_fis(CLI::App& app, Action& action);
void setup_config(CLI::App& app, Action& action);
void setup_tune(CLI::App& app, Action& action);
void setup_workspace(CLI::App& app, Action& action);

/// The config named on the command line, or the embedded default when path is empty.
Config load(const std::string& path, const std::vector<std::string>& overrides);

/// A usage fault found after parsing (exit 2).
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace rrr::cli
