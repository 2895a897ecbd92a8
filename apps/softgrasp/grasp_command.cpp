#include "grasp_command.hpp"

#include <ostream>

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <fmt/ostream.h>

#include "cli.hpp"
#include "contact_command.hpp"
#include "softgrasp/io/scene_file.hpp"

namespace softgrasp::cli {
namespace {

std::string model_label(const grasp::ModelRequest& m) {
  if (m.model == grasp::ModelChoice::kSoftFinger) {
    return fmt::format("sfc (e_z = {:g} mm)", 1e3 * m.e_z);
  }
  return grasp::to_string(m.model);
}

void print_progress(void* context, const std::string& line) {
  fmt::print(*static_cast<std::ostream*>(context), "softgrasp grasp: {}\n", line);
}

std::string number_or_dash(const std::optional<double>& v, const char* format = "{:.4g}") {
  return v ? fmt::format(fmt::runtime(format), *v) : std::string("-");
}

}  // namespace

CLI::App* add_grasp_subcommand(CLI::App& app, GraspArgs& args) {
  CLI::App* cmd = app.add_subcommand(
      "grasp",
      "One grasp end to end: contacts, FEM contact patches and e_z, and the quality of each "
      "contact model (scene file: docs/scene.md)");
  cmd->add_option("scene", args.scene, "scene file (JSON)")->required();
  cmd->add_flag("--json", args.json, "print one JSON object");
  cmd->add_flag("--quiet", args.quiet, "no progress lines on stderr");
  return cmd;
}

int run_grasp(const GraspArgs& args, std::ostream& out, std::ostream& err) {
  const grasp::Scene scene = io::read_scene_file(args.scene);
  const grasp::GraspAnalysis a =
      grasp::analyze_grasp(scene, args.quiet ? nullptr : print_progress, &err);
  if (args.json) {
    out << grasp_analysis_to_json(scene, a).dump(2) << "\n";
  } else {
    fmt::print(out, "scene {}: hand {}, object {} ({})\n", scene.name, scene.hand.name(),
               scene.object.name(), scene.object.material());
    fmt::print(out, "\n{:<16} {:>7} {:>8} {:>8} {:>12} {:>10} {:>10} {:>8}\n", "contact link",
               "f_n (N)", "mu", "surface", "pad", "e_z (mm)", "a (mm)", "status");
    for (std::size_t i = 0; i < a.detection.contacts.size(); ++i) {
      const grasp::DetectedContact& c = a.detection.contacts[i];
      const auto& f = a.fem[i];
      const bool ok = f && f->solution.converged();
      fmt::print(out, "{:<16} {:>7.3g} {:>8.3g} {:>8} {:>12} {:>10} {:>10} {:>8}\n", c.link_name,
                 a.normal_forces[i], a.friction_coefficients[i], f ? f->surface : "-",
                 c.soft ? fmt::format("{} {:.0f}°", fem::to_string(c.pad_location), c.pad_angle)
                        : "rigid",
                 ok ? fmt::format("{:.3f}", 1e3 * f->solution.e_z) : "-",
                 ok ? fmt::format("{:.3f}", 1e3 * f->solution.contact_radius) : "-",
                 f ? fem::to_string(f->solution.status) : "-");
    }
    fmt::print(out, "\ntorque scale rho = {:.4g} mm ({})\n", 1e3 * a.torque_scale,
               a.torque_scale_source);
    fmt::print(out, "\n{:<22} {:>12} {:>12} {:>12} {:>12}\n", "model", "epsilon_l1", "volume_l1",
               "epsilon_linf", "volume_linf");
    for (const grasp::ModelEvaluation& e : a.evaluations) {
      if (!e.quality) {
        fmt::print(out, "{:<22} not computed: {}\n", model_label(e.request), e.reason);
        continue;
      }
      fmt::print(out, "{:<22} {:>12.5g} {:>12} {:>12.5g} {:>12}\n", model_label(e.request),
                 e.quality->l1.epsilon.epsilon, number_or_dash(e.quality->l1.volume.volume),
                 e.quality->linf.epsilon.epsilon, number_or_dash(e.quality->linf.volume.volume));
    }
    for (const std::string& w : a.warnings) fmt::print(out, "warning: {}\n", w);
  }
  return report_fem_nonconvergence("grasp", a, err);
}

int report_fem_nonconvergence(const char* command, const grasp::GraspAnalysis& a,
                              std::ostream& err) {
  for (std::size_t i = 0; i < a.fem.size(); ++i) {
    if (a.fem[i] && !a.fem[i]->solution.converged()) {
      fmt::print(err, "softgrasp: {}: FEM solve of contact {} ('{}') did not converge: {} "
                      "(residual {:.3g})\n",
                 command, i, a.detection.contacts[i].link_name,
                 fem::to_string(a.fem[i]->solution.status), a.fem[i]->solution.residual);
      return kExitNotConverged;
    }
  }
  return kExitOk;
}

}  // namespace softgrasp::cli
