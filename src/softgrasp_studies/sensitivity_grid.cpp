#include "softgrasp/studies/sensitivity_grid.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <exception>
#include <thread>

#include <fmt/format.h>

#include "softgrasp/core/error.hpp"
#include "softgrasp/studies/paper_reproduction.hpp"
#include "softgrasp/wrench/grasp_quality.hpp"
#include "softgrasp/wrench/grasp_wrench_space.hpp"

namespace softgrasp::studies {
namespace {

void validate(const SensitivityGridOptions& o) {
  if (o.friction_coefficients.empty()) {
    throw InvalidInput("sensitivity grid: friction_coefficients: must not be empty");
  }
  for (double mu : o.friction_coefficients) {
    if (!(std::isfinite(mu) && mu > 0.0)) {
      throw InvalidInput(
          fmt::format("sensitivity grid: friction_coefficients: must be > 0, got {}", mu));
    }
  }
  if (o.ellipsoid_sets.empty()) {
    throw InvalidInput("sensitivity grid: ellipsoid_sets: must not be empty");
  }
  for (const EllipsoidSet& e : o.ellipsoid_sets) {
    if (e.points < 5 || (e.pattern == EllipsoidPattern::kGraspIt20 && e.points != 20)) {
      throw InvalidInput(fmt::format(
          "sensitivity grid: ellipsoid_sets \"{}\": points must be >= 5 (20 for graspit20), "
          "got {}",
          e.name, e.points));
    }
  }
  for (double d : o.offsets) {
    if (!(std::isfinite(d) && d > 0.0)) {
      throw InvalidInput(fmt::format("sensitivity grid: offsets: must be > 0, got {}", d));
    }
  }
  if (!(o.tolerance > 0.0 && o.tolerance < 1.0)) {
    throw InvalidInput(
        fmt::format("sensitivity grid: tolerance: must be in (0, 1), got {}", o.tolerance));
  }
  if (o.max_hull_points < 10) {
    throw InvalidInput(fmt::format("sensitivity grid: max_hull_points: must be >= 10, got {}",
                                   o.max_hull_points));
  }
  if (o.threads < 0) {
    throw InvalidInput(
        fmt::format("sensitivity grid: threads: must be >= 0, got {}", o.threads));
  }
}

// The registered setups: the baseline first, then pad × model × μ × ellipsoid × offset in that order
// (offset: none, then axis y, z × sense together, opposite × d = −max … −min, +min … +max).
std::vector<GridSetup> registered_setups(const SensitivityGridOptions& o,
                                         const std::vector<GridPad>& pads) {
  std::vector<double> signed_offsets;
  std::vector<double> magnitudes = o.offsets;
  std::sort(magnitudes.begin(), magnitudes.end());
  for (auto it = magnitudes.rbegin(); it != magnitudes.rend(); ++it) signed_offsets.push_back(-*it);
  for (double d : magnitudes) signed_offsets.push_back(d);
  std::vector<GridSetup> setups;
  for (std::size_t pad = 0; pad < pads.size(); ++pad) {
  for (GridContactModel model : {GridContactModel::kFiniteArea, GridContactModel::kSoftFinger}) {
    for (double mu : o.friction_coefficients) {
      for (const EllipsoidSet& e : o.ellipsoid_sets) {
        GridSetup s;
        s.pad = pad;
        s.model = model;
        s.friction_coefficient = mu;
        s.ellipsoid = e;
        setups.push_back(s);
        if (!pads[pad].offsets) continue;
        for (OffsetAxis axis : {OffsetAxis::kY, OffsetAxis::kZ}) {
          for (OffsetSense sense : {OffsetSense::kTogether, OffsetSense::kOpposite}) {
            for (double d : signed_offsets) {
              GridSetup t = s;
              t.axis = axis;
              t.sense = sense;
              t.offset = d;
              setups.push_back(t);
            }
          }
        }
      }
    }
  }
  }
  return setups;
}

int knobs_moved(const GridSetup& s, const SensitivityGridOptions& o) {
  return int(s.pad != 0) + int(s.model != GridContactModel::kFiniteArea) +
         int(s.friction_coefficient != o.friction_coefficients.front()) +
         int(s.ellipsoid.name != o.ellipsoid_sets.front().name) + int(s.axis != OffsetAxis::kNone);
}

Vec3 offset_vector(const GridSetup& s) {
  switch (s.axis) {
    case OffsetAxis::kY: return Vec3(0.0, s.offset, 0.0);
    case OffsetAxis::kZ: return Vec3(0.0, 0.0, s.offset);
    case OffsetAxis::kNone: break;
  }
  return Vec3::Zero();
}

bool within(double value, double target, double tolerance) {
  return std::abs(value / target - 1.0) <= tolerance;
}

void append_reason(std::string& reason, const std::string& more) {
  if (!reason.empty()) reason += "; ";
  reason += more;
}

// Whether every point of the contact lies on the face (|y|, |z| ≤ L/2, with 1 nm slack for
// the mapping's round-off).
bool on_face(const Vec3& cop, const PointMatrix& boundary, double half_edge) {
  const auto inside = [&](double y, double z) {
    return std::abs(y) <= half_edge + 1e-9 && std::abs(z) <= half_edge + 1e-9;
  };
  if (!inside(cop.y(), cop.z())) return false;
  for (Eigen::Index i = 0; i < boundary.rows(); ++i) {
    if (!inside(boundary(i, 1), boundary(i, 2))) return false;
  }
  return true;
}

}  // namespace

const char* to_string(GridContactModel model) {
  return model == GridContactModel::kFiniteArea ? "finite_area" : "soft_finger";
}

const char* to_string(OffsetAxis axis) {
  switch (axis) {
    case OffsetAxis::kY: return "y";
    case OffsetAxis::kZ: return "z";
    case OffsetAxis::kNone: break;
  }
  return "none";
}

const char* to_string(OffsetSense sense) {
  return sense == OffsetSense::kTogether ? "together" : "opposite";
}

int SensitivityGrid::linf_cell_matches() const {
  int n = 0;
  for (const GridRow& row : rows) {
    for (const GridCell& c : row.cells) n += int(c.linf_matches_paper);
  }
  return n;
}

int SensitivityGrid::l1_cell_matches() const {
  int n = 0;
  for (const GridRow& row : rows) {
    for (const GridCell& c : row.cells) n += int(c.l1_matches_paper);
  }
  return n;
}

grasp::GraspQualityValues evaluate_grid_setup(const GridPatch& point, const GridSetup& setup,
                                              double torque_scale, std::int64_t max_hull_points,
                                              bool with_volume) {
  grasp::GraspQualityValues v;
  const Vec3 shift_a = offset_vector(setup);
  const Vec3 shift_b = setup.sense == OffsetSense::kTogether ? shift_a : Vec3(-shift_a);
  const double mu = setup.friction_coefficient;
  // finger A pushes along −x into the face x = +L/2, finger B along +x (paper_experiment.hpp)
  const Vec3 cop_a = point.pressure_center_a + shift_a;
  const Vec3 cop_b = point.pressure_center_b + shift_b;
  try {
    std::vector<Contact> contacts;
    if (setup.model == GridContactModel::kSoftFinger) {
      contacts = {Contact::soft_finger(cop_a, -Vec3::UnitX(), mu, point.e_z),
                  Contact::soft_finger(cop_b, Vec3::UnitX(), mu, point.e_z)};
    } else {
      const PointMatrix boundary_a = point.boundary_a.rowwise() + shift_a.transpose();
      const PointMatrix boundary_b = point.boundary_b.rowwise() + shift_b.transpose();
      contacts = {Contact::finite_area(cop_a, -Vec3::UnitX(), mu, point.e_z, boundary_a),
                  Contact::finite_area(cop_b, Vec3::UnitX(), mu, point.e_z, boundary_b)};
    }
    const Grasp grasp(contacts, Vec3::Zero(), torque_scale);
    WrenchSetOptions sets;
    sets.ellipsoid_pattern = setup.ellipsoid.pattern;
    sets.ellipsoid_points = setup.ellipsoid.points;
    std::vector<WrenchMatrix> wrench_sets = compute_contact_wrench_sets(grasp, sets);
    const GraspWrenchSpace l1(wrench_sets, GwsType::kL1);
    const GraspWrenchSpace linf(std::move(wrench_sets), GwsType::kLinf);
    const auto take = [&](const GraspWrenchSpace& gws, std::optional<double>& eps,
                          const char* name) {
      const EpsilonResult e = compute_epsilon(gws);
      if (e.status == QualityStatus::kFailed) {
        append_reason(v.reason, fmt::format("{} epsilon: {}", name, e.reason));
        return;
      }
      eps = e.epsilon;
      if (e.status == QualityStatus::kBracketed) {
        append_reason(v.reason, fmt::format("{} epsilon bracketed: {}", name, e.reason));
      }
    };
    take(l1, v.epsilon_l1, "l1");
    take(linf, v.epsilon_linf, "linf");
    if (with_volume) {
      VolumeOptions vo;
      vo.max_hull_points = max_hull_points;
      const VolumeResult vol = compute_volume(l1, vo);
      v.volume_l1 = vol.volume;
      if (!vol.volume) append_reason(v.reason, fmt::format("l1 volume: {}", vol.reason));
    }
  } catch (const std::exception& e) {
    v = grasp::GraspQualityValues{};
    v.reason = fmt::format("quality failed: {}", e.what());
  }
  return v;
}

GridPad built_in_grid_pad(const grasp::PaperExperimentResult& r) {
  compute_table1(r);  // refuses a location without a point at the Table I force
  GridPad pad;
  pad.name = "built-in";
  pad.description = fmt::format(
      "the built-in pad ({:g}×{:g}×{:g} mm semi-axes, {:g} mm layer) held by the built-in hand",
      r.options.pad.length * 1e3, r.options.pad.half_width * 1e3, r.options.pad.depth * 1e3,
      r.options.pad.thickness * 1e3);
  pad.normal_force = r.options.table_force;
  pad.mu_independent = r.options.material == grasp::PadMaterial::kLinear;
  for (const auto& loc : r.locations) {
    const auto& p = loc.points[static_cast<std::size_t>(loc.index_of(r.options.table_force))];
    GridPatch g;
    g.location = loc.location;
    g.angle = loc.site.angle;
    g.status = p.status;
    g.e_z = p.e_z;
    g.contact_radius = p.contact_radius;
    g.mesh_nodes = loc.mesh_nodes;
    g.pressure_center_a = p.pressure_center;
    g.boundary_a = p.boundary;
    g.pressure_center_b = p.pressure_center_b;
    g.boundary_b = p.boundary_b;
    pad.patches.push_back(std::move(g));
  }
  return pad;
}

SensitivityGrid compute_sensitivity_grid(const grasp::PaperExperimentResult& r,
                                         const SensitivityGridOptions& options) {
  return compute_sensitivity_grid({built_in_grid_pad(r)}, r.torque_scale, r.options.cube_edge,
                                  options);
}

SensitivityGrid compute_sensitivity_grid(const std::vector<GridPad>& pads, double torque_scale,
                                         double cube_edge,
                                         const SensitivityGridOptions& options) {
  validate(options);
  if (pads.empty() || pads.front().patches.empty()) {
    throw InvalidInput("sensitivity grid: pads: need at least one pad with a patch");
  }
  for (const GridPad& pad : pads) {
    bool same = pad.patches.size() == pads.front().patches.size() &&
                pad.normal_force == pads.front().normal_force;
    for (std::size_t l = 0; same && l < pad.patches.size(); ++l) {
      same = pad.patches[l].location == pads.front().patches[l].location;
    }
    if (!same) {
      throw InvalidInput(fmt::format(
          "sensitivity grid: pads: pad \"{}\" must have the locations and normal force of pad "
          "\"{}\"",
          pad.name, pads.front().name));
    }
  }
  if (!(std::isfinite(torque_scale) && torque_scale > 0.0)) {
    throw InvalidInput(
        fmt::format("sensitivity grid: torque_scale: must be > 0, got {}", torque_scale));
  }
  if (!(std::isfinite(cube_edge) && cube_edge > 0.0)) {
    throw InvalidInput(fmt::format("sensitivity grid: cube_edge: must be > 0, got {}", cube_edge));
  }
  const auto start = std::chrono::steady_clock::now();
  SensitivityGrid grid;
  grid.options = options;
  grid.normal_force = pads.front().normal_force;
  grid.torque_scale = torque_scale;
  grid.cube_edge = cube_edge;
  grid.pads = pads;
  const std::size_t locations = pads.front().patches.size();
  const double flat_paper = paper_table1_value(fem::PadLocation::kFlat);
  for (const GridSetup& s : registered_setups(options, pads)) {
    GridRow row;
    row.setup = s;
    row.knobs_moved = knobs_moved(s, options);
    for (std::size_t l = 0; l < locations; ++l) {
      GridCell c;
      c.location = pads.front().patches[l].location;
      c.paper_value = paper_table1_value(c.location);
      c.paper_ratio_to_flat = c.paper_value / flat_paper;
      row.cells.push_back(c);
    }
    grid.rows.push_back(std::move(row));
  }

  // the cells, in parallel: each writes only its own slot
  const std::size_t count = grid.rows.size() * locations;
  std::atomic<std::size_t> next{0};
  const auto work = [&] {
    for (std::size_t k = next++; k < count; k = next++) {
      GridRow& row = grid.rows[k / locations];
      GridCell& c = row.cells[k % locations];
      const GridPatch& p = grid.pads[row.setup.pad].patches[k % locations];
      if (!p.missing.empty()) {
        c.quality.reason = p.missing;
        continue;
      }
      if (p.status != fem::SolveStatus::kConverged) {
        c.quality.reason = fmt::format("FEM solve not converged at {} N: status {}",
                                       grid.normal_force, fem::to_string(p.status));
        continue;
      }
      // a "together" offset moves the whole grasp by t: w ↦ [f; (τ + t × f)/ρ], a shear of
      // determinant 1, so the L1 volume is the unshifted row's (taken below, after the loop)
      const bool shear = row.setup.axis != OffsetAxis::kNone &&
                         row.setup.sense == OffsetSense::kTogether;
      c.quality = evaluate_grid_setup(p, row.setup, grid.torque_scale, options.max_hull_points,
                                      !shear);
      const Vec3 shift_a = offset_vector(row.setup);
      const Vec3 shift_b =
          row.setup.sense == OffsetSense::kTogether ? shift_a : Vec3(-shift_a);
      const double half = grid.cube_edge / 2.0;
      c.on_face = on_face(p.pressure_center_a + shift_a,
                          p.boundary_a.rowwise() + shift_a.transpose(), half) &&
                  on_face(p.pressure_center_b + shift_b,
                          p.boundary_b.rowwise() + shift_b.transpose(), half);
    }
  };
  unsigned threads = options.threads > 0 ? static_cast<unsigned>(options.threads)
                                         : std::max(1u, std::thread::hardware_concurrency());
  threads = std::min<unsigned>(threads, static_cast<unsigned>(std::max<std::size_t>(count, 1)));
  std::vector<std::thread> pool;
  for (unsigned t = 1; t < threads; ++t) pool.emplace_back(work);
  work();  // evaluate_grid_setup reports its failures in the cell, so nothing escapes a thread
  for (std::thread& t : pool) t.join();
  // the volumes of the "together" rows: their unshifted row's (the rows of one pad, model, μ
  // and set follow their unshifted row)
  const GridRow* unshifted = nullptr;
  for (GridRow& row : grid.rows) {
    if (row.setup.axis == OffsetAxis::kNone) {
      unshifted = &row;
      continue;
    }
    if (row.setup.sense != OffsetSense::kTogether) continue;
    for (std::size_t l = 0; l < locations; ++l) {
      GridCell& c = row.cells[l];
      if (!c.quality.epsilon_l1 && !c.quality.epsilon_linf) continue;  // no patch, no values
      c.quality.volume_l1 = unshifted->cells[l].quality.volume_l1;
      if (!c.quality.volume_l1) {
        append_reason(c.quality.reason, "l1 volume: as the unshifted row's, not computed");
      }
    }
  }

  // matches and ratios
  const double tol = options.tolerance;
  for (GridRow& row : grid.rows) {
    const GridCell* flat = nullptr;
    for (const GridCell& c : row.cells) {
      if (c.location == fem::PadLocation::kFlat) flat = &c;
    }
    bool linf_values = !row.cells.empty();
    bool l1_values = !row.cells.empty();
    bool linf_ratios = flat != nullptr && row.cells.size() > 1;
    bool l1_ratios = linf_ratios;
    for (GridCell& c : row.cells) {
      const auto& q = c.quality;
      c.linf_matches_paper = q.epsilon_linf && within(*q.epsilon_linf, c.paper_value, tol);
      c.l1_matches_paper = q.epsilon_l1 && within(*q.epsilon_l1, c.paper_value, tol);
      linf_values = linf_values && c.linf_matches_paper;
      l1_values = l1_values && c.l1_matches_paper;
      if (flat != nullptr && flat->quality.epsilon_linf && *flat->quality.epsilon_linf > 0.0 &&
          q.epsilon_linf) {
        c.linf_ratio_to_flat = *q.epsilon_linf / *flat->quality.epsilon_linf;
      }
      if (flat != nullptr && flat->quality.epsilon_l1 && *flat->quality.epsilon_l1 > 0.0 &&
          q.epsilon_l1) {
        c.l1_ratio_to_flat = *q.epsilon_l1 / *flat->quality.epsilon_l1;
      }
      if (&c == flat) continue;
      linf_ratios = linf_ratios && c.linf_ratio_to_flat &&
                    within(*c.linf_ratio_to_flat, c.paper_ratio_to_flat, tol);
      l1_ratios = l1_ratios && c.l1_ratio_to_flat &&
                  within(*c.l1_ratio_to_flat, c.paper_ratio_to_flat, tol);
    }
    row.linf_values_match = linf_values;
    row.l1_values_match = l1_values;
    row.linf_ratios_match = linf_ratios;
    row.l1_ratios_match = l1_ratios;
  }
  grid.seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return grid;
}

}  // namespace softgrasp::studies
