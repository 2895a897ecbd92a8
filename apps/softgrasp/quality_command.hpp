#pragma once
/// @file
/// `softgrasp quality FILE.json`: grasp quality of a list of contacts (docs/cli.md).

#include <iosfwd>
#include <string>

#include "softgrasp/io/quality_file.hpp"
#include "softgrasp/io/quality_report.hpp"
#include "softgrasp/wrench/grasp_quality.hpp"

namespace softgrasp::cli {

// The contacts file and the --json report are softgrasp_io's (io/quality_file.hpp,
// io/quality_report.hpp); the command reads and writes through them.
using io::parse_grasp_json;
using io::quality_to_json;
using io::read_grasp_file;

/// The human-readable report.
void print_quality_table(std::ostream& out, const GraspQuality& q, const Grasp& grasp,
                         const QualityOptions& options);

}  // namespace softgrasp::cli
