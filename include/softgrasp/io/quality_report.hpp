#pragma once
/// @file
/// The grasp-quality report document (`softgrasp quality --json`, keys in docs/cli.md): the
/// epsilon, volume and grasp-matrix measures of a GraspQuality as JSON. Also the "quality" member
/// of each evaluation in the grasp report (io/grasp_report.hpp).

#include <string>

#include <nlohmann/json.hpp>

#include "softgrasp/wrench/grasp_quality.hpp"

namespace softgrasp::io {

/// The --json report (keys documented in docs/cli.md).
nlohmann::json quality_to_json(const GraspQuality& q, const Grasp& grasp,
                               const QualityOptions& options);

/// "inscribed" or "circumscribed" (the report's "linearization").
std::string linearization_name(Linearization l);

}  // namespace softgrasp::io
