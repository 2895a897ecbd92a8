#pragma once
/// @file
/// Parsing of command-line option values shared by the CLI commands. Each rejection throws
/// InvalidInput("<option>: <what is wrong>, got \"<text>\"").

#include <string>
#include <vector>

namespace softgrasp::cli {

[[noreturn]] void reject(const std::string& option, const std::string& what);

/// A finite number; `unit` is appended to the message (e.g. " (N)").
double parse_number(const std::string& option, const std::string& text, const char* unit = "");
/// A finite number > 0.
double parse_positive(const std::string& option, const std::string& text, const char* unit = "");
/// An integer in [lo, hi].
int parse_count(const std::string& option, const std::string& text, int lo, int hi);
/// "F0:F1:N" for `option`: N forces (N) evenly spaced from F0 to F1, both ends included (the last
/// is F1 exactly), 0 < F0 ≤ F1, N in [1, max_forces].
std::vector<double> parse_force_range(const std::string& option, const std::string& text,
                                      int max_forces);

}  // namespace softgrasp::cli
