// SPDX-License-Identifier: BSD-3-Clause
#include "rrr/app/report/tune_start.hpp"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "rrr/app/assembly.hpp"
#include "rrr/app/tune/checkpoint.hpp"
#include "rrr/io/report_folder.hpp"

namespace rrr {

namespace {

/// The text of a checkpoint's part "NAME BYTES\n<BYTES bytes>" at pos, pos moved past it;
/// false when it is not there.
bool part(const std::string& text, size_t& pos, const std::string& name, std::string& out) {
  if (text.compare(pos, name.size() + 1, name + " ") != 0) return false;
  pos += name.size() + 1;
  const size_t end = text.find('\n', pos);
  if (end == std::string::npos) return false;
  const unsigned long long bytes = std::strtoull(text.c_str() + pos, nullptr, 10);
  pos = end + 1;
  if (bytes > text.size() - pos) return false;
  out = text.substr(pos, size_t(bytes));
  pos += size_t(bytes);
  return true;
}

std::string names(const std::vector<FuzzyVariable>& variables) {
  std::string s = "[";
  for (const FuzzyVariable& v : variables) {
    s += std::string(s.size() > 1 ? "," : "") + "[";
    for (size_t k = 0; k < v.sets.size(); ++k) s += (k ? "," : "") + json_string(v.sets[k].name);
    s += "]";
  }
  return s + "]";
}

}  // namespace

TuneStart tune_start(const std::string& dir) {
  const std::string path = dir + "/checkpoint.txt";
  std::ifstream in(path, std::ios::binary);
  if (!in) return {std::nullopt, "no checkpoint.txt (the NLopt algorithms write none)"};
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string text = ss.str();
  // "rrr-sim-checkpoint N\nBYTES\nFINGERPRINT inputs BYTES\n..." (docs/files.md).
  size_t pos = text.find('\n');
  const size_t end = pos == std::string::npos ? pos : text.find('\n', pos + 1);
  if (end == std::string::npos) return {std::nullopt, "checkpoint.txt is truncated"};
  const unsigned long long bytes = std::strtoull(text.c_str() + pos + 1, nullptr, 10);
  pos = end + 1;
  std::string inputs;
  if (bytes > text.size() - pos) return {std::nullopt, "checkpoint.txt is truncated"};
  const std::string fingerprint = text.substr(pos, size_t(bytes));
  pos += size_t(bytes);
  if (!part(text, pos, "inputs", inputs))
    return {std::nullopt, "checkpoint.txt has no input files' hashes"};
  try {
    const Config c = parse_config(fingerprint, path, dir, {}, ConfigUse::Tune);
    for (const ControllerConfig& k : c.controllers) {
      if (k.name != c.tuning.controller) continue;
      if (!k.file.empty() && (!std::filesystem::exists(k.file) ||
                              inputs.find(input_hashes({k.file})) == std::string::npos))
        return {std::nullopt, k.file + " has changed since the tune read it"};
      return {k, ""};
    }
    return {std::nullopt, "the checkpoint's config names no controller " + c.tuning.controller};
  } catch (const std::exception& e) {
    return {std::nullopt, std::string("the checkpoint's config does not load: ") + e.what()};
  }
}

std::string rules_json(const ControllerConfig& c) {
  const InferenceSystem system = make_inference_system(c);
  const InferenceSystem::Description& d = system.description();
  std::string rules = "[";
  for (const FuzzyRule& r : d.rules) {
    std::string a = "[", out = "[";
    for (size_t i = 0; i < d.inputs.size(); ++i)
      a += (i ? "," : "") + std::to_string(r.antecedent[i]);
    for (size_t o = 0; o < r.consequent.size(); ++o)
      out += (o ? "," : "") + std::to_string(r.consequent[o]);
    rules += std::string(rules.size() > 1 ? "," : "") + "{\"a\":" + a + "],\"c\":" + out +
             "],\"w\":" + json_number(r.weight) + "}";
  }
  return "{\"inputs\":" + names(d.inputs) + ",\"outputs\":" + names(d.outputs) +
         ",\"rules\":" + rules + "]}";
}

}  // namespace rrr
