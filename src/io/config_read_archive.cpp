// SPDX-License-Identifier: BSD-3-Clause
// The reader's keys that need more than one typed read: signs, breakpoints, waypoints, CSV
// tables (their times checked), imported .fis/.fll files, keyword-or-number values, and the
// keys of another variant refused.
#include "config_read_archive.hpp"

#include <algorithm>
#include <filesystem>

#include "rrr/io/csv.hpp"
#include "rrr/io/fis_import.hpp"

namespace rrr {
namespace {

namespace fs = std::filesystem;

std::string resolve_path(const Walker& w, const std::string& file) {
  fs::path p(file);
  if (p.is_relative()) p = fs::path(w.base_dir) / p;
  return fs::absolute(p).lexically_normal().string();
}

/// The most rows whose times do not increase that are reported one by one: a file of a
/// million equal times is one fault, not a million lines.
constexpr size_t kMaxTimeFaults = 5;

/// Strictly increasing times, the first at 0 (when first_zero); every fault goes to
/// fault(k, what) with the row k it is in (the caller names the row as its reader counts it),
/// the rows past kMaxTimeFaults together at the first of them.
template <typename Fault>
bool check_times(const std::vector<double>& t, bool first_zero, Fault&& fault) {
  bool ok = true;
  if (first_zero && !t.empty() && t.front() != 0.0) {
    fault(0, "must start at t = 0 (got " + format_number(t.front()) + ")");
    ok = false;
  }
  size_t faults = 0, first_unreported = 0;
  for (size_t k = 1; k < t.size(); ++k)
    if (!(t[k] > t[k - 1])) {
      ok = false;
      if (++faults <= kMaxTimeFaults)
        fault(k, "times must increase strictly (" + format_number(t[k]) + " after " +
                     format_number(t[k - 1]) + ")");
      else if (faults == kMaxTimeFaults + 1)
        first_unreported = k;
    }
  if (faults > kMaxTimeFaults)
    fault(first_unreported,
          "times must increase strictly: " + std::to_string(faults - kMaxTimeFaults) +
              " more rows from here do not");
  return ok;
}

/// Reads a CSV whose columns include `names`; returns the table's columns in that order.
bool read_columns(Section& s, const std::string& key, const std::string& file,
                  const std::vector<std::string>& names, std::vector<std::vector<double>>& cols,
                  std::vector<int>& lines) {
  const YAML::Node n = s.get(key);
  try {
    const CsvTable t = read_csv(file);
    cols.assign(names.size(), {});
    for (size_t c = 0; c < names.size(); ++c) {
      const int j = t.column(names[c]);
      if (j < 0) {
        s.walker().fail(n, s.join(key), Fault::Value,
                        "'" + file + "' has no column '" + names[c] + "'");
        return false;
      }
      for (const auto& row : t.rows) cols[c].push_back(row[j]);
    }
    lines = t.lines;
    if (t.rows.size() < 2) {
      s.walker().fail(n, s.join(key), Fault::Value, "'" + file + "' needs at least 2 rows");
      return false;
    }
    return true;
  } catch (const std::exception& e) {
    s.walker().fail(n, s.join(key), Fault::Value, std::string("cannot be read: ") + e.what());
    return false;
  }
}

}  // namespace

void ReadArchive::signs(const char* k, std::array<int, 3>& modes) {
  if (!s_.has(k)) return;
  const Vec3 w = s_.vec<3>(k, Vec3(1, 1, 1), any);
  for (int i = 0; i < 3; ++i) {
    if (w(i) != 1.0 && w(i) != -1.0)
      s_.walker().fail(s_.get(k)[i], s_.join(k) + "." + std::to_string(i), Fault::Value,
                       "must be 1 or -1 (got " + format_number(w(i)) + ")");
    else
      modes[size_t(i)] = int(w(i));
  }
}

void ReadArchive::breakpoints(const char* k, Breakpoints& b) {
  if (!s_.has(k)) return;
  const Vec2 v = s_.vec<2>(k, Vec2(b.s1, b.s2), any);
  if (!(0.0 < v(0) && v(0) < v(1) && v(1) < 1.0)) {
    s_.walker().fail(s_.get(k), s_.join(k), Fault::Value,
                     "must satisfy 0 < S1 < S2 < 1 (got [" + format_number(v(0)) + ", " +
                         format_number(v(1)) + "])");
    return;
  }
  b = {v(0), v(1)};
}

void ReadArchive::signals(const char* k, std::vector<FisSignal>& v) {
  if (!s_.has(k)) return;
  const YAML::Node n = s_.get(k);
  const std::string words = choices_text(enum_words<FisSignal>());
  if (!n.IsSequence() || n.size() < 1 || n.size() > size_t(kMaxFuzzyInputs)) {
    s_.walker().fail(n, s_.join(k), Fault::Structure,
                     "must be a list of one to three of " + words + " (got " + show(n) + ")");
    return;
  }
  std::vector<FisSignal> read;
  for (const YAML::Node& item : n) {
    FisSignal sig{};
    if (!item.IsScalar() || !parse_enum(item.Scalar(), sig)) {
      s_.walker().fail(item, s_.join(k), Fault::Value,
                       "must list signals among " + words + " (got " + show(item) + ")");
      return;
    }
    if (std::find(read.begin(), read.end(), sig) != read.end()) {
      s_.walker().fail(n, s_.join(k), Fault::Value,
                       std::string("reads ") + enum_name(sig) + " twice (got " + show(n) + ")");
      return;
    }
    read.push_back(sig);
  }
  v = read;
}

void ReadArchive::waypoints(const char* k, std::vector<double>& times, std::vector<Pose>& poses) {
  require(k);
  const YAML::Node pts = s_.get(k);
  if (!pts) return;
  if (!pts.IsSequence() || pts.size() == 0) {
    s_.walker().fail(pts, s_.join(k), Fault::Structure,
                     "must be a non-empty list of [t, x, y, phi] rows");
    return;
  }
  // Every row's faults, then the times of the well-formed ones: all reported together.
  bool rows_ok = true;
  for (size_t r = 0; r < pts.size(); ++r) {
    const std::string path = s_.join(k) + "." + std::to_string(r);
    if (!pts[r].IsSequence() || pts[r].size() != 4) {
      s_.walker().fail(pts[r], path, Fault::Structure,
                       "must be [t, x, y, phi] (got " + show(pts[r]) + ")");
      rows_ok = false;
      continue;
    }
    double v[4];
    for (int i = 0; i < 4; ++i) v[i] = s_.to_number(pts[r][i], path, 0.0, any);
    times.push_back(v[0]);
    poses.emplace_back(v[1], v[2], v[3]);
  }
  if (!rows_ok) return;
  check_times(times, true, [&](size_t r, const std::string& what) {
    s_.walker().fail(pts[r], s_.join(k) + "." + std::to_string(r), Fault::Value, what);
  });
}

void ReadArchive::csv_rows(const char* k, const std::vector<std::string>& names, bool first_zero,
                           std::string& file, std::vector<double>& times, std::vector<Vec3>& rows) {
  require(k);
  if (!s_.has(k)) return;
  file = resolve_path(s_.walker(), s_.text(k, ""));
  std::vector<std::vector<double>> cols;
  std::vector<int> lines;
  if (!read_columns(s_, k, file, names, cols, lines)) return;
  times = cols[0];
  for (size_t r = 0; r < cols[0].size(); ++r) rows.emplace_back(cols[1][r], cols[2][r], cols[3][r]);
  check_times(times, first_zero, [&](size_t r, const std::string& what) {
    s_.walker().fail(s_.get(k), s_.join(k), Fault::Value,
                     "'" + file + "' line " + std::to_string(lines[r]) + ": " + what);
  });
}

void ReadArchive::maxima_note(const char* k, const std::string& file,
                              const InferenceSystem::Description& d) {
  const bool fll = is_fll_path(file);
  const bool maxima = d.defuzz == DefuzzMethod::Som || d.defuzz == DefuzzMethod::Lom ||
                      d.defuzz == DefuzzMethod::Mom;
  if (!fll || !maxima) return;
  s_.walker().notes.push_back(
      s_.walker().where(s_.get(k), s_.join(k)) + ": '" + file + "' defuzzifies by " +
      enum_name(d.defuzz) +
      " as MATLAB does (smallest or largest |y| among the maxima, or the mean of them all); "
      "fuzzylite takes the smallest or largest y, or the midpoint of the first and last, and "
      "can differ when the maxima lie below 0 or apart");
}

void ReadArchive::fis_file(const char* k, std::string& file, const std::string& output,
                           std::shared_ptr<const InferenceSystem::Description>& fis,
                           ImportedCentroid& centroid,
                           std::vector<ControllerConfig::ActuatorFile>& others) {
  if (!s_.has(k)) return;
  const YAML::Node n = s_.get(k);
  // One file (all three actuators), or a list of three, one per actuator (model.md 5c).
  auto read_one = [&](const YAML::Node& node, const std::string& path, std::string& f,
                      std::shared_ptr<const InferenceSystem::Description>& d) {
    if (!node.IsScalar()) {
      s_.walker().fail(node, path, Fault::Structure,
                       "must be a file name (got " + show(node) + ")");
      return;
    }
    f = resolve_path(s_.walker(), node.Scalar());
    try {
      d = std::make_shared<const InferenceSystem::Description>(read_fis_file(f, output));
      maxima_note(k, f, *d);
    } catch (const FisFileError& e) {
      s_.walker().fail(node, path, Fault::Value, e.what());
    }
  };
  if (!n.IsSequence()) {
    read_one(n, s_.join(k), file, fis);
  } else if (n.size() != 3) {
    s_.walker().fail(n, s_.join(k), Fault::Structure,
                     "must be one file or a list of three, one per actuator (got a list of " +
                         std::to_string(n.size()) + ")");
    return;
  } else {
    others.assign(2, {});
    read_one(n[0], s_.join(k) + ".0", file, fis);
    for (size_t i = 1; i < 3; ++i)
      read_one(n[i], s_.join(k) + "." + std::to_string(i), others[i - 1].file, others[i - 1].fis);
  }
  centroid = is_fll_path(file) ? ImportedCentroid::Fuzzylite : ImportedCentroid::Matlab;
  // The default centroid is the file's tool's (model.md 6b, round 4): files of two tools have
  // no common default, so the controller must name one.
  const YAML::Node inference = s_.get("inference");
  const bool named = inference && inference.IsMap() && inference["centroid"];
  for (size_t i = 0; i < others.size() && !named; ++i)
    if (!others[i].file.empty() && is_fll_path(others[i].file) != is_fll_path(file)) {
      s_.walker().fail(n[i + 1], s_.join(k) + "." + std::to_string(i + 1), Fault::Value,
                       "'" + others[i].file + "' and '" + file +
                           "' are files of two tools, whose default centroids differ: set "
                           "inference.centroid (matlab, fuzzylite or exact)");
      break;
    }
}

void ReadArchive::keyword_or_number(const char* k, const char* word, bool& is_word, double& v,
                                    Bound b) {
  if (!s_.has(k)) return;
  const YAML::Node n = s_.get(k);
  is_word = n.IsScalar() && n.Scalar() == word;
  if (!is_word) v = s_.number(k, v, b);
}

void ReadArchive::refuse_other_values(const std::string& selector, const std::string& word,
                                      const std::string& phrase) {
  for (const schema::VariantKeys& v : variants_) {
    if (v.selector != selector) continue;
    std::vector<std::string> own;
    for (const auto& [w, keys] : v.by_word)
      if (w == word) own = keys;
    std::string what = phrase;
    what.replace(what.find("%s"), 2, word);
    std::vector<std::string> refused;
    for (const auto& [w, keys] : v.by_word)
      for (const std::string& k : keys)
        if (std::find(own.begin(), own.end(), k) == own.end() &&
            std::find(refused.begin(), refused.end(), k) == refused.end() && s_.has(k)) {
          refused.push_back(k);
          s_.walker().fail(s_.get(k), s_.join(k), Fault::Structure, "does not apply to " + what);
        }
  }
}

}  // namespace rrr
