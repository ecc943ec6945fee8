// SPDX-License-Identifier: BSD-3-Clause
// The fully resolved config as YAML (interface.md: re-running it gives the same files),
// written through the same schema the reader reads (config_schema.hpp).
#include <yaml-cpp/yaml.h>

#include "rrr/io/config.hpp"
#include "rrr/io/config_schema.hpp"
#include "rrr/io/csv.hpp"

namespace rrr {
namespace {

using schema::OtherKeys;
using schema::Style;

/// The writer: an archive that emits each key the schema names, with its value.
class WriteArchive {
 public:
  explicit WriteArchive(YAML::Emitter& e) : e_(e) {}

  void number(const char* k, double& v, Bound) { num(key(k), v); }
  void integer(const char* k, int& v, int) { key(k) << v; }
  void unsigned_integer(const char* k, std::uint64_t& v) { key(k) << v; }
  void boolean(const char* k, bool& v) { key(k) << v; }
  template <typename E>
  void choice(const char* k, E& v) {
    key(k) << enum_name(v);
  }
  /// A user's free text (a name, a path), always quoted: `name: 007` or `name: true` would
  /// read back as a number or a boolean in other readers and in summary.json.
  void text(const char* k, std::string& v) { key(k) << YAML::DoubleQuoted << v; }
  template <typename V>
  void vec(const char* k, V& v, Bound) {
    list(key(k), v);
  }
  void signs(const char* k, std::array<int, 3>& m) {
    key(k) << YAML::Flow << YAML::BeginSeq << m[0] << m[1] << m[2] << YAML::EndSeq;
  }
  void breakpoints(const char* k, Breakpoints& b) { list(key(k), Vec2(b.s1, b.s2)); }
  /// One group as its word, several as a list.
  void gene_groups(const char* k, GeneGroups& v) {
    if (v.size() == 1) {
      key(k) << enum_name(v.front());
      return;
    }
    key(k) << YAML::Flow << YAML::BeginSeq;
    for (GeneGroup g : v) e_ << enum_name(g);
    e_ << YAML::EndSeq;
  }
  void signals(const char* k, std::vector<FisSignal>& v) {
    key(k) << YAML::Flow << YAML::BeginSeq;
    for (FisSignal s : v) e_ << enum_name(s);
    e_ << YAML::EndSeq;
  }
  void words(const char* k, std::vector<std::string>& v) {
    key(k) << YAML::Flow << YAML::BeginSeq;
    for (const std::string& w : v) e_ << YAML::DoubleQuoted << w;
    e_ << YAML::EndSeq;
  }
  void waypoints(const char* k, std::vector<double>& times, std::vector<Pose>& poses) {
    key(k) << YAML::BeginSeq;
    for (size_t r = 0; r < times.size(); ++r)
      list(e_, Eigen::Vector4d(times[r], poses[r](0), poses[r](1), poses[r](2)));
    e_ << YAML::EndSeq;
  }
  /// A CSV table is written as the absolute path it was read from.
  void csv_rows(const char* k, const std::vector<std::string>&, bool, std::string& file,
                std::vector<double>&, std::vector<Vec3>&) {
    text(k, file);
  }
  /// One file, or the list of three (one per actuator, model.md 5c).
  void fis_file(const char* k, std::string& file, const std::string&,
                std::shared_ptr<const InferenceSystem::Description>&, ImportedCentroid&,
                std::vector<ControllerConfig::ActuatorFile>& others) {
    if (others.empty()) return text(k, file);
    key(k) << YAML::BeginSeq << YAML::DoubleQuoted << file;
    for (const ControllerConfig::ActuatorFile& f : others) e_ << YAML::DoubleQuoted << f.file;
    e_ << YAML::EndSeq;
  }
  template <typename F>
  void map(const char* k, Style st, F&& fn) {
    key(k);
    if (st == Style::Flow) e_ << YAML::Flow;
    e_ << YAML::BeginMap;
    fn(*this);
    e_ << YAML::EndMap;
  }
  template <typename F>
  void optional_map(const char* k, Style st, bool& present, F&& fn) {
    if (present) map(k, st, fn);
  }
  /// 'auto', one flow mapping, or a list of three flow mappings.
  template <typename T, typename F>
  void auto_map_or_list(const char* k, bool& is_auto, T& first, std::vector<T>& others, F&& fn) {
    if (is_auto) {
      key(k) << "auto";
    } else if (others.empty()) {
      map(k, Style::Flow, [&](auto& s) { fn(s, first); });
    } else {
      key(k) << YAML::BeginSeq;
      for (T* element : {&first, &others[0], &others[1]}) {
        e_ << YAML::Flow << YAML::BeginMap;
        fn(*this, *element);
        e_ << YAML::EndMap;
      }
      e_ << YAML::EndSeq;
    }
  }
  void keyword_or_number(const char* k, const char* word, bool& is_word, double& v, Bound) {
    if (is_word)
      key(k) << word;
    else
      num(key(k), v);
  }
  template <typename T, typename F>
  void list(const char* k, const char*, std::vector<T>& v, F&& fn) {
    key(k) << YAML::BeginSeq;
    for (T& element : v) {
      e_ << YAML::BeginMap;
      fn(*this, element);
      e_ << YAML::EndMap;
    }
    e_ << YAML::EndSeq;
  }
  void require(const char*) {}
  bool include(bool written) { return written; }
  template <typename E, typename F>
  void cases(const char*, E& value, OtherKeys, const char*, F&& fn) {
    fn(value);
  }

 private:
  YAML::Emitter& key(const char* k) { return e_ << YAML::Key << k << YAML::Value; }

  /// A number as YAML 1.1 readers (PyYAML) read it too: their float needs a '.' before the
  /// exponent ("1e-08" is a string to them, "1.0e-08" a float).
  static YAML::Emitter& num(YAML::Emitter& e, double v) {
    std::string s = format_number(v);
    const size_t exp = s.find('e');
    if (exp != std::string::npos && s.find('.') == std::string::npos) s.insert(exp, ".0");
    return e << s;
  }
  template <typename V>
  static void list(YAML::Emitter& e, const V& v) {
    e << YAML::Flow << YAML::BeginSeq;
    for (int i = 0; i < int(v.size()); ++i) num(e, v(i));
    e << YAML::EndSeq;
  }

  YAML::Emitter& e_;
};

}  // namespace

std::string resolved_config_yaml(const Config& c) {
  Config copy = c;  // the archives take the fields by reference; the writer changes none
  YAML::Emitter e;
  WriteArchive a(e);
  e << YAML::BeginMap;
  schema::visit(a, copy);
  e << YAML::EndMap;
  return std::string(e.c_str()) + "\n";
}

}  // namespace rrr
