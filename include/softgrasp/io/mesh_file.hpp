#pragma once
/// @file
/// Triangle meshes from OBJ, STL (ASCII and binary), PLY and OFF files, read with assimp.

#include <filesystem>

#include "softgrasp/object/triangle_mesh.hpp"

namespace softgrasp::io {

/// Reads every triangle of the file (polygons triangulated, identical vertices joined) into one
/// mesh, with coordinates multiplied by `scale` (1 for files in metres, 1e-3 for millimetres).
/// All meshes of the file are merged with their node transforms applied; vertices at identical
/// positions are joined across meshes too, so a multi-group OBJ gives one connected surface.
/// Points, lines and zero-area triangles (TriangleMesh's test) are dropped. Only the extensions
/// .obj, .stl (ASCII or binary), .ply and .off are accepted (case-insensitive). Deterministic:
/// vertices are numbered in order of first use, faces keep the file's order.
/// @throws InvalidInput "<what> file <path>: <reason>" for a missing file, an unsupported
/// extension, a parse error, no triangles, non-finite coordinates or scale ≤ 0.
object::TriangleMesh read_mesh_file(const std::filesystem::path& path, double scale = 1.0,
                                    const char* what = "mesh");

}  // namespace softgrasp::io
