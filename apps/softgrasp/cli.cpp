#include "cli.hpp"

#include <cerrno>
#include <cstring>
#include <iostream>
#include <stdexcept>
#include <string>

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <fmt/ostream.h>

#include "contact_command.hpp"
#include "export_scene_command.hpp"
#include "grasp_command.hpp"
#include "quality_command.hpp"
#include "reproduce_command.hpp"
#include "thumb_command.hpp"
#include "serve_command.hpp"
#include "view_command.hpp"
#include "softgrasp/core/error.hpp"

namespace softgrasp::cli {
namespace {

struct QualityArgs {
  std::string file;
  int cone_edges = kDefaultConeEdges;
  int ellipsoid_points = kDefaultEllipsoidPoints;
  std::string pattern = "even";
  std::string linearization = "inscribed";
  std::int64_t max_hull_points = VolumeOptions{}.max_hull_points;
  bool json = false;
};

int run_quality(const QualityArgs& args, std::ostream& out) {
  const Grasp grasp = read_grasp_file(args.file);
  QualityOptions options;
  options.wrench_sets.cone_edges = args.cone_edges;
  options.wrench_sets.ellipsoid_points = args.ellipsoid_points;
  options.wrench_sets.ellipsoid_pattern =
      args.pattern == "graspit20" ? EllipsoidPattern::kGraspIt20 : EllipsoidPattern::kEven;
  options.wrench_sets.linearization = args.linearization == "circumscribed"
                                          ? Linearization::kCircumscribed
                                          : Linearization::kInscribed;
  options.volume.max_hull_points = args.max_hull_points;
  const GraspQuality q = compute_grasp_quality(grasp, options);
  if (args.json) {
    out << quality_to_json(q, grasp, options).dump(2) << "\n";
  } else {
    print_quality_table(out, q, grasp, options);
  }
  return kExitOk;
}

}  // namespace

int run(int argc, const char* const* argv, std::ostream& out, std::ostream& err) {
  CLI::App app{"softgrasp: grasp analysis with deformable fingers", "softgrasp"};
  app.set_version_flag("--version", std::string("softgrasp ") + SOFTGRASP_VERSION);
  app.require_subcommand(1);

  QualityArgs quality;
  CLI::App* quality_cmd = app.add_subcommand(
      "quality", "Grasp quality (epsilon, volume; L1 and Linf) of contacts given in a JSON file");
  quality_cmd->add_option("file", quality.file, "contacts file (JSON, metres; docs/cli.md)")
      ->required();
  quality_cmd->add_option("--cone-edges", quality.cone_edges, "friction cone edges m")
      ->check(CLI::Range(3, 4096))
      ->capture_default_str();
  CLI::Option* points_option = quality_cmd->add_option("--ellipsoid-points", quality.ellipsoid_points,
                          "soft-finger ellipsoid points k (20 with --ellipsoid-pattern graspit20)")
      ->check(CLI::Range(5, 4096))
      ->capture_default_str();
  quality_cmd->add_option("--ellipsoid-pattern", quality.pattern, "even | graspit20")
      ->check(CLI::IsMember({"even", "graspit20"}))
      ->capture_default_str();
  quality_cmd->add_option("--linearization", quality.linearization, "inscribed | circumscribed")
      ->check(CLI::IsMember({"inscribed", "circumscribed"}))
      ->capture_default_str();
  quality_cmd->add_option("--max-hull-points", quality.max_hull_points,
                          "largest point set for one volume hull (L-infinity volume beyond it: "
                          "null with the reason)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  quality_cmd->add_flag("--json", quality.json, "print one JSON object");

  ContactArgs contact;
  CLI::App* contact_cmd = add_contact_subcommand(app, contact);

  GraspArgs grasp;
  CLI::App* grasp_cmd = add_grasp_subcommand(app, grasp);

  ReproduceArgs reproduce;
  CLI::App* reproduce_cmd = add_reproduce_subcommand(app, reproduce);

  ThumbArgs thumb;
  CLI::App* thumb_cmd = add_thumb_subcommand(app, thumb);

  ExportSceneArgs export_scene;
  CLI::App* export_scene_cmd = add_export_scene_subcommand(app, export_scene);
  ViewArgs view;
  CLI::App* view_cmd = add_view_subcommand(app, view);
  ServeArgs serve;
  CLI::App* serve_cmd = add_serve_subcommand(app, serve);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) {
      // --help or --version
      return app.exit(e, out, err);
    }
    fmt::print(err, "softgrasp: {} (see softgrasp --help)\n", e.what());
    return kExitInvalidInput;
  }
  try {
    if (*quality_cmd) {
      if (quality.pattern == "graspit20" && points_option->count() == 0) {
        quality.ellipsoid_points = 20;
      }
      return run_quality(quality, out);
    }
    if (*contact_cmd) return run_contact(contact, out, err);
    if (*grasp_cmd) return run_grasp(grasp, out, err);
    if (*reproduce_cmd) return run_reproduce(reproduce, out, err);
    if (*thumb_cmd) return run_thumb(thumb, out, err);
    if (*export_scene_cmd) return run_export_scene(export_scene, out, err);
    if (*view_cmd) return run_view(view, out);
    if (*serve_cmd) return run_serve(serve, out, err);
  } catch (const InvalidInput& e) {
    fmt::print(err, "softgrasp: {}\n", e.what());
    return kExitInvalidInput;
  } catch (const std::exception& e) {
    fmt::print(err, "softgrasp: internal error: {}\n", e.what());
    return kExitInternal;
  }
  return kExitInternal;
}

int run(int argc, char** argv) {
  const int status = run(argc, argv, std::cout, std::cerr);
  // a report that never reached its reader is a failure (e.g. `> /dev/full` exited 0)
  errno = 0;
  std::cout.flush();
  if (!std::cout) {
    fmt::print(std::cerr, "softgrasp: cannot write to standard output ({})\n",
               errno != 0 ? std::strerror(errno) : "write error");
    return status == kExitOk ? kExitInvalidInput : status;
  }
  return status;
}

}  // namespace softgrasp::cli
