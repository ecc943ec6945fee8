// SPDX-License-Identifier: BSD-3-Clause
#include "rrr/io/config_keys.hpp"

namespace rrr {

std::vector<std::string> config_keys() {
  Config c;
  schema::KeyArchive a("", true);
  schema::visit(a, c);
  return a.keys;
}

std::vector<std::pair<std::string, std::vector<std::string>>> config_choices() {
  Config c;
  schema::KeyArchive a("", true);
  schema::visit(a, c);
  return a.choices;
}

namespace {

/// The finder: an archive that follows a dotted path (list indices included) down the
/// schema's mappings, into every variant of a selector, and lists the `type` selector's keys
/// per value of the mapping it ends at.
class PathArchive {
 public:
  PathArchive(const std::vector<std::string>& parts, size_t depth, schema::VariantKeys& found)
      : parts_(parts), depth_(depth), found_(found) {}

  void number(const char*, double&, Bound) {}
  void integer(const char*, int&, int) {}
  void unsigned_integer(const char*, std::uint64_t&) {}
  void boolean(const char*, bool&) {}
  template <typename E>
  void choice(const char*, E&) {}
  void text(const char*, std::string&) {}
  template <typename V>
  void vec(const char*, V&, Bound) {}
  void signs(const char*, std::array<int, 3>&) {}
  void breakpoints(const char*, Breakpoints&) {}
  void gene_groups(const char*, GeneGroups&) {}
  void signals(const char*, std::vector<FisSignal>&) {}
  void words(const char*, std::vector<std::string>&) {}
  void waypoints(const char*, std::vector<double>&, std::vector<Pose>&) {}
  void csv_rows(const char*, const std::vector<std::string>&, bool, std::string&,
                std::vector<double>&, std::vector<Vec3>&) {}
  void fis_file(const char*, std::string&, const std::string&,
                std::shared_ptr<const InferenceSystem::Description>&, ImportedCentroid&,
                std::vector<ControllerConfig::ActuatorFile>&) {}
  template <typename F>
  void map(const char* k, schema::Style, F&& fn) {
    if (at(k)) enter(depth_ + 1, fn);
  }
  template <typename F>
  void optional_map(const char* k, schema::Style st, bool&, F&& fn) {
    map(k, st, fn);
  }
  template <typename T, typename F>
  void auto_map_or_list(const char* k, bool&, T& first, std::vector<T>&, F&& fn) {
    map(k, schema::Style::Flow, [&](auto& s) { fn(s, first); });
  }
  void keyword_or_number(const char*, const char*, bool&, double&, Bound) {}
  template <typename T, typename F>
  void list(const char* k, const char*, std::vector<T>&, F&& fn) {
    // An element is named by its index; every element has the same schema.
    if (!at(k) || depth_ + 1 >= parts_.size()) return;
    T element{};
    enter(depth_ + 2, [&](auto& a) { fn(a, element); });
  }
  void require(const char*) {}
  bool include(bool) { return true; }
  template <typename E, typename F>
  void cases(const char*, E&, schema::OtherKeys, const char*, F&& fn) {
    for (const auto& entry : EnumNames<E>::table) fn(entry.first);
  }

 private:
  bool at(const char* k) const { return depth_ < parts_.size() && parts_[depth_] == k; }
  template <typename F>
  void enter(size_t depth, F&& fn) {
    if (depth < parts_.size()) {
      PathArchive below(parts_, depth, found_);
      fn(below);
      return;
    }
    schema::KeyArchive keys;
    fn(keys);
    for (const schema::VariantKeys& v : keys.variants)
      if (v.selector == "type") found_ = v;
  }

  const std::vector<std::string>& parts_;
  size_t depth_;
  schema::VariantKeys& found_;
};

}  // namespace

schema::VariantKeys type_keys(const std::string& mapping) {
  std::vector<std::string> parts;
  for (size_t start = 0; start <= mapping.size();) {
    const size_t dot = std::min(mapping.find('.', start), mapping.size());
    parts.push_back(mapping.substr(start, dot - start));
    start = dot + 1;
  }
  schema::VariantKeys found;
  Config c;
  PathArchive a(parts, 0, found);
  schema::visit(a, c);
  return found;
}

}  // namespace rrr
