// Plain CSV: a header row, then rows of numbers. Reading reports the file and line of a fault.
#pragma once

#include <cstdio>
#include <istream>
#include <string>
#include <vector>

namespace rrr {

struct CsvTable {
  std::vector<std::string> header;
  std::vector<std::vector<double>> rows;
  /// Index of a column, or -1.
  int column(const std::string& name) const;
};

/// Reads a numeric CSV file; throws std::runtime_error("FILE:LINE: ...") on a fault (missing
/// file, ragged row, a value that is not a finite number).
CsvTable read_csv(const std::string& path);
/// The same from a stream; `name` stands for the file in messages.
CsvTable parse_csv(std::istream& in, const std::string& name);

/// Formats a double so that it reads back exactly, in the fewest digits.
std::string format_number(double v);

/// Quotes a CSV field if it holds a comma, quote or newline.
std::string csv_field(const std::string& s);

}  // namespace rrr
