#include "softgrasp/fem/contact/force_sweep.hpp"

#include <fmt/format.h>

#include <cmath>

#include "softgrasp/core/error.hpp"

namespace softgrasp::fem {

bool ForceSweep::all_converged() const {
  for (const ForceSweepPoint& p : points) {
    if (p.status != SolveStatus::kConverged) return false;
  }
  return !points.empty();
}

std::vector<double> evenly_spaced_forces(double f0, double f1, int count) {
  if (!std::isfinite(f0) || !std::isfinite(f1) || !(f0 > 0.0) || !(f1 >= f0)) {
    throw InvalidInput(
        fmt::format("evenly_spaced_forces: need 0 < f0 <= f1 (N), got f0 = {}, f1 = {}", f0, f1));
  }
  if (count < 1 || (count == 1 && f1 != f0)) {
    throw InvalidInput(fmt::format(
        "evenly_spaced_forces: count must be >= 1 (and 1 only when f0 = f1), got {}", count));
  }
  std::vector<double> forces(static_cast<std::size_t>(count));
  for (int i = 0; i < count; ++i) {
    forces[static_cast<std::size_t>(i)] =
        count == 1 ? f0 : f0 + (f1 - f0) * static_cast<double>(i) / (count - 1);
  }
  return forces;
}

ForceSweepPoint to_sweep_point(const PlaneContactResult& r, double force) {
  ForceSweepPoint p;
  p.normal_force = force;
  p.status = r.status;
  p.iterations = r.iterations;
  p.residual = r.residual;
  p.linear_solves = r.linear_solves;
  p.solve_seconds = r.solve_seconds;
  if (r.status != SolveStatus::kConverged) return p;
  p.approach = r.approach;
  p.contact_area = r.patch.area;
  p.contact_radius = r.patch.contact_radius;
  p.peak_pressure = r.patch.peak_pressure;
  p.pressure_center = r.patch.pressure_center;
  p.max_torque = r.patch.max_torque;
  p.e_z = r.patch.e_z;
  p.torsional_friction = r.patch.torsional_friction;
  p.contact_nodes = static_cast<int>(r.patch.nodes.size());
  return p;
}

namespace {

void check_forces(const std::vector<double>& forces) {
  if (forces.empty()) {
    throw InvalidInput("sweep_forces: the force list is empty; give at least one force (N)");
  }
  for (std::size_t i = 0; i < forces.size(); ++i) {
    if (!std::isfinite(forces[i]) || !(forces[i] > 0.0)) {
      throw InvalidInput(
          fmt::format("sweep_forces: forces[{}] must be > 0 (N), got {}", i, forces[i]));
    }
  }
}

}  // namespace

namespace {

// One solve per force with the shared factorization and cached columns of `solver`.
template <typename Body, typename Options>
ForceSweep sweep_with(LinearContactSolver& solver, const Body& body,
                      const std::vector<double>& forces, Options options) {
  check_forces(forces);
  if (options.approach) {  // every point would be the same approach: refuse, do not ignore
    throw InvalidInput(fmt::format(
        "sweep_forces: options.approach is set ({} m); a force sweep prescribes the forces, so "
        "leave the approach unset",
        *options.approach));
  }
  ForceSweep sweep;
  sweep.factorization_seconds = solver.factorization_seconds();
  for (double f : forces) {
    options.normal_force = f;
    sweep.points.push_back(to_sweep_point(solver.solve(body, options), f));
  }
  return sweep;
}

}  // namespace

ForceSweep sweep_forces(LinearContactSolver& solver, const RigidPlane& plane,
                        const std::vector<double>& forces, const PlaneContactOptions& options) {
  return sweep_with(solver, plane, forces, options);
}

ForceSweep sweep_forces(LinearContactSolver& solver, const RigidSurface& surface,
                        const std::vector<double>& forces, const SurfaceContactOptions& options) {
  return sweep_with(solver, surface, forces, options);
}

}  // namespace softgrasp::fem
