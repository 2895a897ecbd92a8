#include "softgrasp/grasp/grip_sweep.hpp"

#include <cmath>

#include <fmt/format.h>

#include "softgrasp/core/error.hpp"

namespace softgrasp::grasp {

std::vector<double> grip_sweep_totals(double total, int count) {
  if (count < 2 || count > kMaxGripSweepPoints) {
    throw InvalidInput(
        fmt::format("count: must be in [2, {}], got {}", kMaxGripSweepPoints, count));
  }
  if (!(std::isfinite(total) && total > 0.0)) {
    throw InvalidInput(fmt::format("sweep: grip total must be > 0 and finite (N), got {}", total));
  }
  std::vector<double> totals;
  for (int k = 0; k < count; ++k) {
    totals.push_back(total * (0.1 + 2.4 * k / static_cast<double>(count - 1)));
  }
  return totals;
}

double grip_total(const GripForce& grip) {
  if (grip.per_link.empty()) return grip.total;
  double sum = 0.0;
  for (const auto& [link, f] : grip.per_link) sum += f;
  return sum;
}

GripSweep compute_grip_sweep(const Scene& scene, const GraspAnalysis& analysis,
                             const std::vector<double>& totals, AnalysisProgress progress,
                             void* progress_context) {
  Scene s = scene;
  s.joints.dof_values = analysis.detection.dof_values;
  s.joints.close_until_contact = false;
  s.compute_volumes = false;
  const double per_link_sum = grip_total(scene.grip);
  GripSweep sweep;
  for (double total : totals) {
    if (!(std::isfinite(total) && total > 0.0)) {
      throw InvalidInput(fmt::format("sweep: force must be > 0 and finite (N), got {}", total));
    }
    s.grip.total = total;
    for (auto& [link, f] : s.grip.per_link) {
      f = scene.grip.per_link.at(link) * total / per_link_sum;
    }
    if (progress != nullptr) progress(progress_context, fmt::format("sweep: grip {:g} N", total));
    sweep.totals.push_back(total);
    sweep.analyses.push_back(analyze_grasp(s, progress, progress_context));
  }
  return sweep;
}

}  // namespace softgrasp::grasp
