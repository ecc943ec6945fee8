// SPDX-License-Identifier: BSD-3-Clause
#include "rrr/app/tune/history.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <stdexcept>

#include "rrr/io/csv.hpp"
#include "rrr/io/output_files.hpp"

namespace rrr {

namespace {

constexpr uint64_t kFnvPrime = 1099511628211ull;

std::string errno_text() {
  return std::strerror(errno);
}

}  // namespace

uint64_t fnv1a(uint64_t h, const char* p, size_t n) {
  for (size_t i = 0; i < n; ++i) h = (h ^ uint64_t(static_cast<unsigned char>(p[i]))) * kFnvPrime;
  return h;
}

std::string history_header(const HistoryColumns& columns) {
  std::string h =
      "generation,evaluations,best_fitness,mean_fitness,best_s1_error,best_s2_error,"
      "best_s1_rate,best_s2_rate,feasible_fraction";
  // A column per gene beyond the breakpoints, in the layout's order.
  const std::vector<std::string> names = columns.layout.names();
  for (size_t k = columns.layout.count(GeneGroup::Breakpoints); k < names.size(); ++k)
    h += ",best_" + names[k];
  return h + "\n";
}

std::string history_row(const ga::Report& r, const HistoryColumns& columns) {
  const GeneLayout& layout = columns.layout;
  const bool has_best = !r.best.empty();
  if (has_best && r.best.size() != layout.dimension())
    throw std::logic_error("history_row: " + std::to_string(r.best.size()) + " genes, not " +
                           std::to_string(layout.dimension()));
  // An empty cell: no feasible candidate (best_fitness, mean_fitness) or none at all.
  auto cell = [](double v) { return std::isnan(v) ? std::string() : format_number(v); };
  std::string s = std::to_string(r.generation) + "," + std::to_string(r.evaluations) + "," +
                  (has_best ? cell(r.best_fitness) : "") + "," + cell(r.mean_fitness);
  auto cells = [&](const double* v, size_t n) {
    for (size_t k = 0; k < n; ++k) s += "," + (v ? format_number(v[k]) : std::string());
  };
  const size_t breakpoints = layout.count(GeneGroup::Breakpoints);  // 4 or 0, the first genes
  cells(has_best && breakpoints > 0 ? r.best.data() : nullptr, 4);
  s += "," + format_number(r.feasible_fraction);
  cells(has_best ? r.best.data() + breakpoints : nullptr, layout.dimension() - breakpoints);
  return s + "\n";
}

ga::Report feasible_report(ga::Report r, const ga::Individual& best,
                           const std::vector<ga::Individual>& population) {
  r.best_fitness = best.e.violation <= 0.0 ? best.e.objective : kNoFeasible;
  double sum = 0.0;
  int feasible = 0;
  for (const ga::Individual& i : population)
    if (i.e.violation <= 0.0) {
      sum += i.e.objective;
      ++feasible;
    }
  r.mean_fitness = feasible > 0 ? sum / feasible : kNoFeasible;
  return r;
}

void HistoryFile::count(const std::string& text) {
  mark_.bytes += text.size();
  mark_.rows += uint64_t(std::count(text.begin(), text.end(), '\n'));
  mark_.hash = fnv1a(mark_.hash, text.data(), text.size());
}

void HistoryFile::start(const std::string& rows) {
  const std::string text = history_header(columns_) + rows;
  write_file_atomically(path_, text);
  mark_ = {0, 0, kFnvOffset};
  count(text);
  mark_.rows -= 1;  // the header
}

void HistoryFile::resume(const HistoryMark& mark) {
  auto fail = [&](const std::string& why) {
    throw OutputError(path_ + ": " + why + "; run without --resume to start over");
  };
  // O_NOFOLLOW: the file this search wrote, not whatever a link put in its place.
  const int fd = open_descriptor(path_, O_RDWR | O_CLOEXEC | O_NOFOLLOW);
  if (fd < 0) fail("cannot open the history the checkpoint continues (" + errno_text() + ")");
  mark_ = {0, 0, kFnvOffset};
  std::string buf(1 << 16, '\0');
  bool ok = true;
  while (ok && mark_.bytes < mark.bytes) {
    const size_t want = size_t(std::min<uint64_t>(buf.size(), mark.bytes - mark_.bytes));
    const ssize_t got = ::read(fd, &buf[0], want);
    if (got < 0 && errno == EINTR) continue;
    if (got <= 0) {
      ok = false;
      break;
    }
    count(buf.substr(0, size_t(got)));
  }
  if (!ok) {
    ::close(fd);
    fail("holds " + std::to_string(mark_.bytes) + " bytes, the checkpoint " +
         std::to_string(mark.bytes) + " (truncated)");
  }
  mark_.rows -= 1;  // the header
  if (mark_.hash != mark.hash || mark_.rows != mark.rows) {
    ::close(fd);
    fail("does not match the checkpoint (changed since it was written)");
  }
  // Only a file proven to be this search's is cut back.
  const bool cut = ::ftruncate(fd, off_t(mark.bytes)) == 0 && sync_descriptor(fd);
  const std::string why = errno_text();
  ::close(fd);
  if (!cut) fail("cannot cut back to the checkpoint's generation (" + why + ")");
}

void HistoryFile::append(const std::string& rows) {
  const int fd = open_descriptor(path_, O_WRONLY | O_APPEND | O_CLOEXEC | O_NOFOLLOW);
  if (fd < 0) throw OutputError(path_ + ": cannot append (" + errno_text() + ")");
  size_t done = 0;
  while (done < rows.size()) {
    const ssize_t n = ::write(fd, rows.data() + done, rows.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    done += size_t(n);
  }
  const bool synced = done == rows.size() && sync_descriptor(fd);
  const std::string why = errno_text();
  const bool closed = close_descriptor(fd);
  if (!synced || !closed) throw OutputError(path_ + ": cannot append (" + why + ")");
  count(rows);
}

}  // namespace rrr
