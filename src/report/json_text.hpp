// Inside the report layer: JSON text for the report's large arrays of numbers, at 6 significant
// digits. nlohmann-json (which the summaries use) writes every double at full precision, which
// would triple the size of a report; this writer does only what the scene and the tables need.
#pragma once

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "coopdyn/common/error.hpp"

namespace coopdyn::report::detail {

/// A number at 3 significant digits, for names ("0.571").
inline std::string formatShort(double x) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.3g", x);
  return buffer;
}

class JsonWriter {
 public:
  JsonWriter& beginObject() { return open('{'); }
  JsonWriter& endObject() { return close('}'); }
  JsonWriter& beginArray() { return open('['); }
  JsonWriter& endArray() { return close(']'); }
  JsonWriter& key(const std::string& name) {
    separate();
    quoted(name);
    text_ += ':';
    after_key_ = true;
    return *this;
  }
  JsonWriter& string(const std::string& value) {
    separate();
    quoted(value);
    return *this;
  }
  JsonWriter& boolean(bool value) {
    separate();
    text_ += value ? "true" : "false";
    return *this;
  }
  /// A finite number; NumericalError otherwise (JSON has no NaN, and a report never shows one).
  JsonWriter& number(double x) {
    separate();
    append(x);
    return *this;
  }
  JsonWriter& numbers(const std::vector<double>& values) {
    separate();
    text_ += '[';
    for (std::size_t k = 0; k < values.size(); ++k) {
      if (k) text_ += ',';
      append(values[k]);
    }
    text_ += ']';
    return *this;
  }
  JsonWriter& integers(const std::vector<int>& values) {
    separate();
    text_ += '[';
    for (std::size_t k = 0; k < values.size(); ++k) {
      if (k) text_ += ',';
      text_ += std::to_string(values[k]);
    }
    text_ += ']';
    return *this;
  }
  /// JSON text written elsewhere (a run's summary), inserted as a value.
  JsonWriter& raw(const std::string& json) {
    separate();
    text_ += json;
    return *this;
  }
  const std::string& text() const { return text_; }

 private:
  JsonWriter& open(char bracket) {
    separate();
    text_ += bracket;
    first_ = true;
    return *this;
  }
  JsonWriter& close(char bracket) {
    text_ += bracket;
    first_ = false;
    return *this;
  }
  // A comma before every element but the first of its container, none after a key.
  void separate() {
    if (after_key_) {
      after_key_ = false;
    } else if (!first_ && !text_.empty()) {
      text_ += ',';
    }
    first_ = false;
  }
  void append(double x) {
    if (!std::isfinite(x)) throw NumericalError("the report would hold a non-finite value; nothing was written");
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.6g", x == 0 ? 0.0 : x);
    text_ += buffer;
  }
  void quoted(const std::string& s) {
    text_ += '"';
    for (const char c : s) {
      switch (c) {
        case '"': text_ += "\\\""; break;
        case '\\': text_ += "\\\\"; break;
        case '\n': text_ += "\\n"; break;
        case '\r': text_ += "\\r"; break;
        case '\t': text_ += "\\t"; break;
        case '<': text_ += "\\u003c"; break;  // never "</script>" inside the page's data block
        default:
          if (static_cast<unsigned char>(c) < 0x20) {
            char buffer[8];
            std::snprintf(buffer, sizeof buffer, "\\u%04x", c);
            text_ += buffer;
          } else {
            text_ += c;
          }
      }
    }
    text_ += '"';
  }

  std::string text_;
  bool first_ = true;
  bool after_key_ = false;
};

}  // namespace coopdyn::report::detail
