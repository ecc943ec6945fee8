// SPDX-License-Identifier: BSD-3-Clause
// A run's tables in memory, column by column: trajectory.csv's and torques.csv's columns by
// their header names, each a vector of the numbers the files hold. They are read back from
// the very text the file writers produce (results.hpp), so that they are the files' numbers
// bit for bit (write_number is the shortest round trip) and follow every column the writers
// add; the text is parsed as it streams out, never held whole.
#pragma once

#include <string>
#include <vector>

#include "rrr/io/results.hpp"

namespace rrr {

struct RunTable {
  std::vector<std::string> names;            ///< the header's column names, in order
  std::vector<std::vector<double>> columns;  ///< one per name, one number per row
};

/// trajectory.csv of a run as columns.
RunTable trajectory_table(const SimulationResult& r);
/// torques.csv of a run as columns (a fuzzy controller's normalised columns too: fuzzy_columns).
RunTable torques_table(const SimulationResult& r, const FuzzyColumns& fuzzy);

}  // namespace rrr
