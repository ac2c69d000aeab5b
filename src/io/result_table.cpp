#include "coopdyn/io/result_table.hpp"

#include <iomanip>
#include <sstream>

namespace coopdyn::io {

std::string csvText(const ResultTable& table) {
  std::ostringstream out;
  for (std::size_t c = 0; c < table.columns.size(); ++c) out << (c ? "," : "") << table.columns[c];
  out << '\n' << std::setprecision(12);
  const std::size_t width = table.columns.size();
  for (std::size_t k = 0; k < table.values.size(); ++k) out << table.values[k] << ((k + 1) % width ? "," : "\n");
  return out.str();
}

}  // namespace coopdyn::io
