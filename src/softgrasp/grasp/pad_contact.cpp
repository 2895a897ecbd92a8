#include "softgrasp/grasp/pad_contact.hpp"

#include <chrono>
#include <cmath>
#include <limits>
#include <optional>

#include <fmt/format.h>

#include "softgrasp/core/error.hpp"
#include "softgrasp/fem/contact/newton_contact.hpp"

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

namespace {

// The surface in the pad frame moved along its outward normal d at the contact until it touches
// the undeformed pad (a few passes: exact for a plane in one), and the shift s.
struct Touching {
  fem::RigidSurface surface;
  Vec3 direction = Vec3::UnitZ();
  double shift = 0.0;
};

Touching touching_surface(const fem::TetMesh& pad_mesh, const PadContactProblem& problem) {
  const Eigen::Isometry3d X_PO = problem.pad_to_object.inverse();
  Touching t;
  t.surface = to_pad_frame(problem.surface, X_PO);
  const Vec3 contact_in_pad = X_PO * problem.contact_point;
  t.direction =
      fem::closest_surface_point(t.surface, contact_in_pad, X_PO.linear() * Vec3::UnitZ())
          .normal.normalized();
  for (int pass = 0; pass < 4; ++pass) {
    const auto [phi, node] = closest_node(pad_mesh, t.surface, t.direction);
    if (node < 0) throw InvalidInput("pad contact: the pad mesh has no free boundary node");
    t.surface.point += phi * t.direction;
    t.shift += phi;
    if (std::abs(phi) <= 1e-12 * (1.0 + std::abs(t.shift))) break;
  }
  return t;
}

// Fills the object-frame fields of a converged solution from its pad-frame ones:
// x_O = X_OP (x_P − (s + δ) d).
void map_to_object(PadContactSolution& s, const PadContactProblem& problem) {
  const Eigen::Isometry3d X_OP = problem.pad_to_object;
  const Eigen::Isometry3d X_PO = X_OP.inverse();
  const Vec3 back = (s.touch_shift + s.approach) * s.approach_direction_in_pad;
  auto to_object = [&](const Vec3& x_pad) -> Vec3 { return X_OP * (x_pad - back); };
  s.pressure_center = to_object(s.patch_in_pad.pressure_center);
  s.normal = -(X_OP.linear() * fem::closest_surface_point(to_pad_frame(problem.surface, X_PO),
                                                          X_PO * s.pressure_center,
                                                          s.approach_direction_in_pad)
                                   .normal)
                  .normalized();
  s.boundary.resize(s.patch_in_pad.hull_world.rows(), 3);
  for (Eigen::Index i = 0; i < s.patch_in_pad.hull_world.rows(); ++i) {
    s.boundary.row(i) = to_object(s.patch_in_pad.hull_world.row(i).transpose()).transpose();
  }
  s.contact_points.resize(s.contact_points_in_pad.rows(), 3);
  for (Eigen::Index i = 0; i < s.contact_points_in_pad.rows(); ++i) {
    s.contact_points.row(i) = to_object(s.contact_points_in_pad.row(i).transpose()).transpose();
  }
}

bool close(const Vec3& a, const Vec3& b, double tol) { return (a - b).norm() <= tol; }

}  // namespace

PadContactSolution solve_pad_contact(const fem::TetMesh& pad_mesh,
                                     const PadContactProblem& problem) {
  validate(problem);
  if (problem.materials) fem::validate(*problem.materials, pad_mesh, "pad contact: materials");
  const auto start = Clock::now();
  const Touching t = touching_surface(pad_mesh, problem);
  const fem::RigidSurface& surface = t.surface;
  const Vec3& d = t.direction;

  // the solver's view: the touching plane (or curved surface) and the force along d
  const fem::RigidPlane plane{surface.point, d};
  fem::PlaneContactResult r;
  if (problem.model == fem::MaterialModel::kNeoHookean) {
    fem::NewtonContactSolver solver =
        problem.materials ? fem::NewtonContactSolver(pad_mesh, *problem.materials)
                          : fem::NewtonContactSolver(pad_mesh, problem.material);
    fem::NewtonContactOptions o;
    o.normal_force = problem.normal_force;
    o.friction_coefficient = problem.friction_coefficient;
    o.material_model = fem::MaterialModel::kNeoHookean;
    o.max_iterations = problem.max_iterations;
    o.load_steps = problem.load_steps;
    r = solver.solve(plane, o);
  } else if (surface.shape == fem::RigidSurfaceShape::kPlane) {
    // the plane solve: one condensed active-set problem, no gap re-linearisation
    fem::PlaneContactOptions o;
    o.normal_force = problem.normal_force;
    o.friction_coefficient = problem.friction_coefficient;
    o.max_iterations = problem.max_iterations;
    r = (problem.materials ? fem::LinearContactSolver(pad_mesh, *problem.materials)
                           : fem::LinearContactSolver(pad_mesh, problem.material))
            .solve(plane, o);
  } else {
    fem::SurfaceContactOptions o;
    o.normal_force = problem.normal_force;
    o.friction_coefficient = problem.friction_coefficient;
    o.approach_direction = d;
    o.max_iterations = problem.max_iterations;
    r = (problem.materials ? fem::LinearContactSolver(pad_mesh, *problem.materials)
                           : fem::LinearContactSolver(pad_mesh, problem.material))
            .solve(surface, o);
  }

  PadContactSolution s;
  s.status = r.status;
  s.iterations = r.iterations;
  s.residual = r.residual;
  s.approach = r.approach;
  s.touch_shift = t.shift;
  s.friction_coefficient = problem.friction_coefficient;
  s.surface_in_pad = surface;
  s.approach_direction_in_pad = d;
  s.solve_seconds = std::chrono::duration<double>(Clock::now() - start).count();
  if (r.status != fem::SolveStatus::kConverged) return s;

  s.patch_in_pad = r.patch;
  s.contact_points_in_pad.resize(static_cast<Eigen::Index>(r.patch.nodes.size()), 3);
  for (std::size_t k = 0; k < r.patch.nodes.size(); ++k) {
    const int i = r.patch.nodes[k];
    s.contact_points_in_pad.row(static_cast<Eigen::Index>(k)) =
        pad_mesh.nodes().row(i) + r.displacement.row(i);
  }
  s.displacement_in_pad = r.displacement;
  s.traction = r.traction;
  s.e_z = r.patch.e_z;
  s.max_torque = r.patch.max_torque;
  s.contact_radius = r.patch.contact_radius;
  map_to_object(s, problem);
  return s;
}

std::optional<PadContactSolution> reuse_pad_contact(const fem::TetMesh& pad_mesh,
                                                    const PadContactSolution& solved,
                                                    const PadContactProblem& solved_problem,
                                                    const PadContactProblem& problem) {
  validate(problem);
  if (problem.normal_force != solved_problem.normal_force ||
      problem.friction_coefficient != solved_problem.friction_coefficient ||
      problem.model != solved_problem.model ||
      problem.material.youngs_modulus != solved_problem.material.youngs_modulus ||
      problem.material.poissons_ratio != solved_problem.material.poissons_ratio ||
      problem.materials != solved_problem.materials ||
      problem.max_iterations != solved_problem.max_iterations ||
      problem.load_steps != solved_problem.load_steps ||
      problem.surface.shape != solved_problem.surface.shape ||
      problem.surface.radius != solved_problem.surface.radius) {
    return std::nullopt;
  }
  // the same touching surface in the pad frame, to 1e-9 of the pad's size (round-off of two
  // mirror-image poses is ~1e-16 relative)
  const auto b = pad_mesh.nodes().colwise().maxCoeff() - pad_mesh.nodes().colwise().minCoeff();
  const double tol = 1e-9 * b.norm();
  const Touching t = touching_surface(pad_mesh, problem);
  const fem::RigidSurface& a = solved.surface_in_pad;
  if (!close(t.direction, solved.approach_direction_in_pad, 1e-9)) return std::nullopt;
  if (t.surface.shape == fem::RigidSurfaceShape::kPlane) {
    // planes with one normal: equal when their offsets along it agree
    if (std::abs(t.direction.dot(t.surface.point - a.point)) > tol) return std::nullopt;
  } else {
    if (!close(t.surface.point, a.point, tol)) return std::nullopt;
    if (t.surface.shape == fem::RigidSurfaceShape::kCylinder &&
        t.surface.direction.normalized().cross(a.direction.normalized()).norm() > 1e-9) {
      return std::nullopt;
    }
  }
  PadContactSolution s = solved;
  s.touch_shift = t.shift;
  s.surface_in_pad = t.surface;
  s.friction_coefficient = problem.friction_coefficient;
  s.solve_seconds = 0.0;
  s.reused = true;
  if (s.converged()) map_to_object(s, problem);
  return s;
}

}  // namespace softgrasp::grasp
