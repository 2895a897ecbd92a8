#include "softgrasp/io/scene_file.hpp"

#include <cmath>
#include <cstdint>
#include <limits>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "softgrasp/core/error.hpp"
#include "softgrasp/hand/dlr_hand.hpp"
#include "softgrasp/io/graspit.hpp"
#include "softgrasp/io/json_fields.hpp"
#include "softgrasp/io/mesh_file.hpp"
#include "softgrasp/io/text_file.hpp"
#include "softgrasp/io/urdf.hpp"

namespace softgrasp::io {
namespace {

using nlohmann::json;
namespace fs = std::filesystem;

constexpr double kDeg = M_PI / 180.0;

bool read_bool(const json& j, const JsonPath& at) {
  if (!j.is_boolean()) at.fail(fmt::format("must be true or false, got {}", json_excerpt(j)));
  return j.get<bool>();
}

int read_int(const json& j, const JsonPath& at) {
  if (!j.is_number_integer()) at.fail(fmt::format("must be an integer, got {}", json_excerpt(j)));
  // Range-check before narrowing: get<int>() would silently wrap 4294967299 to 3.
  constexpr auto kMax = std::numeric_limits<int>::max();
  constexpr auto kMin = std::numeric_limits<int>::min();
  const bool in_range = j.is_number_unsigned()
                            ? j.get<std::uint64_t>() <= static_cast<std::uint64_t>(kMax)
                            : j.get<std::int64_t>() >= kMin && j.get<std::int64_t>() <= kMax;
  if (!in_range) at.fail(fmt::format("integer out of range, got {}", json_excerpt(j)));
  return static_cast<int>(j.get<std::int64_t>());
}

int read_int_at_least(const json& j, const JsonPath& at, int minimum) {
  const int v = read_int(j, at);
  if (v < minimum) at.fail(fmt::format("must be >= {}, got {}", minimum, v));
  return v;
}

double read_positive(const json& j, const JsonPath& at) {
  const double v = read_finite_number(j, at);
  if (!(v > 0.0)) at.fail(fmt::format("must be > 0, got {}", v));
  return v;
}

// {"position": [x, y, z] (m), and at most one of "rpy_deg": [roll, pitch, yaw] (fixed axes
// x, y, z), "quaternion": [w, x, y, z], "axis_angle_deg": [ax, ay, az, angle]}
Eigen::Isometry3d read_pose(const json& j, const JsonPath& at) {
  reject_unknown_members(j, {"position", "rpy_deg", "quaternion", "axis_angle_deg"}, at);
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  if (j.contains("position")) X.translation() = read_vec3(j["position"], at / "position");
  int rotations = 0;
  if (j.contains("rpy_deg")) {
    ++rotations;
    const Vec3 rpy = read_vec3(j["rpy_deg"], at / "rpy_deg") * kDeg;
    X.linear() = (Eigen::AngleAxisd(rpy.z(), Vec3::UnitZ()) *
                  Eigen::AngleAxisd(rpy.y(), Vec3::UnitY()) *
                  Eigen::AngleAxisd(rpy.x(), Vec3::UnitX()))
                     .toRotationMatrix();
  }
  if (j.contains("quaternion")) {
    ++rotations;
    const json& q = j["quaternion"];
    const JsonPath qa = at / "quaternion";
    if (!q.is_array() || q.size() != 4)
      qa.fail(fmt::format("must be [w, x, y, z], got {}", json_excerpt(q)));
    Eigen::Quaterniond quat(read_finite_number(q[0], qa / 0), read_finite_number(q[1], qa / 1),
                            read_finite_number(q[2], qa / 2), read_finite_number(q[3], qa / 3));
    if (!(quat.norm() > 1e-12)) qa.fail("must not be zero");
    X.linear() = quat.normalized().toRotationMatrix();
  }
  if (j.contains("axis_angle_deg")) {
    ++rotations;
    const json& a = j["axis_angle_deg"];
    const JsonPath aa = at / "axis_angle_deg";
    if (!a.is_array() || a.size() != 4) {
      aa.fail(fmt::format("must be [ax, ay, az, angle], got {}", json_excerpt(a)));
    }
    const Vec3 axis(read_finite_number(a[0], aa / 0), read_finite_number(a[1], aa / 1),
                    read_finite_number(a[2], aa / 2));
    if (!(axis.norm() > 1e-12)) aa.fail("axis must not be zero");
    X.linear() = Eigen::AngleAxisd(read_finite_number(a[3], aa / 3) * kDeg, axis.normalized())
                     .toRotationMatrix();
  }
  if (rotations > 1) at.fail("give at most one of rpy_deg, quaternion, axis_angle_deg");
  return X;
}

hand::Hand read_hand(const json& j, const JsonPath& at, const fs::path& base) {
  reject_unknown_members(j, {"builtin", "urdf", "graspit"}, at);
  if (j.size() != 1) at.fail("give exactly one of builtin, urdf, graspit");
  if (j.contains("builtin")) {
    const std::string name = read_string(j["builtin"], at / "builtin");
    if (name != "dlr_two_finger") {
      (at / "builtin").fail(fmt::format("unknown built-in hand '{}'; expected dlr_two_finger", name));
    }
    return hand::make_dlr_two_finger_hand();
  }
  if (j.contains("urdf")) return read_urdf(resolve_relative(read_string(j["urdf"], at / "urdf"), base));
  return read_graspit_robot(resolve_relative(read_string(j["graspit"], at / "graspit"), base));
}

object::Object read_object(const json& j, const JsonPath& at, const fs::path& base) {
  reject_unknown_members(
      j, {"name", "primitive", "size", "radius", "height", "mesh", "scale", "graspit", "material"},
      at);
  const int sources = static_cast<int>(j.contains("primitive")) +
                      static_cast<int>(j.contains("mesh")) + static_cast<int>(j.contains("graspit"));
  if (sources != 1) at.fail("give exactly one of primitive, mesh, graspit");
  const std::string name = j.contains("name") ? read_string(j["name"], at / "name") : "object";
  std::optional<std::string> material;
  if (j.contains("material")) material = read_string(j["material"], at / "material");
  if (j.contains("graspit")) {
    object::Object o =
        read_graspit_object(resolve_relative(read_string(j["graspit"], at / "graspit"), base));
    if (!material) return o;
    return object::Object(o.name(), o.mesh(), *material);
  }
  const std::string mat = material.value_or("plastic");
  if (j.contains("mesh")) {
    const double scale = j.contains("scale") ? read_positive(j["scale"], at / "scale") : 1.0;
    const fs::path file = resolve_relative(read_string(j["mesh"], at / "mesh"), base);
    return object::Object(name, read_mesh_file(file, scale, "object mesh"), mat);
  }
  const std::string kind = read_string(j["primitive"], at / "primitive");
  try {
    if (kind == "box") {
      return object::Object::from_primitive(
          name, object::Primitive::box(read_vec3(require_member(j, "size", at), at / "size")), mat);
    }
    if (kind == "sphere") {
      return object::Object::from_primitive(
          name,
          object::Primitive::sphere(read_finite_number(require_member(j, "radius", at), at / "radius")),
          mat);
    }
    if (kind == "cylinder") {
      return object::Object::from_primitive(
          name,
          object::Primitive::cylinder(read_finite_number(require_member(j, "radius", at), at / "radius"),
                                      read_finite_number(require_member(j, "height", at), at / "height")),
          mat);
    }
  } catch (const InvalidInput& e) {
    at.fail(e.what());
  }
  (at / "primitive").fail(fmt::format("unknown primitive '{}'; expected box, sphere, cylinder", kind));
}

grasp::ModelRequest read_model(const json& j, const JsonPath& at) {
  grasp::ModelRequest m;
  try {
    if (j.is_string()) {
      m.model = grasp::parse_model_choice(j.get<std::string>());
    } else {
      reject_unknown_members(j, {"model", "e_z"}, at);
      m.model = grasp::parse_model_choice(read_string(require_member(j, "model", at), at / "model"));
      if (j.contains("e_z")) m.e_z = read_finite_number(j["e_z"], at / "e_z");
    }
  } catch (const InvalidInput& e) {
    const std::string what = e.what();
    if (what.rfind(at.str(), 0) == 0) throw;
    at.fail(what);
  }
  if (m.model == grasp::ModelChoice::kSoftFinger && !(j.is_object() && j.contains("e_z"))) {
    at.fail("sfc needs an e_z (m), e.g. {\"model\": \"sfc\", \"e_z\": 0.002}; use sfc_fem for the "
            "FEM's e_z");
  }
  return m;
}

// "soft_pads": [{"link", "placement", "pad": {...}, "mesh", "youngs", "poisson",
// "friction_material"}] attached to (or replacing) the pads of the hand's links.
hand::Hand attach_soft_pads(const hand::Hand& h, const json& j, const JsonPath& at,
                            const fs::path& base) {
  if (!j.is_array()) at.fail(fmt::format("must be an array, got {}", json_excerpt(j)));
  std::vector<hand::Link> links = h.links();
  for (std::size_t i = 0; i < j.size(); ++i) {
    const json& e = j[i];
    const JsonPath ea = at / i;
    reject_unknown_members(
        e, {"link", "placement", "pad", "mesh", "youngs", "poisson", "friction_material"}, ea);
    const std::string link_name = read_string(require_member(e, "link", ea), ea / "link");
    int index = -1;
    try {
      index = h.link_index(link_name);
    } catch (const InvalidInput& ex) {
      (ea / "link").fail(ex.what());
    }
    hand::SoftPad pad = links[static_cast<std::size_t>(index)].soft_pad.value_or(hand::SoftPad{});
    if (e.contains("placement")) pad.placement = read_pose(e["placement"], ea / "placement");
    if (e.contains("mesh")) {
      pad.mesh_file = resolve_relative(read_string(e["mesh"], ea / "mesh"), base).string();
    }
    if (e.contains("youngs")) pad.material.youngs_modulus = read_positive(e["youngs"], ea / "youngs");
    if (e.contains("poisson")) {
      pad.material.poissons_ratio = read_finite_number(e["poisson"], ea / "poisson");
    }
    if (e.contains("friction_material")) {
      pad.friction_material = read_string(e["friction_material"], ea / "friction_material");
    }
    if (e.contains("pad")) {
      const json& p = e["pad"];
      const JsonPath pa = ea / "pad";
      reject_unknown_members(p, {"length", "half_width", "depth", "thickness", "base_angle",
                                 "tip_angle", "side_angle"},
                             pa);
      auto set = [&](const char* key, double& field) {
        if (p.contains(key)) field = read_finite_number(p[key], pa / key);
      };
      set("length", pad.pad.length);
      set("half_width", pad.pad.half_width);
      set("depth", pad.pad.depth);
      set("thickness", pad.pad.thickness);
      set("base_angle", pad.pad.base_angle);
      set("tip_angle", pad.pad.tip_angle);
      set("side_angle", pad.pad.side_angle);
    }
    hand::validate(pad, ea.str());
    links[static_cast<std::size_t>(index)].soft_pad = pad;
  }
  return hand::Hand(h.name(), std::move(links), h.joints(), h.dofs());
}

void read_joints(const json& j, const JsonPath& at, const hand::Hand& h, grasp::JointSetting& s) {
  reject_unknown_members(j, {"values", "close_until_contact", "close"}, at);
  if (j.contains("values")) {
    const json& v = j["values"];
    const JsonPath va = at / "values";
    if (!v.is_object())
      va.fail(fmt::format("must be an object {{dof name: value}}, got {}", json_excerpt(v)));
    for (const auto& [name, value] : v.items()) {
      int k = -1;
      try {
        k = h.dof_index(name);
      } catch (const InvalidInput& e) {
        (va / name).fail(e.what());
      }
      s.dof_values(k) = read_finite_number(value, va / name);
    }
  }
  if (j.contains("close_until_contact")) {
    s.close_until_contact = read_bool(j["close_until_contact"], at / "close_until_contact");
  }
  if (j.contains("close")) {
    const json& c = j["close"];
    const JsonPath ca = at / "close";
    if (!c.is_object())
      ca.fail(fmt::format("must be an object {{dof name: -1|0|1}}, got {}", json_excerpt(c)));
    s.close_directions.assign(h.dofs().size(), 0);
    for (const auto& [name, value] : c.items()) {
      int k = -1;
      try {
        k = h.dof_index(name);
      } catch (const InvalidInput& e) {
        (ca / name).fail(e.what());
      }
      const int d = read_int(value, ca / name);
      if (d < -1 || d > 1) (ca / name).fail(fmt::format("must be -1, 0 or 1, got {}", d));
      s.close_directions[static_cast<std::size_t>(k)] = d;
    }
  }
}

}  // namespace

grasp::Scene parse_scene(const std::string& json_text, const std::string& label,
                         const fs::path& base_dir) {
  const json j = parse_json(json_text, label);
  const JsonPath root(label);
  reject_unknown_members(j, {"softgrasp_scene", "name", "hand", "hand_pose", "soft_pads", "joints",
                             "object", "object_pose", "friction", "link_material", "grip_force",
                             "models", "link_models", "quality", "contact_tolerance",
                             "allow_missing_contacts", "fem"},
                         root);
  const int version = read_int(require_member(j, "softgrasp_scene", root), root / "softgrasp_scene");
  if (version != kSceneVersion) {
    (root / "softgrasp_scene").fail(fmt::format("unsupported version {}; this build reads {}",
                                                version, kSceneVersion));
  }
  hand::Hand h = read_hand(require_member(j, "hand", root), root / "hand", base_dir);
  if (j.contains("soft_pads")) h = attach_soft_pads(h, j["soft_pads"], root / "soft_pads", base_dir);
  object::Object o = read_object(require_member(j, "object", root), root / "object", base_dir);
  grasp::Scene s(std::move(h), std::move(o));
  if (j.contains("name")) s.name = read_string(j["name"], root / "name");
  if (j.contains("hand_pose")) s.hand_pose = read_pose(j["hand_pose"], root / "hand_pose");
  if (j.contains("object_pose")) s.object_pose = read_pose(j["object_pose"], root / "object_pose");

  // DOFs start at 0 clamped to their limits
  s.joints.dof_values = s.hand.clamp_to_limits(Eigen::VectorXd::Zero(s.hand.num_dofs()));
  if (j.contains("joints")) read_joints(j["joints"], root / "joints", s.hand, s.joints);

  if (j.contains("friction")) {
    const json& f = j["friction"];
    const JsonPath fa = root / "friction";
    reject_unknown_members(f, {"mu", "table"}, fa);
    if (f.contains("mu")) s.friction_coefficient = read_finite_number(f["mu"], fa / "mu");
    if (f.contains("table")) {
      const json& t = f["table"];
      if (!t.is_array()) (fa / "table").fail("must be an array of {a, b, mu}");
      for (std::size_t i = 0; i < t.size(); ++i) {
        const JsonPath ta = fa / "table" / i;
        reject_unknown_members(t[i], {"a", "b", "mu"}, ta);
        try {
          s.friction.set(read_string(require_member(t[i], "a", ta), ta / "a"),
                         read_string(require_member(t[i], "b", ta), ta / "b"),
                         read_finite_number(require_member(t[i], "mu", ta), ta / "mu"));
        } catch (const InvalidInput& e) {
          const std::string what = e.what();
          if (what.rfind(label, 0) == 0) throw;
          ta.fail(what);
        }
      }
    }
  }
  if (j.contains("link_material")) s.link_material = read_string(j["link_material"], root / "link_material");

  if (j.contains("grip_force")) {
    const json& g = j["grip_force"];
    const JsonPath ga = root / "grip_force";
    if (g.is_number()) {
      s.grip.total = read_finite_number(g, ga);
    } else {
      reject_unknown_members(g, {"total", "per_link"}, ga);
      if (g.contains("total")) s.grip.total = read_finite_number(g["total"], ga / "total");
      if (g.contains("per_link")) {
        const json& p = g["per_link"];
        if (!p.is_object()) (ga / "per_link").fail("must be an object {link name: force}");
        for (const auto& [link, f] : p.items()) {
          s.grip.per_link[link] = read_finite_number(f, ga / "per_link" / link);
        }
      }
    }
  }
  if (j.contains("models")) {
    const json& m = j["models"];
    if (!m.is_array()) (root / "models").fail("must be an array of model names or objects");
    s.models.clear();
    for (std::size_t i = 0; i < m.size(); ++i) s.models.push_back(read_model(m[i], root / "models" / i));
  }
  if (j.contains("link_models")) {
    const json& m = j["link_models"];
    if (!m.is_object()) (root / "link_models").fail("must be an object {link name: model}");
    for (const auto& [link, model] : m.items()) {
      s.link_models[link] = read_model(model, root / "link_models" / link);
    }
  }
  if (j.contains("quality")) {
    const json& q = j["quality"];
    const JsonPath qa = root / "quality";
    reject_unknown_members(q, {"cone_edges", "ellipsoid_points", "volumes", "max_hull_points",
                               "torque_scale"},
                           qa);
    if (q.contains("cone_edges")) {
      s.wrench_sets.cone_edges = read_int_at_least(q["cone_edges"], qa / "cone_edges", 3);
    }
    if (q.contains("ellipsoid_points")) {
      s.wrench_sets.ellipsoid_points =
          read_int_at_least(q["ellipsoid_points"], qa / "ellipsoid_points", 5);
    }
    if (q.contains("volumes")) s.compute_volumes = read_bool(q["volumes"], qa / "volumes");
    if (q.contains("max_hull_points")) {
      s.max_hull_points = read_int_at_least(q["max_hull_points"], qa / "max_hull_points", 10);
    }
    if (q.contains("torque_scale")) {
      s.torque_scale = read_finite_number(q["torque_scale"], qa / "torque_scale");
    }
  }
  if (j.contains("contact_tolerance")) {
    s.contact_tolerance = read_finite_number(j["contact_tolerance"], root / "contact_tolerance");
  }
  if (j.contains("allow_missing_contacts")) {
    s.allow_missing_contacts = read_bool(j["allow_missing_contacts"], root / "allow_missing_contacts");
  }
  if (j.contains("fem")) {
    const json& f = j["fem"];
    const JsonPath fa = root / "fem";
    reject_unknown_members(f, {"material", "elements_across_contact", "max_iterations", "load_steps"},
                           fa);
    if (f.contains("material")) {
      s.fem.model = fem::parse_material_model(read_string(f["material"], fa / "material"),
                                              (fa / "material").str());
    }
    if (f.contains("elements_across_contact")) {
      s.fem.elements_across_contact =
          read_finite_number(f["elements_across_contact"], fa / "elements_across_contact");
    }
    if (f.contains("max_iterations")) {
      s.fem.max_iterations = read_int_at_least(f["max_iterations"], fa / "max_iterations", 1);
    }
    if (f.contains("load_steps")) {
      s.fem.load_steps = read_int_at_least(f["load_steps"], fa / "load_steps", 1);
    }
  }
  // cross-field rules (limits, forces, names), with the file named
  try {
    grasp::validate(s);
  } catch (const InvalidInput& e) {
    throw InvalidInput(fmt::format("{}: {}", label, e.what()));
  }
  return s;
}

grasp::Scene read_scene_file(const fs::path& path) {
  return parse_scene(read_text_file(path, "scene"), path.string(), path.parent_path());
}

}  // namespace softgrasp::io
