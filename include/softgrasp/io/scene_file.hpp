#pragma once
/// @file
/// Grasp scene files (JSON, schema in docs/scene.md) → grasp::Scene. Referenced files (URDF,
/// GraspIt! XML, meshes, pad .msh) are resolved relative to the scene file's folder.

#include <filesystem>
#include <string>

#include "softgrasp/grasp/scene.hpp"

namespace softgrasp::io {

/// The version this reader writes and accepts in "softgrasp_scene".
inline constexpr int kSceneVersion = 1;

/// Reads and validates a scene file.
/// @throws InvalidInput "<file>:/<json pointer>: <what>" for any bad field, and the importers'
/// errors (naming the referenced file) for bad hand or object files.
grasp::Scene read_scene_file(const std::filesystem::path& path);

/// The same from JSON text; `label` names the source in messages, `base_dir` resolves relative
/// file references.
grasp::Scene parse_scene(const std::string& json_text, const std::string& label,
                         const std::filesystem::path& base_dir);

}  // namespace softgrasp::io
