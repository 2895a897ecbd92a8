#pragma once
/// @file
/// VTK XML unstructured grid (.vtu, ASCII) output of a tet mesh and its contact solution, for
/// ParaView (REFERENCES §4: tetra cell type 10).

#include <string>
#include <utility>
#include <vector>

#include "softgrasp/fem/material/linear_elasticity.hpp"
#include "softgrasp/fem/material/material_field.hpp"
#include "softgrasp/fem/contact/plane_contact.hpp"
#include "softgrasp/fem/mesh/tet_mesh.hpp"

namespace softgrasp::fem {

/// Writes the undeformed mesh with point data "displacement" (m, 3 components), "traction"
/// (λ_i, N), "gap" (g_i, m; NaN off the boundary surface), "contact" (Int32 0/1), "fixed"
/// (Int32 0/1) and cell data "von_mises" (Pa, small-strain stress of `material`). Apply
/// ParaView's "Warp By Vector" on displacement to see the deformed shape.
/// @throws InvalidInput if the file cannot be written or the result does not match the mesh.
void write_vtu(const std::string& path, const TetMesh& mesh, const ElasticMaterial& material,
               const PlaneContactResult& result);

/// As above for a body of several materials (material_field.hpp, e.g. skin over subcutaneous
/// tissue): "von_mises" of each tet with its own material, plus cell data "material" (Int32, the
/// tet's material index).
/// @throws InvalidInput as above, or if the field does not fit the mesh.
void write_vtu(const std::string& path, const TetMesh& mesh, const MaterialField& materials,
               const PlaneContactResult& result);

/// A ParaView collection (.pvd) of .vtu files, one per time step: `entries` pairs each step's
/// value (a sweep's normal force, N) with its .vtu file name, relative to the .pvd's folder or
/// absolute. The text of the file; write it with any text writer.
/// @throws InvalidInput on an empty list, a non-finite step or an empty or quoted file name.
std::string pvd_collection(const std::vector<std::pair<double, std::string>>& entries);

/// Writes the mesh alone (point data "fixed" only).
/// @throws InvalidInput if the file cannot be written.
void write_vtu(const std::string& path, const TetMesh& mesh);

}  // namespace softgrasp::fem
