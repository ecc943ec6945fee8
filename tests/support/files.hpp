// SPDX-License-Identifier: BSD-3-Clause
// Shared test support for reading the files a run writes back: whole files, CSV cells and
// snapshots of folders.
#pragma once

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace rrr::test {

/// A whole file's bytes ("" if it cannot be read).
inline std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

/// Everything under root, never following a link: path -> kind and bytes (or link target);
/// empty when root does not exist. Two snapshots equal: nothing under root changed.
inline std::map<std::string, std::string> snapshot(const std::string& root) {
  namespace fs = std::filesystem;
  std::map<std::string, std::string> out;
  if (!fs::exists(fs::symlink_status(root))) return out;
  for (auto it = fs::recursive_directory_iterator(root); it != fs::recursive_directory_iterator();
       ++it) {
    const std::string rel = fs::relative(it->path(), root).generic_string();
    const fs::file_status st = it->symlink_status();
    if (fs::is_symlink(st))
      out[rel] = "link " + fs::read_symlink(it->path()).string();
    else if (fs::is_directory(st))
      out[rel] = "folder";
    else
      out[rel] = "file " + slurp(it->path().string());
  }
  return out;
}

/// A CSV file's cells as text, split at every comma (summary.csv holds names as well as
/// numbers; a quoted field with a comma is split too).
inline std::vector<std::vector<std::string>> text_rows(const std::string& path) {
  std::ifstream in(path);
  std::vector<std::vector<std::string>> rows;
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> cells;
    std::stringstream ss(line);
    for (std::string c; std::getline(ss, c, ',');) cells.push_back(c);
    rows.push_back(cells);
  }
  return rows;
}

/// The fields of one CSV row; a field in double quotes may hold commas ("" is a quote).
inline std::vector<std::string> csv_fields(const std::string& line) {
  std::vector<std::string> out(1);
  bool quoted = false;
  for (size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted && c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
      out.back() += '"';
      ++i;
    } else if (c == '"') {
      quoted = !quoted;
    } else if (c == ',' && !quoted) {
      out.emplace_back();
    } else {
      out.back() += c;
    }
  }
  return out;
}

/// The `status` column of a controller's row of summary.csv (found by its header).
inline std::string status_of(const std::string& summary_path, const std::string& controller) {
  std::istringstream in(slurp(summary_path));
  std::string line;
  std::getline(in, line);
  const std::vector<std::string> header = csv_fields(line);
  const size_t column = size_t(std::find(header.begin(), header.end(), "status") - header.begin());
  while (std::getline(in, line)) {
    const std::vector<std::string> row = csv_fields(line);
    if (row.size() == header.size() && row[0] == controller) return row[column];
  }
  return "(no row " + controller + ")";
}

}  // namespace rrr::test
