#pragma once
/// @file
/// SVG picture of one contact patch (paper Fig. 6): the contact nodes as dots coloured by
/// pressure, the convex boundary drawn and its vertices marked, axes in mm.

#include <string>

#include "softgrasp/grasp/paper_experiment.hpp"

namespace softgrasp::cli {

/// The SVG document (UTF-8). `half_extent` (m) is the half width of the square view about the
/// COP (> 0; use the same value for pictures that are to be compared).
/// @throws InvalidInput on a non-positive extent.
std::string render_patch_svg(const grasp::PatchPicture& picture, double half_extent);

}  // namespace softgrasp::cli
