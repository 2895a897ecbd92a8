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

/// The contacts document already parsed (what read_grasp_file does after reading `path`);
/// `file_label` stands for the file in messages ("<file_label>:/contacts/0/mu: ..."). The Python
/// module's softgrasp.quality(dict) goes through here, so it cannot drift from the CLI.
Grasp parse_grasp_json(const nlohmann::json& doc, const std::string& file_label);

/// The --json report (keys documented in docs/cli.md).
nlohmann::json quality_to_json(const GraspQuality& q, const Grasp& grasp,
                               const QualityOptions& options);

/// The human-readable report.
void print_quality_table(std::ostream& out, const GraspQuality& q, const Grasp& grasp,
                         const QualityOptions& options);

}  // namespace softgrasp::cli
