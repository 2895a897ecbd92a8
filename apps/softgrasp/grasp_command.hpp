#pragma once
/// @file
/// `softgrasp grasp SCENE [--json]`: one grasp end to end — contacts, the FEM patch and e_z of each
/// soft contact, and the grasp quality of every requested contact model (docs/cli.md,
/// docs/scene.md).

#include <iosfwd>
#include <string>

#include "softgrasp/grasp/grasp_analysis.hpp"
#include "softgrasp/io/grasp_report.hpp"

namespace CLI {
class App;
}

namespace softgrasp::cli {

struct GraspArgs {
  std::string scene;
  bool json = false;
  bool quiet = false;
};

/// Registers the `grasp` subcommand on `app`.
CLI::App* add_grasp_subcommand(CLI::App& app, GraspArgs& args);

// The --json report is softgrasp_io's (io/grasp_report.hpp).
using io::grasp_analysis_to_json;

/// Reads the scene, runs the pipeline and prints the report. Returns 0, or 3 (after one line on
/// `err`) when a FEM solve did not converge (the report is still printed, with the status).
/// @throws InvalidInput (exit 2) for a bad scene.
int run_grasp(const GraspArgs& args, std::ostream& out, std::ostream& err);

/// kExitNotConverged after one line on `err` ("softgrasp: COMMAND: FEM solve of contact i ('link')
/// did not converge: status (residual r)") for the first non-converged pad solve; else kExitOk.
int report_fem_nonconvergence(const char* command, const grasp::GraspAnalysis& a,
                              std::ostream& err);

}  // namespace softgrasp::cli
