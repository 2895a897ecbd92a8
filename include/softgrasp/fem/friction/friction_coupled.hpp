#pragma once
/// @file
/// Sliding Coulomb friction that deforms the finger (paper §IV-B, Appendix I; REFERENCES §4):
/// during full sliding each contact node i carries, besides its normal force λ_i m, the friction
/// force −μ λ_i v̂_i opposing its slip direction v̂_i relative to the rigid plane. With v̂_i given,
/// the load is still linear in λ, so K u = Σ_i λ_i (m − μ v̂_i) e_i and the contact problem
/// (g ≥ 0, λ ≥ 0, gλ = 0, Σλ = F) is solved exactly by the primal–dual active set on the now
/// unsymmetric condensed system G̃_ij = mᵀ K⁻¹_ij (m − μ v̂_j). v̂_i follows the deformed node
/// positions, and for the maximum torsional friction the centre of rotation (COR) sits at the
/// pressure centre of the resulting tractions: both are iterated to a fixed point.
///
/// The normal–tangential coupling of a body on a rigid flat is of relative size
/// β = (1 − 2ν)/(2(1 − ν)) (zero at ν = 0.5): friction shifts the pressure centre and changes
/// the patch by O(μβ). fem/friction/friction.hpp evaluates friction on the frictionless patch instead.

#include <string>

#include "softgrasp/core/types.hpp"
#include "softgrasp/fem/contact/plane_contact.hpp"

namespace softgrasp::fem {

/// The prescribed relative motion of the finger on the plane (full sliding).
struct SlidingFriction {
  enum class Kind {
    kRotation,     ///< turning by a positive angle about n (into the object) through a COR
    kTranslation,  ///< translating along `direction` (projected on the plane)
  };
  Kind kind = Kind::kRotation;
  /// kRotation: the COR (m, world; projected on the plane). Ignored when
  /// `center_at_pressure_center` is set.
  Vec3 center_of_rotation = Vec3::Zero();
  /// kRotation: put the COR at the pressure centre of the resulting tractions, iterated to
  /// consistency: the maximum torsional friction of the deformed contact.
  bool center_at_pressure_center = true;
  /// kTranslation: the finger's sliding direction (any non-zero length; its in-plane part is used).
  Vec3 direction = Vec3::UnitX();
  /// kRotation: the slip direction is regularised, v̂_i = v_i / √(|v_i|² + ε²) with
  /// ε = regularization × the patch radius, in [0, 0.5]. A node at the COR sticks, so its
  /// friction is anything up to μλ_i; the unregularised rule (full μλ_i for a node a hair off the
  /// COR, none on it) makes the COR ↔ COP map discontinuous, and on a mesh it then cycles between
  /// two sides of the node nearest the COP. 2 % of the radius removes that at a cost of
  /// O(ε²/a²) in τ_max.
  double regularization = 0.02;
  /// Fixed-point updates of the slip directions (and the COR), ≥ 1.
  int max_updates = 40;
  /// Converged when every contact node's v̂_i changed by less than this (rad) and the COR by
  /// less than this times the patch size, in (0, 1e-3].
  double tolerance = 1e-10;
};

/// The friction-coupled solve, returned by value.
struct FrictionCoupledResult {
  /// The contact with friction loads: λ, u (includes the friction-induced deformation), gaps,
  /// the patch (COP, area, τ_max about the COP with these λ, e_z) and status. Its `iterations`
  /// sums the active-set iterations of every update; kMaxIterations also when the fixed point
  /// did not settle within max_updates (see slip_change).
  PlaneContactResult contact;
  Vec3 center_of_rotation = Vec3::Zero();  ///< the final COR (kRotation), on the plane
  Vec3 force = Vec3::Zero();  ///< friction on the object μ Σλ_i v̂_i (N), in the plane
  /// Friction torque on the object about n through the COP, Σ ((r_i − COP) × μλ_i v̂_i)·n (N·m).
  double torque = 0.0;
  /// v̂_i per node (#N×3, in the plane; unit, or shorter within ε of the COR; zero off the
  /// contact).
  PointMatrix slip_direction;
  /// |COP − COP of the frictionless solve at the same force| (m): the coupling's shift.
  double pressure_center_shift = 0.0;
  /// kRotation with the COR at the COP: when the COR ↔ COP map jumps across a node (its slip
  /// flips), no fixed point exists off that node; it sticks and the COR is pinned to it. The
  /// mesh node, or −1 when the fixed point was found off every node.
  int sticking_node = -1;
  /// |COP − COR| / patch radius at the end (0 up to the tolerance unless a node sticks: then the
  /// mismatch its undetermined friction absorbs, of the order of the element size).
  double center_residual = 0.0;
  int updates = 0;          ///< fixed-point updates performed
  double slip_change = 0.0; ///< the last update's largest change of v̂_i (rad)
  /// Newton solve (friction_coupled_newton.hpp): the last update's largest change of the friction
  /// load, max_i μ|λ_i v̂_i − λ_i' v̂_i'| / F (the loads lag the tractions by one update); 0 for
  /// the linear solve, whose λ are solved with their own friction loads.
  double load_change = 0.0;
  /// Frictionless reference at the same force (the start of the iteration).
  double frictionless_max_torque = 0.0;
  double frictionless_contact_radius = 0.0;
  bool converged() const { return contact.status == SolveStatus::kConverged; }
};

/// Checks the options. @throws InvalidInput naming the field and value.
void validate(const SlidingFriction& sliding);

/// Independent check (a conservation law). The largest |min(λ_i/F, g_i/δ)| and equilibrium residual are in `contact`; here the net force
/// and torque balance of the whole finger as an independent check: the reaction at the fixed
/// nodes (rows of K u there, R = K u) plus the applied contact loads Σλ_i (m − μ v̂_i) must vanish. Returns
/// |Σ reaction + Σ load| / F (dimensionless).
double friction_coupled_force_balance(const LinearContactSolver& solver,
                                      const FrictionCoupledResult& result, const Vec3& plane_normal,
                                      double mu);

}  // namespace softgrasp::fem
