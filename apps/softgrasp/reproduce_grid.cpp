#include "reproduce_grid.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <nlohmann/json.hpp>

namespace softgrasp::cli {
namespace {

using json = nlohmann::json;
using studies::GridCell;
using studies::GridRow;
using studies::GridSetup;
using studies::SensitivityGrid;

json opt(const std::optional<double>& v) { return v ? json(*v) : json(nullptr); }

std::string num(const std::optional<double>& v, const char* spec = "{:.4g}") {
  return v ? fmt::format(fmt::runtime(spec), *v) : std::string("n/a");
}

std::string offset_label(const GridSetup& s) {
  if (s.axis == studies::OffsetAxis::kNone) return "none";
  return fmt::format("{} {:+g} mm {}", studies::to_string(s.axis), s.offset * 1e3,
                     studies::to_string(s.sense));
}

std::string setup_label(const SensitivityGrid& g, const GridSetup& s) {
  return fmt::format("{} pad, {}, μ = {:g}, {}, offset {}", g.pads[s.pad].name,
                     studies::to_string(s.model), s.friction_coefficient, s.ellipsoid.name,
                     offset_label(s));
}

std::string matches_label(const GridRow& row) {
  std::vector<std::string> m;
  if (row.linf_values_match) m.emplace_back("L∞ values");
  if (row.linf_ratios_match) m.emplace_back("L∞ ratios");
  if (row.l1_values_match) m.emplace_back("L1 values");
  if (row.l1_ratios_match) m.emplace_back("L1 ratios");
  std::string s;
  for (const std::string& x : m) s += (s.empty() ? "" : ", ") + x;
  return s.empty() ? "–" : s;
}

}  // namespace

void add_sensitivity_grid_section(const studies::PaperGrid& paper_grid,
                                  const grasp::PaperExperimentResult& experiment, json& report,
                                  std::string& md) {
  const SensitivityGrid& grid = paper_grid.grid;
  const auto& o = grid.options;
  const double tol_pct = o.tolerance * 100.0;
  const double deg = 180.0 / std::numbers::pi;

  // --- report.json
  json j;
  j["registration"] =
      "fixed before it was computed (issue 16); every cell is reported; the report's defaults "
      "(the baseline row) stay the paper's stated setup";
  j["normal_force"] = grid.normal_force;
  j["torque_scale"] = grid.torque_scale;
  j["cube_edge"] = grid.cube_edge;
  j["tolerance"] = o.tolerance;
  json pads = json::array();
  for (const studies::GridPad& pad : grid.pads) {
    json patches = json::array();
    for (const studies::GridPatch& p : pad.patches) {
      const bool ok = p.status == fem::SolveStatus::kConverged;
      patches.push_back({{"location", fem::to_string(p.location)},
                         {"angle_deg", p.angle * deg},
                         {"angle_choice", "ours: the paper does not state its pad locations"},
                         {"status", fem::to_string(p.status)},
                         {"e_z", ok ? json(p.e_z) : json(nullptr)},
                         {"contact_radius", ok ? json(p.contact_radius) : json(nullptr)},
                         {"mesh_nodes", p.mesh_nodes}});
    }
    pads.push_back({{"name", pad.name},
                    {"description", pad.description},
                    {"mu_independent", pad.mu_independent},
                    {"patches", patches}});
  }
  j["pads"] = pads;
  if (paper_grid.link_tip) {
    const auto& f = *paper_grid.link_tip;
    j["link_tip_fit"] = {{"file", f.file.string()},
                         {"cap_radius", f.capsule.cap_radius},
                         {"junction_x", f.capsule.junction_x},
                         {"shaft_length", f.capsule.shaft_length},
                         {"base_radius", f.capsule.base_radius},
                         {"thickness", f.capsule.thickness},
                         {"rings", f.rings},
                         {"cap_rings", f.cap_rings},
                         {"vertices_per_ring", f.vertices_per_ring},
                         {"cap_residual", f.cap_residual},
                         {"shaft_residual", f.shaft_residual},
                         {"seconds", paper_grid.link_tip_seconds}};
  }
  json ellipsoids = json::array();
  for (const auto& e : o.ellipsoid_sets) {
    ellipsoids.push_back({{"name", e.name},
                          {"pattern", e.pattern == EllipsoidPattern::kGraspIt20 ? "graspit20"
                                                                                : "even"},
                          {"points", e.points}});
  }
  json offsets_mm = json::array();
  for (double d : o.offsets) offsets_mm.push_back(d * 1e3);
  json pinches = json::array();
  for (const studies::DlrPinch& p : paper_grid.pinches) {
    json dofs = json::array();
    for (Eigen::Index k = 0; k < p.dof_values.size(); ++k) dofs.push_back(p.dof_values(k) * deg);
    pinches.push_back({{"location", fem::to_string(p.location)},
                       {"found", p.found},
                       {"reason", p.found ? json(nullptr) : json(p.reason)},
                       {"dof_values_deg", dofs},
                       {"azimuth_a_deg", p.azimuth_a * deg},
                       {"azimuth_b_deg", p.azimuth_b * deg},
                       {"axes_angle_on_face_deg", p.axes_angle_on_face},
                       {"residual", p.residual},
                       {"cube_centre_in_palm",
                        {p.cube_in_palm.translation().x(), p.cube_in_palm.translation().y(),
                         p.cube_in_palm.translation().z()}},
                       {"starts_tried", p.starts_tried},
                       {"starts_converged", p.starts_converged}});
  }
  if (!paper_grid.pinches.empty()) j["dlr_hand_pinches"] = pinches;
  json pad_names = json::array();
  for (const auto& pad : grid.pads) pad_names.push_back(pad.name);
  j["axes"] = {{"pad", pad_names},
               {"model", {"finite_area", "soft_finger"}},
               {"friction_coefficient", o.friction_coefficients},
               {"ellipsoid", ellipsoids},
               {"offset_axis", {"none", "y", "z"}},
               {"offset_sense", {"together", "opposite"}},
               {"offset_magnitudes_mm", offsets_mm}};
  j["not_in_grid"] = paper_grid.not_in_grid;
  json rows = json::array();
  std::vector<const GridRow*> matching;
  for (const GridRow& row : grid.rows) {
    json cells = json::array();
    for (const GridCell& c : row.cells) {
      cells.push_back({{"location", fem::to_string(c.location)},
                       {"epsilon_l1", opt(c.quality.epsilon_l1)},
                       {"epsilon_linf", opt(c.quality.epsilon_linf)},
                       {"volume_l1", opt(c.quality.volume_l1)},
                       {"linf_ratio_to_flat", opt(c.linf_ratio_to_flat)},
                       {"l1_ratio_to_flat", opt(c.l1_ratio_to_flat)},
                       {"paper_value", c.paper_value},
                       {"paper_ratio_to_flat", c.paper_ratio_to_flat},
                       {"linf_matches_paper", c.linf_matches_paper},
                       {"l1_matches_paper", c.l1_matches_paper},
                       {"on_face", c.on_face},
                       {"reason", c.quality.reason.empty() ? json(nullptr)
                                                           : json(c.quality.reason)}});
    }
    const GridSetup& s = row.setup;
    rows.push_back({{"pad", grid.pads[s.pad].name},
                    {"model", studies::to_string(s.model)},
                    {"friction_coefficient", s.friction_coefficient},
                    {"ellipsoid", s.ellipsoid.name},
                    {"offset_axis", studies::to_string(s.axis)},
                    {"offset_sense", s.axis == studies::OffsetAxis::kNone
                                         ? json(nullptr)
                                         : json(studies::to_string(s.sense))},
                    {"offset_mm", s.offset * 1e3},
                    {"knobs_moved", row.knobs_moved},
                    {"matches",
                     {{"linf_values", row.linf_values_match},
                      {"linf_ratios", row.linf_ratios_match},
                      {"l1_values", row.l1_values_match},
                      {"l1_ratios", row.l1_ratios_match}}},
                    {"cells", cells}});
    if (row.any_match()) matching.push_back(&row);
  }
  j["rows"] = rows;

  // per location: the range of ε over the grid and the cell nearest the paper (L∞)
  json ranges = json::array();
  std::string range_md;
  for (std::size_t l = 0; l < experiment.locations.size(); ++l) {
    double lo_inf = std::numeric_limits<double>::infinity();
    double hi_inf = -lo_inf;
    double lo_1 = lo_inf;
    double hi_1 = -lo_inf;
    const GridRow* nearest = nullptr;
    double nearest_gap = std::numeric_limits<double>::infinity();
    double paper = 0.0;
    for (const GridRow& row : grid.rows) {
      const GridCell& c = row.cells[l];
      paper = c.paper_value;
      if (c.quality.epsilon_linf) {
        lo_inf = std::min(lo_inf, *c.quality.epsilon_linf);
        hi_inf = std::max(hi_inf, *c.quality.epsilon_linf);
        const double gap = std::abs(*c.quality.epsilon_linf / c.paper_value - 1.0);
        if (gap < nearest_gap) {
          nearest_gap = gap;
          nearest = &row;
        }
      }
      if (c.quality.epsilon_l1) {
        lo_1 = std::min(lo_1, *c.quality.epsilon_l1);
        hi_1 = std::max(hi_1, *c.quality.epsilon_l1);
      }
    }
    const char* name = fem::to_string(experiment.locations[l].location);
    if (nearest == nullptr) {
      ranges.push_back({{"location", name}, {"epsilon_linf", nullptr}});
      range_md += fmt::format("| {} | {:.3f} | n/a | n/a | n/a |\n", name, paper);
      continue;
    }
    ranges.push_back({{"location", name},
                      {"paper_value", paper},
                      {"epsilon_linf_min", lo_inf},
                      {"epsilon_linf_max", hi_inf},
                      {"epsilon_l1_min", lo_1},
                      {"epsilon_l1_max", hi_1},
                      {"nearest_linf_gap", nearest_gap},
                      {"nearest_linf_setup", setup_label(grid, nearest->setup)}});
    range_md += fmt::format("| {} | {:.3f} | {:.4g} – {:.4g} | {:.4g} – {:.4g} | {:+.1f} % ({}) |\n",
                            name, paper, lo_inf, hi_inf, lo_1, hi_1,
                            (*nearest->cells[l].quality.epsilon_linf / paper - 1.0) * 100.0,
                            setup_label(grid, nearest->setup));
  }
  json matches = json::array();
  for (const GridRow* row : matching) {
    matches.push_back({{"row", row - grid.rows.data()},
                       {"setup", setup_label(grid, row->setup)},
                       {"knobs_moved", row->knobs_moved},
                       {"what", matches_label(*row)},
                       {"evidence", row->knobs_moved < 2}});
  }
  j["summary"] = {{"rows", grid.rows.size()},
                  {"cells", grid.rows.size() * experiment.locations.size()},
                  {"linf_cell_matches", grid.linf_cell_matches()},
                  {"l1_cell_matches", grid.l1_cell_matches()},
                  {"matching_setups", matches},
                  {"ranges", ranges}};
  j["seconds"] = grid.seconds;
  report["sensitivity_grid"] = j;

  // --- report.md
  md += "\n## Sensitivity grid (pre-registered)\n\n";
  md += fmt::format(
      "What the paper leaves unstated, varied on a grid fixed before it was computed (issue 16), "
      "every cell shown: the pad geometry (below), contact model (finite area, soft finger), "
      "μ ∈ {{{}}}, the soft-finger ellipsoid set ({}), and contact offsets of ±{} mm along either "
      "face axis (y or z), both contacts together or in opposite senses. Fixed: ρ = {:.4g} mm, "
      "f_n = {:g} N. The location angles are our own choice (built-in pad: ",
      fmt::join(o.friction_coefficients, ", "),
      [&] {
        std::string s;
        for (const auto& e : o.ellipsoid_sets) {
          s += fmt::format("{}{} ({} points)", s.empty() ? "" : ", ", e.name, e.points);
        }
        return s;
      }(),
      [&] {
        std::string s;
        for (double d : o.offsets) s += fmt::format("{}{:g}", s.empty() ? "" : ", ", d * 1e3);
        return s;
      }(),
      grid.torque_scale * 1e3, grid.normal_force);
  for (std::size_t l = 0; l < experiment.locations.size(); ++l) {
    md += fmt::format("{}{} {:g}°", l ? ", " : "",
                      fem::to_string(experiment.locations[l].location),
                      experiment.locations[l].site.angle * deg);
  }
  md += fmt::format(
      "; the paper states none). The first row is the report's own setting (Table I above); "
      "\"knobs\" counts how many knobs a row moves away from it. A value or ratio matches when "
      "it is within {:g} % of the paper's; a match that needs two or more knobs moved together "
      "is no evidence (with enough knobs any target is reached). One FEM patch per location is "
      "reused for every row: {}; an offset moves both patches rigidly on their faces (cells "
      "marked † would hang over a cube edge).\n\n",
      tol_pct,
      grid.pads.front().mu_independent
          ? "a linear pad's normal problem is frictionless, so the patch and e_z do not "
            "depend on μ"
          : "the neo-Hookean patch was solved at the report's μ and is reused for the other μ");
  md += "Pads (one FEM solve per location at f_n, reused by every row):\n\n"
        "| pad | location | angle θ (deg) | e_z (mm) | contact radius (mm) | mesh nodes | status "
        "|\n|---|---|---|---|---|---|---|\n";
  for (const studies::GridPad& pad : grid.pads) {
    for (const studies::GridPatch& p : pad.patches) {
      const bool ok = p.status == fem::SolveStatus::kConverged;
      md += fmt::format("| {} | {} | {:.1f} | {} | {} | {} | {} |\n", pad.name,
                        fem::to_string(p.location), p.angle * deg,
                        ok ? fmt::format("{:.3f}", p.e_z * 1e3) : "n/a",
                        ok ? fmt::format("{:.3f}", p.contact_radius * 1e3) : "n/a", p.mesh_nodes,
                        fem::to_string(p.status));
    }
  }
  md += "\n";
  for (const studies::GridPad& pad : grid.pads) {
    md += fmt::format("* **{}**: {}.\n", pad.name, pad.description);
    if (pad.name == "graspit-link3") {
      md += "  Its locations: flat at the shaft's mid-length (its normal tilted by the taper), "
            "intermediate and round on the cap at the built-in pad's angles; its cap is one "
            "sphere, so those two differ only in where the cap meets the shaft. It is placed on "
            "the face centres directly (the contact normal along ∓x, its across direction along "
            "y), not by a hand.\n";
    }
  }
  if (!paper_grid.pinches.empty()) {
    md += "\nThe GraspIt! DLR hand (its own XML and link geometry) pinching the cube between the "
          "thumb's and the middle finger's link3 tips, a configuration per location (the sites "
          "on opposite faces, on one line with their normals; the nearest to mid-range of the "
          "joints among those that keep the palm and both fingers out of the cube; the other "
          "fingers not checked):\n\n"
          "| location | found | thumb d0, d1, d2 (deg) | middle d6, d7, d8 (deg) | tip azimuths "
          "(deg) | angle of the tip axes on the face (deg) |\n|---|---|---|---|---|---|\n";
    for (const studies::DlrPinch& p : paper_grid.pinches) {
      if (!p.found) {
        md += fmt::format("| {} | no: {} | | | | |\n", fem::to_string(p.location), p.reason);
        continue;
      }
      const auto d = [&](int k) {
        return k < p.dof_values.size() ? p.dof_values(k) * deg : std::nan("");
      };
      md += fmt::format("| {} | yes | {:.1f}, {:.1f}, {:.1f} | {:.1f}, {:.1f}, {:.1f} | {:.1f}, "
                        "{:.1f} | {:.1f} |\n",
                        fem::to_string(p.location), d(0), d(1), d(2), d(6), d(7), d(8),
                        p.azimuth_a * deg, p.azimuth_b * deg, p.axes_angle_on_face);
    }
    md += "\nIts rows have no offset: the configuration fixes where the contacts are.\n";
  }
  if (!paper_grid.not_in_grid.empty()) {
    md += "\nNot in this grid:\n\n";
    for (const std::string& why : paper_grid.not_in_grid) md += fmt::format("* {}\n", why);
  }
  md += "\n";
  md += fmt::format(
      "**Result.** Cells within {:g} % of the paper's value: {} of {} in L∞, {} of {} in L1. ",
      tol_pct, grid.linf_cell_matches(), grid.rows.size() * experiment.locations.size(),
      grid.l1_cell_matches(), grid.rows.size() * experiment.locations.size());
  if (matching.empty()) {
    md += "No setup matches the paper's three values or both of its ratios, in either space.\n\n";
  } else {
    md += "Setups that match the paper's three values or both of its ratios:\n\n";
    for (const GridRow* row : matching) {
      md += fmt::format("* row {}: {} — {}; {} knob{} moved{}\n", row - grid.rows.data(),
                        setup_label(grid, row->setup), matches_label(*row), row->knobs_moved,
                        row->knobs_moved == 1 ? "" : "s",
                        row->knobs_moved >= 2 ? " (two or more knobs together: not evidence)"
                                              : "");
    }
    md += "\n";
  }
  md += "Range over the grid, and the cell nearest the paper in L∞:\n\n"
        "| location | paper | ε L∞ range | ε L1 range | nearest L∞ cell |\n|---|---|---|---|---|\n";
  md += range_md;
  md += "\n| row | pad | model | μ | ellipsoid | offset | knobs |";
  for (const auto& loc : experiment.locations) {
    md += fmt::format(" ε L∞ {} |", fem::to_string(loc.location));
  }
  md += " L∞ ratios |";
  for (const auto& loc : experiment.locations) {
    md += fmt::format(" ε L1 {} |", fem::to_string(loc.location));
  }
  md += " L1 ratios |";
  for (const auto& loc : experiment.locations) {
    md += fmt::format(" vol L1 {} |", fem::to_string(loc.location));
  }
  md += " matches |\n|";
  const std::size_t columns = 7 + 3 * experiment.locations.size() + 3;
  for (std::size_t k = 0; k < columns; ++k) md += "---|";
  md += "\n";
  for (const GridRow& row : grid.rows) {
    const GridSetup& s = row.setup;
    md += fmt::format("| {} | {} | {} | {:g} | {} | {} | {} |", &row - grid.rows.data(),
                      grid.pads[s.pad].name, s.model == studies::GridContactModel::kFiniteArea ? "finite area"
                                                                         : "soft finger",
                      s.friction_coefficient, s.ellipsoid.name, offset_label(s), row.knobs_moved);
    const auto mark = [](const GridCell& c, bool match) {
      return std::string(match ? " ✓" : "") + (c.on_face ? "" : " †");
    };
    const auto ratios = [&](bool linf) {
      std::string r;
      for (const GridCell& c : row.cells) {
        if (c.location == fem::PadLocation::kFlat) continue;
        r += fmt::format("{}{}", r.empty() ? "" : " : ",
                         num(linf ? c.linf_ratio_to_flat : c.l1_ratio_to_flat, "{:.3f}"));
      }
      return r.empty() ? std::string("–") : r;
    };
    for (const GridCell& c : row.cells) {
      md += fmt::format(" {}{} |", num(c.quality.epsilon_linf), mark(c, c.linf_matches_paper));
    }
    md += fmt::format(" {} |", ratios(true));
    for (const GridCell& c : row.cells) {
      md += fmt::format(" {}{} |", num(c.quality.epsilon_l1), mark(c, c.l1_matches_paper));
    }
    md += fmt::format(" {} |", ratios(false));
    for (const GridCell& c : row.cells) md += fmt::format(" {} |", num(c.quality.volume_l1));
    md += fmt::format(" {} |\n", matches_label(row));
  }
  md += fmt::format(
      "\n✓: within {:g} % of the paper's value. Ratios are to the row's flat cell (paper: ",
      tol_pct);
  bool first = true;
  for (const GridCell& c : grid.rows.empty() ? std::vector<GridCell>{} : grid.rows.front().cells) {
    if (c.location == fem::PadLocation::kFlat) continue;
    md += fmt::format("{}{:.3f}", first ? "" : " : ", c.paper_ratio_to_flat);
    first = false;
  }
  md += fmt::format("). Grid time {:.1f} s.\n", grid.seconds);
  for (const GridRow& row : grid.rows) {
    for (const GridCell& c : row.cells) {
      if (!c.quality.epsilon_linf || !c.quality.epsilon_l1) {
        md += fmt::format("* row {} {}: {}\n", &row - grid.rows.data(),
                          fem::to_string(c.location), c.quality.reason);
      }
    }
  }
}

}  // namespace softgrasp::cli
