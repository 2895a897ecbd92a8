// studies (submodule softgrasp.studies): the library calls behind the CLI commands. The fingertip
// contact study (`softgrasp contact`): request → run_contact_study → ContactStudy; the run
// releases the GIL (a progress callback, when given, takes it back for each call). The thumb
// experiment (`softgrasp thumb`) is bound in bind_thumb.cpp.

#include <fmt/format.h>

#include "bind.hpp"
#include "softgrasp/studies/contact_study.hpp"
#include "softgrasp/studies/hertz_reference.hpp"
#include "softgrasp/studies/mujoco_export.hpp"
#include "softgrasp/studies/power_law_fit.hpp"

namespace softgrasp::python {
namespace {

using namespace softgrasp::studies;

void bind_contact_request(py::module_& m) {
  namespace d = doc::contact_study;
  py::enum_<FingerKind>(m, "FingerKind", d::FingerKind)
      .value("kSphere", FingerKind::kSphere, d::FingerKind_kSphere)
      .value("kPad", FingerKind::kPad, d::FingerKind_kPad)
      .value("kMeshFile", FingerKind::kMeshFile, d::FingerKind_kMeshFile)
      .value("kSurfaceFile", FingerKind::kSurfaceFile, d::FingerKind_kSurfaceFile);
  py::class_<FingerSpec> finger(m, "FingerSpec", d::FingerSpec);
  finger.def(kwargs_init<FingerSpec>("FingerSpec"))
      .def_readwrite("kind", &FingerSpec::kind, "The FingerKind.")
      .def_readwrite("radius", &FingerSpec::radius, d::FingerSpec_radius)
      .def_readwrite("location", &FingerSpec::location, d::FingerSpec_location)
      .def_readwrite("file", &FingerSpec::file, d::FingerSpec_file)
      .def_readwrite("core_file", &FingerSpec::core_file, d::FingerSpec_core_file)
      .def_readwrite("fixed_plane", &FingerSpec::fixed_plane, d::FingerSpec_fixed_plane);
  def_vec3(finger, "plane_normal", &FingerSpec::plane_normal, d::FingerSpec_plane_normal);
  py::class_<RigidBodySpec> body(m, "RigidBodySpec", d::RigidBodySpec);
  body.def(kwargs_init<RigidBodySpec>("RigidBodySpec"))
      .def_readwrite("shape", &RigidBodySpec::shape, "The fem.RigidSurfaceShape.")
      .def_readwrite("radius", &RigidBodySpec::radius, d::RigidBodySpec_radius)
      .def_property(
          "axis", [](const RigidBodySpec& b) { return b.axis; },
          [](RigidBodySpec& b, const std::optional<DoubleArray>& axis) {
            if (axis) {
              b.axis = to_vec3(*axis, "axis");
            } else {
              b.axis.reset();
            }
          },
          d::RigidBodySpec_axis);
  using R = ContactStudyRequest;
  py::class_<R>(m, "ContactStudyRequest", d::ContactStudyRequest)
      .def(kwargs_init<R>("ContactStudyRequest"))
      .def_readwrite("finger", &R::finger, "The FingerSpec.")
      .def_readwrite("rigid_body", &R::rigid_body, "The RigidBodySpec.")
      .def_readwrite("material", &R::material, d::ContactStudyRequest_material)
      .def_readwrite("model", &R::model, "The fem.MaterialModel.")
      .def_readwrite("element", &R::element, d::ContactStudyRequest_element)
      .def_readwrite("method", &R::method, "The fem.ContactMethod.")
      .def_readwrite("mu", &R::mu, d::ContactStudyRequest_mu)
      .def_readwrite("forces", &R::forces, d::ContactStudyRequest_forces)
      .def_readwrite("approach", &R::approach, d::ContactStudyRequest_approach)
      .def_readwrite("resolution", &R::resolution, d::ContactStudyRequest_resolution)
      .def_readwrite("max_iterations", &R::max_iterations, d::ContactStudyRequest_max_iterations)
      .def_readwrite("load_steps", &R::load_steps, d::ContactStudyRequest_load_steps)
      .def_readwrite("smoothing", &R::smoothing, d::ContactStudyRequest_smoothing)
      .def_readwrite("coupled_friction", &R::coupled_friction,
                     d::ContactStudyRequest_coupled_friction)
      .def_readwrite("limit_surface", &R::limit_surface, d::ContactStudyRequest_limit_surface)
      .def_readwrite("mujoco_force", &R::mujoco_force, d::ContactStudyRequest_mujoco_force)
      .def("element_used", &R::element_used, d::ContactStudyRequest_element_used)
      .def("uses_newton", &R::uses_newton, d::ContactStudyRequest_uses_newton);
  m.def("validate", py::overload_cast<const ContactStudyRequest&>(&validate), py::arg("request"),
        d::validate);
}

void bind_contact_results(py::module_& m) {
  namespace d = doc::contact_study;
  using F = FingerModelInfo;
  py::class_<F>(m, "FingerModelInfo", d::FingerModelInfo)
      .def_readonly("description", &F::description, d::FingerModelInfo_description)
      .def_readonly("hertz_radius", &F::hertz_radius, d::FingerModelInfo_hertz_radius)
      .def_readonly("expected_contact_radius", &F::expected_contact_radius,
                    d::FingerModelInfo_expected_contact_radius)
      .def_readonly("zone_element_size", &F::zone_element_size,
                    d::FingerModelInfo_zone_element_size)
      .def_readonly("pad_site", &F::pad_site, d::FingerModelInfo_pad_site);
  py::class_<LimitSurface>(m, "LimitSurface", d::LimitSurface)
      .def_readonly("samples", &LimitSurface::samples, "fem.FrictionSample per COR.")
      .def_readonly("ellipsoid", &LimitSurface::ellipsoid, "The fem.LimitSurfaceEllipsoid.")
      .def_readonly("pure_torsion", &LimitSurface::pure_torsion, "The fem.PureTorsion point.");

  namespace h = doc::hertz_reference;
  using H = HertzReference;
  py::class_<H>(m, "HertzReference", h::HertzReference)
      .def_readonly("elliptical", &H::elliptical, h::HertzReference_elliptical)
      .def_readonly("radius", &H::radius, h::HertzReference_radius)
      .def_readonly("radius_along_axis", &H::radius_along_axis, h::HertzReference_radius_along_axis)
      .def_readonly("radius_across_axis", &H::radius_across_axis,
                    h::HertzReference_radius_across_axis)
      .def_readonly("semi_axis_1", &H::semi_axis_1, h::HertzReference_semi_axis_1)
      .def_readonly("semi_axis_2", &H::semi_axis_2, h::HertzReference_semi_axis_2)
      .def_readonly("contact_radius", &H::contact_radius, h::HertzReference_contact_radius)
      .def_readonly("approach", &H::approach, h::HertzReference_approach)
      .def_readonly("peak_pressure", &H::peak_pressure, h::HertzReference_peak_pressure)
      .def_readonly("max_torque", &H::max_torque, h::HertzReference_max_torque)
      .def_readonly("e_z", &H::e_z, h::HertzReference_e_z);
  m.def("two_body_radius", &two_body_radius, py::arg("finger_radius"), py::arg("shape"),
        py::arg("body_radius"), h::two_body_radius);
  m.def("hertz_force_at_approach", &hertz_force_at_approach, py::arg("radius"),
        py::arg("material"), py::arg("delta"), h::hertz_force_at_approach);
  m.def("compute_hertz_reference", &compute_hertz_reference, py::arg("finger_radius"),
        py::arg("shape"), py::arg("body_radius"), py::arg("material"), py::arg("mu"),
        py::arg("force"), h::compute_hertz_reference);

  using S = ContactStudySample;
  py::class_<S>(m, "ContactStudySample", d::ContactStudySample)
      .def_readonly("force", &S::force, d::ContactStudySample_force)
      .def_readonly("result", &S::result, d::ContactStudySample_result)
      .def_readonly("seconds", &S::seconds, d::ContactStudySample_seconds)
      .def_readonly("coupled", &S::coupled, d::ContactStudySample_coupled)
      .def_readonly("limit_surface", &S::limit_surface, d::ContactStudySample_limit_surface)
      .def_readonly("hertz", &S::hertz, d::ContactStudySample_hertz);

  namespace p = doc::power_law_fit;
  py::class_<PowerLawFit>(m, "PowerLawFit", p::PowerLawFit)
      .def_readonly("coefficient", &PowerLawFit::coefficient, p::PowerLawFit_coefficient)
      .def_readonly("exponent", &PowerLawFit::exponent, p::PowerLawFit_exponent)
      .def_readonly("rms_residual", &PowerLawFit::rms_residual, p::PowerLawFit_rms_residual);
  m.def("fit_power_law", &fit_power_law, py::arg("x"), py::arg("y"), p::fit_power_law);
  py::class_<SweepFits>(m, "SweepFits", d::SweepFits)
      .def_readonly("radius", &SweepFits::radius, d::SweepFits_radius)
      .def_readonly("torque", &SweepFits::torque, d::SweepFits_torque)
      .def_readonly("reason", &SweepFits::reason, d::SweepFits_reason);
  m.def("fit_sweep", &fit_sweep, py::arg("samples"), py::arg("mu"), d::fit_sweep);

  py::class_<MujocoExport>(m, "MujocoExport", d::MujocoExport)
      .def_readonly("normal_force", &MujocoExport::normal_force, d::MujocoExport_normal_force)
      .def_readonly("torsional_friction", &MujocoExport::torsional_friction,
                    d::MujocoExport_torsional_friction)
      .def_readonly("snippet", &MujocoExport::snippet, d::MujocoExport_snippet);
  namespace x = doc::mujoco_export;
  m.attr("kMujocoRolling") = kMujocoRolling;
  m.def("interpolate_torsional_friction", &interpolate_torsional_friction, py::arg("forces"),
        py::arg("torsional_friction"), py::arg("f"), x::interpolate_torsional_friction);
  m.def("mujoco_snippet", &mujoco_snippet, py::arg("mu"), py::arg("torsional_friction"),
        x::mujoco_snippet);

  py::enum_<ContactStudyStatus>(m, "ContactStudyStatus", d::ContactStudyStatus)
      .value("kConverged", ContactStudyStatus::kConverged, d::ContactStudyStatus_kConverged)
      .value("kContactNotConverged", ContactStudyStatus::kContactNotConverged,
             d::ContactStudyStatus_kContactNotConverged)
      .value("kCoupledFrictionNotConverged", ContactStudyStatus::kCoupledFrictionNotConverged,
             d::ContactStudyStatus_kCoupledFrictionNotConverged);
  m.def("to_string", py::overload_cast<ContactStudyStatus>(&to_string), py::arg("status"),
        d::to_string);
  using Fa = ContactStudyFailure;
  py::class_<Fa>(m, "ContactStudyFailure", d::ContactStudyFailure)
      .def_readonly("force", &Fa::force, d::ContactStudyFailure_force)
      .def_readonly("approach", &Fa::approach, d::ContactStudyFailure_approach)
      .def_readonly("solve_status", &Fa::solve_status, d::ContactStudyFailure_solve_status)
      .def_readonly("iterations", &Fa::iterations, d::ContactStudyFailure_iterations)
      .def_readonly("residual", &Fa::residual, d::ContactStudyFailure_residual)
      .def_readonly("updates", &Fa::updates, d::ContactStudyFailure_updates)
      .def_readonly("slip_change", &Fa::slip_change, d::ContactStudyFailure_slip_change)
      .def_readonly("message", &Fa::message, d::ContactStudyFailure_message);
  using C = ContactStudy;
  py::class_<C>(m, "ContactStudy", d::ContactStudy)
      .def_readonly("status", &C::status, d::ContactStudy_status)
      .def_readonly("failure", &C::failure, "The ContactStudyFailure, or None.")
      .def_readonly("finger", &C::finger, "The FingerModelInfo.")
      .def_property_readonly(
          "mesh", [](const C& s) -> const fem::TetMesh& { return *s.mesh; },
          py::return_value_policy::reference_internal, d::ContactStudy_mesh)
      .def_readonly("plane", &C::plane, d::ContactStudy_plane)
      .def_readonly("rigid_body", &C::rigid_body, d::ContactStudy_rigid_body)
      .def_readonly("element", &C::element, d::ContactStudy_element)
      .def_readonly("samples", &C::samples, "ContactStudySample per converged sample.")
      .def_readonly("fits", &C::fits, "The SweepFits.")
      .def_readonly("mujoco", &C::mujoco, d::ContactStudy_mujoco)
      .def_readonly("solver", &C::solver, d::ContactStudy_solver)
      .def_readonly("sparse_solver", &C::sparse_solver, d::ContactStudy_sparse_solver)
      .def_readonly("factorization_seconds", &C::factorization_seconds,
                    d::ContactStudy_factorization_seconds)
      .def_readonly("seconds", &C::seconds, d::ContactStudy_seconds)
      .def("converged", &C::converged, "True when status is kConverged.")
      .def("__repr__", [](const C& s) {
        return fmt::format("ContactStudy({}, {} samples, {})", to_string(s.status),
                           s.samples.size(), s.finger.description);
      });
  using P = ContactStudyProgress;
  py::class_<P>(m, "ContactStudyProgress", d::ContactStudyProgress)
      .def_readonly("sample_done", &P::sample_done, d::ContactStudyProgress_sample_done)
      .def_property_readonly(
          "finger", [](const P& p) { return p.finger ? *p.finger : FingerModelInfo{}; },
          "The FingerModelInfo (a copy).")
      .def_readonly("samples_done", &P::samples_done, d::ContactStudyProgress_samples_done)
      .def_readonly("sample_count", &P::sample_count, d::ContactStudyProgress_sample_count)
      .def_readonly("force", &P::force, d::ContactStudyProgress_force)
      .def_readonly("seconds", &P::seconds, d::ContactStudyProgress_seconds);
  m.def(
      "run_contact_study",
      [](const ContactStudyRequest& request, const py::object& progress) {
        std::function<void(const ContactStudyProgress&)> callback;
        if (!progress.is_none()) {
          callback = [progress](const ContactStudyProgress& p) {
            py::gil_scoped_acquire acquire;
            progress(p);
          };
        }
        const ContactStudyRequest own = request;  // another thread may change the Python object
        py::gil_scoped_release release;
        return run_contact_study(own, callback);
      },
      py::arg("request"), py::arg("progress") = py::none(),
      (std::string(d::run_contact_study) +
       "\nprogress: None or a callable taking a ContactStudyProgress (called with the GIL).")
          .c_str());
}

}  // namespace

void bind_studies(py::module_& m) {
  bind_contact_request(m);
  bind_contact_results(m);
  bind_thumb(m);  // bind_thumb.cpp: the thumb experiment, the human fingerpad data
}

}  // namespace softgrasp::python
