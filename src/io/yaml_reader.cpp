#include "yaml_reader.hpp"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstdlib>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "common/utf8.hpp"

namespace coopdyn::io {

YamlNode::YamlNode(YAML::Node node, std::string file, std::string path)
    : node_(std::move(node)), file_(std::move(file)), path_(std::move(path)) {}

namespace {

using coopdyn::detail::isValidUtf8;


[[noreturn]] void failAt(const std::string& file, const YAML::Mark& mark, const std::string& message) {
  throw InputError(InputLocation(file, mark.line >= 0 ? mark.line + 1 : 0, mark.line >= 0 ? mark.column + 1 : 0), message);
}

// Every map's keys plain scalars given once, every scalar UTF-8, nesting at most kMaxDepth.
void validateDocument(const YAML::Node& node, const std::string& file, int depth) {
  if (depth > YamlNode::kMaxDepth) failAt(file, node.Mark(), "nested deeper than " + std::to_string(YamlNode::kMaxDepth) + " levels");
  if (node.IsScalar() && !isValidUtf8(node.Scalar())) failAt(file, node.Mark(), "text that is not valid UTF-8");
  if (node.IsSequence()) {
    for (const auto& item : node) validateDocument(item, file, depth + 1);
  }
  if (!node.IsMap()) return;
  std::vector<std::pair<std::string, YAML::Mark>> seen;
  for (const auto& entry : node) {
    if (!entry.first.IsScalar()) failAt(file, entry.first.Mark(), "a field name must be a plain word, not a list or a map");
    const std::string key = entry.first.Scalar();
    if (!isValidUtf8(key)) failAt(file, entry.first.Mark(), "a field name that is not valid UTF-8");
    for (const auto& [other, mark] : seen) {
      if (other == key) {
        failAt(file, entry.first.Mark(), "field '" + key + "' is given twice (first on line " + std::to_string(mark.line + 1) + ")");
      }
    }
    seen.emplace_back(key, entry.first.Mark());
    validateDocument(entry.second, file, depth + 1);
  }
}

// yaml-cpp keeps every value as a node of some hundreds of bytes: bound their number before parsing.
void demandFewItems(const std::string& text, const std::string& source) {
  const auto items = static_cast<std::size_t>(std::count(text.begin(), text.end(), ',') +
                                              std::count(text.begin(), text.end(), '\n'));
  if (items > YamlNode::kMaxItems) {
    throw InputError(InputLocation(source), "holds " + std::to_string(items) + " lines and list entries, more than the " +
                                                std::to_string(YamlNode::kMaxItems) + " a scenario file may (refused before parsing)");
  }
}

}  // namespace

YamlNode YamlNode::loadFile(const std::string& file) {
  namespace fs = std::filesystem;
  std::error_code status_error;
  const fs::file_status status = fs::status(file, status_error);
  if (!fs::exists(status)) throw InputError(InputLocation(file), "file not found");
  if (fs::is_directory(status)) throw InputError(InputLocation(file), "is a folder, not a scenario file");
  if (!fs::is_regular_file(status)) throw InputError(InputLocation(file), "is not a regular file (a device or a pipe?)");
  const std::uintmax_t bytes = fs::file_size(file, status_error);
  if (status_error || bytes > kMaxFileBytes) {
    throw InputError(InputLocation(file), "is larger than " + std::to_string(kMaxFileBytes >> 20) +
                                              " MiB; a scenario file is a few kilobytes (refused before reading)");
  }
  std::ifstream in(file, std::ios::binary);
  std::string text(static_cast<std::size_t>(bytes), '\0');
  if (!in.read(text.data(), static_cast<std::streamsize>(bytes))) throw InputError(InputLocation(file), "cannot read the file");
  return loadString(text, file);
}

YamlNode YamlNode::loadString(const std::string& text, const std::string& source_name) {
  demandFewItems(text, source_name);
  try {
    YAML::Node root = YAML::Load(text);
    validateDocument(root, source_name, 0);
    return YamlNode(root, source_name, "");
  } catch (const YAML::ParserException& error) {
    throw InputError(InputLocation(source_name, error.mark.line + 1, error.mark.column + 1),
                     "YAML syntax error: " + error.msg);
  }
}

InputLocation YamlNode::location() const {
  const YAML::Mark mark = node_.Mark();
  const bool known = mark.line >= 0;
  return InputLocation(file_, known ? mark.line + 1 : 0, known ? mark.column + 1 : 0, path_.empty() ? "(top level)" : path_);
}

void YamlNode::fail(const std::string& message) const { throw InputError(location(), message); }

bool YamlNode::has(const std::string& key) const { return node_.IsMap() && node_[key].IsDefined() && !node_[key].IsNull(); }

std::string nearestKey(const std::string& key, std::initializer_list<const char*> allowed) {
  auto distance = [](const std::string& a, const std::string& b) {
    std::vector<std::size_t> row(b.size() + 1);
    for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
    for (std::size_t i = 1; i <= a.size(); ++i) {
      std::size_t diagonal = row[0];
      row[0] = i;
      for (std::size_t j = 1; j <= b.size(); ++j) {
        const std::size_t above = row[j];
        row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
        diagonal = above;
      }
    }
    return row[b.size()];
  };
  std::string best;
  std::size_t best_distance = std::max<std::size_t>(3, key.size() / 2) + 1;
  for (const char* candidate : allowed) {
    const std::size_t d = distance(key, candidate);
    if (d < best_distance) {
      best_distance = d;
      best = candidate;
    }
  }
  return best;
}

void YamlNode::allowKeys(std::initializer_list<const char*> allowed) const {
  if (!node_.IsMap()) fail("expected a map of fields");
  for (const auto& entry : node_) {
    const std::string key = entry.first.as<std::string>();
    if (std::none_of(allowed.begin(), allowed.end(), [&](const char* a) { return key == a; })) {
      const std::string suggestion = nearestKey(key, allowed);
      std::string known;
      for (const char* a : allowed) known += (known.empty() ? "" : ", ") + std::string(a);
      const YAML::Mark mark = entry.first.Mark();
      throw InputError(InputLocation(file_, mark.line + 1, mark.column + 1, path_.empty() ? key : path_ + "." + key),
                       "unknown field '" + key + "'" +
                           (suggestion.empty() ? "" : "; did you mean '" + suggestion + "'?") + " (fields here: " + known + ")");
    }
  }
}

YamlNode YamlNode::operator[](const std::string& key) const {
  if (!node_.IsMap()) fail("expected a map with the field '" + key + "'");
  if (!has(key)) fail("missing required field '" + key + "'");
  return YamlNode(node_[key], file_, path_.empty() ? key : path_ + "." + key);
}

std::optional<YamlNode> YamlNode::optional(const std::string& key) const {
  if (!has(key)) return std::nullopt;
  return (*this)[key];
}

std::size_t YamlNode::size() const {
  if (!node_.IsSequence()) fail("expected a list");
  return node_.size();
}

YamlNode YamlNode::at(std::size_t index) const {
  if (!node_.IsSequence() || index >= node_.size()) fail("expected a list with an entry " + std::to_string(index));
  return YamlNode(node_[index], file_, path_ + "[" + std::to_string(index) + "]");
}

std::vector<YamlNode> YamlNode::items() const {
  std::vector<YamlNode> out;
  for (std::size_t i = 0; i < size(); ++i) out.push_back(at(i));
  return out;
}

double YamlNode::asDouble() const {
  if (!node_.IsScalar()) fail("expected a number");
  const std::string text = node_.Scalar();
  std::string lower;
  for (char c : text) lower += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (lower == ".nan" || lower == ".inf" || lower == "-.inf" || lower == "+.inf") {
    fail("expected a finite number, got '" + text + "'");
  }
  const std::optional<double> value = parseNumber(text);
  if (!value) fail("expected a number, got '" + text + "'");
  if (!std::isfinite(*value)) fail("expected a finite number, got '" + text + "'");
  return *value;
}

double YamlNode::asPositive(bool allow_zero) const {
  const double value = asDouble();
  if (allow_zero ? !(value >= 0) : !(value > 0)) {
    std::ostringstream out;
    out << "expected a " << (allow_zero ? "non-negative" : "positive") << " number, got " << value;
    fail(out.str());
  }
  return value;
}

double YamlNode::asAtMost(double value, double max, const char* unit) const {
  if (!(std::abs(value) <= max)) {
    std::ostringstream out;
    out.precision(10);  // 1000001 kg past 1e6 kg must not read as 1e+06
    out << value << " " << unit << " is beyond what coopdyn takes (at most " << max << " " << unit << "): check the units";
    fail(out.str());
  }
  return value;
}

int YamlNode::asInt() const {
  const double value = asDouble();
  if (value != std::floor(value) || std::abs(value) > 1e9) fail("expected a whole number");
  return static_cast<int>(value);
}

std::uint64_t YamlNode::asUnsigned64() const {
  const std::string text = asString();
  const bool digits = !text.empty() && text.size() <= 20 && std::all_of(text.begin(), text.end(), [](char c) { return c >= '0' && c <= '9'; });
  errno = 0;
  char* end = nullptr;
  const unsigned long long value = digits ? std::strtoull(text.c_str(), &end, 10) : 0;
  if (!digits || errno == ERANGE || end != text.c_str() + text.size()) {
    fail("expected a whole number from 0 to 18446744073709551615, got '" + text + "'");
  }
  return static_cast<std::uint64_t>(value);
}

bool YamlNode::asBool() const {
  const std::string text = asString();
  if (text == "true" || text == "yes") return true;
  if (text == "false" || text == "no") return false;
  fail("expected true or false, got '" + text + "'");
}

std::string YamlNode::asString() const {
  if (!node_.IsScalar()) fail("expected a single value");
  return node_.Scalar();
}

namespace {

// The name as it can be shown on one line: control characters as \xNN.
std::string printable(const std::string& name) {
  std::string out;
  for (const char c : name) {
    const auto u = static_cast<unsigned char>(c);
    if (u < 0x20 || u == 0x7F) {
      static const char* kHex = "0123456789abcdef";
      out += std::string("\\x") + kHex[u >> 4] + kHex[u & 15];
    } else {
      out += c;
    }
  }
  return out;
}

}  // namespace

std::string YamlNode::asName() const {
  const std::string name = asString();
  if (name.empty() || name.size() > 64) fail("a name must have 1 to 64 characters, got " + std::to_string(name.size()));
  for (const char c : name) {
    const auto u = static_cast<unsigned char>(c);
    if (u < 0x20 || u == 0x7F || c == '/' || c == '\\' || c == ',' || c == '"' || c == '\'') {
      fail("a name must not hold control characters, '/', '\\', ',' or quotes (it names files and CSV columns): '" + printable(name) + "'");
    }
  }
  if (name.front() == '.') fail("a name must not start with '.' (it names files): '" + printable(name) + "'");
  return name;
}

Eigen::VectorXd YamlNode::asVector(int expected_size) const {
  if (!node_.IsSequence()) fail("expected a list of numbers");
  if (expected_size >= 0 && static_cast<int>(node_.size()) != expected_size) {
    fail(expectedGot("number of values", expected_size, static_cast<long>(node_.size())));
  }
  Eigen::VectorXd out(static_cast<Eigen::Index>(node_.size()));
  for (std::size_t i = 0; i < node_.size(); ++i) out[static_cast<Eigen::Index>(i)] = at(i).asDouble();
  return out;
}

Eigen::Matrix3d YamlNode::asMatrix3() const {
  if (!node_.IsSequence() || node_.size() != 3) fail("expected a 3 × 3 matrix as three rows of three numbers");
  Eigen::Matrix3d M;
  for (std::size_t r = 0; r < 3; ++r) M.row(static_cast<Eigen::Index>(r)) = at(r).asVector(3).transpose();
  return M;
}

std::vector<int> YamlNode::asIntList() const {
  std::vector<int> out;
  for (const auto& item : items()) out.push_back(item.asInt());
  return out;
}

}  // namespace coopdyn::io
