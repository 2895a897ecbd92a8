#pragma once
/// @file
/// The view document (format "softgrasp.view", version 1; docs/viewer.md): everything the
/// browser viewer draws for one analysed grasp, in the world frame W — link and object meshes,
/// DOFs with limits, contacts, soft pads with their FEM displacement and pressure, per contact
/// model the quality, worst wrench and the grasp wrench space hulls (L1, L∞), and an optional
/// sweep over the grip force (grasp::compute_grip_sweep). Written by `softgrasp export-scene`,
/// wrapped by `softgrasp view`, served by `softgrasp serve`, and given to Python by
/// `softgrasp.view_document`.

#include <string>

#include <nlohmann/json.hpp>

#include "softgrasp/grasp/grasp_analysis.hpp"
#include "softgrasp/grasp/grip_sweep.hpp"
#include "softgrasp/grasp/scene.hpp"

namespace softgrasp::io {

/// The document's "format" and "version".
inline constexpr const char* kViewFormat = "softgrasp.view";
inline constexpr int kViewVersion = 1;

/// Where the document comes from and what produced it.
struct ViewSource {
  std::string source = "built-in";         ///< the scene file's path, or "built-in"
  std::string generator = "export-scene";  ///< the command, after "softgrasp <version> "
};

/// The view document of an analysed scene (docs/viewer.md). GWS hulls: the L1 hull of the union
/// of the contact wrench sets; the L∞ hull of the Minkowski sum only while its generating point
/// count is ≤ scene.max_hull_points (else null with the reason). Bulk arrays keep 7 significant
/// digits. `sweep` (from grasp::compute_grip_sweep on the same scene and analysis) may be null:
/// the document's "sweep" is then null.
nlohmann::json make_view_document(const grasp::Scene& scene, const grasp::GraspAnalysis& analysis,
                                  const ViewSource& source,
                                  const grasp::GripSweep* sweep = nullptr);

/// Checks that `doc` is a view document this version reads: an object with "format"
/// "softgrasp.view", "version" 1 and the top-level fields the page needs.
/// @throws InvalidInput "<label>:/<field>: <what>" (one line).
void validate_view_document(const nlohmann::json& doc, const std::string& label);

/// The scene of examples/scene_dlr_cube.json (the built-in DLR-style hand closing on a 50 mm
/// cube) with allow_missing_contacts set, used when `serve` or `export-scene` get no scene file.
grasp::Scene builtin_view_scene();

}  // namespace softgrasp::io
