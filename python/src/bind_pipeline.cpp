// Scenes and the grasp pipeline (submodule softgrasp.grasp): scene files → Scene, analyze_grasp
// (releases the GIL) → GraspAnalysis, read-only. softgrasp.grasp_scene() goes through
// _grasp_json, the `grasp --json` document that the CLI uses too (softgrasp_io:
// io/grasp_report.hpp), so the Python dict and `softgrasp grasp --json` cannot drift apart.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <pybind11/stl/filesystem.h>

#include "bind.hpp"
#include "softgrasp/grasp/grasp_analysis.hpp"
#include "softgrasp/io/grasp_report.hpp"
#include "softgrasp/io/scene_file.hpp"

namespace softgrasp::python {
namespace {

using namespace softgrasp::grasp;

// Progress lines reach the Python callable with the GIL re-acquired for the call.
void forward_progress(void* context, const std::string& line) {
  py::gil_scoped_acquire acquire;
  (*static_cast<py::function*>(context))(line);
}

// `spec_json` is the scene as JSON text (from json.dumps) or empty, then `path` is read as the
// CLI reads it. Returns the --json report as text (json.loads gives the dict).
std::string grasp_json(const std::string& spec_json, const std::filesystem::path& path,
                       const std::string& label, const std::filesystem::path& base_dir) {
  py::gil_scoped_release release;
  const Scene scene =
      spec_json.empty() ? io::read_scene_file(path) : io::parse_scene(spec_json, label, base_dir);
  const GraspAnalysis analysis = analyze_grasp(scene);
  return io::grasp_analysis_to_json(scene, analysis).dump();
}

void bind_scene(py::module_& m) {
  namespace d = doc::scene;
  py::enum_<ModelChoice>(m, "ModelChoice", d::ModelChoice)
      .value("kPoint", ModelChoice::kPoint, d::ModelChoice_kPoint)
      .value("kSoftFinger", ModelChoice::kSoftFinger, d::ModelChoice_kSoftFinger)
      .value("kSoftFingerFem", ModelChoice::kSoftFingerFem, d::ModelChoice_kSoftFingerFem)
      .value("kFiniteArea", ModelChoice::kFiniteArea, d::ModelChoice_kFiniteArea);
  m.def("to_string", py::overload_cast<ModelChoice>(&to_string), py::arg("model"), d::to_string);
  m.def("parse_model_choice", &parse_model_choice, py::arg("name"), d::parse_model_choice);

  py::class_<ModelRequest>(m, "ModelRequest", d::ModelRequest)
      .def_readonly("model", &ModelRequest::model, d::ModelRequest_model)
      .def_readonly("e_z", &ModelRequest::e_z, d::ModelRequest_e_z)
      .def("__repr__", [](const ModelRequest& r) {
        return std::string("ModelRequest(") + to_string(r.model) +
               (r.model == ModelChoice::kSoftFinger ? ", e_z=" + std::to_string(r.e_z) : "") + ")";
      });

  py::class_<Scene>(m, "Scene", d::Scene)
      .def_readonly("name", &Scene::name, d::Scene_name)
      .def_property_readonly(
          "hand_name", [](const Scene& s) { return s.hand.name(); }, "The hand's name.")
      .def_property_readonly(
          "object_name", [](const Scene& s) { return s.object.name(); }, "The object's name.")
      .def_property_readonly(
          "dof_names",
          [](const Scene& s) {
            std::vector<std::string> names;
            for (const auto& dof : s.hand.dofs()) names.push_back(dof.name);
            return names;
          },
          "The hand's DOF names, in the order of dof_values.")
      .def_property_readonly(
          "dof_values", [](const Scene& s) { return Eigen::VectorXd(s.joints.dof_values); },
          d::JointSetting_dof_values)
      .def_property_readonly(
          "close_until_contact", [](const Scene& s) { return s.joints.close_until_contact; },
          d::JointSetting_close_until_contact)
      .def_readonly("models", &Scene::models, d::Scene_models)
      .def_property_readonly(
          "grip_total", [](const Scene& s) { return s.grip.total; }, d::GripForce_total)
      .def_property_readonly(
          "grip_per_link", [](const Scene& s) { return s.grip.per_link; }, d::GripForce_per_link)
      .def_readonly("friction_coefficient", &Scene::friction_coefficient,
                    d::Scene_friction_coefficient)
      .def_readonly("torque_scale", &Scene::torque_scale, d::Scene_torque_scale)
      .def_readonly("contact_tolerance", &Scene::contact_tolerance, d::Scene_contact_tolerance)
      .def_readonly("compute_volumes", &Scene::compute_volumes,
                    "Also compute the volumes of the grasp wrench spaces.")
      .def("__repr__", [](const Scene& s) {
        return "Scene('" + s.name + "', hand='" + s.hand.name() + "', object='" + s.object.name() +
               "')";
      });

  namespace f = doc::scene_file;
  m.def(
      "read_scene_file",
      [](const std::filesystem::path& path) {
        py::gil_scoped_release release;
        return io::read_scene_file(path);
      },
      py::arg("path"), (std::string(f::read_scene_file) + "\nReleases the GIL.").c_str());
  m.def(
      "parse_scene",
      [](const std::string& json_text, const std::string& label,
         const std::filesystem::path& base_dir) {
        py::gil_scoped_release release;
        return io::parse_scene(json_text, label, base_dir);
      },
      py::arg("json_text"), py::arg("label") = "spec", py::arg("base_dir") = ".",
      (std::string(f::parse_scene) + "\nReleases the GIL.").c_str());
  m.attr("kSceneVersion") = io::kSceneVersion;
}

void bind_detection(py::module_& m) {
  namespace d = doc::contact_detection;
  using C = DetectedContact;
  py::class_<C>(m, "DetectedContact", d::DetectedContact)
      .def_readonly("link", &C::link, d::DetectedContact_link)
      .def_readonly("link_name", &C::link_name, d::DetectedContact_link_name)
      .def_readonly("position", &C::position, d::DetectedContact_position)
      .def_readonly("normal", &C::normal, d::DetectedContact_normal)
      .def_readonly("distance", &C::distance, d::DetectedContact_distance)
      .def_readonly("link_point", &C::link_point, d::DetectedContact_link_point)
      .def_readonly("soft", &C::soft, d::DetectedContact_soft)
      .def_readonly("pad_angle", &C::pad_angle, d::DetectedContact_pad_angle)
      .def_readonly("pad_location", &C::pad_location,
                    (std::string("fem.PadLocation: ") + d::DetectedContact_pad_location).c_str());
  py::class_<MissedFinger>(m, "MissedFinger", d::MissedFinger)
      .def_readonly("link", &MissedFinger::link, "Index into the hand's links.")
      .def_readonly("link_name", &MissedFinger::link_name, "The link's name.")
      .def_readonly("distance", &MissedFinger::distance, d::MissedFinger_distance);
  using R = ContactDetectionResult;
  py::class_<R>(m, "ContactDetectionResult", d::ContactDetectionResult)
      .def_readonly("dof_values", &R::dof_values, d::ContactDetectionResult_dof_values)
      .def_readonly("contacts", &R::contacts, d::ContactDetectionResult_contacts)
      .def_readonly("missed", &R::missed, d::ContactDetectionResult_missed)
      .def_readonly("steps", &R::steps, d::ContactDetectionResult_steps)
      .def_readonly("seconds", &R::seconds, "Wall time of the detection (s).");
}

void bind_analysis(py::module_& m) {
  namespace p = doc::pad_contact;
  using S = PadContactSolution;
  py::class_<S>(m, "PadContactSolution", p::PadContactSolution)
      .def_readonly("status", &S::status, p::PadContactSolution_status)
      .def_readonly("iterations", &S::iterations, p::PadContactSolution_iterations)
      .def_readonly("residual", &S::residual, p::PadContactSolution_residual)
      .def_readonly("solve_seconds", &S::solve_seconds, p::PadContactSolution_solve_seconds)
      .def_readonly("approach", &S::approach, p::PadContactSolution_approach)
      .def_readonly("touch_shift", &S::touch_shift, p::PadContactSolution_touch_shift)
      .def_readonly("pressure_center", &S::pressure_center, p::PadContactSolution_pressure_center)
      .def_readonly("normal", &S::normal, p::PadContactSolution_normal)
      .def_readonly("boundary", &S::boundary, p::PadContactSolution_boundary)
      .def_readonly("contact_points", &S::contact_points, p::PadContactSolution_contact_points)
      .def_readonly("e_z", &S::e_z, p::PadContactSolution_e_z)
      .def_readonly("max_torque", &S::max_torque, p::PadContactSolution_max_torque)
      .def_readonly("contact_radius", &S::contact_radius, p::PadContactSolution_contact_radius)
      .def_readonly("friction_coefficient", &S::friction_coefficient,
                    p::PadContactSolution_friction_coefficient)
      .def_readonly("reused", &S::reused, p::PadContactSolution_reused)
      .def("converged", &S::converged, "True when status is SolveStatus.kConverged.")
      .def("finite_area_contact", &S::finite_area_contact,
           p::PadContactSolution_finite_area_contact)
      .def("soft_finger_contact", &S::soft_finger_contact,
           p::PadContactSolution_soft_finger_contact);

  namespace d = doc::grasp_analysis;
  py::class_<SoftContactSolve>(m, "SoftContactSolve", d::SoftContactSolve)
      .def_readonly("contact", &SoftContactSolve::contact, d::SoftContactSolve_contact)
      .def_readonly("mesh_nodes", &SoftContactSolve::mesh_nodes, d::SoftContactSolve_mesh_nodes)
      .def_readonly("mesh_tets", &SoftContactSolve::mesh_tets, d::SoftContactSolve_mesh_tets)
      .def_readonly("surface", &SoftContactSolve::surface, d::SoftContactSolve_surface)
      .def_readonly("solution", &SoftContactSolve::solution, "PadContactSolution of the solve.");
  using E = ModelEvaluation;
  py::class_<E>(m, "ModelEvaluation", d::ModelEvaluation)
      .def_readonly("request", &E::request, d::ModelEvaluation_request)
      .def_property_readonly(
          "model", [](const E& e) { return std::string(to_string(e.request.model)); },
          "The model's name: \"pcwf\", \"sfc\", \"sfc_fem\" or \"finite_area\".")
      .def_readonly("contacts", &E::contacts, d::ModelEvaluation_contacts)
      .def_readonly("quality", &E::quality,
                    (std::string("GraspQuality, or None: ") + d::ModelEvaluation_quality).c_str())
      .def_readonly("reason", &E::reason, d::ModelEvaluation_reason);
  using A = GraspAnalysis;
  py::class_<A>(m, "GraspAnalysis", d::GraspAnalysis)
      .def_readonly("detection", &A::detection, d::GraspAnalysis_detection)
      .def_property_readonly(
          "contacts", [](const A& a) { return a.detection.contacts; },
          "detection.contacts: the DetectedContacts, object frame.")
      .def_readonly("normal_forces", &A::normal_forces, d::GraspAnalysis_normal_forces)
      .def_readonly("friction_coefficients", &A::friction_coefficients,
                    d::GraspAnalysis_friction_coefficients)
      .def_readonly("fem", &A::fem,
                    (std::string("SoftContactSolve or None, ") + d::GraspAnalysis_fem).c_str())
      .def_readonly("reference_point", &A::reference_point, d::GraspAnalysis_reference_point)
      .def_readonly("torque_scale", &A::torque_scale, d::GraspAnalysis_torque_scale)
      .def_readonly("torque_scale_source", &A::torque_scale_source,
                    d::GraspAnalysis_torque_scale_source)
      .def_readonly("evaluations", &A::evaluations, d::GraspAnalysis_evaluations)
      .def_readonly("warnings", &A::warnings, d::GraspAnalysis_warnings)
      .def_readonly("fem_seconds", &A::fem_seconds, d::GraspAnalysis_fem_seconds)
      .def_readonly("quality_seconds", &A::quality_seconds, d::GraspAnalysis_quality_seconds)
      .def("complete", &A::complete, d::GraspAnalysis_complete);

  m.def(
      "analyze_grasp",
      [](const Scene& scene, const std::optional<py::function>& progress) {
        py::function callback = progress ? *progress : py::function();
        py::gil_scoped_release release;
        return progress ? analyze_grasp(scene, &forward_progress, &callback) : analyze_grasp(scene);
      },
      py::arg("scene"), py::arg("progress") = py::none(),
      (std::string(d::analyze_grasp) +
       "\nprogress: optional callable(line: str), called after each stage. Releases the GIL.")
          .c_str());

  namespace g = doc::grasp_report;
  m.def("_grasp_json", &grasp_json, py::arg("spec_json"), py::arg("path"), py::arg("label"),
        py::arg("base_dir"),
        (std::string(g::grasp_analysis_to_json) +
         "\n\nInternal: softgrasp.grasp_scene() is the public entry point.")
            .c_str());
}

}  // namespace

void bind_pipeline(py::module_& m) {
  bind_scene(m);
  bind_detection(m);
  bind_analysis(m);
}

}  // namespace softgrasp::python
