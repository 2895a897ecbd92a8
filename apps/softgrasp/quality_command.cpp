#include "quality_command.hpp"

#include <ostream>

#include <fmt/format.h>
#include <fmt/ostream.h>

namespace softgrasp::cli {

void print_quality_table(std::ostream& out, const GraspQuality& q, const Grasp& grasp,
                         const QualityOptions& options) {
  fmt::print(out, "contacts          {} ({} wrenches each: {})\n", grasp.contacts().size(),
             io::linearization_name(options.wrench_sets.linearization),
             fmt::join(q.wrenches_per_contact, ", "));
  fmt::print(out, "torque scale      {:.6g} m ({})\n", q.torque_scale,
             q.torque_scale_given ? "given" : "largest distance from center to a contact");
  fmt::print(out, "force closure     {}\n\n", q.l1.epsilon.force_closure ? "yes" : "no");
  fmt::print(out, "{:<6} {:>12} {:>27} {:>13}  {}\n", "space", "epsilon",
             "[inscribed, circumscribed]", "volume", "worst direction [fx fy fz tx ty tz]/rho");
  for (const auto& [name, space] :
       {std::pair<const char*, const SpaceQuality*>{"L1", &q.l1}, {"Linf", &q.linf}}) {
    const std::string bounds =
        space->epsilon_inscribed
            ? fmt::format("[{:.6g}, {:.6g}]", *space->epsilon_inscribed,
                          *space->epsilon_circumscribed)
            : std::string("-");
    const std::string volume =
        space->volume.volume ? fmt::format("{:.6g}", *space->volume.volume) : "n/a";
    fmt::print(out, "{:<6} {:>12.6g} {:>27} {:>13}  [{:.3f}]\n", name, space->epsilon.epsilon,
               bounds, volume, fmt::join(space->epsilon.worst_direction, " "));
  }
  fmt::print(out, "\ngrasp matrix      sigma_min {:.6g}, isotropy {:.6g}, rank {}\n",
             q.grasp_matrix.sigma_min, q.grasp_matrix.isotropy, q.grasp_matrix.rank);
  for (const auto& [name, space] :
       {std::pair<const char*, const SpaceQuality*>{"L1", &q.l1}, {"Linf", &q.linf}}) {
    if (!space->epsilon.reason.empty()) fmt::print(out, "{}: {}\n", name, space->epsilon.reason);
    if (!space->volume.reason.empty()) {
      fmt::print(out, "{} volume: {}\n", name, space->volume.reason);
    }
  }
}

}  // namespace softgrasp::cli
