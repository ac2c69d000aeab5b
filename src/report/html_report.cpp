#include "coopdyn/report/html_report.hpp"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>

#include <unistd.h>

#include <nlohmann/json.hpp>

#include "coopdyn/common/error.hpp"
#include "json_text.hpp"
#include "report_assets.hpp"

namespace coopdyn::report {

namespace fs = std::filesystem;

namespace {

// Every k-th row (k the least that keeps at most kMaxReportRows), the last row always among them.
void writeTable(detail::JsonWriter& json, const io::ResultTable& table) {
  const int rows = table.numRows();
  const int stride = std::max(1, (rows + kMaxReportRows - 1) / kMaxReportRows);
  std::vector<double> kept;
  int kept_rows = 0;
  for (int r = 0; r < rows; ++r) {
    if (r % stride != 0 && r != rows - 1) continue;
    const auto row = table.values.begin() + static_cast<long>(r) * table.numColumns();
    kept.insert(kept.end(), row, row + table.numColumns());
    ++kept_rows;
  }
  json.beginObject();
  json.key("columns").beginArray();
  for (const std::string& column : table.columns) json.string(column);
  json.endArray();
  json.key("rows").number(kept_rows).key("recorded_rows").number(rows).key("stride").number(stride);
  json.key("values").numbers(kept).endObject();
}

nlohmann::json parsedSummary(const std::string& text) {
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& error) {
    throw InputError(InputLocation("summary.json"), std::string("not valid JSON: ") + error.what());
  }
}

// A text field of the summary, `fallback` when it is absent; InputError naming it when it holds
// something else (a hand-edited summary).
std::string textField(const nlohmann::json& summary, const char* field, const std::string& fallback) {
  if (!summary.contains(field)) return fallback;
  if (!summary[field].is_string()) {
    throw InputError(InputLocation("summary.json", 0, 0, field), "expected a text, got " + std::string(summary[field].type_name()));
  }
  return summary[field].get<std::string>();
}

// The kind of run a summary describes; InputError for one a report is not made for.
std::string analysisOf(const nlohmann::json& summary) {
  const auto& kinds = reportedAnalyses();
  std::string known;
  for (const std::string& k : kinds) known += (known.empty() ? "" : ", ") + k;
  if (!summary.is_object() || !summary.contains("analysis") || !summary["analysis"].is_string()) {
    throw InputError(InputLocation("summary.json", 0, 0, "analysis"), "not a run's summary: no kind of run (expected one of " + known + ")");
  }
  const std::string analysis = summary["analysis"].get<std::string>();
  if (std::find(kinds.begin(), kinds.end(), analysis) == kinds.end()) {
    throw InputError(InputLocation("summary.json", 0, 0, "analysis"), "a run of an unknown kind '" + analysis + "' (expected one of " + known + ")");
  }
  return analysis;
}

void refuseFailedRun(const nlohmann::json& summary) {
  if (textField(summary, "status", "completed") != "failed") return;
  std::string when = "part-way";
  if (summary.contains("failed_at_s") && summary["failed_at_s"].is_number()) {
    when = "at t = " + detail::formatShort(summary["failed_at_s"].get<double>()) + " s";
  }
  throw InputError(InputLocation("summary.json", 0, 0, "status"),
                   "the run failed " + when + "; a failed run gets no report (its partial tables are in its folder)");
}

// scene.json as sceneJson writes it: an object with its arrays (their contents are drawn as given).
void demandScene(const std::string& text) {
  const nlohmann::json scene = nlohmann::json::parse(text, nullptr, false);
  if (!scene.is_object()) throw InputError(InputLocation("scene.json"), "not a JSON object (expected what coopdyn run writes)");
  for (const char* field : {"times", "chains", "bodies", "triads", "arrows", "paths", "cones", "up"}) {
    if (!scene.contains(field) || !scene[field].is_array()) {
      throw InputError(InputLocation("scene.json", 0, 0, field), "expected an array (the file is not what coopdyn run writes)");
    }
  }
  if (!scene.contains("metres_per_newton") || !scene["metres_per_newton"].is_number()) {
    throw InputError(InputLocation("scene.json", 0, 0, "metres_per_newton"), "expected a number");
  }
}

std::string readText(const fs::path& path) {
  std::error_code error;
  if (!fs::exists(path, error)) throw InputError(InputLocation(path.string()), "does not exist (the run folder's manifest lists it)");
  if (!fs::is_regular_file(path, error)) throw InputError(InputLocation(path.string()), "is not a regular file");
  // The largest table a run may record (2e6 samples) is far below this.
  constexpr std::uintmax_t kMaxBytes = std::uintmax_t{4} << 30;
  if (fs::file_size(path, error) > kMaxBytes || error) {
    throw InputError(InputLocation(path.string()), "is larger than 4 GiB; not a file coopdyn run wrote (refused before reading)");
  }
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  if (!in) throw InputError(InputLocation(path.string()), "cannot read the file");
  return text.str();
}

// The page's data block: JSON that cannot end the <script> element it sits in.
std::string dataBlock(const RunRecord& run, const nlohmann::json& summary) {
  detail::JsonWriter json;
  json.beginObject();
  json.key("coopdyn_version").string(COOPDYN_VERSION_STRING);
  json.key("analysis").string(analysisOf(summary));
  json.key("summary").raw(summary.dump(2));
  json.key("scene").raw(run.scene_json.empty() ? "null" : run.scene_json);
  json.key("tables").beginObject();
  for (const io::ResultTable& table : run.tables) {
    json.key(table.file);
    writeTable(json, table);
  }
  json.endObject();
  json.endObject();
  // Every '<' as \u003c: '<' is only ever inside a JSON string, where the escape means the same,
  // so no text of the summary, scene or tables (a hand-edited folder's among them) can close the
  // <script> element or open another.
  std::string text = json.text();
  std::string safe;
  safe.reserve(text.size());
  for (const char c : text) {
    if (c == '<') {
      safe += "\\u003c";
    } else {
      safe += c;
    }
  }
  return safe;
}

}  // namespace

std::string reportHtml(const RunRecord& run) {
  const nlohmann::json summary = parsedSummary(run.summary_json);
  analysisOf(summary);
  refuseFailedRun(summary);
  if (!run.scene_json.empty()) demandScene(run.scene_json);
  const std::string title = textField(summary, "scenario", "run");
  std::string escaped_title;
  for (const char c : title) {
    if (c == '<') escaped_title += "&lt;";
    else if (c == '&') escaped_title += "&amp;";
    else escaped_title += c;
  }
  std::string html;
  html += "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n";
  html += "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n";
  html += "<meta name=\"generator\" content=\"coopdyn " COOPDYN_VERSION_STRING "\">\n";
  html += "<title>coopdyn report: " + escaped_title + "</title>\n<style>\n";
  html += detail::reportStyle();
  html += "\n</style>\n</head>\n<body>\n<div id=\"report\"></div>\n";
  html += "<script id=\"coopdyn-data\" type=\"application/json\">" + dataBlock(run, summary) + "</script>\n";
  html += "<script>\n";
  html += detail::reportScript();
  html += "\n</script>\n</body>\n</html>\n";
  return html;
}

RunRecord readRunFolder(const fs::path& folder) {
  const std::string where = folder.string();
  std::error_code error;
  if (!fs::is_directory(folder, error)) throw InputError(InputLocation(where), "not a folder (expected the --out folder of a finished run)");
  for (const char* required : {"summary.json", "scene.json", ".coopdyn-files"}) {
    if (!fs::exists(folder / required, error)) {
      throw InputError(InputLocation(where), std::string("not the folder of a finished coopdyn run: it has no ") + required +
                                                 " (`coopdyn run FILE --out FOLDER` writes one)");
    }
  }
  RunRecord run;
  run.summary_json = readText(folder / "summary.json");
  const nlohmann::json summary = parsedSummary(run.summary_json);
  analysisOf(summary);
  refuseFailedRun(summary);
  run.scene_json = readText(folder / "scene.json");
  for (const io::ManifestEntry& entry : io::readManifest(folder)) {
    const std::string& name = entry.name;
    if (name.compare(name.size() - 4, 4, ".csv") != 0) continue;
    run.tables.push_back(io::tableFromCsv(readText(folder / name), name));
  }
  try {
    demandScene(run.scene_json);
  } catch (const InputError& error) {  // named by its place in the folder
    throw InputError(InputLocation((folder / "scene.json").string(), 0, 0, error.location().field), error.message());
  }
  return run;
}

void demandReplaceableByReport(const fs::path& path) {
  std::error_code error;
  if (fs::is_directory(path, error)) throw InputError(InputLocation(path.string()), "is a folder; --report takes the report's file name");
  if (!fs::exists(path, error)) return;
  // A pipe or a device: opening one to read its start would block or consume it.
  if (!fs::is_regular_file(path, error)) {
    throw InputError(InputLocation(path.string()), "exists and is not a regular file: not overwritten (give the report a file name of its own)");
  }
  std::ifstream in(path, std::ios::binary);
  std::string start(15, '\0');
  in.read(start.data(), static_cast<std::streamsize>(start.size()));
  if (start != "<!DOCTYPE html>") {
    throw InputError(InputLocation(path.string()),
                     "exists and is not an HTML report: not overwritten (give the report a file name of its own)");
  }
}

void writeReport(const fs::path& path, const std::string& html) {
  demandReplaceableByReport(path);
  const fs::path partial = path.string() + ".coopdyn-partial-" + std::to_string(::getpid());
  {
    errno = 0;
    std::ofstream out(partial, std::ios::binary | std::ios::trunc);
    out << html;
    out.close();
    if (!out) {
      const std::string reason = errno != 0 ? std::strerror(errno) : "the write failed";
      std::error_code ignored;
      fs::remove(partial, ignored);
      throw InputError(InputLocation(path.string()), "cannot write the report: " + reason);
    }
  }
  std::error_code error;
  fs::rename(partial, path, error);
  if (error) {
    fs::remove(partial, error);
    throw InputError(InputLocation(path.string()), "cannot write the report: " + error.message());
  }
}

std::string writeReportOfFolder(const fs::path& folder, const std::string& output) {
  const RunRecord run = readRunFolder(folder);
  const std::string path = output.empty() ? (folder / "report.html").string() : output;
  writeReport(path, reportHtml(run));
  return path;
}

}  // namespace coopdyn::report
