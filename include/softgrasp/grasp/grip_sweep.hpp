#pragma once
/// @file
/// The grip-force sweep: one grasp re-analysed at scaled grip totals with its joints held where
/// the first analysis left them (the view document's "sweep", `softgrasp export-scene --sweep`,
/// POST /api/sweep of `softgrasp serve`). Per-link forces scale proportionally, so the ratio
/// between the fingers is kept; each point is a full analyze_grasp (FEM patch, e_z, quality).

#include <vector>

#include "softgrasp/grasp/grasp_analysis.hpp"
#include "softgrasp/grasp/scene.hpp"

namespace softgrasp::grasp {

/// Most grip totals in one sweep.
inline constexpr int kMaxGripSweepPoints = 20;

/// The grasp re-analysed at scaled grip totals.
struct GripSweep {
  std::vector<double> totals;           ///< grip totals (N), each > 0
  std::vector<GraspAnalysis> analyses;  ///< one per total, same order
};

/// The grip total of a scene, the base of its sweep: Σ of the per-link forces when they are
/// given (grip.total is then unused), else grip.total (N).
double grip_total(const GripForce& grip);

/// The grip totals of a sweep with `count` points, evenly spaced from 0.1 to 2.5 times `total`:
/// total · (0.1 + 2.4 k / (count − 1)), k = 0 … count − 1.
/// @throws InvalidInput unless 2 ≤ count ≤ kMaxGripSweepPoints ("count: ...") and total > 0
/// and finite ("sweep: grip total ...").
std::vector<double> grip_sweep_totals(double total, int count);

/// The scene re-analysed at each of `totals` (N): joints held at `analysis`'s final DOF values
/// (no closing), grip.total set to the total and each per-link force f scaled to
/// f · total / Σ f, volumes off. Progress gets a line "sweep: grip <total> N" before each
/// analysis, then the analysis's own lines.
/// @throws InvalidInput for a total that is not > 0 and finite ("sweep: force ..."), after the
/// totals before it were analysed, and from analyze_grasp (stops the sweep).
GripSweep compute_grip_sweep(const Scene& scene, const GraspAnalysis& analysis,
                             const std::vector<double>& totals, AnalysisProgress progress = nullptr,
                             void* progress_context = nullptr);

}  // namespace softgrasp::grasp
