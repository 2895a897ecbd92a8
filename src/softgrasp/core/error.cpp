#include "softgrasp/core/error.hpp"

#include <fmt/format.h>

namespace softgrasp::internal {

void fail_check(const char* condition, const char* file, int line, const std::string& detail) {
  throw std::logic_error(
      fmt::format("softgrasp internal error at {}:{}: check '{}' failed: {}", file, line,
                  condition, detail));
}

}  // namespace softgrasp::internal
