#pragma once
/// @file
/// The averaged nodal pressure (ANP) tet of Bonet & Burton (1998, "A simple average nodal
/// pressure tetrahedral element for incompressible and nearly incompressible dynamic explicit
/// applications"), in its energy form: the body's energy is
///
///   E(u) = Σ_e E_e^shear(u_e) + Σ_a V_a Ψ(J̄_a),   J̄_a = v_a / V_a,
///   v_a = Σ_{e∋a} v_e / 4,  V_a = Σ_{e∋a} V_e / 4,
///
/// with E_e^shear the material's energy with λ = 0 (neo_hookean.hpp) and Ψ its λ-term:
/// λ/2 (ln J)² (neo-Hookean, v_e the deformed tet volume) or λ/2 (J − 1)² (linear, v_e the
/// linearised volume V_e (1 + div u)). The internal force is the exact gradient and the tangent the
/// exact Hessian (symmetric):
///
///   f = f^shear + Σ_e p̄_e ∂v_e/∂u,  p̄_e = ¼ Σ_{a∈e} Ψ'(J̄_a) (the element pressure is the mean
///   of its nodes' pressures),
///   K = K^shear + Σ_e p̄_e ∂²v_e/∂u² + Bᵀ diag(Ψ''(J̄_a)/V_a) B,  B_a = ∂v_a/∂u.
///
/// The B term couples each node with the nodes of the tets around its neighbours (a two-ring
/// stencil). At rest the tangent is the linear ANP stiffness. Nodes stay the P1 nodes, so the
/// paper's per-node contact applies unchanged (REFERENCES §4).

#include <Eigen/Core>

#include "softgrasp/fem/material/neo_hookean.hpp"
#include "softgrasp/fem/mesh/tet_mesh.hpp"

namespace softgrasp::fem {

/// Rest nodal volumes V_a = Σ_{e∋a} V_e / 4 (m³, #N); they sum to the mesh volume.
Eigen::VectorXd nodal_volumes(const TetMesh& mesh);

/// Nodal volume ratios J̄_a = v_a / V_a of the displacement (#N×3, m) with the exact deformed tet
/// volumes (dimensionless, #N; 1 at rest). A non-positive value flags an inverted neighbourhood.
/// @throws InvalidInput if the displacement is not #N by 3.
Eigen::VectorXd nodal_volume_ratios(const TetMesh& mesh, const PointMatrix& displacement);

/// Exact volume change Σ_e (v_e − V_e) (m³) of the displacement (#N×3, m): the deformed mesh's
/// volume minus the rest volume (the ANP element's Σ_a V_a (J̄_a − 1), identically).
/// @throws InvalidInput if the displacement is not #N by 3.
double compute_volume_change(const TetMesh& mesh, const PointMatrix& displacement);

/// The ANP body response (energy, force, tangent) of the displacement u (3N, DoF 3·node + axis)
/// for the linear or neo-Hookean model (formulas in the file comment). `valid` is false when some
/// tet's J ≤ 0 (neo-Hookean), or some J̄_a ≤ 0; `inverted_tet` then names a tet.
/// @throws InvalidInput on an invalid material or a u of the wrong size.
BodyResponse compute_anp_body_response(const TetMesh& mesh, const ElasticMaterial& material,
                                       MaterialModel model, const Eigen::VectorXd& u,
                                       bool with_tangent);

/// The ANP body response with a per-tet material field (material_field.hpp): the shear terms per
/// tet with its own μ; the volumetric term per node *and λ*: a node where tets of k distinct λ
/// meet carries k volume ratios J̄_a,m = v_a,m / V_a,m (v_a,m, V_a,m a quarter of the deformed
/// and rest volumes of its tets with λ_m) with energy V_a,m Ψ_m(J̄_a,m), and a tet's pressure
/// p̄_e is the mean over its corners of their λ_e pressures. No modulus is averaged, so a layered
/// bar under uniform strain per layer is reproduced exactly (the patch test, per layer).
/// Materials of equal λ share the nodal ratio, so a field whose materials all have one λ (e.g.
/// copies of one material) gives the single-material overload's numbers.
/// @throws InvalidInput on a field invalid for the mesh or a u of the wrong size.
BodyResponse compute_anp_body_response(const TetMesh& mesh, const MaterialField& field,
                                       MaterialModel model, const Eigen::VectorXd& u,
                                       bool with_tangent);

}  // namespace softgrasp::fem
