#include "softgrasp/io/quality_file.hpp"

#include <optional>
#include <vector>

#include <fmt/format.h>

#include "softgrasp/core/error.hpp"
#include "softgrasp/io/json_fields.hpp"

namespace softgrasp::io {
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
  if (!j.is_array())
    at.fail(fmt::format("must be an array of [x, y, z] points, got {}", json_excerpt(j)));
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
  if (!list.is_array())
    at.fail(fmt::format("must be an array of contacts, got {}", json_excerpt(list)));
  if (list.empty()) at.fail("must contain at least one contact, got an empty list");
  std::vector<Contact> contacts;
  for (size_t i = 0; i < list.size(); ++i) contacts.push_back(read_contact(list[i], at / i));
  return with_location(root / "object", [&] { return Grasp(contacts, center, torque_scale); });
}

}  // namespace softgrasp::io
