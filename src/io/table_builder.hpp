// Inside the io layer: builds one ResultTable column by column, then row by row; a non-finite
// value is refused before the table is used.
#pragma once

#include <cmath>
#include <string>
#include <utility>

#include "coopdyn/common/error.hpp"
#include "coopdyn/io/result_table.hpp"

namespace coopdyn::io::detail {

class TableBuilder {
 public:
  explicit TableBuilder(std::string file) { table_.file = std::move(file); }
  void column(const std::string& name) { table_.columns.push_back(name); }
  void beginRow() { row_size_ = 0; }
  void value(double x) {
    if (!std::isfinite(x)) {
      throw NumericalError(table_.file + ": column '" + table_.columns[row_size_] +
                           "' would hold a non-finite value; nothing was written");
    }
    table_.values.push_back(x);
    ++row_size_;
  }
  void endRow() { COOPDYN_ASSERT(row_size_ == table_.columns.size()); }
  ResultTable table() && { return std::move(table_); }

 private:
  ResultTable table_;
  std::size_t row_size_ = 0;
};

}  // namespace coopdyn::io::detail
