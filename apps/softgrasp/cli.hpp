#pragma once
/// @file
/// The softgrasp command line. Exit status: 0 success, 2 invalid input (one line on stderr
/// naming the file, field and value), 1 internal error.

#include <iosfwd>

namespace softgrasp::cli {

inline constexpr int kExitOk = 0;
inline constexpr int kExitInternal = 1;
inline constexpr int kExitInvalidInput = 2;

/// Runs the CLI with the given streams (tests call this in-process).
int run(int argc, const char* const* argv, std::ostream& out, std::ostream& err);
/// Runs the CLI on std::cout / std::cerr.
int run(int argc, char** argv);

}  // namespace softgrasp::cli
