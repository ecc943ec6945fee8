// SPDX-License-Identifier: BSD-3-Clause
// history.csv of interface.md: one row per generation (0 included) of the level-2 search,
// appended as the search goes (never rewritten whole, so that a long tune's I/O stays linear
// in its generations). The checkpoint records how far the file went (HistoryMark); a resume
// cuts the file back there, so that rows appended after the checkpoint's generation (a kill
// between the append and the checkpoint's rename) are written again, once.
#pragma once

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "rrr/tuning/ga.hpp"
#include "rrr/tuning/tuned_genes.hpp"

namespace rrr {

/// history.csv's columns for a layout (interface.md: its columns kept, in its order; new ones
/// at the end; model.md "Round-4 decisions"): the four best_<breakpoint> columns always,
/// holding the tuned breakpoints, empty when the breakpoints are not tuned; then
/// feasible_fraction; then a best_<gene> column per other gene of the layout (best_g_se,
/// best_g_sce, best_g_su when the scaling is tuned, best_g_kp ... for the gains, best_mf_...,
/// best_rule..., best_w_rule...).
struct HistoryColumns {
  GeneLayout layout;  ///< what the search's genes are
};

/// The header line of the columns.
std::string history_header(const HistoryColumns& columns);

/// A best_fitness or mean_fitness of kNoFeasible (NaN): no feasible candidate, an empty cell.
constexpr double kNoFeasible = std::numeric_limits<double>::quiet_NaN();

/// A row of the columns; r.best holds the layout's genes. A row without a best (no candidate
/// in the search space yet) leaves its gene cells empty, the fixed breakpoints' too.
std::string history_row(const ga::Report& r, const HistoryColumns& columns);

/// The GA's (or ALGA's) report with interface.md's figures: best_fitness the best feasible
/// objective so far (`best`, the solver's best, if feasible), mean_fitness the mean objective
/// of the generation's feasible candidates; kNoFeasible where there is none. Both in the
/// objective's own units (no penalty, no Theta).
ga::Report feasible_report(ga::Report r, const ga::Individual& best,
                           const std::vector<ga::Individual>& population);

/// FNV-1a, 64 bits (Fowler, Noll, Vo; IETF draft-eastlake-fnv) of n bytes at p, continued
/// from h (kFnvOffset to begin): a checksum, not a defence.
constexpr uint64_t kFnvOffset = 14695981039346656037ull;
uint64_t fnv1a(uint64_t h, const char* p, size_t n);

/// How far history.csv went: its length, its data rows (the header not counted) and an
/// FNV-1a 64-bit hash of its bytes, so that a resume can tell the file it appended to.
struct HistoryMark {
  uint64_t bytes = 0, rows = 0, hash = 0;
};

/// history.csv as a search writes it.
class HistoryFile {
 public:
  HistoryFile(std::string path, HistoryColumns columns)
      : path_(std::move(path)), columns_(std::move(columns)) {}
  /// A row of this file's columns (history_row).
  std::string row(const ga::Report& r) const { return history_row(r, columns_); }
  /// A new file: the header and the first rows, written atomically (any earlier file replaced).
  void start(const std::string& rows);
  /// Continues the file a checkpoint describes: its first mark.bytes bytes must be the ones
  /// hashed, holding the header and mark.rows rows; anything after them is cut off (fsync'ed).
  /// A file that does not match is an OutputError naming it.
  void resume(const HistoryMark& mark);
  /// Appends rows (whole lines) and flushes them to the disk (fsync) before returning.
  void append(const std::string& rows);
  const HistoryMark& mark() const { return mark_; }

 private:
  void count(const std::string& text);
  std::string path_;
  HistoryColumns columns_;
  HistoryMark mark_;
};

}  // namespace rrr
