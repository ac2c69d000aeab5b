// The HTML report of a run: one self-contained page (its scripts inlined, no network, no server)
// with the run's plots, a 3D view of the robots and the JSON summary's numbers
// (docs/report.md). Made from what an output folder holds: summary.json, scene.json and the CSV
// tables, so that `coopdyn run FILE --report R` and `coopdyn report DIR` give the same page.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "coopdyn/io/result_table.hpp"

namespace coopdyn::report {

/// A finished run as its output folder holds it.
struct RunRecord {
  std::string summary_json;  ///< the run's JSON summary (`--json`); its "analysis" names the kind of run
  std::string scene_json;    ///< what the 3D view draws (sceneJson)
  std::vector<io::ResultTable> tables;
};

/// Kinds of run a report is made for, as their summaries name them.
inline const std::vector<std::string>& reportedAnalyses() {
  static const std::vector<std::string> names{"simulation", "control", "load_distribution", "mobile_lift",
                                              "general_contacts"};
  return names;
}

/// At most this many rows of each table go into a report (every k-th row, the last always kept):
/// a 10 s run sampled at 1 kHz stays a few megabytes.
inline constexpr int kMaxReportRows = 1500;

/// The page. InputError for a summary that is not a run's (no "analysis", an unknown kind) and
/// for a failed run (a failed run gets no report: its partial tables are in its folder).
std::string reportHtml(const RunRecord& run);

/// Reads a finished output folder: summary.json, scene.json and the CSV files the folder's
/// manifest names. InputError, naming the folder, when it is not a finished run.
RunRecord readRunFolder(const std::filesystem::path& folder);

/// InputError unless a report may be written to `path`: a file that does not exist yet, or an
/// HTML page (an earlier report). Nothing else is overwritten: not a run's input, nor a file of
/// its output folder.
void demandReplaceableByReport(const std::filesystem::path& path);

/// Writes `html` to `path` whole or not at all (a temporary file beside it, renamed), after
/// demandReplaceableByReport.
void writeReport(const std::filesystem::path& path, const std::string& html);

/// The report of a finished output folder (readRunFolder), written to `output` (empty:
/// FOLDER/report.html); returns the file's path. InputError as readRunFolder and reportHtml.
std::string writeReportOfFolder(const std::filesystem::path& folder, const std::string& output = "");

}  // namespace coopdyn::report
