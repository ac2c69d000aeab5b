// A run's time series and sweeps as tables of numbers: what `--out` writes as CSV files and what
// the Python package returns as arrays, from the one description.
#pragma once

#include <string>
#include <vector>

namespace coopdyn::io {

/// One table of a run: named columns, one row per sample. Every value is finite (the io layer
/// throws NumericalError rather than make a table with a non-finite value).
struct ResultTable {
  std::string file;                  ///< its CSV file's name in an output folder ("joints.csv")
  std::vector<std::string> columns;  ///< C: column names, each with its unit ("time_s", "left.j0.q_rad")
  std::vector<double> values;        ///< rows × C, row by row

  int numColumns() const { return static_cast<int>(columns.size()); }
  int numRows() const { return columns.empty() ? 0 : static_cast<int>(values.size() / columns.size()); }
};

/// The CSV text of a table: the header line, then one line per row at 12 significant digits.
std::string csvText(const ResultTable& table);

/// A table from the CSV text csvText writes (named `file`, for messages). InputError naming the
/// line for a row of the wrong width, a field that is not a finite number, an empty header.
ResultTable tableFromCsv(const std::string& text, const std::string& file);

}  // namespace coopdyn::io
