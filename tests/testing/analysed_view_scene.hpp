#pragma once
// The built-in DLR-style cube grasp with coarse pads (tests/viewer/data/dlr_cube_coarse.json,
// ~0.5 s), analysed once per test executable, with its view document: the fixture of the view
// document's tests (tests/io/) and of the viewer commands' tests (tests/viewer/).

#include <string>
#include <utility>

#include <nlohmann/json.hpp>

#include "softgrasp/grasp/grasp_analysis.hpp"
#include "softgrasp/grasp/scene.hpp"
#include "softgrasp/io/scene_file.hpp"
#include "softgrasp/io/view_document.hpp"

namespace softgrasp::testing {

struct AnalysedViewScene {
  grasp::Scene scene;
  grasp::GraspAnalysis analysis;
  nlohmann::json doc;  ///< io::make_view_document of it, source = its path, "export-scene"
};

/// The scene file's path.
inline const std::string& coarse_view_scene_path() {
  static const std::string path =
      std::string(SOFTGRASP_SOURCE_DIR) + "/tests/viewer/data/dlr_cube_coarse.json";
  return path;
}

/// One analysis of it for the whole executable.
inline const AnalysedViewScene& coarse_view_scene() {
  static const AnalysedViewScene a = [] {
    grasp::Scene s = io::read_scene_file(coarse_view_scene_path());
    grasp::GraspAnalysis an = grasp::analyze_grasp(s);
    nlohmann::json d = io::make_view_document(s, an, {coarse_view_scene_path(), "export-scene"});
    return AnalysedViewScene{std::move(s), std::move(an), std::move(d)};
  }();
  return a;
}

}  // namespace softgrasp::testing
