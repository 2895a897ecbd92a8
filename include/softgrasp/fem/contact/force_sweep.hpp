#pragma once
/// @file
/// Force sweeps: the contact patch measures, max torsional friction τ_max and e_z against the
/// total normal force f_n at one contact location (paper Fig. 3, §IV-B).

#include <vector>

#include "softgrasp/fem/contact/plane_contact.hpp"
#include "softgrasp/fem/contact/rigid_surface.hpp"

namespace softgrasp::fem {

/// One point of a force sweep. The measures are valid only when status is kConverged
/// (they are 0 otherwise).
struct ForceSweepPoint {
  double normal_force = 0.0;  ///< prescribed f_n = Σλ_i (N)
  SolveStatus status = SolveStatus::kMaxIterations;
  int iterations = 0;
  double residual = 0.0;                ///< complementarity residual of the solve
  double approach = 0.0;                ///< δ (m)
  double contact_area = 0.0;            ///< m²
  double contact_radius = 0.0;          ///< √(area/π) (m)
  double peak_pressure = 0.0;           ///< Pa (noisy, see ContactPatch)
  Vec3 pressure_center = Vec3::Zero();  ///< COP (m)
  double max_torque = 0.0;              ///< τ_max (N·m) about the COP
  double e_z = 0.0;                     ///< τ_max / (μ f_n) (m), paper eq. 3
  double torsional_friction = 0.0;      ///< τ_max / f_n (m)
  int contact_nodes = 0;
  int linear_solves = 0;       ///< sparse solves this point needed (cached columns are free)
  double solve_seconds = 0.0;  ///< wall time of this point (s)
};

/// A force sweep, returned by value.
struct ForceSweep {
  std::vector<ForceSweepPoint> points;  ///< in the order of the requested forces
  double factorization_seconds = 0.0;   ///< the one factorization shared by every point (s)
  bool all_converged() const;
};

/// `count` forces evenly spaced from f0 to f1, both ends included (the CLI's F0:F1:N).
/// @throws InvalidInput unless 0 < f0 ≤ f1 (finite) and count ≥ 1 (count = 1 needs f0 = f1).
std::vector<double> evenly_spaced_forces(double f0, double f1, int count);

/// Solves the contact at each force in turn with one solver, so the factorization and the
/// flexibility columns of earlier points are reused (a point only pays for nodes that newly
/// enter the patch). `options.normal_force` is ignored; μ and max_iterations apply to every
/// point. A point that does not converge is reported with its status and the sweep goes on.
/// @throws InvalidInput on an empty list, a non-positive or non-finite force, or what
///   LinearContactSolver::solve rejects.
ForceSweep sweep_forces(LinearContactSolver& solver, const RigidPlane& plane,
                        const std::vector<double>& forces, const PlaneContactOptions& options);

/// The same sweep against a curved (or plane) rigid body, LinearContactSolver::solve(surface, ...)
/// at each force; the flexibility blocks of earlier points are reused. `options.normal_force` is
/// ignored.
/// @throws InvalidInput as the plane overload, or what the RigidSurface solve rejects.
ForceSweep sweep_forces(LinearContactSolver& solver, const RigidSurface& surface,
                        const std::vector<double>& forces, const SurfaceContactOptions& options);

/// The sweep point of one solve result at force `force` (helper for other solvers' sweeps).
ForceSweepPoint to_sweep_point(const PlaneContactResult& result, double force);

}  // namespace softgrasp::fem
