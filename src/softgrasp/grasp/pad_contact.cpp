#include "softgrasp/grasp/pad_contact.hpp"

#include <chrono>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "softgrasp/core/error.hpp"
#include "softgrasp/fem/newton_contact.hpp"

namespace softgrasp::grasp {
namespace {

using Clock = std::chrono::steady_clock;

fem::RigidSurface to_pad_frame(const fem::RigidSurface& s, const Eigen::Isometry3d& X_PO) {
  fem::RigidSurface p = s;
  p.point = X_PO * s.point;
  p.direction = X_PO.linear() * s.direction;
  return p;
}

// Smallest signed distance of the pad's undeformed boundary nodes to the surface, and its node.
std::pair<double, int> closest_node(const fem::TetMesh& mesh, const fem::RigidSurface& surface,
                                    const Vec3& fallback) {
  double best = std::numeric_limits<double>::infinity();
  int node = -1;
  for (int i : mesh.boundary_nodes()) {
    if (mesh.is_fixed(i)) continue;
    const double phi =
        fem::closest_surface_point(surface, mesh.nodes().row(i).transpose(), fallback)
            .signed_distance;
    if (phi < best) {
      best = phi;
      node = i;
    }
  }
  return {best, node};
}

void validate(const PadContactProblem& p) {
  if (!(std::isfinite(p.normal_force) && p.normal_force > 0.0)) {
    throw InvalidInput(
        fmt::format("pad contact: normal_force: must be > 0 and finite (N), got {}", p.normal_force));
  }
  require_finite_nonnegative(p.friction_coefficient, "pad contact: friction_coefficient");
  if (p.max_iterations < 1) {
    throw InvalidInput(
        fmt::format("pad contact: max_iterations: must be >= 1, got {}", p.max_iterations));
  }
  if (p.load_steps < 1) {
    throw InvalidInput(fmt::format("pad contact: load_steps: must be >= 1, got {}", p.load_steps));
  }
  if (!p.contact_point.allFinite()) {
    throw InvalidInput("pad contact: contact_point: must be finite");
  }
  if (!p.pad_to_object.matrix().allFinite()) {
    throw InvalidInput("pad contact: pad_to_object: must be finite");
  }
  fem::validate(p.surface, "pad contact: surface");
  if (p.model == fem::MaterialModel::kNeoHookean &&
      p.surface.shape != fem::RigidSurfaceShape::kPlane) {
    throw InvalidInput(fmt::format(
        "pad contact: surface: a {} needs the linear material model (the neo-Hookean Newton "
        "solver takes planes only)",
        fem::to_string(p.surface.shape)));
  }
}

}  // namespace

Contact PadContactSolution::finite_area_contact() const {
  if (!converged()) {
    throw InvalidInput(fmt::format("finite-area contact: the FEM solve did not converge ({})",
                                   fem::to_string(status)));
  }
  return Contact::finite_area(pressure_center, normal, friction_coefficient, e_z, boundary);
}

Contact PadContactSolution::soft_finger_contact() const {
  if (!converged()) {
    throw InvalidInput(fmt::format("soft-finger contact: the FEM solve did not converge ({})",
                                   fem::to_string(status)));
  }
  return Contact::soft_finger(pressure_center, normal, friction_coefficient, e_z);
}

PadContactSolution solve_pad_contact(const fem::TetMesh& pad_mesh,
                                     const PadContactProblem& problem) {
  validate(problem);
  const auto start = Clock::now();
  const Eigen::Isometry3d X_OP = problem.pad_to_object;
  const Eigen::Isometry3d X_PO = X_OP.inverse();

  // the surface in the pad frame, its outward normal d at the contact, and the shift s along d
  // that makes it touch the undeformed pad (a few passes: exact for a plane in one)
  fem::RigidSurface surface = to_pad_frame(problem.surface, X_PO);
  const Vec3 contact_in_pad = X_PO * problem.contact_point;
  const Vec3 d = fem::closest_surface_point(surface, contact_in_pad, X_PO.linear() * Vec3::UnitZ())
                     .normal.normalized();
  double shift = 0.0;
  for (int pass = 0; pass < 4; ++pass) {
    const auto [phi, node] = closest_node(pad_mesh, surface, d);
    if (node < 0) throw InvalidInput("pad contact: the pad mesh has no free boundary node");
    surface.point += phi * d;
    shift += phi;
    if (std::abs(phi) <= 1e-12 * (1.0 + std::abs(shift))) break;
  }

  fem::PlaneContactResult r;
  if (problem.model == fem::MaterialModel::kLinear) {
    fem::LinearContactSolver solver(pad_mesh, problem.material);
    fem::SurfaceContactOptions o;
    o.normal_force = problem.normal_force;
    o.friction_coefficient = problem.friction_coefficient;
    o.approach_direction = d;
    o.max_iterations = problem.max_iterations;
    r = solver.solve(surface, o);
  } else {
    fem::NewtonContactSolver solver(pad_mesh, problem.material);
    fem::NewtonContactOptions o;
    o.normal_force = problem.normal_force;
    o.friction_coefficient = problem.friction_coefficient;
    o.material_model = fem::MaterialModel::kNeoHookean;
    o.max_iterations = problem.max_iterations;
    o.load_steps = problem.load_steps;
    fem::RigidPlane plane;
    plane.point = surface.point;
    plane.normal = d;
    r = solver.solve(plane, o);
  }

  PadContactSolution s;
  s.status = r.status;
  s.iterations = r.iterations;
  s.residual = r.residual;
  s.approach = r.approach;
  s.touch_shift = shift;
  s.friction_coefficient = problem.friction_coefficient;
  s.solve_seconds = std::chrono::duration<double>(Clock::now() - start).count();
  if (r.status != fem::SolveStatus::kConverged) return s;

  s.patch_in_pad = r.patch;
  const Vec3 back = (shift + r.approach) * d;  // undo the touch shift and the approach
  auto to_object = [&](const Vec3& x_pad) -> Vec3 { return X_OP * (x_pad - back); };
  s.pressure_center = to_object(r.patch.pressure_center);
  s.normal = -(X_OP.linear() *
               fem::closest_surface_point(to_pad_frame(problem.surface, X_PO),
                                          X_PO * s.pressure_center, d)
                   .normal)
                  .normalized();
  s.boundary.resize(r.patch.hull_world.rows(), 3);
  for (Eigen::Index i = 0; i < r.patch.hull_world.rows(); ++i) {
    s.boundary.row(i) = to_object(r.patch.hull_world.row(i).transpose()).transpose();
  }
  s.contact_points.resize(static_cast<Eigen::Index>(r.patch.nodes.size()), 3);
  for (std::size_t k = 0; k < r.patch.nodes.size(); ++k) {
    const int i = r.patch.nodes[k];
    const Vec3 x = (pad_mesh.nodes().row(i) + r.displacement.row(i)).transpose();
    s.contact_points.row(static_cast<Eigen::Index>(k)) = to_object(x).transpose();
  }
  s.e_z = r.patch.e_z;
  s.max_torque = r.patch.max_torque;
  s.contact_radius = r.patch.contact_radius;
  return s;
}

}  // namespace softgrasp::grasp
