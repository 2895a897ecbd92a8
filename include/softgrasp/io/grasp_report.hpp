#pragma once
/// @file
/// The grasp report document (`softgrasp grasp --json`, keys in docs/cli.md): a scene's
/// detection, the FEM solve of each soft contact and the quality of every contact model.

#include <nlohmann/json.hpp>

#include "softgrasp/grasp/grasp_analysis.hpp"
#include "softgrasp/grasp/scene.hpp"

namespace softgrasp::io {

/// The --json report of an analysis (keys in docs/cli.md).
nlohmann::json grasp_analysis_to_json(const grasp::Scene& scene, const grasp::GraspAnalysis& a);

}  // namespace softgrasp::io
