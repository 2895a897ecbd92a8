#include "quality_command.hpp"

#include <ostream>

#include <fmt/format.h>
#include <fmt/ostream.h>

#include "json_input.hpp"
#include "softgrasp/core/error.hpp"

namespace softgrasp::cli {
namespace {

// Re-throws a library validation error ("mu: must be ...") under the JSON location of the
// object holding the field: "grasp.json:/contacts/0/mu: must be ...".
template <typename F>
auto with_location(const JsonPath& at, F&& f) {
  try {
    return f();
  } catch (const InvalidInput& e) {
    throw InvalidInput(at.str() + "/" + e.what());
  }
}

PointMatrix read_points(const nlohmann::json& j, const JsonPath& at) {
  if (!j.is_array()) at.fail(fmt::format("must be an array of [x, y, z] points, got {}", j.dump()));
  PointMatrix points(static_cast<Eigen::Index>(j.size()), 3);
  for (size_t i = 0; i < j.size(); ++i) {
    points.row(static_cast<Eigen::Index>(i)) = read_vec3(j[i], at / i).transpose();
  }
  return points;
}

Contact read_contact(const nlohmann::json& j, const JsonPath& at) {
  reject_unknown_members(j, {"position", "normal", "mu", "model", "e_z", "boundary"}, at);
  const Vec3 position = read_vec3(require_member(j, "position", at), at / "position");
  const Vec3 normal = read_vec3(require_member(j, "normal", at), at / "normal");
  const double mu = read_finite_number(require_member(j, "mu", at), at / "mu");
  const std::string model_name = read_string(require_member(j, "model", at), at / "model");
  const ContactModel model = with_location(at, [&] { return parse_contact_model(model_name); });
  if (model == ContactModel::kPointWithFriction) {
    for (const char* unused : {"e_z", "boundary"}) {
      if (j.contains(unused)) (at / unused).fail("not used by model \"pcwf\"; remove it");
    }
    return with_location(at, [&] { return Contact::point_with_friction(position, normal, mu); });
  }
  const double e_z = read_finite_number(require_member(j, "e_z", at), at / "e_z");
  if (model == ContactModel::kSoftFinger) {
    if (j.contains("boundary")) {
      (at / "boundary").fail("not used by model \"sfc\"; use \"finite_area\" for a patch");
    }
    return with_location(at, [&] { return Contact::soft_finger(position, normal, mu, e_z); });
  }
  const PointMatrix patch = read_points(require_member(j, "boundary", at), at / "boundary");
  return with_location(at,
                       [&] { return Contact::finite_area(position, normal, mu, e_z, patch); });
}

nlohmann::json to_json(const Vec6& v) { return {v[0], v[1], v[2], v[3], v[4], v[5]}; }

nlohmann::json optional_number(const std::optional<double>& v) {
  return v ? nlohmann::json(*v) : nlohmann::json(nullptr);
}

std::string linearization_name(Linearization l) {
  return l == Linearization::kInscribed ? "inscribed" : "circumscribed";
}

}  // namespace

Grasp read_grasp_file(const std::string& path) {
  return parse_grasp_json(read_json_file(path), path);
}

Grasp parse_grasp_json(const nlohmann::json& doc, const std::string& file_label) {
  const JsonPath root(file_label);
  reject_unknown_members(doc, {"object", "contacts"}, root);
  Vec3 center = Vec3::Zero();
  std::optional<double> torque_scale;
  if (doc.contains("object")) {
    const nlohmann::json& object = doc["object"];
    const JsonPath at = root / "object";
    reject_unknown_members(object, {"center", "torque_scale"}, at);
    if (object.contains("center")) center = read_vec3(object["center"], at / "center");
    if (object.contains("torque_scale")) {
      torque_scale = read_finite_number(object["torque_scale"], at / "torque_scale");
      if (!(*torque_scale > 0.0)) {
        (at / "torque_scale").fail(fmt::format("must be > 0 (m), got {}", *torque_scale));
      }
    }
  }
  const nlohmann::json& list = require_member(doc, "contacts", root);
  const JsonPath at = root / "contacts";
  if (!list.is_array()) at.fail(fmt::format("must be an array of contacts, got {}", list.dump()));
  if (list.empty()) at.fail("must contain at least one contact, got an empty list");
  std::vector<Contact> contacts;
  for (size_t i = 0; i < list.size(); ++i) contacts.push_back(read_contact(list[i], at / i));
  return with_location(root / "object", [&] { return Grasp(contacts, center, torque_scale); });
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

void print_quality_table(std::ostream& out, const GraspQuality& q, const Grasp& grasp,
                         const QualityOptions& options) {
  fmt::print(out, "contacts          {} ({} wrenches each: {})\n", grasp.contacts().size(),
             linearization_name(options.wrench_sets.linearization),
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
