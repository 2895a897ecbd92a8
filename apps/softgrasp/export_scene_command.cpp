#include "export_scene_command.hpp"

#include <ostream>

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <fmt/ostream.h>

#include "cli.hpp"
#include "contact_command.hpp"
#include "grasp_command.hpp"
#include "softgrasp/core/error.hpp"
#include "softgrasp/grasp/grip_sweep.hpp"
#include "softgrasp/io/scene_file.hpp"
#include "softgrasp/io/view_document.hpp"
#include "staged_files.hpp"

namespace softgrasp::cli {
namespace {

void print_progress(void* context, const std::string& line) {
  fmt::print(*static_cast<std::ostream*>(context), "softgrasp export-scene: {}\n", line);
}

}  // namespace

CLI::App* add_export_scene_subcommand(CLI::App& app, ExportSceneArgs& args) {
  CLI::App* cmd = app.add_subcommand(
      "export-scene",
      "Analyse a scene and write the view document the browser viewer reads (docs/viewer.md)");
  cmd->add_option("scene", args.scene,
                  "scene file (JSON, docs/scene.md); default: the built-in DLR-style cube grasp");
  cmd->add_option("--out", args.out, "view document to write (JSON)")->required();
  cmd->add_option("--sweep", args.sweep,
                  "also re-evaluate the grasp at N grip totals from 0.1 to 2.5 times the scene's "
                  "(2..20; 0: none)")
      ->capture_default_str();
  cmd->add_flag("--quiet", args.quiet, "no progress lines on stderr");
  return cmd;
}

int run_export_scene(const ExportSceneArgs& args, std::ostream& out, std::ostream& err) {
  check_output_path("--out", args.out);
  const grasp::Scene scene = args.scene.empty() ? io::builtin_view_scene()
                                                : io::read_scene_file(args.scene);
  std::vector<double> totals;
  if (args.sweep != 0) {
    // the option's own message first (the library's names its argument, "count")
    if (args.sweep < 2 || args.sweep > grasp::kMaxGripSweepPoints) {
      throw InvalidInput(fmt::format("--sweep: must be in [2, {}], got {}",
                                     grasp::kMaxGripSweepPoints, args.sweep));
    }
    totals = grasp::grip_sweep_totals(grasp::grip_total(scene.grip), args.sweep);
  }
  grasp::AnalysisProgress progress = args.quiet ? nullptr : print_progress;
  const grasp::GraspAnalysis a = grasp::analyze_grasp(scene, progress, &err);
  grasp::GripSweep sweep;
  if (!totals.empty()) sweep = grasp::compute_grip_sweep(scene, a, totals, progress, &err);
  const io::ViewSource source{args.scene.empty() ? "built-in" : args.scene, "export-scene"};
  const nlohmann::json doc =
      io::make_view_document(scene, a, source, totals.empty() ? nullptr : &sweep);
  const std::string text = doc.dump() + "\n";
  StagedFiles files;
  files.write_text("--out", args.out, text);
  files.commit();
  fmt::print(out, "wrote {} ({:.0f} kB): scene '{}', {} contacts, {} models{}\n", args.out,
             static_cast<double>(text.size()) / 1024.0, scene.name, a.detection.contacts.size(),
             a.evaluations.size(), totals.empty() ? "" : fmt::format(", sweep of {}", totals.size()));
  return report_fem_nonconvergence("export-scene", a, err);
}

}  // namespace softgrasp::cli
