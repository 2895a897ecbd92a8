#include "softgrasp/io/quality_report.hpp"

#include <optional>
#include <utility>

namespace softgrasp::io {
namespace {

nlohmann::json to_json(const Vec6& v) { return {v[0], v[1], v[2], v[3], v[4], v[5]}; }

nlohmann::json optional_number(const std::optional<double>& v) {
  return v ? nlohmann::json(*v) : nlohmann::json(nullptr);
}

}  // namespace

std::string linearization_name(Linearization l) {
  return l == Linearization::kInscribed ? "inscribed" : "circumscribed";
}

nlohmann::json quality_to_json(const GraspQuality& q, const Grasp& grasp,
                               const QualityOptions& options) {
  nlohmann::json j;
  j["units"] = "wrenches [f; tau/torque_scale] in N with unit normal force per contact; "
               "torque_scale in m";
  j["torque_scale"] = q.torque_scale;
  j["torque_scale_source"] = q.torque_scale_given ? "given" : "max_contact_distance";
  j["linearization"] = linearization_name(options.wrench_sets.linearization);
  j["cone_edges"] = options.wrench_sets.cone_edges;
  j["ellipsoid_points"] = options.wrench_sets.ellipsoid_points;
  j["contacts"] = grasp.contacts().size();
  j["wrenches_per_contact"] = q.wrenches_per_contact;
  j["force_closure"] = q.l1.epsilon.force_closure;
  for (const auto& [suffix, space] :
       {std::pair<std::string, const SpaceQuality*>{"l1", &q.l1}, {"linf", &q.linf}}) {
    j["epsilon_" + suffix] = space->epsilon.epsilon;
    j["epsilon_" + suffix + "_status"] = quality_status_name(space->epsilon.status);
    j["epsilon_" + suffix + "_upper_bound"] = space->epsilon.upper_bound;
    j["worst_direction_" + suffix] = to_json(space->epsilon.worst_direction);
    j["iterations_" + suffix] = space->epsilon.iterations;
    if (space->epsilon_inscribed) {
      j["epsilon_" + suffix + "_bounds"] = {*space->epsilon_inscribed,
                                            *space->epsilon_circumscribed};
    }
    j["volume_" + suffix] = optional_number(space->volume.volume);
    if (!space->volume.reason.empty()) j["volume_" + suffix + "_reason"] = space->volume.reason;
    if (!space->epsilon.reason.empty()) j["reason_" + suffix] = space->epsilon.reason;
  }
  j["sigma_min"] = q.grasp_matrix.sigma_min;
  j["isotropy"] = q.grasp_matrix.isotropy;
  j["grasp_matrix_rank"] = q.grasp_matrix.rank;
  return j;
}

}  // namespace softgrasp::io
