#include "softgrasp/core/error.hpp"

#include <fmt/format.h>

#include <cmath>

namespace softgrasp {

void require_finite_nonnegative(double value, const char* field, const char* unit) {
  if (!std::isfinite(value) || value < 0.0) {
    throw InvalidInput(fmt::format("{}: must be finite and >= 0{}, got {}", field, unit, value));
  }
}

}  // namespace softgrasp

namespace softgrasp::internal {

void fail_check(const char* condition, const char* file, int line, const std::string& detail) {
  throw std::logic_error(
      fmt::format("softgrasp internal error at {}:{}: check '{}' failed: {}", file, line,
                  condition, detail));
}

}  // namespace softgrasp::internal
