#pragma once
/// @file
/// `softgrasp quality FILE.json`: grasp quality of a list of contacts (docs/cli.md).

#include <iosfwd>
#include <string>

#include <nlohmann/json.hpp>

#include "softgrasp/wrench/grasp_quality.hpp"

namespace softgrasp::cli {

/// Reads the contacts file (schema in docs/cli.md). Throws InvalidInput naming file and field.
Grasp read_grasp_file(const std::string& path);

/// The --json report (keys documented in docs/cli.md).
nlohmann::json quality_to_json(const GraspQuality& q, const Grasp& grasp,
                               const QualityOptions& options);

/// The human-readable report.
void print_quality_table(std::ostream& out, const GraspQuality& q, const Grasp& grasp,
                         const QualityOptions& options);

}  // namespace softgrasp::cli
