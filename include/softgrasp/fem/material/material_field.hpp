#pragma once
/// @file
/// A per-tet material field: several isotropic materials (e.g. skin over subcutaneous tissue,
/// issue 7 item 2; ThumbModel::tet_layer) and, per tet, the index of its material. The
/// field-taking overloads of assemble_stiffness (linear_elasticity.hpp), compute_body_response
/// (neo_hookean.hpp), compute_anp_body_response (averaged_nodal_pressure.hpp) and the
/// LinearContactSolver / NewtonContactSolver constructors evaluate each tet with its own λ, μ;
/// the single-material functions are the uniform field (one code path, identical results).
///
/// ANP element with several materials: each node carries one volume ratio J̄ per distinct λ
/// around it (the tets of each λ around the node are averaged separately), so the volumetric
/// energy Σ V_a,k Ψ_k(J̄_a,k) uses every material's own λ_k and no modulus is averaged; a node
/// inside one material has one J̄ as in the uniform element (averaged_nodal_pressure.hpp).

#include <string>
#include <vector>

#include "softgrasp/fem/material/linear_elasticity.hpp"
#include "softgrasp/fem/mesh/tet_mesh.hpp"

namespace softgrasp::fem {

/// Materials and the material index of every tet.
struct MaterialField {
  std::vector<ElasticMaterial> materials;  ///< ≥ 1 entries, each valid (validate)
  std::vector<int> tet_material;           ///< #T entries, each in [0, materials.size())

  /// The material of tet t (no bounds check; call validate first).
  const ElasticMaterial& of_tet(Eigen::Index t) const {
    return materials[static_cast<std::size_t>(tet_material[static_cast<std::size_t>(t)])];
  }
};

/// Every tet of `mesh` made of `material` (not validated).
MaterialField uniform_material_field(const TetMesh& mesh, const ElasticMaterial& material);

/// Checks that the field fits `mesh`: materials non-empty and each valid, one index per tet,
/// each index in range.
/// @param where the field path used in the message, e.g. "thumb.json:/layers".
/// @throws InvalidInput "<where>/tet_material: ..." or "<where>/materials/<k>/youngs_modulus: ...",
///   naming the offending size, tet or value.
void validate(const MaterialField& field, const TetMesh& mesh,
              const std::string& where = "material field");

/// The largest ν among the materials used by some tet: what locks first, so kAuto elements
/// (resolve_element_kind) and locking_warning use it. Requires a validated field.
double max_poissons_ratio(const MaterialField& field);

/// The largest shear modulus μ (Pa) among the materials used by some tet. Requires a validated
/// field.
double max_shear_modulus(const MaterialField& field);

}  // namespace softgrasp::fem
