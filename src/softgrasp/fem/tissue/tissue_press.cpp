#include "softgrasp/fem/tissue/tissue_press.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <optional>

#include "softgrasp/core/error.hpp"
#include "softgrasp/fem/material/averaged_nodal_pressure.hpp"
#include "softgrasp/fem/contact/newton_contact.hpp"

namespace softgrasp::fem {

bool TissuePress::all_converged() const {
  return std::all_of(points.begin(), points.end(),
                     [](const TissuePressPoint& p) { return p.status == SolveStatus::kConverged; });
}

namespace {

void validate(const Vec3& pad_point, const Vec3& pad_normal, const TissuePressOptions& o) {
  if (o.forces.empty()) throw InvalidInput("tissue press: forces: the list is empty");
  for (std::size_t i = 0; i < o.forces.size(); ++i) {
    if (!(o.forces[i] > 0.0) || !std::isfinite(o.forces[i])) {
      throw InvalidInput(
          fmt::format("tissue press: forces[{}]: must be finite and > 0 N, got {}", i, o.forces[i]));
    }
  }
  if (!pad_point.allFinite()) {
    throw InvalidInput(fmt::format("tissue press: pad_point: must be finite, got ({}, {}, {})",
                                   pad_point.x(), pad_point.y(), pad_point.z()));
  }
  if (!pad_normal.allFinite() || !(pad_normal.norm() > 0.0)) {
    throw InvalidInput(
        fmt::format("tissue press: pad_normal: must be finite and non-zero, got ({}, {}, {})",
                    pad_normal.x(), pad_normal.y(), pad_normal.z()));
  }
  if (!(o.load_step_force > 0.0) || !std::isfinite(o.load_step_force)) {
    throw InvalidInput(fmt::format(
        "tissue press: load_step_force: must be finite and > 0 N, got {}", o.load_step_force));
  }
  if (o.profile_rings < 2) {
    throw InvalidInput(
        fmt::format("tissue press: profile_rings: must be >= 2, got {}", o.profile_rings));
  }
  if (!(o.bulge_zone_factor >= 1.0) || !std::isfinite(o.bulge_zone_factor)) {
    throw InvalidInput(fmt::format("tissue press: bulge_zone_factor: must be finite and >= 1, got {}",
                                   o.bulge_zone_factor));
  }
}

// The per-tet materials: one material, or {material, skin} on tet_layer (validated).
MaterialField tissue_field(const TetMesh& mesh, const TissuePressOptions& o, int& skin_tets) {
  skin_tets = 0;
  if (!o.skin) return uniform_material_field(mesh, o.material);
  fem::validate(*o.skin, "tissue press: skin");
  if (o.tet_layer.empty()) {
    throw InvalidInput(
        "tissue press: skin: the mesh has no skin layer (tet_layer is empty); make the thumb with "
        "skin_thickness or give tet_layer");
  }
  if (static_cast<Eigen::Index>(o.tet_layer.size()) != mesh.num_tets()) {
    throw InvalidInput(
        fmt::format("tissue press: tet_layer: must have one entry per tet ({}), got {}",
                    mesh.num_tets(), o.tet_layer.size()));
  }
  for (std::size_t t = 0; t < o.tet_layer.size(); ++t) {
    const int l = o.tet_layer[t];
    if (l != 0 && l != 1) {
      throw InvalidInput(fmt::format(
          "tissue press: tet_layer[{}]: must be 0 (subcutaneous) or 1 (skin), got {}", t, l));
    }
    skin_tets += l;
  }
  if (skin_tets == 0) {
    throw InvalidInput(
        "tissue press: skin: the mesh has no skin layer (no tet has tet_layer 1); make the thumb "
        "with a larger skin_thickness");
  }
  MaterialField field{{o.material, *o.skin}, o.tet_layer};
  fem::validate(field, mesh, "tissue press: layers");
  return field;
}

// The measures of a converged solve.
void measure(const TetMesh& mesh, const RigidPlane& plane, const PlaneContactResult& r,
             const TissuePressOptions& o, TissuePressPoint& p) {
  const ContactPatch& patch = r.patch;
  const Vec3 m = plane.normal.normalized();
  p.approach = r.approach;
  p.contact_area = patch.area;
  p.contact_radius = patch.contact_radius;
  p.peak_pressure = patch.peak_pressure;
  p.max_torque = patch.max_torque;
  p.e_z = patch.e_z;
  p.contact_nodes = static_cast<int>(patch.nodes.size());
  p.force_balance = std::abs(r.traction.sum() - p.force) / p.force;
  p.volume_change = compute_volume_change(mesh, r.displacement);
  p.relative_volume_change = p.volume_change / mesh.volume();

  // radial profile about the COP, radii in the plane
  const Vec3 cop = patch.pressure_center;
  auto in_plane = [&m](const Vec3& d) { return Vec3(d - d.dot(m) * m); };
  std::vector<double> radius;
  std::vector<double> force;
  double max_r = 0.0;
  for (int i : patch.nodes) {
    const Vec3 x = mesh.nodes().row(i).transpose() + r.displacement.row(i).transpose();
    const double ri = in_plane(x - cop).norm();
    radius.push_back(ri);
    force.push_back(std::max(0.0, r.traction(i)));
    max_r = std::max(max_r, ri);
  }
  // mean spacing of the contact nodes (the patch area shared among them)
  const double spacing =
      patch.nodes.empty() ? 0.0 : std::sqrt(patch.area / static_cast<double>(patch.nodes.size()));
  if (patch.nodes.size() >= 3 && max_r + 0.5 * spacing > 0.0) {
    // rings at least two node spacings wide, so each holds several nodes
    const double outer = max_r + 0.5 * spacing;
    const int rings = std::clamp(static_cast<int>(outer / (2.0 * spacing)), 2, o.profile_rings);
    p.profile = compute_pressure_profile(radius, force, outer, rings);
  }

  // side bulge: outward lateral displacement of free surface nodes near the patch
  const double zone = o.bulge_zone_factor * std::max(max_r, spacing);
  std::vector<char> contact(static_cast<std::size_t>(mesh.num_nodes()), 0);
  for (int i : patch.nodes) contact[static_cast<std::size_t>(i)] = 1;
  p.side_bulge = 0.0;
  p.side_bulge_node = -1;
  for (int i : mesh.boundary_nodes()) {
    if (mesh.is_fixed(i) || contact[static_cast<std::size_t>(i)] != 0) continue;
    const Vec3 d = mesh.nodes().row(i).transpose() - cop;
    if (d.norm() > zone) continue;
    const Vec3 lateral = in_plane(d);
    if (lateral.norm() <= 1e-9 * zone) continue;
    const double outward = r.displacement.row(i).dot(lateral.normalized().transpose());
    if (p.side_bulge_node < 0 || outward > p.side_bulge) {
      p.side_bulge = outward;
      p.side_bulge_node = i;
    }
  }
}

}  // namespace

TissuePress press_tissue(const TetMesh& mesh, const Vec3& pad_point, const Vec3& pad_normal,
                         const TissuePressOptions& options) {
  validate(pad_point, pad_normal, options);
  TissuePress out;
  out.materials = tissue_field(mesh, options, out.skin_tets);
  // one material: the single-material constructor (the uniform field, the same code path)
  NewtonContactSolver solver = options.skin ? NewtonContactSolver(mesh, out.materials)
                                            : NewtonContactSolver(mesh, options.material);
  out.plane.point = pad_point;
  out.plane.normal = -pad_normal.normalized();
  std::optional<PlaneContactResult> previous;  // the last converged solution (warm_start)
  double previous_force = 0.0;
  for (std::size_t k = 0; k < options.forces.size(); ++k) {
    const double force = options.forces[k];
    NewtonContactOptions o;
    o.normal_force = force;
    o.friction_coefficient = options.friction_coefficient;
    o.material_model = options.material_model;
    o.element = options.element;
    o.load_steps = std::max(1, static_cast<int>(std::ceil(force / options.load_step_force - 1e-9)));
    o.max_iterations = options.max_iterations;
    o.tolerance = options.tolerance;
    PlaneContactResult r;
    const bool warm = options.warm_start && previous && force > previous_force;
    if (warm) {
      NewtonContactOptions w = o;
      w.warm_start = &*previous;
      w.load_steps = std::max(
          1, static_cast<int>(std::ceil((force - previous_force) / options.load_step_force - 1e-9)));
      r = solver.solve(out.plane, w);
    }
    // a failed warm start is retried from rest; its work still counts in the point's cost
    int failed_iterations = 0;
    double failed_seconds = 0.0;
    if (warm && r.status != SolveStatus::kConverged) {
      failed_iterations = r.iterations;
      failed_seconds = r.solve_seconds;
    }
    if (!warm || r.status != SolveStatus::kConverged) r = solver.solve(out.plane, o);
    if (options.warm_start && r.status == SolveStatus::kConverged) {
      previous = r;
      previous_force = force;
    }
    TissuePressPoint p;
    p.force = force;
    p.status = r.status;
    p.iterations = r.iterations + failed_iterations;
    p.residual = r.residual;
    p.element = r.element;
    p.solve_seconds = r.solve_seconds + failed_seconds;
    if (r.status == SolveStatus::kConverged) measure(solver.mesh(), out.plane, r, options, p);
    out.points.push_back(std::move(p));
    if (options.keep_solutions) out.solutions.push_back(std::move(r));
    if (options.progress) options.progress(k, out.points.back());
  }
  return out;
}

TissuePress press_tissue(const ThumbModel& thumb, TissuePressOptions options) {
  if (options.tet_layer.empty()) options.tet_layer = thumb.tet_layer;
  return press_tissue(thumb.mesh, thumb.pad_point, thumb.pad_normal, options);
}

}  // namespace softgrasp::fem
