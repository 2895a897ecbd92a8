#pragma once
// Runs the softgrasp CLI in-process with captured streams (for the tests/cli suites).

#include <sstream>
#include <string>
#include <vector>

#include "cli.hpp"

namespace softgrasp::testing {

struct CliOutcome {
  int status = 0;
  std::string out;
  std::string err;
};

/// softgrasp ARGS... through softgrasp::cli::run; stdout and stderr are captured.
inline CliOutcome run_cli(std::vector<std::string> args) {
  args.insert(args.begin(), "softgrasp");
  std::vector<const char*> argv;
  for (const auto& a : args) argv.push_back(a.c_str());
  std::ostringstream out;
  std::ostringstream err;
  const int status = cli::run(static_cast<int>(argv.size()), argv.data(), out, err);
  return {status, out.str(), err.str()};
}

}  // namespace softgrasp::testing
