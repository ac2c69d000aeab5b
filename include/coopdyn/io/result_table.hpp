// A run's time series and sweeps as tables of numbers: what `--out` writes as CSV files and what
// the Python package returns as arrays, from the one description; and the run folder's manifest
// of the files a run wrote there.
#pragma once

#include <cstdint>
#include <filesystem>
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

/// One line of a run folder's manifest `.coopdyn-files`: a file the run wrote there, with its size
/// and last-write time then, so that a later run removes it only while it is still that file.
struct ManifestEntry {
  std::string name;
  std::uintmax_t size = 0;
  long long written = 0;  ///< last-write time, in the file clock's ticks
  bool recorded = false;  ///< size and time are on record (a manifest before 2026-12-22 had names only)
  /// The entry of `folder / name` as it is now.
  static ManifestEntry of(const std::filesystem::path& folder, const std::string& name);
  /// True when `folder / name` is still the file the run wrote: same size and last-write time on
  /// record. False without a record: such a file is never removed.
  bool unchanged(const std::filesystem::path& folder) const;
};
/// True for the name of a file a run writes into its folder: one of its tables, summary.json,
/// scene.json. The only names a manifest can make a rerun remove.
bool isRunFileName(const std::string& name);
/// The manifest's entries ("name<TAB>size<TAB>time" per line, or a bare name from an older
/// version, read without a record); a malformed line, or a name that is not a run's file
/// (isRunFileName), is skipped.
std::vector<ManifestEntry> readManifest(const std::filesystem::path& folder);

}  // namespace coopdyn::io
