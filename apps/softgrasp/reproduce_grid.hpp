#pragma once
/// @file
/// The "Sensitivity grid" section of `softgrasp reproduce` (issue 16): every cell of the
/// pre-registered grid of studies/sensitivity_grid.hpp in report.json and report.md, with the
/// cells and setups that come within 5 % of the paper's values and ratios, and each match's
/// number of knobs moved (two or more: stated, and not evidence).

#include <string>

#include <nlohmann/json_fwd.hpp>

#include "softgrasp/grasp/paper_experiment.hpp"
#include "softgrasp/studies/paper_grid.hpp"

namespace softgrasp::cli {

/// Adds report["sensitivity_grid"] and appends "## Sensitivity grid" to `markdown`.
void add_sensitivity_grid_section(const studies::PaperGrid& grid,
                                  const grasp::PaperExperimentResult& experiment,
                                  nlohmann::json& report, std::string& markdown);

}  // namespace softgrasp::cli
