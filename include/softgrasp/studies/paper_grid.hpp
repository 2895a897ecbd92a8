#pragma once
/// @file
/// The sensitivity grid of the report (`softgrasp reproduce`, issue 16): the registered grid of
/// studies/sensitivity_grid.hpp over the built-in pad of the experiment and, where the GraspIt!
/// models are at hand and gmsh meshes it, the round tip of the GraspIt! DLR distal link placed
/// on the face centres (studies/link_tip_pad.hpp) and placed by configurations of the GraspIt!
/// DLR hand (studies/dlr_hand_pinch.hpp). What could not be added is listed with the reason,
/// never silently dropped.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "softgrasp/grasp/paper_experiment.hpp"
#include "softgrasp/studies/dlr_hand_pinch.hpp"
#include "softgrasp/studies/link_tip_pad.hpp"
#include "softgrasp/studies/sensitivity_grid.hpp"

namespace softgrasp::studies {

/// The GraspIt! DLR distal link below a GraspIt! models folder.
std::filesystem::path dlr_link_tip_file(const std::filesystem::path& graspit_models);
/// The GraspIt! DLR hand (robot XML) below a GraspIt! models folder.
std::filesystem::path dlr_hand_file(const std::filesystem::path& graspit_models);

/// The report's grid and what is not in it.
struct PaperGrid {
  SensitivityGrid grid;
  std::optional<LinkTipFit> link_tip;   ///< the fitted GraspIt! pad, when it is in the grid
  std::vector<DlrPinch> pinches;        ///< the hand's configurations, when it was searched
  std::vector<std::string> not_in_grid; ///< "<what>: <why>" for each part left out
  double link_tip_seconds = 0.0;        ///< fitting, meshing and solving the GraspIt! pad
};

/// Builds the report's grid from the experiment (its Table I force, material, μ and cube).
/// `graspit_models`: the GraspIt! models folder (dlr_link_tip_file, dlr_hand_file below it), or
/// nullopt to leave the GraspIt! pads out (said so). A missing file, a file without a round tip,
/// a failed meshing and a hand that does not reach a location are listed in not_in_grid. The
/// neo-Hookean experiment keeps the GraspIt! pads out (they are solved with the linear pad). The
/// grid's μ values start with the experiment's (the baseline row is the report's own setting),
/// then the registered ones.
PaperGrid run_paper_grid(const grasp::PaperExperimentResult& experiment,
                         const std::optional<std::filesystem::path>& graspit_models,
                         const SensitivityGridOptions& options = {});

}  // namespace softgrasp::studies
