#include "reproduce_human.hpp"

#include <filesystem>
#include <optional>
#include <ostream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "softgrasp/core/error.hpp"
#include "softgrasp/grasp/human_pinch.hpp"
#include "thumb_command.hpp"

namespace softgrasp::cli {

void add_human_thumb_section(nlohmann::json& report, std::string& md, const ReportWriter& write,
                             std::ostream* err) {
  const std::string data_path = SOFTGRASP_HUMAN_DATA;  // the repository's data file
  std::optional<HumanFingerpadData> data;
  std::string data_note;
  if (std::filesystem::exists(data_path)) {
    try {
      data = io::read_human_fingerpad(data_path);
    } catch (const InvalidInput& e) {
      data_note = e.what();
    }
  } else {
    data_note = "the data file " + data_path + " is missing";
  }
  md += "\n## Human thumb (issue 7)\n\n";
  std::optional<ThumbExperiment> run;
  try {
    studies::ThumbStudyOptions options;  // level 0, E = 0.1 MPa, ν = 0.49, element auto
    options.forces = {0.5, 1.0, 2.0, 5.0, 10.0};
    run = studies::run_thumb_experiment(options, data ? &*data : nullptr, err);
  } catch (const InvalidInput& x) {
    // e.g. gmsh missing: the section says so instead of failing the report
    md += fmt::format("Not run: {}\n", x.what());
    report["human_thumb"] = {{"status", "not_run"}, {"reason", x.what()}};
    return;
  }
  const ThumbExperiment& e = *run;
  const HumanFingerpadData* d = data ? &*data : nullptr;
  nlohmann::json section = nlohmann::json::parse(thumb_summary_json(e, d));
  if (!data_note.empty()) section["human_data_note"] = data_note;
  report["human_thumb"] = section;
  const ThumbPictures pic = render_thumb_pictures(e, d);
  md += fmt::format(
      "Parametric thumb, level 0 ({} nodes, {} tets, bone nodes fixed), tissue E = {:.3g} MPa, "
      "ν = {:g}, neo-Hookean with the locking-free ANP element, pressed by a plane along the pad "
      "normal ({:.1f} s).\n\n| F (N) | status | area (mm²) | δ (mm) | e_z (mm) | ΔV/V | side "
      "bulge (mm) | profile: better fit |\n|---|---|---|---|---|---|---|---|\n",
      e.thumb.mesh.num_nodes(), e.thumb.mesh.num_tets(),
      1e-6 * e.options.material.youngs_modulus, e.options.material.poissons_ratio, e.seconds);
  for (const auto& p : e.press.points) {
    if (p.status != fem::SolveStatus::kConverged) {
      md += fmt::format("| {:g} | {} (residual {:.1e}) | | | | | | |\n", p.force,
                        fem::to_string(p.status), p.residual);
      continue;
    }
    md += fmt::format(
        "| {:g} | converged | {:.1f} | {:.3f} | {:.3f} | {:.1e} | {:.3f} | {} (paraboloid {:.3f}, "
        "Hertz {:.3f}) |\n",
        p.force, 1e6 * p.contact_area, 1e3 * p.approach, 1e3 * p.e_z, p.relative_volume_change,
        1e3 * p.side_bulge,
        p.profile.ring_pressure.empty() ? "-" : fem::to_string(p.profile.better),
        p.profile.paraboloid.residual, p.profile.hertz.residual);
  }
  md += fmt::format("\nModulus fit to human contact areas (0.25–5 N): {}.\n",
                    e.fit_attempted ? e.fit_note : data_note);
  if (d != nullptr && !d->not_found.empty()) {
    md += "Human data not found (data/human_fingerpad.json):\n";
    for (const auto& s : d->not_found) md += "* " + s + "\n";
  }
  md += "\nPictures:";
  for (auto [name, svg] : {std::pair{"human_thumb_cross_section.svg", &pic.cross_section},
                           std::pair{"human_thumb_contact_area.svg", &pic.contact_area},
                           std::pair{"human_thumb_force_displacement.svg", &pic.force_displacement},
                           std::pair{"human_thumb_e_z.svg", &pic.e_z},
                           std::pair{"human_thumb_pressure_profile.svg", &pic.pressure_profile}}) {
    if (svg->empty()) continue;
    write(name, *svg);
    md += fmt::format(" [{}]({})", name, name);
  }
  md += ".\n";
}

void add_human_pinch_section(nlohmann::json& report, std::string& markdown, std::ostream* err) {
  std::string& md = markdown;
  md += "\n## Human pinch (thumb and index fingertip on a cube)\n\n";
  if (err != nullptr) *err << "reproduce: human pinch (thumb + index on a 25 mm cube) ...\n";
  const grasp::HumanPinchOptions options;
  std::optional<grasp::HumanPinchReport> run;  // (no default constructor: it holds a Scene)
  try {
    run.emplace(grasp::run_human_pinch(options));
  } catch (const InvalidInput& x) {
    md += fmt::format("Not run: {}\n", x.what());
    report["human_pinch"] = {{"status", "not_run"}, {"reason", x.what()}};
    return;
  }
  const grasp::HumanPinchReport& r = *run;
  const grasp::GraspAnalysis& a = r.analysis;
  nlohmann::json section;
  section["cube_size"] = options.cube_size;
  section["grip_force"] = options.grip_force;
  section["friction_coefficient"] = options.friction_coefficient;
  section["tissue"] = {{"youngs_modulus", options.tissue.youngs_modulus},
                       {"poissons_ratio", options.tissue.poissons_ratio}};
  section["mesh"] = {{"nodes", r.mesh_nodes}, {"tets", r.mesh_tets}};
  nlohmann::json contacts = nlohmann::json::array();
  for (std::size_t i = 0; i < a.detection.contacts.size(); ++i) {
    contacts.push_back({{"link", a.detection.contacts[i].link_name},
                        {"mattress_e_z", r.mattress_e_z.at(i)},
                        {"fem_e_z", r.fem_e_z.at(i)},
                        {"fem_contact_radius", r.contact_radius.at(i)}});
  }
  section["contacts"] = contacts;
  nlohmann::json evals = nlohmann::json::array();
  md += fmt::format(
      "Thumb and index distal segments (parametric thumb, level 0: {} nodes / {} tets; tissue "
      "E = {:g} MPa, ν = {:g}, neo-Hookean with the locking-free element) pinch a {:g} mm cube "
      "at {:g} N in all (μ = {:g}). Contacts:\n\n| link | FEM contact radius (mm) | FEM e_z (mm) | "
      "mattress e_z (mm, GraspIt!, F = {:g} N) |\n|---|---|---|---|\n",
      r.mesh_nodes, r.mesh_tets, options.tissue.youngs_modulus * 1e-6,
      options.tissue.poissons_ratio, options.cube_size * 1e3, options.grip_force,
      options.friction_coefficient, options.mattress_force);
  for (std::size_t i = 0; i < a.detection.contacts.size(); ++i) {
    md += fmt::format("| {} | {:.3f} | {:.3f} | {:.3f} |\n", a.detection.contacts[i].link_name,
                      r.contact_radius.at(i) * 1e3, r.fem_e_z.at(i) * 1e3,
                      r.mattress_e_z.at(i) * 1e3);
  }
  md += "\n| contact model | ε L1 | ε L∞ |\n|---|---|---|\n";
  for (std::size_t k = 0; k < a.evaluations.size(); ++k) {
    const grasp::ModelEvaluation& e = a.evaluations[k];
    const auto value = [](const std::optional<double>& v) {
      return v ? nlohmann::json(*v) : nlohmann::json(nullptr);
    };
    evals.push_back({{"model", grasp::to_string(e.request.model)},
                     {"e_z", e.request.model == grasp::ModelChoice::kSoftFinger
                                 ? nlohmann::json(e.request.e_z)
                                 : nlohmann::json(nullptr)},
                     {"epsilon_l1", value(r.epsilon_l1.at(k))},
                     {"epsilon_linf", value(r.epsilon_linf.at(k))},
                     {"reason", e.reason}});
    const auto cell = [](const std::optional<double>& v) {
      return v ? fmt::format("{:.4f}", *v) : std::string("–");
    };
    std::string label = grasp::to_string(e.request.model);
    if (e.request.model == grasp::ModelChoice::kSoftFinger) {
      label += fmt::format(" (mattress e_z {:.2f} mm)", e.request.e_z * 1e3);
    }
    md += fmt::format("| {} | {} | {} |\n", label, cell(r.epsilon_l1.at(k)),
                      cell(r.epsilon_linf.at(k)));
  }
  section["evaluations"] = evals;
  section["complete"] = a.complete();
  section["fem_seconds"] = a.fem_seconds;
  report["human_pinch"] = section;
  md += fmt::format(
      "\nRigid point contacts cannot resist torsion about the pinch axis (ε = 0); the FEM's "
      "finite-area contact and the mattress e_z both can. All FEM solves converged: **{}**. FEM "
      "{:.1f} s.\n",
      a.complete() ? "yes" : "no", a.fem_seconds);
}

}  // namespace softgrasp::cli
