#pragma once
/// @file
/// Compressible neo-Hookean hyperelasticity on P1 tets (large deformation, paper Appendix I:
/// "non-linear dependencies of K on u"; REFERENCES §4 "Large strain"), with the energy, internal
/// forces and tangent stiffness of a body, and the same three for linear elasticity so that
/// solvers can treat both alike.

#include <string>

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include "softgrasp/fem/material/element_kind.hpp"
#include "softgrasp/fem/material/linear_elasticity.hpp"
#include "softgrasp/fem/mesh/tet_mesh.hpp"

namespace softgrasp::fem {

/// The constitutive model of a solve.
enum class MaterialModel {
  kLinear,      ///< small-strain linear elasticity, W = ½ λ (tr ε)² + μ ε:ε
  kNeoHookean,  ///< W = μ/2 (tr FᵀF − 3) − μ ln J + λ/2 (ln J)², same λ, μ at small strain
};

/// "linear", "neo-hookean".
const char* to_string(MaterialModel model);
/// Inverse of to_string. @throws InvalidInput "<where>: must be linear or neo-hookean, got "x"".
MaterialModel parse_material_model(const std::string& text, const std::string& where);

/// Energy (J), nodal internal forces (N, 12: corner a, axis i at 3a+i; the energy gradient) and
/// tangent stiffness (N/m, the force Jacobian) of one tet. `valid` is false, and the other
/// members unset, when the deformed tet is inverted or flat (J ≤ 0) for the neo-Hookean model.
struct TetResponse {
  bool valid = true;
  double energy = 0.0;
  Eigen::Matrix<double, 12, 1> force = Eigen::Matrix<double, 12, 1>::Zero();
  Eigen::Matrix<double, 12, 12> tangent = Eigen::Matrix<double, 12, 12>::Zero();
};

/// Response of the tet with rest corners X (rows, m) and corner displacements u (rows, m).
/// Neo-Hookean: P = μF + (λ ln J − μ)F⁻ᵀ, force_a = V P ∇N_a.
TetResponse tet_response(const Eigen::Matrix<double, 4, 3>& X, const Eigen::Matrix<double, 4, 3>& u,
                         const ElasticMaterial& material, MaterialModel model,
                         bool with_tangent = true);

/// The whole body's response to the displacement u (3N, DoF 3·node + axis).
struct BodyResponse {
  bool valid = true;  ///< false when some tet is inverted (then only `inverted_tet` is set)
  Eigen::Index inverted_tet = -1;
  double energy = 0.0;                  ///< J
  Eigen::VectorXd force;                ///< 3N internal forces (N), the energy gradient
  Eigen::SparseMatrix<double> tangent;  ///< 3N×3N (N/m), empty unless requested
};

/// Sums tet_response over the mesh. @throws InvalidInput on an invalid material or a u of the
/// wrong size.
BodyResponse compute_body_response(const TetMesh& mesh, const ElasticMaterial& material,
                                   MaterialModel model, const Eigen::VectorXd& u,
                                   bool with_tangent);

/// The same with a choice of element (element_kind.hpp): kLinearTet sums tet_response as above,
/// kAveragedNodalPressure evaluates the λ-term on nodal volume ratios
/// (averaged_nodal_pressure.hpp), kAuto picks by the material's ν (resolve_element_kind).
/// @throws InvalidInput on an invalid material or a u of the wrong size.
BodyResponse compute_body_response(const TetMesh& mesh, const ElasticMaterial& material,
                                   MaterialModel model, ElementKind element,
                                   const Eigen::VectorXd& u, bool with_tangent);

/// The body's response with a per-tet material field (material_field.hpp): each tet with its own
/// λ, μ. The single-material overloads are this with the uniform field (same numbers).
/// @throws InvalidInput on a field invalid for the mesh or a u of the wrong size.
BodyResponse compute_body_response(const TetMesh& mesh, const MaterialField& field,
                                   MaterialModel model, const Eigen::VectorXd& u,
                                   bool with_tangent);

/// The same with a choice of element: kAveragedNodalPressure as compute_anp_body_response with
/// the field (one λ-term per node and material), kAuto picks by the field's largest ν.
/// @throws InvalidInput on a field invalid for the mesh or a u of the wrong size.
BodyResponse compute_body_response(const TetMesh& mesh, const MaterialField& field,
                                   MaterialModel model, ElementKind element,
                                   const Eigen::VectorXd& u, bool with_tangent);

}  // namespace softgrasp::fem
