// SPDX-License-Identifier: BSD-3-Clause
// What a tune started from, for its page: the tuned controller's start system (its sets and
// rules before level 2), drawn beside the tuned ones.
#pragma once

#include <optional>
#include <string>

#include "rrr/io/config.hpp"

namespace rrr {

/// The start of the tune in folder dir, or why there is none to draw.
struct TuneStart {
  std::optional<ControllerConfig> controller;
  std::string why_none;  ///< set when controller is empty
};

/// The controller `tuning.controller` names in the config the tune ran: the fingerprint of
/// dir/checkpoint.txt (docs/files.md), which is that config resolved, with its .fis/.fll
/// files by absolute path. None when there is no checkpoint (the NLopt algorithms write none),
/// when it cannot be read, or when the start's file has changed since the tune read it (its
/// hash in the checkpoint differs): a start drawn from another file would be wrong.
TuneStart tune_start(const std::string& dir);

/// A fuzzy controller's rules for the page: {"inputs": [set names per input], "outputs":
/// [set names per output], "rules": [{"a": [antecedent per input, 1-based, 0 none, -k NOT],
/// "c": [consequent per output, 0-based, -1 none], "w": weight}, ...]}.
std::string rules_json(const ControllerConfig& c);

}  // namespace rrr
