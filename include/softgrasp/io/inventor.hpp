#pragma once
/// @file
/// Triangle meshes from Open Inventor (.iv) and VRML 1/2 (.wrl) scene graphs, read with Coin3D.

#include <filesystem>

#include "softgrasp/object/triangle_mesh.hpp"

namespace softgrasp::io {

/// Reads every triangle the scene graph renders (all shapes, with each shape's model matrix
/// applied, so Transform / Translation / Rotation / Scale nodes are honoured) into one mesh;
/// identical vertices are joined and zero-area triangles dropped. Coordinates are multiplied by
/// `scale` (1e-3 for GraspIt! files, which are in mm). Thread-safe (Coin calls are serialised).
/// @throws InvalidInput "<what> file <path>: <reason>" for a missing file, a parse error (Coin's
///   message), no triangles, or scale ≤ 0.
object::TriangleMesh read_inventor_file(const std::filesystem::path& path, double scale = 1.0,
                                        const char* what = "inventor");

}  // namespace softgrasp::io
