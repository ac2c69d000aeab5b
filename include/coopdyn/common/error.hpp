// Errors and checks, in three tiers (docs/conventions.md):
//   COOPDYN_ASSERT  internal invariant; compiled out with NDEBUG, never user-facing.
//   COOPDYN_DEMAND  always-on precondition of a library call; throws ContractError.
//   InputError      something a user wrote (file, field, value) is wrong; says where and why.
//   NumericalError  a well-formed problem cannot be solved as posed (a singular grasp or arm);
//   InfeasibleError, one kind of it: the physics forbids the request (a lift that cannot be done,
//                   a load no torque within the limits can carry), and the message says which
//                   limit or contact fails and by how much.
#pragma once

#include <cassert>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>

namespace coopdyn {

/// A library function was called in a way its contract forbids (wrong sizes, a model that
/// does not support the request). Programming error of the caller.
class ContractError : public std::logic_error {
 public:
  using std::logic_error::logic_error;
  /// what() without where in coopdyn's sources it was demanded: for a user's eyes.
  ContractError(const std::string& message, const std::string& where) : std::logic_error(message + " [" + where + "]"), message_(message) {}
  std::string message() const { return message_.empty() ? std::string(what()) : message_; }

 private:
  std::string message_;
};

/// Where in a user's input a problem is. Empty fields are unknown and left out of the message.
struct InputLocation {
  InputLocation() = default;
  explicit InputLocation(std::string file_path, int line_number = 0, int column_number = 0,
                         std::string field_path = {})
      : file(std::move(file_path)), line(line_number), column(column_number), field(std::move(field_path)) {}

  std::string file;   ///< path as the user gave it
  int line = 0;       ///< 1-based; 0 when unknown
  int column = 0;     ///< 1-based; 0 when unknown
  std::string field;  ///< dotted path of the field, e.g. "robots[1].base.rpy_deg"
};

/// A user's input is wrong. what() is one line: "file:line:col: field: message".
class InputError : public std::runtime_error {
 public:
  InputError(InputLocation location, const std::string& message);
  explicit InputError(const std::string& message) : InputError(InputLocation{}, message) {}

  const InputLocation& location() const { return location_; }
  const std::string& message() const { return message_; }

 private:
  InputLocation location_;
  std::string message_;
};

/// A numerical problem cannot be solved as posed (singular grasp, unreachable pose, infeasible
/// limits). The message says which element is responsible.
class NumericalError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A physically infeasible request: well posed, but no forces within the limits realise it.
class InfeasibleError : public NumericalError {
 public:
  using NumericalError::NumericalError;
};

namespace detail {
[[noreturn]] void throwContractError(const char* condition, const char* file, int line,
                                     const std::string& message);
}  // namespace detail

/// The whole of `text` as a number (std::stod), or nothing when any of it is not part of one.
std::optional<double> parseNumber(const std::string& text);

/// "expected N, got M" in the project's wording.
std::string expectedGot(const std::string& what, long expected, long got);

/// A number for a message: `decimals` digits after the point, or with decimals < 0 the
/// shortest form with 5 significant digits; from 10¹² in magnitude in scientific notation.
std::string formatNumber(double value, int decimals = -1);

}  // namespace coopdyn

#define COOPDYN_ASSERT(condition) assert(condition)

#define COOPDYN_DEMAND(condition, message)                                              \
  do {                                                                                  \
    if (!(condition)) {                                                                 \
      ::coopdyn::detail::throwContractError(#condition, __FILE__, __LINE__, (message)); \
    }                                                                                   \
  } while (false)
