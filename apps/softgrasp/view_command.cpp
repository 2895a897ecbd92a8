#include "view_command.hpp"

#include <ostream>

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <fmt/ostream.h>

#include "cli.hpp"
#include "json_input.hpp"
#include "softgrasp/hand/dlr_hand.hpp"
#include "softgrasp/io/view_document.hpp"
#include "softgrasp/object/primitives.hpp"
#include "staged_files.hpp"
#include "web_bundle.hpp"

namespace softgrasp::cli {

CLI::App* add_view_subcommand(CLI::App& app, ViewArgs& args) {
  CLI::App* cmd = app.add_subcommand(
      "view", "Write a self-contained viewer page for a view document (from export-scene)");
  cmd->add_option("file", args.file, "view document (JSON, softgrasp.view version 1)")
      ->required();
  cmd->add_option("--html", args.html, "page to write (HTML)")->required();
  return cmd;
}

void write_static_page(const nlohmann::json& document, const std::string& option,
                       const std::string& path) {
  StagedFiles files;
  files.write_text(option, path, static_page(document));
  files.commit();
}

int run_view(const ViewArgs& args, std::ostream& out) {
  check_output_path("--html", args.html);
  const nlohmann::json doc = read_json_file(args.file);
  io::validate_view_document(doc, args.file);
  write_static_page(doc, "--html", args.html);
  fmt::print(out, "wrote {}{}\n", args.html,
             web_bundle_is_placeholder() ? " (placeholder viewer: web/dist was missing at build time)"
                                         : "");
  return kExitOk;
}

std::string paper_case_page(const grasp::PaperExperimentResult& r,
                            const grasp::LocationResult& loc) {
  const grasp::PaperExperimentOptions& o = r.options;
  hand::DlrHandOptions hand_options = o.hand;
  hand_options.pad = o.pad;
  hand_options.pad.material = {o.youngs_modulus, o.poissons_ratio};
  grasp::Scene scene(hand::make_dlr_two_finger_hand(hand_options),
                     object::Object::from_primitive(
                         "cube", object::Primitive::box(Vec3::Constant(o.cube_edge)), "plastic"));
  scene.name = fmt::format("paper experiment, {} pad location, {:g} N per pad",
                           fem::to_string(loc.location), o.table_force);
  scene.joints.dof_values = loc.dof_values;
  scene.object_pose = loc.cube_pose;
  scene.friction_coefficient = o.friction_coefficient;
  scene.grip.per_link = {{"f0_distal", o.table_force}, {"f1_distal", o.table_force}};
  scene.models = {{grasp::ModelChoice::kPoint, 0.0},
                  {grasp::ModelChoice::kSoftFingerFem, 0.0},
                  {grasp::ModelChoice::kFiniteArea, 0.0}};
  scene.torque_scale = r.torque_scale;
  scene.wrench_sets = o.wrench_sets;
  scene.compute_volumes = false;
  scene.max_hull_points = o.max_hull_points;
  scene.fem.model = o.material == grasp::PadMaterial::kNeoHookean ? fem::MaterialModel::kNeoHookean
                                                                  : fem::MaterialModel::kLinear;
  scene.fem.elements_across_contact = o.pad.elements_across_contact;
  scene.fem.max_iterations = o.max_iterations;
  scene.fem.load_steps = o.load_steps;
  const grasp::GraspAnalysis a = grasp::analyze_grasp(scene);
  return static_page(io::make_view_document(scene, a, {"softgrasp reproduce", "reproduce"}));
}

}  // namespace softgrasp::cli
