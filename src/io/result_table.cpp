#include "coopdyn/io/result_table.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <string_view>

#include "coopdyn/common/error.hpp"

namespace coopdyn::io {

std::string csvText(const ResultTable& table) {
  std::ostringstream out;
  for (std::size_t c = 0; c < table.columns.size(); ++c) out << (c ? "," : "") << table.columns[c];
  out << '\n' << std::setprecision(12);
  const std::size_t width = table.columns.size();
  for (std::size_t k = 0; k < table.values.size(); ++k) out << table.values[k] << ((k + 1) % width ? "," : "\n");
  return out.str();
}

namespace {

std::vector<std::string> fields(const std::string& line) {
  std::vector<std::string> out;
  std::size_t start = 0;
  for (std::size_t comma; (comma = line.find(',', start)) != std::string::npos; start = comma + 1) {
    out.push_back(line.substr(start, comma - start));
  }
  out.push_back(line.substr(start));
  return out;
}

}  // namespace

ResultTable tableFromCsv(const std::string& text, const std::string& file) {
  ResultTable table;
  table.file = file;
  std::istringstream in(text);
  std::string line;
  int line_number = 0;
  while (std::getline(in, line)) {
    ++line_number;
    if (line_number == 1) {
      table.columns = fields(line);
      if (line.empty()) throw InputError(InputLocation(file, 1), "expected a header line of column names");
      continue;
    }
    const std::vector<std::string> row = fields(line);
    if (row.size() != table.columns.size()) {
      throw InputError(InputLocation(file, line_number),
                       expectedGot("values on the line (one per column)", static_cast<long>(table.columns.size()),
                                   static_cast<long>(row.size())));
    }
    for (std::size_t c = 0; c < row.size(); ++c) {
      char* end = nullptr;
      const double x = std::strtod(row[c].c_str(), &end);
      if (row[c].empty() || *end != '\0' || !std::isfinite(x)) {
        throw InputError(InputLocation(file, line_number, 0, table.columns[c]), "expected a finite number, got '" + row[c] + "'");
      }
      table.values.push_back(x);
    }
  }
  if (table.columns.empty()) throw InputError(InputLocation(file), "the file is empty (expected a header line of column names)");
  return table;
}

namespace fs = std::filesystem;

namespace {

long long lastWriteTicks(const fs::path& path, std::error_code& error) {
  return static_cast<long long>(fs::last_write_time(path, error).time_since_epoch().count());
}

}  // namespace

bool isRunFileName(const std::string& name) {
  // Every table a run of any kind writes, its summary and its scene (Cli.EveryFileARunWritesIsNamedAsARunsFile).
  static const std::array<std::string_view, 15> kRunFiles = {
      "joints.csv",          "object.csv",           "contact_wrenches.csv", "internal_forces.csv", "energy.csv",
      "control_joints.csv",  "control_object.csv",   "distribution.csv",     "power.csv",           "acceleration_sweep.csv",
      "share_sweep.csv",     "general_contact.csv",  "general_contact_joints.csv", "summary.json", "scene.json"};
  return std::find(kRunFiles.begin(), kRunFiles.end(), name) != kRunFiles.end();
}

ManifestEntry ManifestEntry::of(const fs::path& folder, const std::string& name) {
  std::error_code size_error, time_error;
  ManifestEntry entry;
  entry.name = name;
  entry.size = fs::file_size(folder / name, size_error);
  entry.written = lastWriteTicks(folder / name, time_error);
  entry.recorded = !size_error && !time_error;
  return entry;
}

bool ManifestEntry::unchanged(const fs::path& folder) const {
  if (!recorded) return false;
  std::error_code error;
  const fs::path path = folder / name;
  if (!fs::is_regular_file(fs::symlink_status(path, error))) return false;
  const std::uintmax_t now_size = fs::file_size(path, error);
  if (error || now_size != size) return false;
  const long long now_written = lastWriteTicks(path, error);
  return !error && now_written == written;
}

std::vector<ManifestEntry> readManifest(const fs::path& folder) {
  std::vector<ManifestEntry> entries;
  std::ifstream in(folder / ".coopdyn-files");
  for (std::string line; std::getline(in, line);) {
    std::istringstream fields(line);
    ManifestEntry entry;
    std::string size, written;
    if (!std::getline(fields, entry.name, '\t') || !isRunFileName(entry.name)) continue;
    if (line.find('\t') == std::string::npos) {  // an older version's bare name
      entries.push_back(entry);
      continue;
    }
    if (!std::getline(fields, size, '\t') || !std::getline(fields, written)) continue;
    try {
      std::size_t used_size = 0, used_written = 0;
      entry.size = std::stoull(size, &used_size);
      entry.written = std::stoll(written, &used_written);
      if (used_size != size.size() || used_written != written.size()) continue;
    } catch (const std::exception&) {
      continue;
    }
    entry.recorded = true;
    entries.push_back(entry);
  }
  return entries;
}

}  // namespace coopdyn::io
