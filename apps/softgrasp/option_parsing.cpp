#include "option_parsing.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>

#include <fmt/format.h>

#include "softgrasp/core/error.hpp"
#include "softgrasp/fem/contact/force_sweep.hpp"

namespace softgrasp::cli {

void reject(const std::string& option, const std::string& what) {
  throw InvalidInput(option + ": " + what);
}

double parse_number(const std::string& option, const std::string& text, const char* unit) {
  const char* begin = text.c_str();
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(begin, &end);
  if (text.empty() || end != begin + text.size() || errno == ERANGE || !std::isfinite(v)) {
    reject(option, fmt::format("must be a finite number{}, got \"{}\"", unit, text));
  }
  return v;
}

double parse_positive(const std::string& option, const std::string& text, const char* unit) {
  const double v = parse_number(option, text, unit);
  if (!(v > 0.0)) reject(option, fmt::format("must be > 0{}, got {}", unit, text));
  return v;
}

int parse_count(const std::string& option, const std::string& text, int lo, int hi) {
  const char* begin = text.c_str();
  char* end = nullptr;
  errno = 0;
  const long v = std::strtol(begin, &end, 10);
  if (text.empty() || end != begin + text.size() || errno == ERANGE || v < lo || v > hi) {
    reject(option, fmt::format("must be an integer in [{}, {}], got \"{}\"", lo, hi, text));
  }
  return static_cast<int>(v);
}

std::vector<double> parse_force_range(const std::string& option, const std::string& text,
                                      int max_forces) {
  const auto bad = [&](const std::string& why) {
    reject(option, fmt::format("must be F0:F1:N with 0 < F0 <= F1 (N) and N in [1, {}] forces "
                               "({}), got \"{}\"",
                               max_forces, why, text));
  };
  const auto first = text.find(':');
  const auto second = first == std::string::npos ? first : text.find(':', first + 1);
  if (second == std::string::npos || text.find(':', second + 1) != std::string::npos) {
    bad("need three fields separated by ':'");
  }
  double f0 = 0.0;
  double f1 = 0.0;
  int n = 0;
  try {
    f0 = parse_number(option, text.substr(0, first));
    f1 = parse_number(option, text.substr(first + 1, second - first - 1));
    n = parse_count(option, text.substr(second + 1), 1, max_forces);
  } catch (const InvalidInput&) {
    bad("a field is not a number");
  }
  if (!(f0 > 0.0)) bad("F0 must be > 0");
  if (!(f1 >= f0)) bad("F1 must be >= F0");
  if (n == 1 && f1 != f0) bad("N = 1 needs F0 = F1");
  if (n > 1 && f1 == f0) bad("F0 = F1 needs N = 1");
  std::vector<double> forces = fem::evenly_spaced_forces(f0, f1, n);
  forces.back() = f1;
  return forces;
}

}  // namespace softgrasp::cli
