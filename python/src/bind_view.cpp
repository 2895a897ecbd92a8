// The view document of the browser viewer (softgrasp_io: io/view_document.hpp) in submodule
// softgrasp.grasp: softgrasp.view_document() goes through _view_json, the calls `softgrasp
// export-scene` makes (grasp::compute_grip_sweep for a sweep, io::make_view_document), so the
// Python dict and the CLI's file cannot drift apart.

#include <filesystem>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <pybind11/stl/filesystem.h>

#include "bind.hpp"
#include "softgrasp/core/error.hpp"
#include "softgrasp/grasp/grasp_analysis.hpp"
#include "softgrasp/grasp/grip_sweep.hpp"
#include "softgrasp/io/scene_file.hpp"
#include "softgrasp/io/view_document.hpp"

namespace softgrasp::python {
namespace {

// The scene: `spec_json` (JSON text from json.dumps) when given, else the file `path` as the CLI
// reads it, else (both empty) the built-in scene. `sweep`: 0 or a point count in [2, 20]. Returns
// the document as text (json.loads gives the dict).
std::string view_json(const std::string& spec_json, const std::filesystem::path& path,
                      const std::string& label, const std::filesystem::path& base_dir, int sweep) {
  if (sweep != 0 && (sweep < 2 || sweep > grasp::kMaxGripSweepPoints)) {
    throw InvalidInput(
        fmt::format("sweep: must be 0 or in [2, {}], got {}", grasp::kMaxGripSweepPoints, sweep));
  }
  py::gil_scoped_release release;
  const bool builtin = spec_json.empty() && path.empty();
  const grasp::Scene scene = builtin             ? io::builtin_view_scene()
                             : spec_json.empty() ? io::read_scene_file(path)
                                                 : io::parse_scene(spec_json, label, base_dir);
  std::vector<double> totals;
  if (sweep != 0) totals = grasp::grip_sweep_totals(grasp::grip_total(scene.grip), sweep);
  const grasp::GraspAnalysis analysis = grasp::analyze_grasp(scene);
  grasp::GripSweep grip_sweep;
  if (!totals.empty()) grip_sweep = grasp::compute_grip_sweep(scene, analysis, totals);
  const io::ViewSource source{builtin             ? "built-in"
                              : spec_json.empty() ? path.string()
                                                  : label,
                              "python"};
  return io::make_view_document(scene, analysis, source, totals.empty() ? nullptr : &grip_sweep)
      .dump();
}

}  // namespace

void bind_view(py::module_& m) {
  m.def("_view_json", &view_json, py::arg("spec_json"), py::arg("path"), py::arg("label"),
        py::arg("base_dir"), py::arg("sweep"),
        (std::string(doc::view_document::make_view_document) +
         "\n\nInternal: softgrasp.view_document() is the public entry point.")
            .c_str());
}

}  // namespace softgrasp::python
