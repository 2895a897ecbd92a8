#include "thumb_command.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <optional>
#include <ostream>
#include <sstream>

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <fmt/ostream.h>
#include <nlohmann/json.hpp>

#include "cli.hpp"
#include "contact_command.hpp"
#include "option_parsing.hpp"
#include "softgrasp/core/error.hpp"
#include "softgrasp/fem/material/element_kind.hpp"
#include "softgrasp/fem/contact/vtu_writer.hpp"
#include "staged_files.hpp"
#include "svg_plot.hpp"

namespace softgrasp::cli {
namespace {

using nlohmann::json;

using studies::kThumbFitHigh;
using studies::kThumbFitLow;

// ---- pictures --------------------------------------------------------------------------------

std::string cross_section_svg(const ThumbExperiment& e, std::size_t k) {
  using Segment = studies::SectionSegment;
  const studies::ThumbCrossSection section = studies::thumb_cross_section(e, k);
  const auto& before = section.rest;
  const auto& after = section.deformed;
  const auto& inner = section.bone;
  double umin = 1e9, umax = -1e9, vmin = 1e9, vmax = -1e9;
  for (const auto* set : {&before, &after, &inner}) {
    for (const Segment& g : *set) {
      for (int c : {0, 2}) {
        umin = std::min(umin, g[c]);
        umax = std::max(umax, g[c]);
        vmin = std::min(vmin, g[c + 1]);
        vmax = std::max(vmax, g[c + 1]);
      }
    }
  }
  const double delta = e.press.points[k].approach;
  vmin = std::min(vmin, delta);
  const double w = 640, h = 520, margin = 50;
  const double scale = std::min((w - 2 * margin) / std::max(umax - umin, 1e-9),
                                (h - 2 * margin - 40) / std::max(vmax - vmin, 1e-9));
  auto X = [&](double u) { return margin + (u - umin) * scale; };
  auto Y = [&](double v) { return h - margin - (v - vmin) * scale; };
  std::ostringstream o;
  o << fmt::format(
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{}\" height=\"{}\" viewBox=\"0 0 {} {}\">\n"
      "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n",
      w, h, w, h);
  o << fmt::format(
      "<text x=\"{}\" y=\"22\" font-family=\"sans-serif\" font-size=\"14\">Thumb cross-section "
      "across the pad at F = {:g} N: undeformed dashed, deformed solid, bone grey</text>\n",
      margin, e.press.points[k].force);
  o << fmt::format(
      "<text x=\"{}\" y=\"40\" font-family=\"sans-serif\" font-size=\"12\">side bulge {:.3f} mm, "
      "approach {:.3f} mm, contact width {:.2f} mm (2a); scale bar 5 mm</text>\n",
      margin, 1e3 * e.press.points[k].side_bulge, 1e3 * delta,
      2e3 * e.press.points[k].contact_radius);
  auto draw = [&](const std::vector<Segment>& set, const char* style) {
    for (const Segment& g : set) {
      o << fmt::format("<line x1=\"{:.2f}\" y1=\"{:.2f}\" x2=\"{:.2f}\" y2=\"{:.2f}\" {}/>\n",
                       X(g[0]), Y(g[1]), X(g[2]), Y(g[3]), style);
    }
  };
  draw(inner, "stroke=\"#888\" stroke-width=\"1.5\"");
  draw(before, "stroke=\"#555\" stroke-width=\"1.2\" stroke-dasharray=\"5 4\"");
  draw(after, "stroke=\"#c0392b\" stroke-width=\"2\"");
  // the pressing plane at its final approach
  o << fmt::format(
      "<line x1=\"{:.2f}\" y1=\"{:.2f}\" x2=\"{:.2f}\" y2=\"{:.2f}\" stroke=\"#2471a3\" "
      "stroke-width=\"2\"/>\n",
      X(umin), Y(delta), X(umax), Y(delta));
  o << fmt::format(
      "<line x1=\"{:.2f}\" y1=\"{:.2f}\" x2=\"{:.2f}\" y2=\"{:.2f}\" stroke=\"black\" "
      "stroke-width=\"3\"/>\n",
      X(umin), h - 15, X(umin) + 0.005 * scale, h - 15);
  o << "</svg>\n";
  return o.str();
}

}  // namespace

ThumbPictures render_thumb_pictures(const ThumbExperiment& e, const HumanFingerpadData* data) {
  ThumbPictures pic;
  PlotSeries area{"FEM thumb", {}, {}};
  PlotSeries fd{"FEM thumb", {}, {}};
  PlotSeries ez{"FEM thumb (mu = 1)", {}, {}};
  std::size_t last = std::string::npos;
  for (std::size_t i = 0; i < e.press.points.size(); ++i) {
    const auto& p = e.press.points[i];
    if (p.status != fem::SolveStatus::kConverged) continue;
    area.x.push_back(p.force);
    area.y.push_back(1e6 * p.contact_area);
    fd.x.push_back(1e3 * p.approach);
    fd.y.push_back(p.force);
    ez.x.push_back(p.force);
    ez.y.push_back(1e3 * p.e_z);
    last = i;
  }
  const std::string model_label = fmt::format(
      "E = {:.3g} MPa, nu = {:g}", 1e-6 * e.options.material.youngs_modulus,
      e.options.material.poissons_ratio);
  auto human_series = [data](bool areas) {
    std::vector<PlotSeries> out;
    if (data == nullptr) return out;
    std::map<std::string, PlotSeries> by;
    for (const auto& p : areas ? data->contact_area : data->force_displacement) {
      PlotSeries& s = by[p.series];
      s.label = "human: " + p.series;
      s.x.push_back(areas ? p.force : 1e3 * p.value);
      s.y.push_back(areas ? 1e6 * p.value : p.force);
    }
    for (auto& [k, s] : by) out.push_back(std::move(s));
    return out;
  };
  auto plot = [](LinePlot lp) { return lp.series.empty() ? std::string() : render_svg(lp); };
  LinePlot a{"Contact area vs load (" + model_label + ")", "normal force (N)",
             "contact area (mm^2)", {}};
  if (!area.x.empty()) a.series.push_back(area);
  for (auto& s : human_series(true)) a.series.push_back(std::move(s));
  pic.contact_area = plot(a);
  LinePlot f{"Force vs displacement (" + model_label + ")", "approach delta (mm)",
             "normal force (N)", {}};
  if (!fd.x.empty()) f.series.push_back(fd);
  for (auto& s : human_series(false)) f.series.push_back(std::move(s));
  pic.force_displacement = plot(f);
  LinePlot z{"Soft-finger e_z vs load (eq. 3)", "normal force (N)", "e_z (mm)", {}};
  if (!ez.x.empty()) z.series.push_back(ez);
  pic.e_z = plot(z);
  const std::size_t k = studies::thumb_profile_point(e.press);
  if (k != std::string::npos) {
    const fem::PressureProfile& pr = e.press.points[k].profile;
    PlotSeries rings{"FEM ring-integrated pressure", {}, {}};
    for (std::size_t i = 0; i < pr.ring_pressure.size(); ++i) {
      rings.x.push_back(0.5e3 * (pr.ring_inner[i] + pr.ring_outer[i]));
      rings.y.push_back(1e-3 * pr.ring_pressure[i]);
    }
    auto curve = [&](const fem::PressureShapeFit& fit, const char* name) {
      PlotSeries c{fmt::format("{} fit, residual {:.3f}", name, fit.residual), {}, {}};
      const double rmax = std::max(pr.ring_outer.back(), fit.contact_radius);
      for (int i = 0; i <= 40; ++i) {
        const double r = rmax * i / 40.0;
        const double q = std::max(0.0, 1.0 - r * r / (fit.contact_radius * fit.contact_radius));
        const double v = fit.shape == fem::PressureShape::kHertz ? std::sqrt(q) : q;
        c.x.push_back(1e3 * r);
        c.y.push_back(1e-3 * fit.peak_pressure * v);
      }
      return c;
    };
    LinePlot p{fmt::format("Pressure profile at F = {:g} N vs inverted paraboloid and Hertz",
                           e.press.points[k].force),
               "distance from the pressure centre r (mm)", "pressure (kPa)",
               {rings, curve(pr.paraboloid, "paraboloid p0(1-r^2/a^2)"),
                curve(pr.hertz, "Hertz p0 sqrt(1-r^2/a^2)")}};
    pic.pressure_profile = render_svg(p);
  }
  if (last != std::string::npos && last < e.press.solutions.size()) {
    pic.cross_section = cross_section_svg(e, last);
  }
  return pic;
}

std::string thumb_summary_json(const ThumbExperiment& e, const HumanFingerpadData* data) {
  json j;
  j["command"] = "thumb";
  j["units"] = "SI (N, m, m^2, Pa, s)";
  j["mesh"] = {{"nodes", e.thumb.mesh.num_nodes()},
               {"tets", e.thumb.mesh.num_tets()},
               {"fixed_nodes", e.thumb.mesh.fixed_nodes().size()},
               {"volume", e.thumb.mesh.volume()},
               {"pad_point", {e.thumb.pad_point.x(), e.thumb.pad_point.y(), e.thumb.pad_point.z()}},
               {"pad_normal",
                {e.thumb.pad_normal.x(), e.thumb.pad_normal.y(), e.thumb.pad_normal.z()}}};
  // the layers used: one tissue, or skin over subcutaneous tissue (tet counts per layer)
  const auto num_tets = static_cast<int>(e.thumb.mesh.num_tets());
  json layers = json::array();
  layers.push_back({{"name", e.skin ? "subcutaneous" : "tissue"},
                    {"youngs_modulus", e.options.material.youngs_modulus},
                    {"poissons_ratio", e.options.material.poissons_ratio},
                    {"tets", num_tets - e.press.skin_tets}});
  if (e.skin) {
    layers.push_back({{"name", "skin"},
                      {"youngs_modulus", e.skin->material.youngs_modulus},
                      {"poissons_ratio", e.skin->material.poissons_ratio},
                      {"thickness", e.skin->thickness},
                      {"tets", e.press.skin_tets}});
  }
  j["material"] = {{"youngs_modulus", e.options.material.youngs_modulus},
                   {"poissons_ratio", e.options.material.poissons_ratio},
                   {"model", fem::to_string(e.options.material_model)},
                   {"friction_coefficient", e.options.friction_coefficient},
                   {"layers", layers}};
  json pts = json::array();
  for (const auto& p : e.press.points) {
    json q = {{"force", p.force},
              {"status", fem::to_string(p.status)},
              {"iterations", p.iterations},
              {"residual", p.residual},
              {"element", fem::to_string(p.element)},
              {"solve_seconds", p.solve_seconds}};
    if (p.status == fem::SolveStatus::kConverged) {
      q["approach"] = p.approach;
      q["contact_area"] = p.contact_area;
      q["contact_radius"] = p.contact_radius;
      q["contact_nodes"] = p.contact_nodes;
      q["peak_pressure"] = p.peak_pressure;
      q["max_torque"] = p.max_torque;
      q["e_z"] = p.e_z;
      q["force_balance"] = p.force_balance;
      q["volume_change"] = p.volume_change;
      q["relative_volume_change"] = p.relative_volume_change;
      q["side_bulge"] = p.side_bulge;
      if (!p.profile.ring_pressure.empty()) {
        auto fit = [](const fem::PressureShapeFit& f) {
          return json{{"peak_pressure", f.peak_pressure},
                      {"contact_radius", f.contact_radius},
                      {"residual", f.residual}};
        };
        q["pressure_profile"] = {{"ring_inner", p.profile.ring_inner},
                                 {"ring_outer", p.profile.ring_outer},
                                 {"ring_pressure", p.profile.ring_pressure},
                                 {"paraboloid", fit(p.profile.paraboloid)},
                                 {"hertz", fit(p.profile.hertz)},
                                 {"better", fem::to_string(p.profile.better)}};
      }
    }
    pts.push_back(q);
  }
  j["points"] = pts;
  if (e.fit_attempted) {
    json f = {{"range", {kThumbFitLow, kThumbFitHigh}},
              {"points", e.fit_data.forces.size()},
              {"note", e.fit_note}};
    if (!e.fit_data.forces.empty()) {
      f["status"] = fem::to_string(e.fit.status);
      f["youngs_modulus"] = e.fit.modulus;
      f["forces"] = e.fit_data.forces;
      f["measured_areas"] = e.fit_data.areas;
      f["model_areas"] = e.fit.model_areas;
      f["relative_residuals"] = e.fit.relative_residuals;
      f["max_relative_residual"] = e.fit.max_relative_residual;
      f["goal"] = 0.25;
      f["within_goal"] = e.fit.within_goal;
      f["evaluations"] = e.fit.evaluations;
    } else {
      f["status"] = "no_data";
    }
    j["fit"] = f;
  } else {
    j["fit"] = nullptr;
  }
  if (data != nullptr) {
    j["human_data"] = {{"contact_area_points", data->contact_area.size()},
                       {"force_displacement_points", data->force_displacement.size()},
                       {"sources", data->sources},
                       {"not_found", data->not_found}};
  }
  j["seconds"] = e.seconds;
  return j.dump(2) + "\n";
}

CLI::App* add_thumb_subcommand(CLI::App& app, ThumbArgs& a) {
  CLI::App* cmd = app.add_subcommand(
      "thumb",
      "Human thumb (FEM, bone + nearly incompressible tissue) pressed by a plane at 0-10 N: "
      "contact area, displacement, e_z, pressure profile, side bulge; optional modulus fit");
  cmd->add_option("--level", a.level, "thumb mesh level 0 (coarse) | 1 | 2; default 0");
  cmd->add_option("--forces", a.forces,
                  "forces (N): a list F1,F2,... or F0:F1:N; default 0.25,0.5,1,2,3.5,5,7.5,10");
  cmd->add_option("--modulus", a.modulus, "tissue Young's modulus E (Pa) > 0; default 1e5");
  cmd->add_option("--nu", a.nu, "tissue Poisson's ratio in [0, 0.4999]; default 0.49");
  cmd->add_option("--element", a.element, "auto | linear-tet | anp; default auto (anp)");
  cmd->add_option("--out", a.out, "output folder (created); default thumb_out");
  cmd->add_option("--skin-modulus", a.skin_modulus,
                  "skin layer Young's modulus (Pa) > 0 over the tissue; needs --skin-thickness");
  cmd->add_option("--skin-nu", a.skin_nu,
                  "skin Poisson's ratio in [0, 0.4999]; default: --nu; needs --skin-modulus");
  cmd->add_option("--skin-thickness", a.skin_thickness,
                  "skin layer thickness (m) > 0: tets whose centroid is that close to the surface; "
                  "needs --skin-modulus");
  cmd->add_option("--fit", a.fit,
                  "human data file (e.g. data/human_fingerpad.json): fit E to its contact areas "
                  "in 0.25-5 N first, and plot its points");
  cmd->add_flag("--quiet", a.quiet, "no progress lines on stderr");
  return cmd;
}

int run_thumb(const ThumbArgs& a, std::ostream& out, std::ostream& err) {
  // options, all validated before any work
  const int level = a.level.empty() ? 0 : parse_count("--level", a.level, 0, 2);
  std::vector<double> forces = {0.25, 0.5, 1.0, 2.0, 3.5, 5.0, 7.5, 10.0};
  if (!a.forces.empty()) {
    if (a.forces.find(':') != std::string::npos) {
      forces = parse_force_range("--forces", a.forces, 200);
    } else {
      forces.clear();
      std::stringstream ss(a.forces);
      std::string item;
      while (std::getline(ss, item, ',')) forces.push_back(parse_positive("--forces", item, " (N)"));
      if (forces.empty()) reject("--forces", "no force given");
    }
  }
  const double modulus = a.modulus.empty() ? 1e5 : parse_positive("--modulus", a.modulus, " (Pa)");
  const double nu = a.nu.empty() ? 0.49 : parse_number("--nu", a.nu);
  if (!(nu >= 0.0 && nu <= 0.4999)) {
    reject("--nu", fmt::format("must be in [0, 0.4999], got {}", a.nu));
  }
  std::optional<ThumbSkin> skin;
  if (!a.skin_modulus.empty()) {
    if (a.skin_thickness.empty()) {
      reject("--skin-modulus",
             fmt::format("{} Pa needs a skin layer: give --skin-thickness T (m)", a.skin_modulus));
    }
    ThumbSkin s;
    s.material.youngs_modulus = parse_positive("--skin-modulus", a.skin_modulus, " (Pa)");
    s.material.poissons_ratio = a.skin_nu.empty() ? nu : parse_number("--skin-nu", a.skin_nu);
    if (!(s.material.poissons_ratio >= 0.0 && s.material.poissons_ratio <= 0.4999)) {
      reject("--skin-nu", fmt::format("must be in [0, 0.4999], got {}", a.skin_nu));
    }
    s.thickness = parse_positive("--skin-thickness", a.skin_thickness, " (m)");
    skin = s;
  } else if (!a.skin_thickness.empty() || !a.skin_nu.empty()) {
    reject(a.skin_thickness.empty() ? "--skin-nu" : "--skin-thickness",
           "needs --skin-modulus E (Pa), the skin layer's modulus");
  }
  const fem::ElementKind element =
      a.element.empty() ? fem::ElementKind::kAuto : fem::parse_element_kind(a.element, "--element");
  const std::string dir = a.out.empty() ? "thumb_out" : a.out;
  std::optional<HumanFingerpadData> data;
  if (!a.fit.empty()) data = read_human_fingerpad(a.fit);
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec || !std::filesystem::is_directory(dir)) {
    reject("--out", fmt::format("cannot create the folder \"{}\": {}", dir, ec.message()));
  }

  ThumbStudyOptions options;
  options.level = level;
  options.forces = forces;
  options.youngs_modulus = modulus;
  options.poissons_ratio = nu;
  options.element = element;
  options.skin = skin;
  options.keep_solutions = true;
  const ThumbExperiment e = [&] {
    try {
      return run_thumb_experiment(options, data ? &*data : nullptr, a.quiet ? nullptr : &err);
    } catch (const studies::StudyInputError& x) {
      // the study names its field, the command its option
      static const std::pair<const char*, const char*> kOptions[] = {
          {"level", "--level"},         {"forces", "--forces"},
          {"youngs_modulus", "--modulus"}, {"poissons_ratio", "--nu"},
          {"skin.material", "--skin-modulus"}, {"skin.thickness", "--skin-thickness"}};
      for (const auto& [field, option] : kOptions) {
        if (x.field() == field) reject(option, x.detail());
      }
      throw;
    }
  }();
  const HumanFingerpadData* d = data ? &*data : nullptr;
  const ThumbPictures pic = render_thumb_pictures(e, d);

  // files: all or nothing
  namespace fs = std::filesystem;
  StagedFiles files;
  std::vector<std::pair<double, std::string>> steps;
  for (std::size_t i = 0; i < e.press.points.size(); ++i) {
    if (e.press.points[i].status != fem::SolveStatus::kConverged) continue;
    const std::string name = fmt::format("thumb_{:03d}.vtu", i);
    const std::string path = (fs::path(dir) / name).string();
    const std::string temporary = files.stage("--out", path);
    if (e.skin) {
      // von Mises of each tet with its own layer's material, and the layer index
      fem::write_vtu(temporary, e.thumb.mesh, e.press.materials, e.press.solutions[i]);
    } else {
      fem::write_vtu(temporary, e.thumb.mesh, e.options.material, e.press.solutions[i]);
    }
    steps.emplace_back(e.press.points[i].force, name);
  }
  if (!steps.empty()) {
    files.write_text("--out", (fs::path(dir) / "thumb.pvd").string(), fem::pvd_collection(steps));
  }
  for (auto [name, svg] : {std::pair{"cross_section.svg", &pic.cross_section},
                           std::pair{"contact_area.svg", &pic.contact_area},
                           std::pair{"force_displacement.svg", &pic.force_displacement},
                           std::pair{"e_z.svg", &pic.e_z},
                           std::pair{"pressure_profile.svg", &pic.pressure_profile}}) {
    if (!svg->empty()) files.write_text("--out", (fs::path(dir) / name).string(), *svg);
  }
  files.write_text("--out", (fs::path(dir) / "summary.json").string(), thumb_summary_json(e, d));
  files.commit();

  // the table on stdout
  fmt::print(out, "thumb level {}: {} nodes, {} tets; E = {:.4g} Pa, nu = {:g}, {:.1f} s\n",
             level, e.thumb.mesh.num_nodes(), e.thumb.mesh.num_tets(),
             e.options.material.youngs_modulus, nu, e.seconds);
  if (e.skin) {
    fmt::print(out,
               "layers: skin E = {:.4g} Pa, nu = {:g}, thickness {:g} mm ({} tets) over "
               "subcutaneous E = {:.4g} Pa ({} tets)\n",
               e.skin->material.youngs_modulus, e.skin->material.poissons_ratio,
               1e3 * e.skin->thickness, e.press.skin_tets, e.options.material.youngs_modulus,
               e.thumb.mesh.num_tets() - e.press.skin_tets);
  } else {
    fmt::print(out, "layers: one tissue ({} tets)\n", e.thumb.mesh.num_tets());
  }
  fmt::print(out, "{:>8} {:>10} {:>10} {:>10} {:>9} {:>10} {:>9} {:>10} {:>6}\n", "F (N)",
             "status", "area mm2", "delta mm", "e_z mm", "p_max kPa", "dV/V", "bulge mm",
             "shape");
  bool all = true;
  for (const auto& p : e.press.points) {
    if (p.status != fem::SolveStatus::kConverged) {
      all = false;
      fmt::print(out, "{:>8g} {:>10} residual {:.2e}\n", p.force, fem::to_string(p.status),
                 p.residual);
      continue;
    }
    fmt::print(out, "{:>8g} {:>10} {:>10.2f} {:>10.3f} {:>9.3f} {:>10.2f} {:>9.1e} {:>10.3f} {:>6}\n",
               p.force, "converged", 1e6 * p.contact_area, 1e3 * p.approach, 1e3 * p.e_z,
               1e-3 * p.peak_pressure, p.relative_volume_change, 1e3 * p.side_bulge,
               p.profile.ring_pressure.empty() ? "-" : fem::to_string(p.profile.better));
  }
  if (e.fit_attempted) fmt::print(out, "fit: {}\n", e.fit_note);
  fmt::print(out, "wrote {}/ (thumb_*.vtu, thumb.pvd, *.svg, summary.json)\n", dir);
  if (!all) {
    fmt::print(err, "softgrasp: some forces did not converge (see {}/summary.json)\n", dir);
    return kExitNotConverged;
  }
  return kExitOk;
}

}  // namespace softgrasp::cli
