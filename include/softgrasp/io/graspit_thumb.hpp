#pragma once
/// @file
/// The GraspIt! human hand's distal thumb link surface (models/robots/HumanHand/iv/thumb3.wrl,
/// VRML 2), the real thumb geometry of issue 7 item 2b: an open surface (it is cut where the link
/// joins the middle phalanx), to be closed with fem::cap_open_surface and meshed with
/// fem::make_thumb_from_surface.

#include <filesystem>

#include "softgrasp/fem/mesh/gmsh_mesher.hpp"

namespace softgrasp::io {

/// models/robots/HumanHand/iv/thumb3.wrl under a graspit-models folder.
std::filesystem::path graspit_thumb_path(const std::filesystem::path& graspit_models);

/// Reads a GraspIt! link surface (.wrl / .iv) with read_inventor_file, converting GraspIt!'s
/// millimetres to metres (scale 1e-3), in the file's own (link) frame; identical vertices are
/// joined and zero-area triangles dropped (read_inventor_file). The result may be open.
/// @throws InvalidInput "graspit thumb file <path>: <reason>" as read_inventor_file.
fem::SurfaceTriangles read_graspit_thumb_surface(const std::filesystem::path& path);

}  // namespace softgrasp::io
