#include "softgrasp/io/view_document.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <map>
#include <optional>

#include <fmt/format.h>

#include "softgrasp/contact/contact_frame.hpp"
#include "softgrasp/core/error.hpp"
#include "softgrasp/hand/soft_pad.hpp"
#include "softgrasp/io/json_fields.hpp"
#include "softgrasp/io/scene_file.hpp"
#include "softgrasp/wrench/convex_hull.hpp"
#include "softgrasp/wrench/grasp_quality.hpp"
#include "softgrasp/wrench/grasp_wrench_space.hpp"

namespace softgrasp::io {
namespace {

using json = nlohmann::json;

// Bulk arrays (mesh coordinates, hull data) keep 7 significant digits: sub-µm on a metre-sized
// scene, and a third of the file size of full double precision.
double round7(double x) {
  if (!std::isfinite(x) || x == 0.0) return x;
  return std::strtod(fmt::format("{:.7g}", x).c_str(), nullptr);
}

json vec3(const Vec3& v) { return {v.x(), v.y(), v.z()}; }

json vec6(const Vec6& v) {
  json j = json::array();
  for (int k = 0; k < 6; ++k) j.push_back(v(k));
  return j;
}

json pose_json(const Eigen::Isometry3d& X) {
  const Eigen::Quaterniond q(X.linear());
  return {{"position", vec3(X.translation())}, {"quaternion", {q.w(), q.x(), q.y(), q.z()}}};
}

json flat_points(const PointMatrix& p) {
  json j = json::array();
  for (Eigen::Index i = 0; i < p.rows(); ++i) {
    for (int k = 0; k < 3; ++k) j.push_back(round7(p(i, k)));
  }
  return j;
}

template <typename Faces>
json flat_faces(const Faces& f, Eigen::Index offset = 0) {
  json j = json::array();
  for (Eigen::Index i = 0; i < f.rows(); ++i) {
    for (int k = 0; k < 3; ++k) j.push_back(static_cast<Eigen::Index>(f(i, k)) + offset);
  }
  return j;
}

json mesh_json(const object::TriangleMesh& m) {
  return {{"vertices", flat_points(m.vertices())}, {"triangles", flat_faces(m.faces())}};
}

// Several surfaces as one mesh, each mapped by X.
json merged_mesh_json(const std::vector<object::TriangleMesh>& meshes,
                      const Eigen::Isometry3d& X) {
  if (meshes.empty()) return nullptr;
  json vertices = json::array();
  json triangles = json::array();
  Eigen::Index offset = 0;
  for (const object::TriangleMesh& m : meshes) {
    const object::TriangleMesh w = m.transformed(X);
    for (const auto& v : flat_points(w.vertices())) vertices.push_back(v);
    for (const auto& t : flat_faces(w.faces(), offset)) triangles.push_back(t);
    offset += w.num_vertices();
  }
  return {{"vertices", vertices}, {"triangles", triangles}};
}

std::string model_label(const grasp::ModelRequest& m) {
  switch (m.model) {
    case grasp::ModelChoice::kPoint:
      return "point contact with friction";
    case grasp::ModelChoice::kSoftFinger:
      return fmt::format("soft finger, e_z = {:g} mm", 1e3 * m.e_z);
    case grasp::ModelChoice::kSoftFingerFem:
      return "soft finger, e_z from the FEM";
    case grasp::ModelChoice::kFiniteArea:
      return "finite-area contact (FEM patch)";
  }
  return grasp::to_string(m.model);
}

// A 6-vector [f; τ/ρ] from the object frame into the world axes.
Vec6 rotate_wrench(const Eigen::Matrix3d& R, const Vec6& w) {
  Vec6 r;
  r.head<3>() = R * w.head<3>();
  r.tail<3>() = R * w.tail<3>();
  return r;
}

json space_quality_json(const SpaceQuality& s, const Eigen::Matrix3d& R) {
  const Vec6 u = rotate_wrench(R, s.epsilon.worst_direction);
  return {{"epsilon", s.epsilon.epsilon},
          {"force_closure", s.epsilon.force_closure},
          {"status", std::string(quality_status_name(s.epsilon.status))},
          {"volume", s.volume.volume ? json(*s.volume.volume) : json(nullptr)},
          {"worst_direction", vec6(u)},
          {"worst_wrench", vec6(s.epsilon.epsilon * u)}};
}

// The hull of a GWS's generating points as {"points", "facets"}, or the reason it is not given.
json hull_json(const GraspWrenchSpace& gws, std::int64_t max_points, std::string& reason) {
  if (gws.dimension() < 6) {
    reason = fmt::format("the space has no interior (dimension {})", gws.dimension());
    return nullptr;
  }
  const std::int64_t count = gws.generating_point_count();
  if (count > max_points) {
    reason = fmt::format("{} generating points exceed max_hull_points ({})", count, max_points);
    return nullptr;
  }
  const WrenchMatrix points = gws.enumerate_generating_points(max_points);
  const ConvexHull hull = compute_convex_hull(RowMatrixXd(points));
  if (!hull.ok) {
    reason = "convex hull failed: " + hull.message;
    return nullptr;
  }
  json vertices = json::array();
  for (int v : hull.vertices) {
    json p = json::array();
    for (int k = 0; k < 6; ++k) p.push_back(round7(points(v, k)));
    vertices.push_back(p);
  }
  json facets = json::array();
  for (Eigen::Index f = 0; f < hull.normals.rows(); ++f) {
    json n = json::array();
    for (Eigen::Index k = 0; k < hull.normals.cols(); ++k) n.push_back(round7(hull.normals(f, k)));
    facets.push_back({{"normal", n}, {"offset", round7(hull.offsets(f))}});
  }
  return {{"points", vertices}, {"facets", facets}};
}

json gws_json(const grasp::Scene& scene, const grasp::GraspAnalysis& a,
              const grasp::ModelEvaluation& e, const Eigen::Matrix3d& R) {
  json g = {{"l1", nullptr}, {"linf", nullptr}, {"reason_l1", ""}, {"reason_linf", ""}};
  if (e.contacts.empty()) {
    g["reason_l1"] = g["reason_linf"] = "the model was not built: " + e.reason;
    return g;
  }
  std::vector<WrenchMatrix> sets;
  try {
    sets = compute_contact_wrench_sets(Grasp(e.contacts, a.reference_point, a.torque_scale),
                                       scene.wrench_sets);
  } catch (const InvalidInput& ex) {
    g["reason_l1"] = g["reason_linf"] = std::string("wrench sets failed: ") + ex.what();
    return g;
  }
  for (WrenchMatrix& w : sets) {
    for (Eigen::Index r = 0; r < w.rows(); ++r) {
      w.row(r) = rotate_wrench(R, w.row(r).transpose()).transpose();
    }
  }
  // L1 points are Σ|W_i| (a few hundred), hulled whatever max_hull_points says; L∞ only within it
  constexpr std::int64_t kMaxL1Points = 20000;
  std::string reason;
  g["l1"] = hull_json(GraspWrenchSpace(sets, GwsType::kL1), kMaxL1Points, reason);
  g["reason_l1"] = reason;
  reason.clear();
  g["linf"] = hull_json(GraspWrenchSpace(sets, GwsType::kLinf), scene.max_hull_points, reason);
  g["reason_linf"] = reason;
  return g;
}

json contact_json(const grasp::GraspAnalysis& a, std::size_t i, const Eigen::Isometry3d& X_WO) {
  const grasp::DetectedContact& c = a.detection.contacts[i];
  const Eigen::Matrix3d R = X_WO.linear();
  const ContactFrame frame = ContactFrame::from_normal(c.normal);
  json cj = {{"link", c.link_name},
             {"point", vec3(X_WO * c.position)},
             {"normal", vec3(R * frame.normal())},
             {"tangent1", vec3(R * frame.t1())},
             {"tangent2", vec3(R * frame.t2())},
             {"distance", c.distance},
             {"normal_force", a.normal_forces[i]},
             {"friction_coefficient", a.friction_coefficients[i]},
             {"soft_pad", c.soft},
             {"pad_location", c.soft ? json(fem::to_string(c.pad_location)) : json(nullptr)},
             {"pad_angle_deg", c.soft ? json(c.pad_angle) : json(nullptr)},
             {"fem", nullptr}};
  if (a.fem[i]) {
    const grasp::SoftContactSolve& f = *a.fem[i];
    const grasp::PadContactSolution& s = f.solution;
    const bool ok = s.converged();
    json boundary = json::array();
    if (ok) {
      for (Eigen::Index r = 0; r < s.boundary.rows(); ++r) {
        boundary.push_back(vec3(X_WO * Vec3(s.boundary.row(r).transpose())));
      }
    }
    cj["fem"] = {{"status", fem::to_string(s.status)},
                 {"residual", s.residual},
                 {"iterations", s.iterations},
                 {"surface", f.surface},
                 {"mesh_nodes", f.mesh_nodes},
                 {"reused", s.reused},
                 {"e_z", ok ? json(s.e_z) : json(nullptr)},
                 {"max_torque", ok ? json(s.max_torque) : json(nullptr)},
                 {"contact_radius", ok ? json(s.contact_radius) : json(nullptr)},
                 {"approach", ok ? json(s.approach) : json(nullptr)},
                 {"pressure_center", ok ? vec3(X_WO * s.pressure_center) : json(nullptr)},
                 {"boundary", boundary}};
  }
  return cj;
}

// A pad with a converged FEM solve: its tet mesh's boundary in W, the displacement (finger
// advanced by s + δ toward the object, so the deformed patch lies on the object's surface, as
// the contact's pressure centre and boundary) and the nodal pressure λ_i / A_i.
void fem_pad_json(json& pj, const grasp::SoftContactSolve& f, const Eigen::Isometry3d& X_WP) {
  const fem::TetMesh& mesh = *f.pad_mesh;
  const grasp::PadContactSolution& s = f.solution;
  const std::vector<int>& nodes = mesh.boundary_nodes();
  std::vector<Eigen::Index> local(static_cast<std::size_t>(mesh.num_nodes()), -1);
  for (std::size_t k = 0; k < nodes.size(); ++k) {
    local[static_cast<std::size_t>(nodes[k])] = static_cast<Eigen::Index>(k);
  }
  const auto& faces = mesh.boundary_faces();
  // lumped (undeformed) area: a third of each boundary triangle at each of its corners
  Eigen::VectorXd area = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(nodes.size()));
  json triangles = json::array();
  for (Eigen::Index t = 0; t < faces.rows(); ++t) {
    const Vec3 a = mesh.nodes().row(faces(t, 0)).transpose();
    const Vec3 b = mesh.nodes().row(faces(t, 1)).transpose();
    const Vec3 c = mesh.nodes().row(faces(t, 2)).transpose();
    const double third = (b - a).cross(c - a).norm() / 6.0;
    for (int k = 0; k < 3; ++k) {
      const Eigen::Index v = local[static_cast<std::size_t>(faces(t, k))];
      area(v) += third;
      triangles.push_back(v);
    }
  }
  const Vec3 back = (s.touch_shift + s.approach) * s.approach_direction_in_pad;
  const Eigen::Matrix3d R = X_WP.linear();
  json vertices = json::array();
  json displacement = json::array();
  json pressure = json::array();
  double max_pressure = 0.0;
  for (std::size_t k = 0; k < nodes.size(); ++k) {
    const int n = nodes[k];
    const Vec3 x = X_WP * Vec3(mesh.nodes().row(n).transpose());
    const Vec3 u = R * (Vec3(s.displacement_in_pad.row(n).transpose()) - back);
    for (int d = 0; d < 3; ++d) {
      vertices.push_back(round7(x(d)));
      displacement.push_back(round7(u(d)));
    }
    const double p = s.traction(n) / area(static_cast<Eigen::Index>(k));
    max_pressure = std::max(max_pressure, p);
    pressure.push_back(round7(p));
  }
  pj["mesh"] = {{"vertices", vertices}, {"triangles", triangles}};
  pj["displacement"] = displacement;
  pj["pressure"] = pressure;
  pj["max_pressure"] = max_pressure;
}

json sweep_json(const grasp::GripSweep& sweep) {
  json forces = json::array();
  json torques = json::array();
  json ez = json::array();
  json eps_l1 = json::object();
  json eps_linf = json::object();
  for (std::size_t k = 0; k < sweep.analyses.size(); ++k) {
    const grasp::GraspAnalysis& a = sweep.analyses[k];
    forces.push_back(sweep.totals[k]);
    json t = json::array();
    json e = json::array();
    for (const auto& f : a.fem) {
      const bool ok = f && f->solution.converged();
      t.push_back(ok ? json(f->solution.max_torque) : json(nullptr));
      e.push_back(ok ? json(f->solution.e_z) : json(nullptr));
    }
    torques.push_back(t);
    ez.push_back(e);
    std::map<std::string, int> seen;
    for (const grasp::ModelEvaluation& m : a.evaluations) {
      std::string key = grasp::to_string(m.request.model);
      if (seen[key]++ > 0) key += fmt::format("#{}", seen[key] - 1);
      if (!eps_l1.contains(key)) eps_l1[key] = eps_linf[key] = json::array();
      eps_l1[key].push_back(m.quality ? json(m.quality->l1.epsilon.epsilon) : json(nullptr));
      eps_linf[key].push_back(m.quality ? json(m.quality->linf.epsilon.epsilon) : json(nullptr));
    }
  }
  return {{"normal_force", forces},
          {"max_torque", torques},
          {"e_z", ez},
          {"epsilon_l1", eps_l1},
          {"epsilon_linf", eps_linf}};
}

}  // namespace

json make_view_document(const grasp::Scene& scene, const grasp::GraspAnalysis& a,
                        const ViewSource& source, const grasp::GripSweep* sweep) {
  const Eigen::Isometry3d& X_WO = scene.object_pose;
  const Eigen::Matrix3d R = X_WO.linear();
  json doc;
  doc["format"] = kViewFormat;
  doc["version"] = kViewVersion;
  doc["generator"] = fmt::format("softgrasp {} {}", SOFTGRASP_VERSION, source.generator);
  doc["scene"] = {{"name", scene.name}, {"source", source.source}};
  doc["units"] = "SI: m, N, N·m, Pa, rad; world frame";

  // object
  doc["object"] = {{"name", scene.object.name()},
                   {"material", scene.object.material()},
                   {"pose", pose_json(X_WO)},
                   {"mesh", mesh_json(scene.object.mesh().transformed(X_WO))},
                   {"centroid", vec3(X_WO * a.reference_point)}};

  // hand at the final DOF values
  const hand::Hand& hand = scene.hand;
  const std::vector<Eigen::Isometry3d> poses =
      hand.link_poses(scene.hand_pose, a.detection.dof_values);
  json links = json::array();
  for (std::size_t l = 0; l < hand.links().size(); ++l) {
    const hand::Link& link = hand.links()[l];
    links.push_back({{"name", link.name},
                     {"pose", pose_json(poses[l])},
                     {"mesh", merged_mesh_json(link.geometry, poses[l])},
                     {"soft_pad", link.soft_pad.has_value()}});
  }
  json dofs = json::array();
  for (std::size_t k = 0; k < hand.dofs().size(); ++k) {
    const hand::Dof& d = hand.dofs()[k];
    const hand::JointType type =
        hand.joints()[static_cast<std::size_t>(d.joints.front().joint)].type;
    dofs.push_back({{"name", d.name},
                    {"value", a.detection.dof_values(static_cast<Eigen::Index>(k))},
                    {"min", d.lower},
                    {"max", d.upper},
                    {"unit", type == hand::JointType::kPrismatic ? "m" : "rad"}});
  }
  doc["hand"] = {{"name", hand.name()},
                 {"pose", pose_json(scene.hand_pose)},
                 {"links", links},
                 {"dofs", dofs}};
  json per_link = json::object();
  for (const auto& [link, f] : scene.grip.per_link) per_link[link] = f;
  double total = 0.0;
  for (double f : a.normal_forces) total += f;
  doc["grip"] = {{"total", total}, {"per_link", per_link}};

  // contacts
  json contacts = json::array();
  for (std::size_t i = 0; i < a.detection.contacts.size(); ++i) {
    contacts.push_back(contact_json(a, i, X_WO));
  }
  doc["contacts"] = contacts;

  // soft pads: the FEM surface where solved, else the undeformed outer surface
  json pads = json::array();
  for (std::size_t l = 0; l < hand.links().size(); ++l) {
    const hand::Link& link = hand.links()[l];
    if (!link.soft_pad) continue;
    json pj = {{"link", link.name}, {"contact", nullptr}, {"mesh", nullptr},
               {"displacement", nullptr}, {"pressure", nullptr}, {"max_pressure", nullptr}};
    const grasp::SoftContactSolve* solve = nullptr;
    for (std::size_t i = 0; i < a.detection.contacts.size(); ++i) {
      if (a.detection.contacts[i].link != static_cast<int>(l)) continue;
      pj["contact"] = i;
      if (a.fem[i] && a.fem[i]->solution.converged() && a.fem[i]->pad_mesh) solve = &*a.fem[i];
    }
    if (solve != nullptr) {
      fem_pad_json(pj, *solve, poses[l] * link.soft_pad->placement);
    } else {
      pj["mesh"] = mesh_json(hand::pad_surface(*link.soft_pad).transformed(poses[l]));
    }
    pads.push_back(pj);
  }
  doc["pads"] = pads;

  // models: quality and GWS hulls in world axes, torques about the reference point over ρ
  doc["reference_point"] = vec3(X_WO * a.reference_point);
  doc["torque_scale"] = a.torque_scale;
  doc["torque_scale_source"] = a.torque_scale_source;
  json models = json::array();
  for (const grasp::ModelEvaluation& e : a.evaluations) {
    json mj = {{"model", grasp::to_string(e.request.model)},
               {"e_z", e.request.model == grasp::ModelChoice::kSoftFinger ? json(e.request.e_z)
                                                                            : json(nullptr)},
               {"label", model_label(e.request)},
               {"quality", nullptr},
               {"reason", e.reason}};
    if (e.quality) {
      mj["quality"] = {{"l1", space_quality_json(e.quality->l1, R)},
                       {"linf", space_quality_json(e.quality->linf, R)}};
    }
    mj["gws"] = gws_json(scene, a, e, R);
    models.push_back(mj);
  }
  doc["models"] = models;
  doc["sweep"] = sweep != nullptr ? sweep_json(*sweep) : json(nullptr);
  doc["warnings"] = a.warnings;
  doc["complete"] = a.complete();
  doc["timing"] = {{"detection_seconds", a.detection.seconds},
                   {"fem_seconds", a.fem_seconds},
                   {"quality_seconds", a.quality_seconds}};
  return doc;
}

void validate_view_document(const json& doc, const std::string& label) {
  const JsonPath at(label);
  if (!doc.is_object()) at.fail("must be a JSON object (a softgrasp.view document)");
  const json& format = require_member(doc, "format", at);
  if (!format.is_string() || format.get<std::string>() != kViewFormat) {
    (at / "format").fail(fmt::format("expected \"{}\", got {}", kViewFormat, json_excerpt(format)));
  }
  const json& version = require_member(doc, "version", at);
  if (!version.is_number_integer() || version.get<std::int64_t>() != kViewVersion) {
    (at / "version")
        .fail(fmt::format("expected {} (this softgrasp reads softgrasp.view version "
                          "{}), got {}",
                          kViewVersion, kViewVersion, json_excerpt(version)));
  }
  for (const char* key : {"object", "hand"}) {
    if (!require_member(doc, key, at).is_object()) (at / key).fail("must be an object");
  }
  for (const char* key : {"contacts", "pads", "models"}) {
    if (!require_member(doc, key, at).is_array()) (at / key).fail("must be an array");
  }
  const json& object = doc["object"];
  if (!require_member(object, "mesh", at / "object").is_object()) {
    (at / "object" / "mesh").fail("must be an object");
  }
  for (const char* key : {"links", "dofs"}) {
    if (!require_member(doc["hand"], key, at / "hand").is_array()) {
      (at / "hand" / key).fail("must be an array");
    }
  }
}

grasp::Scene builtin_view_scene() {
  // examples/scene_dlr_cube.json, plus allow_missing_contacts: in the viewer a finger dragged
  // off the cube loses its contact (the grasp is then reported without it) instead of failing
  static const char* const kScene = R"({
  "softgrasp_scene": 1,
  "name": "built-in DLR-style hand closing on a 50 mm cube",
  "hand": {"builtin": "dlr_two_finger"},
  "object": {"name": "cube", "primitive": "box", "size": [0.05, 0.05, 0.05], "material": "plastic"},
  "object_pose": {"position": [0, 0, 0.17]},
  "joints": {"close_until_contact": true},
  "grip_force": {"total": 10},
  "models": ["pcwf", {"model": "sfc", "e_z": 0.002}, "sfc_fem", "finite_area"],
  "quality": {"volumes": false},
  "allow_missing_contacts": true
})";
  return parse_scene(kScene, "built-in scene", ".");
}

}  // namespace softgrasp::io
