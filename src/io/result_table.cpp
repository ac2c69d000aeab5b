#include "coopdyn/io/result_table.hpp"

#include <cmath>
#include <cstdlib>
#include <iomanip>
#include <sstream>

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

}  // namespace coopdyn::io
