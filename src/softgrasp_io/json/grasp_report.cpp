#include "softgrasp/io/grasp_report.hpp"

#include "softgrasp/io/quality_report.hpp"

namespace softgrasp::io {
namespace {

nlohmann::json vec(const Vec3& v) { return {v.x(), v.y(), v.z()}; }

nlohmann::json rows(const PointMatrix& m) {
  nlohmann::json j = nlohmann::json::array();
  for (Eigen::Index i = 0; i < m.rows(); ++i) j.push_back({m(i, 0), m(i, 1), m(i, 2)});
  return j;
}

}  // namespace

nlohmann::json grasp_analysis_to_json(const grasp::Scene& scene, const grasp::GraspAnalysis& a) {
  nlohmann::json j;
  j["scene"] = scene.name;
  j["units"] = "SI: m, N, rad; positions and normals in the object frame";
  j["hand"] = scene.hand.name();
  j["object"] = scene.object.name();
  nlohmann::json dofs = nlohmann::json::object();
  for (std::size_t k = 0; k < scene.hand.dofs().size(); ++k) {
    dofs[scene.hand.dofs()[k].name] = a.detection.dof_values(static_cast<Eigen::Index>(k));
  }
  j["dof_values"] = dofs;
  j["detection"] = {{"steps", a.detection.steps}, {"seconds", a.detection.seconds}};
  nlohmann::json missed = nlohmann::json::array();
  for (const auto& m : a.detection.missed) {
    missed.push_back({{"link", m.link_name}, {"distance", m.distance}});
  }
  j["missed_fingers"] = missed;
  nlohmann::json contacts = nlohmann::json::array();
  for (std::size_t i = 0; i < a.detection.contacts.size(); ++i) {
    const grasp::DetectedContact& c = a.detection.contacts[i];
    nlohmann::json cj = {{"link", c.link_name},
                         {"position", vec(c.position)},
                         {"normal", vec(c.normal)},
                         {"distance", c.distance},
                         {"soft", c.soft},
                         {"normal_force", a.normal_forces[i]},
                         {"mu", a.friction_coefficients[i]}};
    if (c.soft) {
      cj["pad_angle_deg"] = c.pad_angle;
      cj["pad_location"] = fem::to_string(c.pad_location);
    }
    if (a.fem[i]) {
      const grasp::SoftContactSolve& f = *a.fem[i];
      const grasp::PadContactSolution& s = f.solution;
      nlohmann::json fj = {{"surface", f.surface},
                           {"status", fem::to_string(s.status)},
                           {"iterations", s.iterations},
                           {"residual", s.residual},
                           {"mesh_nodes", f.mesh_nodes},
                           {"mesh_tets", f.mesh_tets},
                           {"seconds", s.solve_seconds}};
      if (s.converged()) {
        fj["e_z"] = s.e_z;
        fj["max_torque"] = s.max_torque;
        fj["contact_radius"] = s.contact_radius;
        fj["approach"] = s.approach;
        fj["pressure_center"] = vec(s.pressure_center);
        fj["contact_normal"] = vec(s.normal);
        fj["boundary"] = rows(s.boundary);
      }
      cj["fem"] = fj;
    }
    contacts.push_back(cj);
  }
  j["contacts"] = contacts;
  j["reference_point"] = vec(a.reference_point);
  j["torque_scale"] = a.torque_scale;
  j["torque_scale_source"] = a.torque_scale_source;
  nlohmann::json evals = nlohmann::json::array();
  QualityOptions q;
  q.wrench_sets = scene.wrench_sets;
  for (const grasp::ModelEvaluation& e : a.evaluations) {
    nlohmann::json ej = {{"model", grasp::to_string(e.request.model)}};
    if (e.request.model == grasp::ModelChoice::kSoftFinger) ej["e_z"] = e.request.e_z;
    if (e.quality) {
      ej["quality"] = quality_to_json(*e.quality,
                                      Grasp(e.contacts, a.reference_point, a.torque_scale), q);
      ej["quality"]["torque_scale_source"] = a.torque_scale_source;  // ρ is the scene's choice
    } else {
      ej["quality"] = nullptr;
      ej["reason"] = e.reason;
    }
    evals.push_back(ej);
  }
  j["evaluations"] = evals;
  j["warnings"] = a.warnings;
  j["fem_seconds"] = a.fem_seconds;
  j["quality_seconds"] = a.quality_seconds;
  j["complete"] = a.complete();
  return j;
}

}  // namespace softgrasp::io
