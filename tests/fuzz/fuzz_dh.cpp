// libFuzzer target: a DH table from any bytes — a line of column names, then rows of numbers —
// through dhRowsFromTable and robotFromDh; it becomes a robot model or an InputError.
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>
#include <vector>

#include "coopdyn/common/error.hpp"
#include "coopdyn/model/dh.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::istringstream text(std::string(reinterpret_cast<const char*>(data), size));
  std::string line;
  std::getline(text, line);
  std::vector<std::string> columns;
  std::istringstream names(line);
  for (std::string name; names >> name;) columns.push_back(name);
  std::vector<std::vector<double>> rows;
  while (std::getline(text, line) && rows.size() < 64) {
    std::vector<double> row;
    std::istringstream values(line);
    for (std::string value; values >> value;) {
      const auto number = coopdyn::parseNumber(value);
      row.push_back(number ? *number : 0.0);
    }
    rows.push_back(row);
  }
  try {
    const auto dh_rows = coopdyn::dhRowsFromTable(columns, rows, coopdyn::InputLocation("<fuzz>"));
    coopdyn::robotFromDh("fuzz", coopdyn::DhConvention::kStandard, dh_rows);
  } catch (const coopdyn::InputError&) {
  }
  return 0;
}
