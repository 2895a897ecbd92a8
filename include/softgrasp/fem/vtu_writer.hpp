#pragma once
/// @file
/// VTK XML unstructured grid (.vtu, ASCII) output of a tet mesh and its contact solution, for
/// ParaView (REFERENCES §4: tetra cell type 10).

#include <string>

#include "softgrasp/fem/linear_elasticity.hpp"
#include "softgrasp/fem/plane_contact.hpp"
#include "softgrasp/fem/tet_mesh.hpp"

namespace softgrasp::fem {

/// Writes the undeformed mesh with point data "displacement" (m, 3 components), "traction"
/// (λ_i, N), "gap" (g_i, m; NaN off the boundary surface), "contact" (Int32 0/1), "fixed"
/// (Int32 0/1) and cell data "von_mises" (Pa, small-strain stress of `material`). Apply
/// ParaView's "Warp By Vector" on displacement to see the deformed shape.
/// @throws InvalidInput if the file cannot be written or the result does not match the mesh.
void write_vtu(const std::string& path, const TetMesh& mesh, const ElasticMaterial& material,
               const PlaneContactResult& result);

/// Writes the mesh alone (point data "fixed" only).
/// @throws InvalidInput if the file cannot be written.
void write_vtu(const std::string& path, const TetMesh& mesh);

}  // namespace softgrasp::fem
