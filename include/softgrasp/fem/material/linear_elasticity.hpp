#pragma once
/// @file
/// Isotropic linear elasticity on linear (P1) tetrahedra: material, element stiffness, global
/// stiffness assembly and stresses. Displacement DoFs are numbered 3·node + axis.

#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <string>

#include "softgrasp/fem/material/element_kind.hpp"
#include "softgrasp/fem/mesh/tet_mesh.hpp"

namespace softgrasp::fem {

struct MaterialField;  // material_field.hpp

/// Isotropic elastic material constants.
struct ElasticMaterial {
  double youngs_modulus = 0.8e6;  ///< E (Pa), > 0. Default: soft rubber as in the paper §IV-D.
  double poissons_ratio = 0.3;    ///< ν, in (−1, 0.5).

  /// Lamé's first parameter λ = Eν/((1+ν)(1−2ν)) (Pa).
  double lame_lambda() const;
  /// Shear modulus μ = E/(2(1+ν)) (Pa).
  double shear_modulus() const;
  /// Plane-strain modulus E* = E/(1−ν²) (Pa), as in Hertz theory (REFERENCES §3).
  double plane_strain_modulus() const;
};

/// Checks E > 0 and −1 < ν < 0.5 (both finite).
/// @param where the field path used in the message, e.g. "fingertip.json:/material".
/// @throws InvalidInput "<where>/youngs_modulus: must be > 0, got ...".
void validate(const ElasticMaterial& material, const std::string& where = "material");

/// Gradients (1/m) of the four P1 shape functions of the tet with corners x (rows), one per row,
/// and its volume (m³) in `volume`. Requires a positive volume.
Eigen::Matrix<double, 4, 3> shape_gradients(const Eigen::Matrix<double, 4, 3>& x, double* volume);

/// 12×12 stiffness (N/m) of one P1 tet with corners x (rows):
/// K_(3a+i, 3b+j) = V [λ ∂_i N_a ∂_j N_b + μ ∂_j N_a ∂_i N_b + μ (∇N_a·∇N_b) δ_ij].
Eigen::Matrix<double, 12, 12> tet_stiffness(const Eigen::Matrix<double, 4, 3>& x,
                                            const ElasticMaterial& material);

/// Global stiffness K (3N×3N, N/m, symmetric positive semi-definite; its null space holds the
/// six rigid motions), eq. 9's K for linear elasticity. Fixed nodes are not eliminated.
/// @throws InvalidInput if the material is invalid.
Eigen::SparseMatrix<double> assemble_stiffness(const TetMesh& mesh,
                                               const ElasticMaterial& material);

/// The stiffness of the chosen element (element_kind.hpp): kLinearTet as above;
/// kAveragedNodalPressure K = K^shear + Bᵀ diag(λ / V_a) B, the λ-term on nodal volume ratios
/// (averaged_nodal_pressure.hpp; a two-ring stencil); kAuto picks by the material's ν.
/// @throws InvalidInput if the material is invalid.
Eigen::SparseMatrix<double> assemble_stiffness(const TetMesh& mesh,
                                               const ElasticMaterial& material,
                                               ElementKind element);

/// The linear-tet stiffness of a per-tet material field (material_field.hpp): each tet with its
/// own λ, μ. The single-material overload above is this with the uniform field (same numbers).
/// @throws InvalidInput if the field is invalid for the mesh.
Eigen::SparseMatrix<double> assemble_stiffness(const TetMesh& mesh, const MaterialField& field);

/// The stiffness of the chosen element with a material field: kAveragedNodalPressure puts one
/// λ-term per node and material (material_field.hpp); kAuto picks by the field's largest ν
/// (max_poissons_ratio).
/// @throws InvalidInput if the field is invalid for the mesh.
Eigen::SparseMatrix<double> assemble_stiffness(const TetMesh& mesh, const MaterialField& field,
                                               ElementKind element);

/// Per-tet Cauchy stress (Pa) of the displacement u (#N×3, m) under small strain, as Voigt rows
/// [σxx σyy σzz σyz σxz σxy].
Eigen::Matrix<double, Eigen::Dynamic, 6, Eigen::RowMajor> tet_stresses(
    const TetMesh& mesh, const ElasticMaterial& material, const PointMatrix& displacement);

/// Von Mises equivalent stress (Pa) of Voigt stress rows.
Eigen::VectorXd von_mises(const Eigen::Matrix<double, Eigen::Dynamic, 6, Eigen::RowMajor>& stress);

}  // namespace softgrasp::fem
