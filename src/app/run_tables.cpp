// SPDX-License-Identifier: BSD-3-Clause
#include "rrr/app/run_tables.hpp"

#include <charconv>
#include <cstring>
#include <limits>
#include <stdexcept>

namespace rrr {

namespace {

/// Parses CSV text as it is appended: the first line names the columns, every further line
/// holds one number per column or an empty cell (NaN: a value its controller does not have).
class TableSink final : public TextSink {
 public:
  TableSink(RunTable& table, size_t rows) : table_(table), rows_(rows) {}
  using TextSink::append;
  void append(const char* data, size_t n) override {
    const char* const end = data + n;
    while (data < end) {
      const char* nl = static_cast<const char*>(std::memchr(data, '\n', size_t(end - data)));
      if (!nl) {
        partial_.append(data, size_t(end - data));
        return;
      }
      if (partial_.empty()) {
        line(data, nl);
      } else {
        partial_.append(data, size_t(nl - data));
        line(partial_.data(), partial_.data() + partial_.size());
        partial_.clear();
      }
      data = nl + 1;
    }
  }

 private:
  void line(const char* p, const char* end) {
    if (table_.names.empty()) {
      for (const char* f = p; f <= end; ++f) {
        const char* c = f;
        while (c < end && *c != ',') ++c;
        table_.names.emplace_back(f, c);
        f = c;
      }
      table_.columns.resize(table_.names.size());
      for (auto& c : table_.columns) c.reserve(rows_);
      return;
    }
    for (auto& column : table_.columns) {
      if (p == end || *p == ',') {  // an empty cell: a value the controller does not have
        column.push_back(std::numeric_limits<double>::quiet_NaN());
        p += (p < end);
        continue;
      }
      double v = 0.0;
      const auto [next, ec] = std::from_chars(p, end, v);
      if (ec != std::errc()) throw std::logic_error("run table: a row is not numbers");
      column.push_back(v);
      p = next + (next < end);  // past the comma
    }
  }

  RunTable& table_;
  size_t rows_;
  std::string partial_;
};

RunTable table_of(size_t rows, const TextWriter& write) {
  RunTable t;
  TableSink sink(t, rows);
  write(sink);
  return t;
}

}  // namespace

RunTable trajectory_table(const SimulationResult& r) {
  return table_of(r.samples.size(), [&](TextSink& out) { write_trajectory_csv(out, r); });
}

RunTable torques_table(const SimulationResult& r, const FuzzyColumns& fuzzy) {
  return table_of(r.samples.size(), [&](TextSink& out) { write_torques_csv(out, r, fuzzy); });
}

}  // namespace rrr
