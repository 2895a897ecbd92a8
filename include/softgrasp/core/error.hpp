#pragma once
/// @file
/// Error policy: invalid user input throws InvalidInput (a std::invalid_argument) with the message
/// "<where>: <what is wrong> (<values>); <hint>". Internal invariants use SOFTGRASP_CHECK, which is
/// always on and throws std::logic_error. Solver non-convergence is a status, never an exception.

#include <stdexcept>
#include <string>

namespace softgrasp {

/// Thrown for invalid user input. The message names the field and the offending value.
class InvalidInput : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

/// Throws InvalidInput("<field>: must be finite and >= 0<unit>, got <value>") unless value is
/// finite and non-negative; `unit` is e.g. " (a length in m)".
void require_finite_nonnegative(double value, const char* field, const char* unit = "");

namespace internal {
[[noreturn]] void fail_check(const char* condition, const char* file, int line,
                             const std::string& detail);
}  // namespace internal

}  // namespace softgrasp

/// Always-on internal invariant check (not for user input).
#define SOFTGRASP_CHECK(condition, detail)                                          \
  do {                                                                              \
    if (!(condition)) {                                                             \
      ::softgrasp::internal::fail_check(#condition, __FILE__, __LINE__, (detail)); \
    }                                                                               \
  } while (false)
