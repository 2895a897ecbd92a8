#include "reproduce_command.hpp"
#include "reproduce_grid.hpp"
#include "reproduce_human.hpp"
#include "option_parsing.hpp"

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <fmt/ostream.h>
#include <nlohmann/json.hpp>

#include "cli.hpp"
#include "staged_files.hpp"
#include "reproduce_svg.hpp"
#include "softgrasp/core/error.hpp"
#include "softgrasp/grasp/paper_experiment.hpp"
#include "softgrasp/studies/paper_reproduction.hpp"
#include "softgrasp/studies/paper_grid.hpp"
#include "svg_plot.hpp"
#include "view_command.hpp"

namespace softgrasp::cli {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;
using grasp::GraspQualityValues;
using grasp::LocationResult;
using grasp::PaperExperimentResult;
using softgrasp::GwsType;

constexpr int kExitNotConverged = 3;
constexpr int kMaxForces = 200;


// The output directory, written through a temporary sibling "DIR.tmp-XXXXXX": every file is
// written there first and renamed into DIR once all of them are complete; the temporary is
// removed on every path, and so are DIR's missing parents (created for it) when nothing was
// committed.
class StagedDirectory {
 public:
  explicit StagedDirectory(const std::string& out) : target_(out) {
    if (out.empty()) reject("--out", "must name a directory, got \"\"");
    std::error_code ec;
    if (fs::exists(target_, ec) && !fs::is_directory(target_, ec)) {
      reject("--out", fmt::format("cannot write \"{}\": exists and is not a directory", out));
    }
    created_ = create_parent_directories("--out", out);
    fs::path parent = target_.parent_path();
    if (parent.empty()) parent = ".";
    std::string tmpl = (parent / (target_.filename().string() + ".tmp-XXXXXX")).string();
    std::vector<char> buffer(tmpl.begin(), tmpl.end());
    buffer.push_back('\0');
    if (::mkdtemp(buffer.data()) == nullptr) {
      const std::string why = std::strerror(errno);
      remove_created_directories(created_);
      reject("--out", fmt::format("cannot write \"{}\": {}", out, why));
    }
    staging_ = buffer.data();
  }
  StagedDirectory(const StagedDirectory&) = delete;
  StagedDirectory& operator=(const StagedDirectory&) = delete;
  ~StagedDirectory() {
    std::error_code ec;
    fs::remove_all(staging_, ec);
    if (!committed_) remove_created_directories(created_);
  }

  void write(const std::string& name, const std::string& text) {
    const fs::path path = staging_ / name;
    std::ofstream f(path, std::ios::binary);
    f << text;
    f.close();
    if (!f) reject("--out", fmt::format("cannot write \"{}\"", path.string()));
    names_.push_back(name);
  }

  void commit() {
    std::error_code ec;
    fs::create_directories(target_, ec);
    if (ec) reject("--out", fmt::format("cannot create \"{}\": {}", target_.string(), ec.message()));
    for (const std::string& name : names_) {
      fs::rename(staging_ / name, target_ / name, ec);
      if (ec) {
        reject("--out", fmt::format("cannot write \"{}\": {}", (target_ / name).string(),
                                    ec.message()));
      }
    }
    committed_ = true;
  }

 private:
  fs::path target_;
  fs::path staging_;
  std::vector<std::string> names_;
  std::vector<std::string> created_;  // DIR's parents created for it
  bool committed_ = false;
};

json opt(const std::optional<double>& v) { return v ? json(*v) : json(nullptr); }

std::string csv_opt(const std::optional<double>& v) {
  return v ? fmt::format("{:.10g}", *v) : std::string();
}

// The sweep forces, the paper's Table I and the trends are softgrasp_studies'
// (studies/paper_reproduction.hpp); the command formats them.
using studies::is_sweep_force;

json quality_json(const GraspQualityValues& q) {
  return {{"epsilon_l1", opt(q.epsilon_l1)},
          {"volume_l1", opt(q.volume_l1)},
          {"epsilon_linf", opt(q.epsilon_linf)},
          {"volume_linf", opt(q.volume_linf)},
          {"reason", q.reason.empty() ? json(nullptr) : json(q.reason)}};
}

const LocationResult* find_location(const PaperExperimentResult& r, fem::PadLocation location) {
  for (const auto& l : r.locations) {
    if (l.location == location) return &l;
  }
  return nullptr;
}

// Series over the sweep forces of one location, converged points only.
template <class Get>
PlotSeries series(const LocationResult& loc, const PaperExperimentResult& r, std::string label,
                  Get get) {
  PlotSeries s;
  s.label = std::move(label);
  for (std::size_t k = 0; k < loc.points.size(); ++k) {
    const auto& p = loc.points[k];
    if (!is_sweep_force(r, p.normal_force)) continue;
    const std::optional<double> v = get(k);
    if (!v) continue;
    s.x.push_back(p.normal_force);
    s.y.push_back(*v);
  }
  return s;
}

std::string plot_or_note(LinePlot plot) {
  std::erase_if(plot.series, [](const PlotSeries& s) { return s.x.empty(); });
  if (plot.series.empty()) {
    return "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"400\" height=\"60\"><text x=\"10\" "
           "y=\"30\">no converged solve to plot</text></svg>\n";
  }
  return render_svg(plot);
}

std::string fmt_opt(const std::optional<double>& v, const char* spec = "{:.4g}") {
  return v ? fmt::format(fmt::runtime(spec), *v) : std::string("n/a");
}

}  // namespace

CLI::App* add_reproduce_subcommand(CLI::App& app, ReproduceArgs& a) {
  CLI::App* cmd = app.add_subcommand(
      "reproduce", "The paper's experiment: cube between two soft fingerpads (Table I, Figs. 3, "
                   "5, 6) written to --out DIR");
  cmd->add_option("--out", a.out, "output directory (created; files replaced atomically)")
      ->required();
  cmd->add_option("--forces", a.forces, "force sweep F0:F1:N (N), both ends included")
      ->capture_default_str();
  cmd->add_option("--force", a.force, "normal force of Table I (N)")->capture_default_str();
  cmd->add_option("--cube-edge", a.cube_edge, "cube edge length L (m)")->capture_default_str();
  cmd->add_option("--mu", a.mu, "friction coefficient (rubber on plastic/metal: 1)")
      ->capture_default_str();
  cmd->add_option("--material", a.material, "pad material model: linear | neo-hookean")
      ->capture_default_str();
  cmd->add_option("--resolution", a.resolution,
                  "pad mesh: elements across the expected contact radius at the largest force")
      ->capture_default_str();
  cmd->add_option("--max-iterations", a.max_iterations, "FEM iteration limit (default 60)");
  cmd->add_option("--graspit-models", a.graspit_models,
                  "GraspIt! models folder: the DLR link3.iv tip is the sensitivity grid's second "
                  "pad (default: the shared folder beside the repository; left out, with a note, "
                  "when it is not there)");
  cmd->add_flag("--quiet", a.quiet, "no progress lines on stderr");
  return cmd;
}

int run_reproduce(const ReproduceArgs& a, std::ostream& out, std::ostream& err) {
  const auto start = std::chrono::steady_clock::now();
  // validate every option before any work
  grasp::PaperExperimentOptions o;
  o.forces = parse_force_range("--forces", a.forces, kMaxForces);
  o.table_force = parse_positive("--force", a.force);
  o.cube_edge = parse_positive("--cube-edge", a.cube_edge);
  o.friction_coefficient = parse_number("--mu", a.mu);
  if (o.friction_coefficient < 0.0) reject("--mu", fmt::format("must be >= 0, got {}", a.mu));
  if (a.material == "linear") {
    o.material = grasp::PadMaterial::kLinear;
  } else if (a.material == "neo-hookean") {
    o.material = grasp::PadMaterial::kNeoHookean;
  } else {
    reject("--material", fmt::format("must be linear or neo-hookean, got \"{}\"", a.material));
  }
  o.pad.elements_across_contact = parse_positive("--resolution", a.resolution);
  if (o.pad.elements_across_contact < 1.0 || o.pad.elements_across_contact > 20.0) {
    reject("--resolution", fmt::format("must be in [1, 20], got {}", a.resolution));
  }
  if (!a.max_iterations.empty()) {
    o.max_iterations = parse_count("--max-iterations", a.max_iterations, 1, 10000);
  }
  // Fig. 6: the paper's 5 N and 25 N where the sweep covers them, else the Table I force
  o.picture_forces.clear();
  for (double f : {5.0, 25.0}) {
    if (f >= o.forces.front() && f <= o.forces.back()) o.picture_forces.push_back(f);
  }
  if (o.picture_forces.empty()) o.picture_forces.push_back(o.table_force);
  // the grid's GraspIt! pads: a folder the user names must hold the DLR hand and its link
  const fs::path graspit_models = a.graspit_models.empty()
                                      ? fs::path(SOFTGRASP_SHARED_DIR) / "graspit-models"
                                      : fs::path(a.graspit_models);
  if (!a.graspit_models.empty()) {
    std::error_code ec;
    for (const fs::path& f : {studies::dlr_link_tip_file(graspit_models),
                              studies::dlr_hand_file(graspit_models)}) {
      if (!fs::is_regular_file(f, ec)) {
        reject("--graspit-models", fmt::format("\"{}\" has no {}", a.graspit_models,
                                               fs::relative(f, graspit_models).string()));
      }
    }
  }
  StagedDirectory dir(a.out);

  struct Progress {
    std::ostream* err;
    std::chrono::steady_clock::time_point start;
  } progress{&err, start};
  const auto callback = [](void* context, const std::string& line) {
    auto* p = static_cast<Progress*>(context);
    const double t =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - p->start).count();
    fmt::print(*p->err, "reproduce: {} ({:.1f} s)\n", line, t);
    p->err->flush();
  };
  const PaperExperimentResult r =
      grasp::run_paper_experiment(o, a.quiet ? nullptr : +callback, &progress);

  // --- report.json
  json j;
  j["inputs"] = {
      {"cube_edge", o.cube_edge},
      {"friction_coefficient", o.friction_coefficient},
      {"torque_scale", r.torque_scale},
      {"torque_scale_rule", "cube max radius L*sqrt(3)/2 about the cube centre"},
      {"youngs_modulus", o.youngs_modulus},
      {"poissons_ratio", o.poissons_ratio},
      {"material", grasp::to_string(o.material)},
      {"forces", r.options.forces},
      {"table_force", o.table_force},
      {"picture_forces", o.picture_forces},
      {"elements_across_contact", o.pad.elements_across_contact},
      {"cone_edges", o.wrench_sets.cone_edges},
      {"ellipsoid_points", o.wrench_sets.ellipsoid_points},
      {"pad", {{"length", o.pad.length}, {"half_width", o.pad.half_width},
               {"depth", o.pad.depth}, {"thickness", o.pad.thickness}}},
      {"grasp", "the built-in DLR-style hand (hand/dlr_hand.hpp) pinching the cube: finger f0 "
                "on the face x = +L/2 (n = -x), f1 on x = -L/2 (n = +x), at the face centres"}};
  json hand = json::object();
  for (const auto& loc : r.locations) {
    const double deg = 180.0 / std::numbers::pi;
    hand[fem::to_string(loc.location)] = {
        {"dof_values_deg",
         {{"f0_base", loc.dof_values(0) * deg}, {"f0_middle", loc.dof_values(1) * deg},
          {"f1_base", loc.dof_values(2) * deg}, {"f1_middle", loc.dof_values(3) * deg}}},
        {"cube_centre_in_palm", {loc.cube_pose.translation().x(), loc.cube_pose.translation().y(),
                                 loc.cube_pose.translation().z()}}};
  }
  j["hand"] = hand;
  bool table_affected = false;
  json table1 = json::array();
  std::string table1_csv =
      "location,normal_force,epsilon_linf,paper_value,epsilon_linf_ratio_to_flat,"
      "paper_ratio_to_flat,epsilon_l1,epsilon_l1_ratio_to_flat,volume_l1,volume_linf,status\n";
  const std::vector<studies::Table1Row> table1_rows = studies::compute_table1(r);
  for (const studies::Table1Row& row : table1_rows) {
    const auto& q = row.quality;
    if (row.status != fem::SolveStatus::kConverged) table_affected = true;
    json e = quality_json(q);
    e["location"] = fem::to_string(row.location);
    e["normal_force"] = row.normal_force;
    e["model"] = "finite_area";
    e["status"] = fem::to_string(row.status);
    e["paper_value"] = row.paper_value;
    e["space"] = "linf (the paper's: the Minkowski sum, §IV-C/D); l1 beside it";
    e["epsilon_linf_ratio_to_flat"] = opt(row.epsilon_linf_ratio_to_flat);
    e["epsilon_l1_ratio_to_flat"] = opt(row.epsilon_l1_ratio_to_flat);
    e["paper_ratio_to_flat"] = row.paper_ratio_to_flat;
    table1.push_back(e);
    table1_csv += fmt::format(
        "{},{:g},{},{:g},{},{:.10g},{},{},{},{},{}\n", fem::to_string(row.location),
        row.normal_force, csv_opt(q.epsilon_linf), row.paper_value,
        csv_opt(row.epsilon_linf_ratio_to_flat), row.paper_ratio_to_flat, csv_opt(q.epsilon_l1),
        csv_opt(row.epsilon_l1_ratio_to_flat), csv_opt(q.volume_l1), csv_opt(q.volume_linf),
        fem::to_string(row.status));
  }
  j["table1"] = table1;

  json fig3 = json::object();
  std::string fig3_csv = "location,normal_force,max_torque,e_z,contact_radius,contact_nodes,status\n";
  json solves = json::array();
  for (const auto& loc : r.locations) {
    json f = {{"forces", json::array()}, {"max_torque", json::array()}, {"e_z", json::array()},
              {"contact_radius", json::array()}, {"status", json::array()}};
    for (const auto& p : loc.points) {
      const bool ok = p.status == fem::SolveStatus::kConverged;
      solves.push_back({{"location", fem::to_string(loc.location)},
                        {"normal_force", p.normal_force},
                        {"status", fem::to_string(p.status)},
                        {"iterations", p.iterations},
                        {"residual", p.residual},
                        {"seconds", p.solve_seconds},
                        {"contact_nodes", p.contact_nodes},
                        {"boundary_vertices", p.boundary_vertices}});
      if (!is_sweep_force(r, p.normal_force)) continue;
      f["forces"].push_back(p.normal_force);
      f["max_torque"].push_back(ok ? json(p.max_torque) : json(nullptr));
      f["e_z"].push_back(ok ? json(p.e_z) : json(nullptr));
      f["contact_radius"].push_back(ok ? json(p.contact_radius) : json(nullptr));
      f["status"].push_back(fem::to_string(p.status));
      fig3_csv += ok ? fmt::format("{},{:g},{:.10g},{:.10g},{:.10g},{},{}\n",
                                   fem::to_string(loc.location), p.normal_force, p.max_torque,
                                   p.e_z, p.contact_radius, p.contact_nodes,
                                   fem::to_string(p.status))
                     : fmt::format("{},{:g},,,,,{}\n", fem::to_string(loc.location),
                                   p.normal_force, fem::to_string(p.status));
    }
    f["mesh"] = {{"nodes", loc.mesh_nodes}, {"tets", loc.mesh_tets},
                 {"factorization_seconds", loc.factorization_seconds}};
    f["site"] = {{"angle_deg", loc.site.angle * 180.0 / std::numbers::pi},
                 {"radius_along", loc.site.radius_along},
                 {"radius_across", loc.site.radius_across}};
    fig3[fem::to_string(loc.location)] = f;
  }
  j["fig3"] = fig3;
  j["solves"] = solves;

  // Fig. 5: the flat location
  const LocationResult* flat = find_location(r, fem::PadLocation::kFlat);
  json fig5 = {{"location", "flat"}};
  std::string fig5_csv =
      "normal_force,status,finite_area_epsilon_l1,finite_area_epsilon_linf,finite_area_volume_l1,"
      "finite_area_volume_linf,sfc_epsilon_l1,sfc_epsilon_linf,sfc_volume_l1,point_epsilon_l1,"
      "point_epsilon_linf,point_volume_l1\n";
  if (flat != nullptr) {
    json forces = json::array();
    json fa = {{"epsilon_l1", json::array()}, {"epsilon_linf", json::array()},
               {"volume_l1", json::array()}, {"volume_linf", json::array()}};
    json sfc = fa;
    json pt = fa;
    const auto add = [](json& m, const GraspQualityValues& q) {
      m["epsilon_l1"].push_back(opt(q.epsilon_l1));
      m["epsilon_linf"].push_back(opt(q.epsilon_linf));
      m["volume_l1"].push_back(opt(q.volume_l1));
      m["volume_linf"].push_back(opt(q.volume_linf));
    };
    for (std::size_t k = 0; k < flat->points.size(); ++k) {
      const auto& p = flat->points[k];
      if (!is_sweep_force(r, p.normal_force)) continue;
      const auto& q = flat->qualities[k];
      forces.push_back(p.normal_force);
      add(fa, q.finite_area);
      add(sfc, q.soft_finger);
      add(pt, q.point);
      fig5_csv += fmt::format(
          "{:g},{},{},{},{},{},{},{},{},{},{},{}\n", p.normal_force, fem::to_string(p.status),
          csv_opt(q.finite_area.epsilon_l1), csv_opt(q.finite_area.epsilon_linf),
          csv_opt(q.finite_area.volume_l1), csv_opt(q.finite_area.volume_linf),
          csv_opt(q.soft_finger.epsilon_l1), csv_opt(q.soft_finger.epsilon_linf),
          csv_opt(q.soft_finger.volume_l1), csv_opt(q.point.epsilon_l1),
          csv_opt(q.point.epsilon_linf), csv_opt(q.point.volume_l1));
    }
    fig5["forces"] = forces;
    for (const char* key : {"epsilon_l1", "epsilon_linf", "volume_l1", "volume_linf"}) {
      fig5[key] = fa[key];
    }
    fig5["model"] = "finite_area";
    fig5["soft_finger"] = sfc;
    fig5["point_contact"] = pt;
    fig5["point_contact"]["model"] = "pcwf (rigid fingers)";
  }
  j["fig5"] = fig5;
  j["all_converged"] = r.all_converged();
  j["timing"] = {{"fem_seconds", r.fem_seconds}, {"quality_seconds", r.quality_seconds}};

  // --- plots
  LinePlot fig3_plot;
  fig3_plot.title = "Max torsional friction vs normal force (paper Fig. 3)";
  fig3_plot.x_label = "normal force f_n (N)";
  fig3_plot.y_label = "max torque tau_z (N·mm)";
  for (const auto& loc : r.locations) {
    fig3_plot.series.push_back(series(loc, r, fem::to_string(loc.location),
                                      [&](std::size_t k) -> std::optional<double> {
                                        const auto& p = loc.points[k];
                                        if (p.status != fem::SolveStatus::kConverged) return {};
                                        return p.max_torque * 1e3;
                                      }));
  }
  LinePlot fig5_plot;
  fig5_plot.title = "Grasp quality vs normal force, flat location (paper Fig. 5)";
  fig5_plot.x_label = "normal force per contact f_n (N)";
  fig5_plot.y_label = "epsilon (dimensionless, torque / rho)";
  if (flat != nullptr) {
    const auto eps = [&](auto member, bool l1) {
      return [&, member, l1](std::size_t k) -> std::optional<double> {
        const GraspQualityValues& q = flat->qualities[k].*member;
        return l1 ? q.epsilon_l1 : q.epsilon_linf;
      };
    };
    fig5_plot.series.push_back(
        series(*flat, r, "finite area, L1", eps(&grasp::QualityPoint::finite_area, true)));
    fig5_plot.series.push_back(
        series(*flat, r, "finite area, Linf", eps(&grasp::QualityPoint::finite_area, false)));
    fig5_plot.series.push_back(
        series(*flat, r, "soft finger (FEM e_z), L1", eps(&grasp::QualityPoint::soft_finger, true)));
    fig5_plot.series.push_back(
        series(*flat, r, "rigid point contacts, L1", eps(&grasp::QualityPoint::point, true)));
    fig5_plot.series.push_back(
        series(*flat, r, "rigid point contacts, Linf", eps(&grasp::QualityPoint::point, false)));
  }

  // --- Fig. 6 pictures, one common scale
  double extent = 0.0;
  for (const auto& pic : r.pictures) {
    for (Eigen::Index i = 0; i < pic.nodes.rows(); ++i) {
      extent = std::max({extent, std::abs(pic.nodes(i, 0)), std::abs(pic.nodes(i, 1))});
    }
  }
  extent = extent > 0.0 ? 1.15 * extent : 0.005;
  json fig6 = json::array();
  for (const auto& pic : r.pictures) {
    const std::string name = fmt::format("fig6_{}_{:g}N.svg", fem::to_string(pic.location),
                                         pic.normal_force);
    dir.write(name, render_patch_svg(pic, extent));
    fig6.push_back({{"file", name},
                    {"location", fem::to_string(pic.location)},
                    {"normal_force", pic.normal_force},
                    {"status", fem::to_string(pic.status)},
                    {"contact_nodes", pic.nodes.rows()},
                    {"boundary_vertices", pic.boundary.rows()}});
  }
  j["fig6"] = fig6;

  // --- report.md
  std::string md = "# softgrasp reproduce: Ciocarlie, Miller & Allen (IROS 2005)\n\n";
  md += fmt::format(
      "Cube of edge {:g} mm between two opposing soft fingerpads (pad {:g}×{:g}×{:g} mm semi-axes, "
      "{:g} mm layer, E = {:g} MPa, ν = {:g}, {} material), contacts at the centres of two "
      "opposite faces; μ = {:g} (rubber on plastic/metal, GraspIt! table); torque scale ρ = {:.4g} "
      "mm (the cube's max radius); unit normal force per contact (paper §IV-A); {} cone edges, "
      "{} ellipsoid points (inscribed).\n\n",
      o.cube_edge * 1e3, o.pad.length * 1e3, o.pad.half_width * 1e3, o.pad.depth * 1e3,
      o.pad.thickness * 1e3, o.youngs_modulus * 1e-6, o.poissons_ratio,
      grasp::to_string(o.material), o.friction_coefficient, r.torque_scale * 1e3,
      o.wrench_sets.cone_edges, o.wrench_sets.ellipsoid_points);
  md += "The built-in DLR-style hand (two planar fingers with GraspIt!'s DLR link lengths, "
        "hand/dlr_hand.hpp) holds the cube; per location its pinch configuration:\n\n"
        "| location | f0 base (deg) | f0 middle (deg) | cube centre above the palm (mm) |\n"
        "|---|---|---|---|\n";
  for (const auto& loc : r.locations) {
    md += fmt::format("| {} | {:.2f} | {:.2f} | {:.1f} |\n", fem::to_string(loc.location),
                      loc.dof_values(0) * 180.0 / std::numbers::pi,
                      loc.dof_values(1) * 180.0 / std::numbers::pi,
                      loc.cube_pose.translation().z() * 1e3);
  }
  md += "\n";
  md += fmt::format("## Table I (finite-area contacts, f_n = {:g} N per contact)\n\n",
                    o.table_force);
  md += "Compared in the paper's own space, **L∞** (§IV-C/D: \"the convex hull of the Minkowski "
        "sum of all contact wrench spaces\"); L1 and the volumes beside it. The paper does not "
        "state its normalisation, so compare the ratios to the flat grasp too.\n\n";
  md += "| location | paper | **ε L∞** | L∞ ratio to flat | paper ratio | ε L1 | L1 ratio to flat "
        "| volume L1 | volume L∞ | FEM status |\n";
  md += "|---|---|---|---|---|---|---|---|---|---|\n";
  for (const studies::Table1Row& row : table1_rows) {
    const auto& q = row.quality;
    md += fmt::format("| {} | {:.3f} | **{}** | {} | {:.3f} | {} | {} | {} | {} | {} |\n",
                      fem::to_string(row.location), row.paper_value, fmt_opt(q.epsilon_linf),
                      fmt_opt(row.epsilon_linf_ratio_to_flat, "{:.3f}"), row.paper_ratio_to_flat,
                      fmt_opt(q.epsilon_l1), fmt_opt(row.epsilon_l1_ratio_to_flat, "{:.3f}"),
                      fmt_opt(q.volume_l1), fmt_opt(q.volume_linf), fem::to_string(row.status));
  }
  for (const studies::Table1Row& row : table1_rows) {
    if (!row.quality.reason.empty()) {
      md += fmt::format("\n* {}: {}", fem::to_string(row.location), row.quality.reason);
    }
  }
  md += fmt::format(
      "\n\nOurs is {} the paper's in L∞: at ρ = {:.4g} mm two opposing contacts are limited by "
      "torsion about the grasp axis (ε L1 ≈ μ e_z/ρ, ε L∞ ≈ twice that), while the paper's "
      "values look force-limited. The sensitivity grid below tells which unstated settings do "
      "and do not reach them.\n",
      [&] {
        const auto& f = table1_rows.front().quality.epsilon_linf;
        if (!f) return std::string("not comparable with");
        const double x = *f / table1_rows.front().paper_value;
        return fmt::format("{:.2g} × ({}: {:.4g} vs {:.3f})", x,
                           fem::to_string(table1_rows.front().location), *f,
                           table1_rows.front().paper_value);
      }(),
      r.torque_scale * 1e3);
  // trends
  md += "\n## Trends\n\n";
  for (GwsType space : {GwsType::kLinf, GwsType::kL1}) {
    if (const auto t = studies::compute_table1_trend(table1_rows, space)) {
      md += fmt::format("* flat > intermediate > round ({} epsilon at {:g} N): **{}** "
                        "({:.4g} / {:.4g} / {:.4g}).\n",
                        space == GwsType::kLinf ? "L∞" : "L1", o.table_force,
                        t->decreasing ? "yes" : "no", t->first, t->second, t->third);
    }
  }
  if (flat != nullptr) {
    for (GwsType space : {GwsType::kLinf, GwsType::kL1}) {
      const auto t = studies::compute_fig5_trend(r, space);
      if (!t) continue;
      const auto& curve = t->curve;
      md += fmt::format(
          "* Fig. 5, flat, finite area {}: ε rises from {:.4g} at {:g} N to {:.4g} at {:g} N "
          "(**{}**); gain {:.4g} over {:g}–{:g} N vs {:.4g} over {:g}–{:g} N (levelling off: "
          "**{}**).\n",
          space == GwsType::kLinf ? "L∞" : "L1", curve.front().second, curve.front().first,
          curve.back().second, curve.back().first, t->rising ? "rising" : "not rising",
          t->first_half_gain, curve.front().first, curve[t->mid].first, t->second_half_gain,
          curve[t->mid].first, curve.back().first, t->levelling_off ? "yes" : "no");
    }
    md += "* Rigid point contacts (PCWF): the same quality at every force (ε = 0: two opposing "
          "point contacts cannot resist torsion about the grasp axis, REFERENCES §2).\n";
  }
  md += "\n## Fig. 3: max torsional friction τ_max (N·mm) against f_n\n\n| f_n (N) |";
  for (const auto& loc : r.locations) md += fmt::format(" {} |", fem::to_string(loc.location));
  md += "\n|---|";
  for (std::size_t i = 0; i < r.locations.size(); ++i) md += "---|";
  md += "\n";
  for (double f : r.options.forces) {
    md += fmt::format("| {:g} |", f);
    for (const auto& loc : r.locations) {
      const auto& p = loc.points[static_cast<std::size_t>(loc.index_of(f))];
      md += p.status == fem::SolveStatus::kConverged
                ? fmt::format(" {:.3f} (e_z {:.2f} mm) |", p.max_torque * 1e3, p.e_z * 1e3)
                : fmt::format(" {} |", fem::to_string(p.status));
    }
    md += "\n";
  }
  // --- interactive view pages of the three cases (softgrasp view, docs/viewer.md)
  md += "\n## Views\n\nThe grasp of each case at the Table I force, in the browser viewer:";
  for (const auto& loc : r.locations) {
    const std::string name = fmt::format("{}.html", fem::to_string(loc.location));
    try {
      dir.write(name, paper_case_page(r, loc));
      md += fmt::format(" [{}]({})", fem::to_string(loc.location), name);
    } catch (const InvalidInput& e) {
      md += fmt::format(" {} (no page: {})", fem::to_string(loc.location), e.what());
    }
  }
  md += ".\n";
  md += fmt::format(
      "\nFiles: report.json, table1.csv, fig3.csv, fig5.csv, fig3.svg, fig5.svg, fig6_*.svg.\n"
      "All FEM solves converged: **{}**. Time: FEM {:.1f} s, wrench spaces {:.1f} s.\n",
      r.all_converged() ? "yes" : "no", r.fem_seconds, r.quality_seconds);

  // --- the human thumb (issue 7, reproduce_human.cpp)
  add_human_thumb_section(
      j, md, [&dir](const std::string& n, const std::string& t) { dir.write(n, t); },
      a.quiet ? nullptr : &err);
  add_human_pinch_section(j, md, a.quiet ? nullptr : &err);
  // --- the pre-registered sensitivity grid of Table I (issue 16, reproduce_grid.cpp)
  if (!a.quiet) {
    fmt::print(err, "reproduce: sensitivity grid (GraspIt! pads from {}) ...\n",
               graspit_models.string());
  }
  const studies::PaperGrid paper_grid = studies::run_paper_grid(r, graspit_models);
  const studies::SensitivityGrid& grid = paper_grid.grid;
  if (!a.quiet) {
    fmt::print(err, "reproduce: sensitivity grid: {} pads, {} setups x {} locations ({:.1f} s)\n",
               grid.pads.size(), grid.rows.size(), r.locations.size(),
               grid.seconds + paper_grid.link_tip_seconds);
  }
  add_sensitivity_grid_section(paper_grid, r, j, md);
  const double total =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  j["timing"]["grid_seconds"] = grid.seconds;
  j["timing"]["total_seconds"] = total;
  dir.write("report.json", j.dump(2) + "\n");
  dir.write("report.md", md);
  dir.write("table1.csv", table1_csv);
  dir.write("fig3.csv", fig3_csv);
  dir.write("fig5.csv", fig5_csv);
  dir.write("fig3.svg", plot_or_note(fig3_plot));
  dir.write("fig5.svg", plot_or_note(fig5_plot));
  dir.commit();
  fmt::print(out, "reproduce: wrote {} ({:.1f} s)\n", a.out, total);
  if (table_affected) {
    fmt::print(err,
               "softgrasp: reproduce: a Table I FEM solve at f_n = {:g} N did not converge "
               "(see {}/report.json)\n",
               o.table_force, a.out);
    return kExitNotConverged;
  }
  return kExitOk;
}

}  // namespace softgrasp::cli
