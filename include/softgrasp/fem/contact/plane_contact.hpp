#pragma once
/// @file
/// Frictionless normal contact of a linear elastic fingertip with a rigid plane under a
/// prescribed total normal force (paper Appendix I, eqs. 6 and 9; REFERENCES §4), and the contact
/// patch quantities the grasp analysis needs: pressure centre, convex boundary, area, peak
/// pressure and the maximum torsional friction with its e_z (paper §III-C, §IV-B; eq. 3).

#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "softgrasp/core/types.hpp"
#include "softgrasp/fem/material/element_kind.hpp"
#include "softgrasp/fem/material/linear_elasticity.hpp"
#include "softgrasp/fem/mesh/tet_mesh.hpp"

namespace softgrasp::fem {

struct RigidSurface;           // rigid_surface.hpp
struct MaterialField;          // material_field.hpp
struct SurfaceContactOptions;  // rigid_surface.hpp
struct SlidingFriction;        // friction_coupled.hpp
struct FrictionCoupledResult;  // friction_coupled.hpp

/// A rigid plane {x : m·(x − point) = 0}. `normal` m is the plane's outward normal, pointing from
/// the object toward the finger: m = −n of REFERENCES §1. It need not be unit length (it is
/// normalised). The plane advances toward the finger along m by the approach δ.
struct RigidPlane {
  Vec3 point = Vec3::Zero();    ///< a point of the plane at zero approach (m)
  Vec3 normal = Vec3::UnitZ();  ///< outward normal m (from the object toward the finger)
};

/// Why a solve stopped. Anything but kConverged means the numbers must not be used.
enum class SolveStatus {
  /// complementarity reached (active set unchanged): exact on the direct condensed route, to
  /// ≤ 1e-6 δ on the gaps where projected CG solved a large set (direct_set_limit)
  kConverged,
  /// the active set still changed after max_iterations (or projected CG stalled above 1e-6 δ)
  kMaxIterations,
  kFactorizationFailed,  ///< the stiffness was not positive definite (e.g. unconstrained body)
  kSingularContact,      ///< the condensed contact system was singular
  kInvertedElement,      ///< a tet inverted (J ≤ 0) and no shorter Newton step avoided it
};

/// Human-readable status name ("converged", "max_iterations", ...).
const char* to_string(SolveStatus status);

/// Options of a plane contact solve.
struct PlaneContactOptions {
  double normal_force = 1.0;          ///< F = Σλ_i (N), > 0 (prescribed total normal force)
  double friction_coefficient = 1.0;  ///< μ ≥ 0, used only for τ_max (no friction in the solve)
  int max_iterations = 50;            ///< primal–dual active set iterations, ≥ 1
  /// Prescribed approach instead of prescribed force (LinearContactSolver's plane solve; the
  /// curved and Newton solves have their own `approach`; refused by the friction-coupled solve):
  /// the plane advances by this δ (m) along m from `point`, and F = Σλ_i is the result
  /// (`normal_force` unused). Must exceed the finger's distance to the plane at zero approach
  /// (otherwise the plane does not touch it). Unset: the force is prescribed.
  std::optional<double> approach;
  /// Active sets of up to this many nodes are solved directly (the condensed flexibility G_AA
  /// from forward half solves, a dense LU); larger ones by projected conjugate gradients, one
  /// full solve with the factorization per iteration (LinearContactSolver's plane solve). The
  /// direct route's cost grows with the square of the contact nodes, CG's with its iterations
  /// (docs/performance.md). 0: CG from the first iteration.
  std::size_t direct_set_limit = 1500;
};

/// The contact patch measured from a converged solution (all in SI units, world frame unless
/// stated). The plane frame has origin at the pressure centre, axes (t1, t2) built from
/// n = −m by the canonical rule of REFERENCES §1; against a curved RigidSurface, "the plane" is
/// the displaced surface's tangent plane at the COP and m its normal there.
struct ContactPatch {
  std::vector<int> nodes;       ///< nodes in contact (λ > 0, g = 0), sorted
  std::vector<int> hull_nodes;  ///< nodes of the convex boundary, counter-clockwise in (t1, t2)
  PointMatrix hull_world;       ///< their deformed positions (m), one per row
  Eigen::Matrix<double, Eigen::Dynamic, 2, Eigen::RowMajor>
      hull_plane;                       ///< (t1, t2) coordinates (m)
  Vec3 pressure_center = Vec3::Zero();  ///< COP = Σλ_i r_i / Σλ_i on the plane (m)
  Vec3 tangent1 = Vec3::UnitX();        ///< t1 of the plane frame
  Vec3 tangent2 = Vec3::UnitY();        ///< t2 of the plane frame
  double normal_force = 0.0;            ///< Σλ_i (N)
  /// Area (m²) of the region where the interpolated contact indicator φ = k g − λ is negative on
  /// the deformed surface, projected on the plane (the patch edge located inside elements).
  double area = 0.0;
  double contact_radius = 0.0;  ///< √(area/π) (m)
  /// Area (m²) of the same region measured on the deformed surface itself (each surface
  /// triangle in its own plane, not projected): above `area` by O(slope²) at the patch edge, and
  /// by O((a/R_s)²) against a curved rigid body.
  double surface_area = 0.0;
  double peak_pressure = 0.0;  ///< max_i λ_i / A_i, A_i the lumped projected area (Pa); noisy
  double max_torque = 0.0;  ///< τ_max = μ Σλ_i |r_i − COP| (N·m), full sliding about the COP
  double e_z = 0.0;         ///< τ_max / (μ F) (m), paper eq. 3; 0 when μ = 0
  double torsional_friction = 0.0;  ///< τ_max / F = μ e_z (m), MuJoCo's μ_tor
};

/// Result of a plane contact solve, returned by value.
struct PlaneContactResult {
  SolveStatus status = SolveStatus::kMaxIterations;
  int iterations = 0;  ///< active set iterations
  /// Complementarity residual max_i |min(λ_i / F, g_i / δ)| (dimensionless, 0 when exact).
  double residual = 0.0;
  /// Equilibrium residual ‖K u − f‖ / ‖f‖ over the free DoFs.
  double equilibrium_residual = 0.0;
  double approach = 0.0;         ///< δ, the plane's advance along m (m)
  PointMatrix displacement;      ///< u (#N×3, m)
  Eigen::VectorXd traction;      ///< λ_i (N) per node, 0 off the contact
  Eigen::VectorXd gap;           ///< g_i = m·(X_i + u_i − point) − δ (m) per node
  std::vector<char> in_contact;  ///< per node: 1 when in the final active set
  ContactPatch patch;            ///< valid when status is kConverged
  int linear_solves = 0;         ///< right-hand sides solved with the factorization
  double solve_seconds = 0.0;    ///< wall time of this solve (s), factorization excluded
  /// Contact normal m_i per node (#N×3): the rigid surface's unit outward normal at the closest
  /// point of the deformed node, the direction of the force λ_i m_i. Filled by the
  /// RigidSurface solve (all nodes); empty from the plane solves (m everywhere).
  PointMatrix contact_normal;
  /// Gap linearisations (normal updates) of a RigidSurface solve; 0 for the plane solves.
  int linearizations = 0;
  /// The element the solve used (element_kind.hpp, never kAuto); LinearContactSolver: linear tets.
  ElementKind element = ElementKind::kLinearTet;
  /// Non-empty when the numbers deserve caution: linear tets at ν > 0.45 lock (locking_warning).
  /// Set by NewtonContactSolver; the LinearContactSolver solves leave it empty.
  std::string warning;
};

/// Linear elastic fingertip held at its fixed nodes, pressed on rigid planes. Owns the mesh, the
/// stiffness and its factorization (computed once, REFERENCES §4: CHOLMOD when available) and a
/// cache of flexibility columns, so a force sweep against planes of one orientation costs few
/// extra solves. Not thread-safe (solve updates the cache).
class LinearContactSolver {
 public:
  /// @throws InvalidInput if the material is invalid or the mesh has no fixed nodes.
  LinearContactSolver(TetMesh mesh, const ElasticMaterial& material);
  /// A body of several materials (material_field.hpp): K assembled with each tet's own λ, μ.
  /// The single-material constructor is this with the uniform field (same results).
  /// @throws InvalidInput if the field is invalid for the mesh or the mesh has no fixed nodes.
  LinearContactSolver(TetMesh mesh, MaterialField field);
  ~LinearContactSolver();
  LinearContactSolver(LinearContactSolver&&) noexcept;
  LinearContactSolver& operator=(LinearContactSolver&&) noexcept;

  /// Solves K u = Σ_i λ_i m e_i (eq. 9, f = 0) with g ≥ 0, λ ≥ 0, gλ = 0 (eq. 6) at the
  /// non-fixed boundary nodes and Σλ_i = F, by a primal–dual active set method (semismooth Newton
  /// on min(λ, k g) = 0) on the system condensed onto the contact nodes; the approach δ is an
  /// unknown. Exact complementarity at convergence. With `options.approach` set, δ is given and
  /// Σλ_i is the result (the same active set without the force row).
  /// @throws InvalidInput on a non-positive force, negative μ, zero normal, non-finite input, or
  /// a prescribed approach that does not reach the finger.
  PlaneContactResult solve(const RigidPlane& plane, const PlaneContactOptions& options);

  /// Frictionless contact with a curved (or plane) rigid body given by its signed distance φ
  /// (rigid_surface.hpp), moved by δ d along the approach direction d, under the prescribed
  /// force F = Σλ_i (m_i·d) (or, with `options.approach` set, at that δ, F the result). The force on node i is λ_i m_i, m_i = ∇φ at the node's deformed
  /// position (the normal at its closest surface point), with g_i = φ(X_i + u_i − δ d) ≥ 0,
  /// λ_i ≥ 0, g_i λ_i = 0. Sequential linearisation: the gap is linearised at the current state,
  /// g_i ≈ φ(y_i) + m_i·(u_i − u_i⁰) − (m_i·d)(δ − δ⁰), the linearised problem is solved exactly
  /// by the condensed primal–dual active set (G_ij = m_iᵀ K⁻¹_ij m_j, three flexibility columns
  /// per contact node, cached across solves), and m_i and the linearisation point are updated
  /// until the normals settle and the true gaps of the contact nodes vanish. φ is convex for
  /// every supported shape, so each linearised solution already satisfies g_i ≥ 0 against the
  /// true surface. `gap` holds the true φ(X_i + u_i − δ d) at every node, `contact_normal` the
  /// m_i, `linearizations` the number of linearised solves (`iterations` sums their active set
  /// iterations). The patch frame is the tangent plane of the displaced surface at the COP.
  /// Status kMaxIterations when the active set or the normals have not settled.
  /// @throws InvalidInput on a bad surface (validate), force, μ, direction or iteration limits.
  PlaneContactResult solve(const RigidSurface& surface, const SurfaceContactOptions& options);

  /// Plane contact under full sliding friction that deforms the finger (friction_coupled.hpp):
  /// the loads λ_i (m − μ v̂_i) with the slip directions v̂_i (and the COR) iterated to a fixed
  /// point, starting from the frictionless solve. μ = options.friction_coefficient.
  /// @throws InvalidInput as the frictionless solve, or on invalid `sliding`.
  FrictionCoupledResult solve(const RigidPlane& plane, const PlaneContactOptions& options,
                              const SlidingFriction& sliding);

  const TetMesh& mesh() const;
  /// The material of the single-material constructor; with a MaterialField, its materials[0].
  const ElasticMaterial& material() const;
  /// The per-tet materials (uniform for the single-material constructor).
  const MaterialField& material_field() const;
  /// The full 3N×3N stiffness (N/m).
  const Eigen::SparseMatrix<double>& stiffness() const;
  /// Factorization wall time (s) and the sparse solver's name.
  double factorization_seconds() const;
  static const char* sparse_solver_name();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace softgrasp::fem
