#pragma once
/// @file
/// Newton solver for frictionless plane contact of a linear or compressible neo-Hookean
/// fingertip under a prescribed total normal force or a prescribed approach (paper Appendix I,
/// eqs. 6–10: "Newton
/// iteration ... non-linear dependencies of K on u"), with two contact methods: an exact active
/// set inside Newton (default) and the paper's smoothed complementarity function eq. (7).

#include <memory>
#include <optional>

#include "softgrasp/fem/material/linear_elasticity.hpp"
#include "softgrasp/fem/material/material_field.hpp"
#include "softgrasp/fem/material/neo_hookean.hpp"
#include "softgrasp/fem/contact/plane_contact.hpp"
#include "softgrasp/fem/contact/rigid_surface.hpp"
#include "softgrasp/fem/mesh/tet_mesh.hpp"

namespace softgrasp::fem {

/// How the contact conditions g ≥ 0, λ ≥ 0, gλ = 0 (eq. 6) enter Newton's method.
enum class ContactMethod {
  /// Exact: on the current active set A the contact nodes are tied to the plane
  /// (m·u_i = δ − d_i) and the energy E(u) − Fδ is minimised by Newton with a backtracking line
  /// search; λ_i is the nodal reaction; A ← {λ > 0} ∪ {g < 0} (primal–dual active set).
  kActiveSet,
  /// The paper's eq. (7), w(g, λ̃) = (g + λ̃)/2 − √(((g − λ̃)/2)² + ε) = 0 at every candidate
  /// node, with λ̃_i = λ_i / k_i (k_i = mᵀK_ii m, so λ̃ is a length like g; against a ball or
  /// cylinder m = the normal at the node's rest closest point and g the true gap φ) and
  /// ε = (smoothing · δ)², δ the current approach (frozen once the force residual is below
  /// 1e-3 F and δ has settled to 1e-3: docs/fem.md, "ε's scale ℓ"): every node then satisfies
  /// g_i λ̃_i = (smoothing · δ)². A node is "in contact" when λ̃_i > g_i.
  kSmoothed,
};

/// "active_set", "smoothed".
const char* to_string(ContactMethod method);

/// Options of a Newton contact solve.
struct NewtonContactOptions {
  /// F (N), > 0: Σλ_i against a RigidPlane; against a RigidSurface the force along the
  /// approach direction d, F = Σλ_i (m_i·d) (as SurfaceContactOptions::normal_force). Unused
  /// when `approach` is set.
  double normal_force = 1.0;
  /// Prescribed approach instead of prescribed force (both contact methods, both materials,
  /// planes and RigidSurfaces): the rigid body advances by this δ (m; a plane along m from its
  /// `point`, a RigidSurface along d) and F (Σλ_i, or Σλ_i (m_i·d)) is the result. δ is then no
  /// unknown: the −Fδ work term and the force equation are dropped, the load steps advance δ in
  /// equal increments from the first touch (a warm start: from its δ) to this value, the force
  /// residual is relative to the force carried, and smoothed ε = (smoothing · δ)². Must be finite
  /// and exceed the first touch (the candidates' smallest distance along the approach direction,
  /// touch_approach). Refused by solve_friction_coupled. Unset (the default): the force is given.
  std::optional<double> approach;
  double friction_coefficient = 1.0;  ///< μ ≥ 0, for τ_max and e_z only
  MaterialModel material_model = MaterialModel::kNeoHookean;
  /// Element technology (element_kind.hpp): kAuto uses the locking-free averaged nodal pressure
  /// tet when ν > 0.45, else linear tets; the result names the one used, and warns when linear
  /// tets run at ν > 0.45.
  ElementKind element = ElementKind::kAuto;
  ContactMethod method = ContactMethod::kActiveSet;
  /// eq. (7)'s ε = (smoothing · δ)², in (0, 0.1]. 1e-5 matches the active set to < 1e-5 on
  /// the Hertz test; 1e-3 lowers τ_max by 0.1 % (forces on nodes just off the patch).
  double smoothing = 1e-5;
  /// The force (a prescribed approach: the approach beyond first touch) is applied in this many
  /// equal increments, each solved from the previous one (≥ 1; large neo-Hookean loads from rest
  /// need a few).
  int load_steps = 1;
  int max_iterations = 60;  ///< Newton iterations per load step, ≥ 1
  double tolerance = 1e-9;  ///< on the force residual relative to F, in (0, 1e-3]
  /// Dead nodal loads on the finger besides the contact (#N×3, N, world frame; rows of fixed
  /// nodes ignored), e.g. the sliding friction −μλ_i v̂_i of friction_coupled.hpp held fixed
  /// for one solve: eq. 9 becomes f_int(u) = Σλ_i m e_i + f_ext and the energy E(u) − Fδ − f_extᵀu.
  /// Empty (the default): none.
  PointMatrix external_load;
  /// Start from this solution of the same solver (displacement, approach, contact set, λ)
  /// instead of from rest, e.g. the previous point of a force sweep or friction update; the
  /// load steps then go from its Σλ to normal_force. Not owned; nullptr (the default): from
  /// rest. Must have converged and have one displacement row per node.
  const PlaneContactResult* warm_start = nullptr;
};

/// Deformable fingertip (fixed nodes held) pressed on rigid planes, balls or cylinders, solved by
/// Newton's method.
/// Refactorizes the tangent every iteration (CHOLMOD when available). Not thread-safe.
class NewtonContactSolver {
 public:
  /// @throws InvalidInput if the material is invalid or the mesh has no fixed nodes.
  NewtonContactSolver(TetMesh mesh, const ElasticMaterial& material);
  /// A body of several materials (material_field.hpp), e.g. skin over subcutaneous tissue: each
  /// tet with its own λ, μ (the ANP element: one volume ratio per node and material). kAuto
  /// elements and the locking warning go by the field's largest ν. The single-material
  /// constructor is this with the uniform field (same results).
  /// @throws InvalidInput if the field is invalid for the mesh or the mesh has no fixed nodes.
  NewtonContactSolver(TetMesh mesh, MaterialField field);
  ~NewtonContactSolver();
  NewtonContactSolver(NewtonContactSolver&&) noexcept;
  NewtonContactSolver& operator=(NewtonContactSolver&&) noexcept;

  /// Solves f_int(u) = Σ_i λ_i m e_i (eq. 9), eq. 6 (or its smoothing, eq. 7–8) and Σλ_i = F
  /// (options.approach set: at the given δ, without the force equation; F = Σλ_i the result,
  /// reported as patch.normal_force).
  /// `iterations` counts Newton iterations over all load steps (a neo-Hookean ANP solve adds
  /// those of its start, the linear ANP solve of the first load step); `residual` is the force
  /// residual ‖f_int − r_c‖∞ / F; `linear_solves` counts factorizations. `element` and
  /// `warning` of the result name the element used (options.element resolved by ν). Status
  /// kInvertedElement when no step shorter than 2⁻³⁰ keeps every tet's J > 0.
  /// @throws InvalidInput on out-of-range options, a bad plane, or a prescribed approach that
  /// does not reach the finger.
  PlaneContactResult solve(const RigidPlane& plane, const NewtonContactOptions& options);

  /// Frictionless contact with a rigid plane, ball or cylinder (rigid_surface.hpp) moved by δ d
  /// toward the finger, d = `approach_direction` (normalised), with the conventions of
  /// LinearContactSolver::solve(const RigidSurface&, ...): gap g_i = φ(X_i + u_i − δ d) ≥ 0,
  /// force λ_i m_i on node i (m_i = ∇φ, the surface's outward normal at the node's closest
  /// point), λ_i ≥ 0, g_i λ_i = 0, and the prescribed force along d, F = Σλ_i (m_i·d) =
  /// options.normal_force: the stationarity conditions of E(u) − Fδ − f_extᵀu on the set
  /// φ(X_i + u_i − δ d) = 0 of the active nodes.
  ///
  /// Active set inside Newton (options.method kActiveSet): each iteration first projects every
  /// active node onto the displaced surface, u_i ← u_i − φ(y_i) m_i (y_i = X_i + u_i − δ d; exact
  /// closest-point projection), then ties it to the tangent plane there,
  /// du_i = a t1_i + b t2_i + (m_i·d) dδ m_i (so m_i·(du_i − d dδ) = 0, the linearised gap), and
  /// takes a Newton step on the reduced energy with the Hessian of the Lagrangian,
  /// Tᵀ(K_t − Σλ_i J_iᵀ∇²φ_i J_i)T (∇²φ = (I − m mᵀ)/ρ for a ball, (P − m mᵀ)/ρ for a cylinder, ρ
  /// the distance to the centre or axis; used once the force residual is < 1e-2 F, and dropped for
  /// an iteration whose Hessian it would make indefinite); each line-search trial is projected back
  /// onto the surface before its energy and validity are evaluated. λ_i = m_i·(f_int,i − f_ext,i);
  /// the set update and convergence test are those of the plane solve (A ← {λ > 0} ∪ {g < 0} once
  /// the force residual is below 1e-4 F; converged when the set is unchanged and the residual ‖·‖∞
  /// of the reduced gradient < tolerance·F). Neo-Hookean and ANP solves start from a linear solve
  /// as the plane solve does (the condensed LinearContactSolver curved solve, or the linear ANP
  /// Newton solve); external_load, warm_start (F_start = Σλ_i (m_i·d) of the start) and
  /// load_steps work as for planes.
  ///
  /// A plane (RigidSurface::plane) is delegated to solve(RigidPlane, ...) (same doubles when d is
  /// along the plane's normal m; an oblique d solves with Σλ = F/(m·d) and reports δ along d).
  /// `contact_normal` holds m_i (the force directions at contact nodes, elsewhere the normal at
  /// the closest point), `gap` the true φ, `linearizations` the Newton iterations of the curved
  /// loop (each re-linearises the surface), the patch is measured in the tangent plane of the
  /// displaced surface at the COP with e_z = τ_max/(μF).
  ///
  /// Smoothed (options.method kSmoothed): eq. (7) at every candidate on the true gap
  /// g_i = φ(X_i + u_i − δ d) with the ε scaling of the plane solve (the same load step, shared),
  /// unknowns u, δ and λ; the Newton matrix includes the curvature term −λ_i ∇²φ_i (as the
  /// active set, once the force residual is < 1e-2 F). "In contact": λ̃_i > g_i.
  /// With options.approach the body is moved by that δ along d (a plane: δ (m·d) along m) and
  /// F = Σλ_i (m_i·d) is the result, as for planes.
  /// @throws InvalidInput on the options of the plane solve, a bad surface (validate), a
  /// non-finite or zero approach direction, a plane whose normal is not toward d (m·d ≤ 0), or
  /// a prescribed approach that does not reach the finger.
  PlaneContactResult solve(const RigidSurface& surface, const Vec3& approach_direction,
                           const NewtonContactOptions& options);

  const TetMesh& mesh() const;
  /// The material of the single-material constructor; with a MaterialField, its materials[0].
  const ElasticMaterial& material() const;
  /// The per-tet materials (uniform for the single-material constructor).
  const MaterialField& material_field() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace softgrasp::fem
