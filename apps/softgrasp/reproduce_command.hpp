#pragma once
/// @file
/// `softgrasp reproduce --out DIR`: the paper's experiment (cube between two soft fingerpads at
/// flat / intermediate / round locations; Table I, Figs. 3, 5, 6) written as report.json,
/// report.md, CSV tables and SVG plots (docs/cli.md).

#include <iosfwd>
#include <string>

namespace CLI {
class App;
}

namespace softgrasp::cli {

/// The raw option strings of `softgrasp reproduce` (validated by run_reproduce).
struct ReproduceArgs {
  std::string out;
  std::string forces = "0.5:25:50";
  std::string force = "5";
  std::string cube_edge = "0.05";
  std::string mu = "1";
  std::string material = "linear";
  std::string resolution = "5";
  std::string max_iterations;
  /// GraspIt! models folder for the grid's second pad (models/robots/DLR/iv/link3.iv); empty:
  /// the shared folder beside the repository, left out of the grid (said so) when missing there.
  std::string graspit_models;
  bool quiet = false;
};

/// Registers the `reproduce` subcommand on `app`, storing the option strings in `args`.
CLI::App* add_reproduce_subcommand(CLI::App& app, ReproduceArgs& args);

/// Runs the experiment and writes DIR. Returns 0, or 3 (after one line on `err`) when a Table I
/// solve did not converge (the files are still written, with the status).
/// @throws InvalidInput (exit 2) naming the option and value, before any solve.
int run_reproduce(const ReproduceArgs& args, std::ostream& out, std::ostream& err);

}  // namespace softgrasp::cli
