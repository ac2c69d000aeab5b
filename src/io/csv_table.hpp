// Inside the io layer: one CSV table, header of named columns with units, rows of numbers at full
// precision; a non-finite value is refused before anything is written.
#pragma once

#include <cmath>
#include <iomanip>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "coopdyn/common/error.hpp"

namespace coopdyn::io::detail {

class CsvTable {
 public:
  explicit CsvTable(std::string file) : file_(std::move(file)) {}
  void column(const std::string& name) { header_.push_back(name); }
  void beginRow() { row_.clear(); }
  void value(double x) {
    if (!std::isfinite(x)) {
      throw NumericalError(file_ + ": column '" + header_[row_.size()] + "' would hold a non-finite value; nothing was written");
    }
    row_.push_back(x);
  }
  void endRow() {
    COOPDYN_ASSERT(row_.size() == header_.size());
    for (std::size_t c = 0; c < row_.size(); ++c) body_ << (c ? "," : "") << std::setprecision(12) << row_[c];
    body_ << '\n';
  }
  std::pair<std::string, std::string> text() const {
    std::ostringstream out;
    for (std::size_t c = 0; c < header_.size(); ++c) out << (c ? "," : "") << header_[c];
    out << '\n' << body_.str();
    return {file_, out.str()};
  }

 private:
  std::string file_;
  std::vector<std::string> header_;
  std::vector<double> row_;
  std::ostringstream body_;
};

}  // namespace coopdyn::io::detail
