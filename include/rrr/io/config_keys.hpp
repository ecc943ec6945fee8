// SPDX-License-Identifier: BSD-3-Clause
// The keys of the config as the schema (config_schema.hpp) describes them: every dotted key
// for `rrr-sim config --keys` and the docs' check, one mapping's accepted keys for the
// reader, and the keys of each variant (a trajectory's, a torque's type) for the reader and
// the --set engine.
#pragma once

#include <algorithm>
#include <string>
#include <utility>
#include <vector>

#include "rrr/io/config_schema.hpp"

namespace rrr {

/// Every key of the config, dotted, "N" for a list index (controllers.N.kp), in the
/// schema's order. A key that is a value or a mapping (controllers.N.scaling) is listed with
/// the mapping's keys.
std::vector<std::string> config_keys();

/// Every key that is an enumerated choice, dotted as in config_keys, with its words in the
/// name table's order (trajectory.type: circle, line, waypoints, csv).
std::vector<std::pair<std::string, std::vector<std::string>>> config_choices();

namespace schema {

/// The keys a selector's value brings in, per value, as the lister met them.
struct VariantKeys {
  std::string selector;
  OtherKeys other = OtherKeys::Unknown;
  std::string phrase;  ///< "a %s trajectory": what a key of another variant does not apply to
  std::vector<std::pair<std::string, std::vector<std::string>>> by_word;
};

}  // namespace schema

/// The keys each value of a mapping's `type` selects, per type word, as the schema says; the
/// mapping is named by its dotted path, list indices included ("trajectory", "controllers.0",
/// "controllers.0.torque", "tuning.scenarios.1.trajectory"); no words for a mapping without a
/// `type` (or a path the schema does not have).
schema::VariantKeys type_keys(const std::string& mapping);

namespace schema {

/// The lister: an archive that records key names instead of values.
class KeyArchive {
 public:
  /// descend: list the keys below nested mappings and lists as dotted paths (for
  /// config_keys); else list one mapping's own keys only. peek: the mapping being read, whose
  /// selector narrows an OtherKeys::Unknown choice to its value's keys.
  explicit KeyArchive(std::string prefix = "", bool descend = false, YAML::Node peek = {})
      : prefix_(std::move(prefix)), descend_(descend), peek_(peek) {}

  std::vector<std::string> keys;
  std::vector<VariantKeys> variants;
  std::vector<std::pair<std::string, std::vector<std::string>>> choices;  ///< key, its words

  void number(const char* k, double&, Bound) { add(k); }
  void integer(const char* k, int&, int) { add(k); }
  void unsigned_integer(const char* k, std::uint64_t&) { add(k); }
  void boolean(const char* k, bool&) { add(k); }
  template <typename E>
  void choice(const char* k, E&) {
    add(k);
    choices.emplace_back(join(k), enum_words<E>());
  }
  void text(const char* k, std::string&) { add(k); }
  template <typename V>
  void vec(const char* k, V&, Bound) {
    add(k);
  }
  void signs(const char* k, std::array<int, 3>&) { add(k); }
  void breakpoints(const char* k, Breakpoints&) { add(k); }
  void gene_groups(const char* k, GeneGroups&) {
    add(k);
    choices.emplace_back(join(k), gene_words());
  }
  void signals(const char* k, std::vector<FisSignal>&) {
    add(k);
    choices.emplace_back(join(k), enum_words<FisSignal>());
  }
  void words(const char* k, std::vector<std::string>&) { add(k); }
  void waypoints(const char* k, std::vector<double>&, std::vector<Pose>&) { add(k); }
  void csv_rows(const char* k, const std::vector<std::string>&, bool, std::string&,
                std::vector<double>&, std::vector<Vec3>&) {
    add(k);
  }
  void fis_file(const char* k, std::string&, const std::string&,
                std::shared_ptr<const InferenceSystem::Description>&, ImportedCentroid&,
                std::vector<ControllerConfig::ActuatorFile>&) {
    add(k);
  }
  template <typename F>
  void map(const char* k, Style, F&& fn) {
    if (!descend_) return add(k);
    KeyArchive sub(join(k), true);
    fn(sub);
    append(sub);
  }
  template <typename F>
  void optional_map(const char* k, Style st, bool&, F&& fn) {
    map(k, st, fn);
  }
  /// A list's elements have the keys of the one mapping.
  template <typename T, typename F>
  void auto_map_or_list(const char* k, bool&, T& first, std::vector<T>&, F&& fn) {
    add(k);
    if (descend_) map(k, Style::Flow, [&](auto& s) { fn(s, first); });
  }
  void keyword_or_number(const char* k, const char*, bool&, double&, Bound) { add(k); }
  template <typename T, typename F>
  void list(const char* k, const char*, std::vector<T>&, F&& fn) {
    if (!descend_) return add(k);
    KeyArchive sub(join(k) + ".N", true);
    T element{};
    fn(sub, element);
    append(sub);
  }
  void require(const char*) {}
  bool include(bool) { return true; }
  template <typename E, typename F>
  void cases(const char* selector, E&, OtherKeys other, const char* phrase, F&& fn) {
    E narrowed{};
    const YAML::Node& peek = peek_;  // const: looking a key up must not add it
    const bool narrow = other == OtherKeys::Unknown && peek.IsMap() && peek[selector] &&
                        peek[selector].IsScalar() && parse_enum(peek[selector].Scalar(), narrowed);
    VariantKeys v{selector, other, phrase, {}};
    for (const auto& [value, word] : EnumNames<E>::table) {
      if (narrow && value != narrowed) continue;
      const size_t before = keys.size();
      fn(value);
      v.by_word.emplace_back(word,
                             std::vector<std::string>(keys.begin() + long(before), keys.end()));
    }
    // Once each: a key several values take (kp of pd and fuzzy_pd) is one key of the mapping.
    std::vector<std::string> once;
    for (const std::string& k : keys)
      if (std::find(once.begin(), once.end(), k) == once.end()) once.push_back(k);
    keys = once;
    std::vector<std::pair<std::string, std::vector<std::string>>> choices_once;
    for (const auto& c : choices)
      if (std::find(choices_once.begin(), choices_once.end(), c) == choices_once.end())
        choices_once.push_back(c);
    choices = choices_once;
    variants.push_back(v);
  }

 private:
  std::string join(const char* k) const { return prefix_.empty() ? k : prefix_ + "." + k; }
  void add(const char* k) { keys.push_back(join(k)); }
  void append(const KeyArchive& sub) {
    keys.insert(keys.end(), sub.keys.begin(), sub.keys.end());
    choices.insert(choices.end(), sub.choices.begin(), sub.choices.end());
  }

  std::string prefix_;
  bool descend_;
  YAML::Node peek_;
};

}  // namespace schema
}  // namespace rrr
