// SPDX-License-Identifier: BSD-3-Clause
// The config's reader (config_reader.cpp): an archive that reads and type-checks each key the
// schema names through the walker, its CSV tables, waypoints and imported files included.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "rrr/io/config.hpp"
#include "rrr/io/config_keys.hpp"
#include "rrr/io/config_schema.hpp"
#include "rrr/io/config_walker.hpp"

namespace rrr {

/// The reader: an archive that reads and type-checks each key the schema names.
class ReadArchive {
 public:
  using KeyArchive = schema::KeyArchive;
  using OtherKeys = schema::OtherKeys;
  using Style = schema::Style;

  /// Reads the mapping `node` at path as fn (a section's visit) describes it.
  template <typename F>
  static void read(Walker& w, const YAML::Node& node, const std::string& path, F&& fn) {
    KeyArchive keys("", false, node);
    fn(keys);
    ReadArchive a(w, node, path, keys);
    fn(a);
  }

  void number(const char* k, double& v, Bound b) { v = s_.number(k, v, b); }
  void integer(const char* k, int& v, int min) { v = s_.integer(k, v, min); }
  void unsigned_integer(const char* k, std::uint64_t& v) { v = s_.unsigned_integer(k, v); }
  void boolean(const char* k, bool& v) { v = s_.boolean(k, v); }
  template <typename E>
  void choice(const char* k, E& v) {
    v = s_.choice(k, v);
  }
  void text(const char* k, std::string& v) { v = s_.text(k, v); }
  template <int N>
  void vec(const char* k, Eigen::Matrix<double, N, 1>& v, Bound b) {
    v = s_.vec<N>(k, v, b);
  }
  /// Working modes: a list of three signs.
  void signs(const char* k, std::array<int, 3>& modes);
  /// A pair [S1, S2] with 0 < S1 < S2 < 1.
  void breakpoints(const char* k, Breakpoints& b);
  /// tuning.genes: a group or a list of groups.
  void gene_groups(const char* k, GeneGroups& v) { read_gene_groups(s_, k, v); }
  /// A FIS's `inputs`: a list of one to three signal words.
  void signals(const char* k, std::vector<FisSignal>& v);
  /// A list of words (tuning.mf's set names).
  void words(const char* k, std::vector<std::string>& v) { read_words(s_, k, v); }
  /// Rows [t, x, y, phi], t strictly increasing from 0.
  void waypoints(const char* k, std::vector<double>& times, std::vector<Pose>& poses);
  /// A CSV file of times and three columns (t,x,y,phi or t,tau1,tau2,tau3).
  void csv_rows(const char* k, const std::vector<std::string>& names, bool first_zero,
                std::string& file, std::vector<double>& times, std::vector<Vec3>& rows);

  /// A .fll's maximum defuzzifiers are read as MATLAB's (model.md 6b): say so where the
  /// result can differ from fuzzylite's own.
  void maxima_note(const char* k, const std::string& file, const InferenceSystem::Description& d);

  /// The file relative to the config; a fault in it is one line of its own file and line.
  /// The file relative to the config; a fault in it is one line of its own file and line.
  /// The centroid becomes the file's tool's (model.md 6b, round 4), which inference.centroid,
  /// read after, may change.
  /// A list of three files is one per actuator (model.md 5c): others gets actuators 2 and 3's;
  /// files of two tools (whose default centroids differ) need inference.centroid.
  void fis_file(const char* k, std::string& file, const std::string& output,
                std::shared_ptr<const InferenceSystem::Description>& fis,
                ImportedCentroid& centroid, std::vector<ControllerConfig::ActuatorFile>& others);

  template <typename F>
  void map(const char* k, Style, F&& fn) {
    read(s_.walker(), s_.get(k), s_.join(k), fn);
  }
  template <typename F>
  void optional_map(const char* k, Style st, bool& present, F&& fn) {
    if (!s_.has(k)) return;
    present = true;
    map(k, st, fn);
  }
  /// 'auto', one mapping (first), or a list of three mappings (first and others, one per
  /// actuator, model.md 5c).
  template <typename T, typename F>
  void auto_map_or_list(const char* k, bool& is_auto, T& first, std::vector<T>& others, F&& fn) {
    const YAML::Node n = s_.get(k);
    if (n && n.IsScalar() && n.Scalar() == "auto") {
      is_auto = true;
      return;
    }
    auto one = [&fn](T& element) {
      T* e = &element;
      return [&fn, e](auto& a) { fn(a, *e); };
    };
    if (n && n.IsSequence()) {
      if (n.size() != 3) {
        s_.walker().fail(n, s_.join(k), Fault::Structure,
                         "must be one mapping or a list of three, one per actuator (got a list "
                         "of " +
                             std::to_string(n.size()) + ")");
        return;
      }
      others.assign(2, first);
      T* elements[] = {&first, &others[0], &others[1]};
      for (size_t i = 0; i < 3; ++i) {
        const std::string path = s_.join(k) + "." + std::to_string(i);
        if (!n[i].IsMap())
          s_.walker().fail(n[i], path, Fault::Structure,
                           "must be a mapping (got " + show(n[i]) + ")");
        read(s_.walker(), n[i].IsMap() ? n[i] : YAML::Node(), path, one(*elements[i]));
      }
      return;
    }
    if (n && !n.IsMap()) {
      KeyArchive keys;
      fn(keys, first);
      std::string list;
      for (const auto& key : keys.keys) list += (list.empty() ? "" : ", ") + key;
      s_.walker().fail(n, s_.join(k), Fault::Structure,
                       "must be 'auto' or {" + list +
                           "}, or a list of three, one per actuator (got " + show(n) + ")");
    }
    read(s_.walker(), n && n.IsMap() ? n : YAML::Node(), s_.join(k), one(first));
  }
  void keyword_or_number(const char* k, const char* word, bool& is_word, double& v, Bound b);
  template <typename T, typename F>
  void list(const char* k, const char* noun, std::vector<T>& v, F&& fn) {
    if (!s_.has(k)) return;
    const YAML::Node n = s_.get(k);
    if (!n.IsSequence()) {
      s_.walker().fail(n, s_.join(k), Fault::Structure,
                       std::string("must be a list of ") + noun + " (got " + show(n) + ")");
      return;
    }
    v.clear();
    for (size_t i = 0; i < n.size(); ++i) {
      T element{};
      read(s_.walker(), n[i], s_.join(k) + "." + std::to_string(i),
           [&](auto& a) { fn(a, element); });
      v.push_back(std::move(element));
    }
  }
  void require(const char* k) { s_.require(k, blamed_); }
  bool include(bool) { return true; }
  /// The keys a selector's value brings in. A key of another value "does not apply" (or was
  /// already refused as unknown); a --set of the selector is blamed for the new value's
  /// missing keys. A required selector that is missing or unknown selects nothing.
  template <typename E, typename F>
  void cases(const char* selector, E& value, OtherKeys other, const char* phrase, F&& fn) {
    if (other == OtherKeys::DoesNotApply) refuse_other_values(selector, enum_name(value), phrase);
    const YAML::Node n = s_.get(selector);
    E parsed{};
    const bool known =
        s_.has(selector) ? n.IsScalar() && parse_enum(n.Scalar(), parsed) : !s_.required(selector);
    if (other == OtherKeys::Unknown && !known) return;
    blamed_ = s_.join(selector);
    fn(value);
    blamed_.clear();
  }

 private:
  ReadArchive(Walker& w, const YAML::Node& node, const std::string& path, const KeyArchive& keys)
      : s_(w, node, path, keys.keys), variants_(keys.variants) {}

  void refuse_other_values(const std::string& selector, const std::string& word,
                           const std::string& phrase);

  Section s_;
  std::vector<schema::VariantKeys> variants_;
  std::string blamed_;  ///< the selector whose value the keys being read depend on
};

}  // namespace rrr
