// Reading YAML with the position of every value at hand: each YamlNode knows its file, its line
// and column, and its dotted field path, so every error it raises says where the user must look.
#pragma once

#include <cstdint>
#include <initializer_list>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <yaml-cpp/yaml.h>

#include "coopdyn/common/error.hpp"

namespace coopdyn::io {

class YamlNode {
 public:
  static constexpr std::uintmax_t kMaxFileBytes = 16u << 20;  ///< 16 MiB: a scenario is a few kB
  /// Lines plus list entries: yaml-cpp takes some hundreds of bytes per value (10⁶: ~0.6 GB, seconds).
  static constexpr std::size_t kMaxItems = 1000000;
  static constexpr int kMaxDepth = 64;
  YamlNode(YAML::Node node, std::string file, std::string path);

  /// Parses a whole file; syntax errors become InputError with the line. Refused before parsing: a
  /// missing file, a folder, a device or pipe, a file over kMaxFileBytes. Refused after: a field name
  /// that is not a plain scalar, a field given twice, text that is not UTF-8, nesting deeper than
  /// kMaxDepth.
  static YamlNode loadFile(const std::string& file);
  static YamlNode loadString(const std::string& text, const std::string& source_name);

  const std::string& path() const { return path_; }
  const std::string& file() const { return file_; }
  InputLocation location() const;
  [[noreturn]] void fail(const std::string& message) const;

  bool isMap() const { return node_.IsMap(); }
  bool isSequence() const { return node_.IsSequence(); }
  bool isScalar() const { return node_.IsScalar(); }
  bool has(const std::string& key) const;
  /// Throws for any key outside `allowed`, suggesting the nearest allowed one.
  void allowKeys(std::initializer_list<const char*> allowed) const;
  /// The value of a required key (throws "missing required field").
  YamlNode operator[](const std::string& key) const;
  std::optional<YamlNode> optional(const std::string& key) const;
  std::size_t size() const;
  YamlNode at(std::size_t index) const;
  std::vector<YamlNode> items() const;

  double asDouble() const;
  /// A finite number > 0 (or ≥ 0 with allow_zero).
  double asPositive(bool allow_zero = false) const;
  /// A value whose magnitude is at most `max` (of `unit`): beyond it lies a slip of units, refused
  /// as such ("… is beyond what coopdyn takes (at most 1000 m/s²): check the units").
  double asAtMost(double value, double max, const char* unit) const;
  int asInt() const;
  /// A whole number 0 … 2⁶⁴ − 1, read from its digits (a double would round the large ones).
  std::uint64_t asUnsigned64() const;
  bool asBool() const;
  std::string asString() const;
  /// A name that goes into file names and CSV headers: 1 to 64 characters, none of them a control
  /// character, a path separator, a comma or a quote, and not starting with a dot.
  std::string asName() const;
  /// A sequence of exactly `expected_size` numbers (any size with -1).
  Eigen::VectorXd asVector(int expected_size = -1) const;
  Eigen::Vector3d asVector3() const { return asVector(3); }
  Eigen::Matrix3d asMatrix3() const;
  std::vector<int> asIntList() const;

 private:
  YAML::Node node_;
  std::string file_;
  std::string path_;
};

/// The allowed key nearest to `key` by edit distance, or empty when none is close.
std::string nearestKey(const std::string& key, std::initializer_list<const char*> allowed);

}  // namespace coopdyn::io
