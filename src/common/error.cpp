#include "coopdyn/common/error.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace coopdyn {

namespace {
std::string formatInputError(const InputLocation& where, const std::string& message) {
  std::ostringstream out;
  if (!where.file.empty()) {
    out << where.file;
    if (where.line > 0) {
      out << ':' << where.line;
      if (where.column > 0) out << ':' << where.column;
    }
    out << ": ";
  }
  if (!where.field.empty()) out << where.field << ": ";
  out << message;
  return out.str();
}
}  // namespace

InputError::InputError(InputLocation location, const std::string& message)
    : std::runtime_error(formatInputError(location, message)),
      location_(std::move(location)),
      message_(message) {}

std::optional<double> parseNumber(const std::string& text) {
  std::size_t used = 0;
  double value = 0;
  try {
    value = std::stod(text, &used);
  } catch (const std::exception&) {
    return std::nullopt;
  }
  if (used != text.size() || text.empty()) return std::nullopt;
  return value;
}

std::string expectedGot(const std::string& what, long expected, long got) {
  std::ostringstream out;
  out << what << ": expected " << expected << ", got " << got;
  return out.str();
}

std::string formatNumber(double value, int decimals) {
  std::ostringstream out;
  if (decimals >= 0 && std::abs(value) >= 1e12) {
    // Fixed notation would print every digit of a huge value (300 of them for 1e300).
    out.setf(std::ios::scientific);
    out.precision(std::max(decimals, 3));
  } else if (decimals >= 0) {
    out.setf(std::ios::fixed);
    out.precision(decimals);
  } else {
    out.precision(5);
  }
  out << value;
  std::string text = out.str();
  // No "-0" or "-0.000": a value that rounds to zero prints without a sign.
  if (text.size() > 1 && text[0] == '-' && text.find_first_not_of("0.", 1) == std::string::npos) text.erase(0, 1);
  return text;
}

namespace detail {
void throwContractError(const char* condition, const char* file, int line,
                        const std::string& message) {
  std::ostringstream where;
  where << condition << " failed at " << file << ':' << line;
  throw ContractError(message, where.str());
}
}  // namespace detail

}  // namespace coopdyn
