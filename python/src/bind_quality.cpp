// softgrasp.quality(spec): the contacts reader and the `quality --json` document that the CLI
// uses too (softgrasp_io: io/quality_file.hpp, io/quality_report.hpp), so the Python dict and
// `softgrasp quality --json` cannot drift apart.

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "bind.hpp"
#include "softgrasp/core/error.hpp"
#include "softgrasp/io/json_fields.hpp"
#include "softgrasp/io/quality_file.hpp"
#include "softgrasp/io/quality_report.hpp"

namespace softgrasp::python {
namespace {

// The options of `softgrasp quality` (apps/softgrasp/cli.cpp), with the CLI's ranges.
QualityOptions quality_options(int cone_edges, int ellipsoid_points, const std::string& pattern,
                               const std::string& linearization, std::int64_t max_hull_points) {
  if (cone_edges < 3 || cone_edges > 4096) {
    throw InvalidInput(fmt::format("cone_edges: must be in [3, 4096], got {}", cone_edges));
  }
  if (ellipsoid_points < 5 || ellipsoid_points > 4096) {
    throw InvalidInput(
        fmt::format("ellipsoid_points: must be in [5, 4096], got {}", ellipsoid_points));
  }
  if (pattern != "even" && pattern != "graspit20") {
    throw InvalidInput(fmt::format(
        "ellipsoid_pattern: must be \"even\" or \"graspit20\", got \"{}\"", pattern));
  }
  if (linearization != "inscribed" && linearization != "circumscribed") {
    throw InvalidInput(fmt::format(
        "linearization: must be \"inscribed\" or \"circumscribed\", got \"{}\"", linearization));
  }
  if (max_hull_points <= 0) {
    throw InvalidInput(fmt::format("max_hull_points: must be > 0, got {}", max_hull_points));
  }
  QualityOptions options;
  options.wrench_sets.cone_edges = cone_edges;
  options.wrench_sets.ellipsoid_points = ellipsoid_points;
  options.wrench_sets.ellipsoid_pattern =
      pattern == "graspit20" ? EllipsoidPattern::kGraspIt20 : EllipsoidPattern::kEven;
  options.wrench_sets.linearization = linearization == "circumscribed"
                                          ? Linearization::kCircumscribed
                                          : Linearization::kInscribed;
  options.volume.max_hull_points = max_hull_points;
  return options;
}

// `spec_json` is the spec as JSON text (from json.dumps) or empty, then `path` is read as the
// CLI reads it. Returns the --json report as text (json.loads gives the dict).
std::string quality_json(const std::string& spec_json, const std::string& path,
                         const std::string& label, int cone_edges, int ellipsoid_points,
                         const std::string& pattern, const std::string& linearization,
                         std::int64_t max_hull_points) {
  const QualityOptions options =
      quality_options(cone_edges, ellipsoid_points, pattern, linearization, max_hull_points);
  py::gil_scoped_release release;
  const Grasp grasp = spec_json.empty()
                          ? io::read_grasp_file(path)
                          : io::parse_grasp_json(io::parse_json(spec_json, label), label);
  const GraspQuality q = compute_grasp_quality(grasp, options);
  return io::quality_to_json(q, grasp, options).dump();
}

}  // namespace

void bind_quality(py::module_& m) {
  namespace f = doc::quality_file;
  namespace r = doc::quality_report;
  m.def("_quality_json", &quality_json, py::arg("spec_json"), py::arg("path"), py::arg("label"),
        py::arg("cone_edges"), py::arg("ellipsoid_points"), py::arg("ellipsoid_pattern"),
        py::arg("linearization"), py::arg("max_hull_points"),
        (std::string(f::parse_grasp_json) + "\n\n" + r::quality_to_json +
         "\n\nInternal: softgrasp.quality() is the public entry point.")
            .c_str());
}

}  // namespace softgrasp::python
