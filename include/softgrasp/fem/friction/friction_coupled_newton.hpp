#pragma once
/// @file
/// Sliding Coulomb friction that deforms the finger (friction_coupled.hpp) for the Newton solver:
/// neo-Hookean or linear material, linear or ANP tets (paper Appendix I eqs. 6–10 with the
/// friction loads). Each contact node carries λ_i m − μ λ_i v̂_i; the friction part enters
/// NewtonContactSolver as a dead load (NewtonContactOptions::external_load) computed from the
/// previous update's λ, deformed positions and COR, and the updates are iterated to a fixed point,
/// each Newton solve warm-started from the previous one. At the fixed point the equations are
/// those of LinearContactSolver::solve(plane, options, sliding) (for the linear material on
/// linear tets the two agree to the solvers' tolerances). Against a curved rigid body (ball,
/// cylinder) the same fixed point runs on NewtonContactSolver::solve(surface, d, options), each
/// node sliding in its own tangent plane (the second overload below).

#include "softgrasp/fem/friction/friction_coupled.hpp"
#include "softgrasp/fem/material/neo_hookean.hpp"
#include "softgrasp/fem/contact/newton_contact.hpp"
#include "softgrasp/fem/contact/rigid_surface.hpp"

namespace softgrasp::fem {

/// Plane contact under full sliding friction that deforms the finger, solved by Newton's method.
/// Starts from the frictionless solve with `options` (its `warm_start`, if any, e.g. a converged
/// frictionless solution at this force, is used for that solve only), then repeats: friction loads
/// −μλ_i v̂_i on the contact nodes (μ = options.friction_coefficient) → Newton solve warm-started
/// from the previous update (one load step) → new positions, COR (at the COP for torsion,
/// SlidingFriction) and v̂. Converged when the slips and the COR settle (sliding.tolerance) and the
/// friction load changed by at most options.tolerance × F (`load_change`: then the last Newton
/// solve's loads are its own tractions' to its force tolerance). The same regularisation,
/// COR ↔ COP iteration and sticking-node pin as the linear solve.
/// Result: `contact` holds the last solve (status, u, λ, gaps, patch when converged); its
/// `iterations` and `linear_solves` sum all solves (the frictionless one included). When the fixed
/// point did not settle within sliding.max_updates, status kMaxIterations and
/// `contact.residual` = the last Newton force residual + `load_change` (a bound on the force
/// residual relative to F with the final state's own friction loads); when a Newton solve fails,
/// its status and residual. Either way the patch, force and torque stay empty.
/// @throws InvalidInput as NewtonContactSolver::solve, on invalid `sliding`, or when
/// options.external_load is set (this function owns it).
FrictionCoupledResult solve_friction_coupled(NewtonContactSolver& solver, const RigidPlane& plane,
                                             const NewtonContactOptions& options,
                                             const SlidingFriction& sliding);

/// The same against a curved rigid body (a ball or cylinder, rigid_surface.hpp) moved by δ d
/// toward the finger, d = `approach_direction`, through NewtonContactSolver::solve(surface, d,
/// options): F = options.normal_force = Σλ_i (m_i·d), m_i the outward normal at node i's closest
/// surface point, as in the frictionless curved solve. On a curved body:
/// - *the contact plane* is the tangent plane at the COP's closest point of the displaced
///   surface (the patch's plane, ContactPatch), with n_c the normal into the object there;
/// - *rotation* (SlidingFriction::kRotation) is the finger turning by a positive angle about n_c
///   through the COR; the COR (the prescribed one, or the COP for the maximum torsional friction)
///   lies on the displaced surface: a prescribed COR is replaced by its closest surface point,
///   and n_c is re-evaluated at the COR every update;
/// - each contact node slides in its own tangent plane (normal m_i): v̂_i is the rigid motion's
///   velocity at the deformed node, n_c × (x_i − COR) (rotation) or `direction` (translation),
///   projected on that plane, then regularised (rotation, ε as on the plane) or normalised;
/// - `force` = μ Σλ_i v̂_i (a 3-vector: the v̂_i lie in different planes), `torque` its moment
///   about the axis n_c through the COP, Σ ((x_i − COP) × μλ_i v̂_i)·n_c;
/// - `center_of_rotation` the final COR (on the displaced surface).
/// The fixed point, its convergence report (updates, slip_change, load_change, status,
/// residual) and the sticking-node pin are those of the plane overload. A RigidSurface::plane
/// with d along its normal is handed to the plane overload (the same doubles; `contact_normal`
/// filled); an oblique plane goes the curved way.
/// @throws InvalidInput as the plane overload, on a bad surface or approach direction (as
/// NewtonContactSolver::solve), on options.method kSmoothed against a ball or cylinder (not
/// covered here), or on a translation `direction` along d (no component in the contact plane).
FrictionCoupledResult solve_friction_coupled(NewtonContactSolver& solver, const RigidSurface& body,
                                             const Vec3& approach_direction,
                                             const NewtonContactOptions& options,
                                             const SlidingFriction& sliding);

/// Independent check (a conservation law) of a Newton friction-coupled result: the internal
/// forces are re-evaluated at its displacement (compute_body_response with `model` and the
/// result's element), the reaction R at the fixed nodes is their sum there, and the whole
/// finger's balance R + Σλ_i (m − μ v̂_i) = 0 is measured. Returns |Σ R + Σ load| / Σλ.
/// @throws InvalidInput when the result does not belong to the solver's mesh.
double friction_coupled_force_balance(const NewtonContactSolver& solver,
                                      const FrictionCoupledResult& result, const Vec3& plane_normal,
                                      double mu, MaterialModel model);

/// The same for a result of the curved overload: m_i is recomputed from the geometry (the
/// outward normal at node i's closest point of `surface` moved by the result's δ along
/// `approach_direction`). Returns |Σ R + Σλ_i (m_i − μ v̂_i)| / Σλ.
/// @throws InvalidInput on a bad surface or direction, or a result of another mesh.
double friction_coupled_force_balance(const NewtonContactSolver& solver,
                                      const FrictionCoupledResult& result,
                                      const RigidSurface& surface, const Vec3& approach_direction,
                                      double mu, MaterialModel model);

}  // namespace softgrasp::fem
