// grasp (submodule softgrasp.grasp): the paper's cube experiment. run_paper_experiment releases
// the GIL; its progress lines can go to a Python callable.

#include "bind.hpp"
#include "softgrasp/grasp/paper_experiment.hpp"

namespace softgrasp::python {
namespace {

using namespace softgrasp::grasp;

// Progress lines reach the Python callable with the GIL re-acquired for the call.
void forward_progress(void* context, const std::string& line) {
  py::gil_scoped_acquire acquire;
  (*static_cast<py::function*>(context))(line);
}

}  // namespace

void bind_grasp(py::module_& m) {
  namespace d = doc::paper_experiment;
  py::enum_<PadMaterial>(m, "PadMaterial", d::PadMaterial)
      .value("kLinear", PadMaterial::kLinear, d::PadMaterial_kLinear)
      .value("kNeoHookean", PadMaterial::kNeoHookean, d::PadMaterial_kNeoHookean);
  m.def("to_string", py::overload_cast<PadMaterial>(&to_string), py::arg("material"),
        d::to_string);

  using O = PaperExperimentOptions;
  py::class_<O>(m, "PaperExperimentOptions", d::PaperExperimentOptions)
      .def(kwargs_init<O>("PaperExperimentOptions"))
      .def_readwrite("cube_edge", &O::cube_edge, d::PaperExperimentOptions_cube_edge)
      .def_readwrite("friction_coefficient", &O::friction_coefficient,
                     d::PaperExperimentOptions_friction_coefficient)
      .def_readwrite("torque_scale", &O::torque_scale, d::PaperExperimentOptions_torque_scale)
      .def_readwrite("forces", &O::forces, d::PaperExperimentOptions_forces)
      .def_readwrite("table_force", &O::table_force, d::PaperExperimentOptions_table_force)
      .def_readwrite("picture_forces", &O::picture_forces,
                     d::PaperExperimentOptions_picture_forces)
      .def_readwrite("locations", &O::locations, "PadLocations to run, in order.")
      .def_readwrite("pad", &O::pad, d::PaperExperimentOptions_pad)
      .def_readwrite("youngs_modulus", &O::youngs_modulus,
                     d::PaperExperimentOptions_youngs_modulus)
      .def_readwrite("poissons_ratio", &O::poissons_ratio,
                     d::PaperExperimentOptions_poissons_ratio)
      .def_readwrite("material", &O::material, "PadMaterial of the FEM.")
      .def_readwrite("max_iterations", &O::max_iterations,
                     d::PaperExperimentOptions_max_iterations)
      .def_readwrite("load_steps", &O::load_steps, d::PaperExperimentOptions_load_steps)
      .def_readwrite("wrench_sets", &O::wrench_sets, d::PaperExperimentOptions_wrench_sets)
      .def_readwrite("max_hull_points", &O::max_hull_points,
                     d::PaperExperimentOptions_max_hull_points);

  using P = ExperimentPoint;
  py::class_<P>(m, "ExperimentPoint", d::ExperimentPoint)
      .def_readonly("normal_force", &P::normal_force, d::ExperimentPoint_normal_force)
      .def_readonly("status", &P::status, "fem.SolveStatus of the solve.")
      .def_readonly("iterations", &P::iterations, "Solver iterations.")
      .def_readonly("residual", &P::residual, "Solver residual.")
      .def_readonly("solve_seconds", &P::solve_seconds, "Wall time of the solve (s).")
      .def_readonly("max_torque", &P::max_torque, d::ExperimentPoint_max_torque)
      .def_readonly("e_z", &P::e_z, d::ExperimentPoint_e_z)
      .def_readonly("contact_radius", &P::contact_radius, d::ExperimentPoint_contact_radius)
      .def_readonly("contact_nodes", &P::contact_nodes, "Nodes in contact.")
      .def_readonly("boundary_vertices", &P::boundary_vertices, "Convex boundary vertices.")
      .def_readonly("pressure_center", &P::pressure_center, d::ExperimentPoint_pressure_center)
      .def_readonly("boundary", &P::boundary, "Boundary vertices on the face (#B, 3), m.")
      .def_readonly("pressure_center_b", &P::pressure_center_b,
                    d::ExperimentPoint_pressure_center_b)
      .def_readonly("boundary_b", &P::boundary_b,
                    "Finger B's boundary vertices on the face x = -L/2 (#B, 3), m.");
  using V = GraspQualityValues;
  py::class_<V>(m, "GraspQualityValues", d::GraspQualityValues)
      .def_readonly("epsilon_l1", &V::epsilon_l1, "ε of the L1 space, or None.")
      .def_readonly("volume_l1", &V::volume_l1, "Volume of the L1 space, or None.")
      .def_readonly("epsilon_linf", &V::epsilon_linf, "ε of the L∞ space, or None.")
      .def_readonly("volume_linf", &V::volume_linf, "Volume of the L∞ space, or None.")
      .def_readonly("reason", &V::reason, d::GraspQualityValues_reason);
  py::class_<QualityPoint>(m, "QualityPoint", d::QualityPoint)
      .def_readonly("normal_force", &QualityPoint::normal_force, "f_n (N).")
      .def_readonly("finite_area", &QualityPoint::finite_area, d::QualityPoint_finite_area)
      .def_readonly("soft_finger", &QualityPoint::soft_finger, d::QualityPoint_soft_finger)
      .def_readonly("point", &QualityPoint::point, d::QualityPoint_point);
  using L = LocationResult;
  py::class_<L>(m, "LocationResult", d::LocationResult)
      .def_readonly("location", &L::location, "fem.PadLocation.")
      .def_readonly("site", &L::site, "fem.PadContactSite of the location.")
      .def_readonly("mesh_nodes", &L::mesh_nodes, "Pad mesh nodes.")
      .def_readonly("mesh_tets", &L::mesh_tets, "Pad mesh tets.")
      .def_readonly("factorization_seconds", &L::factorization_seconds, "Factorization time (s).")
      .def_readonly("points", &L::points, d::LocationResult_points)
      .def_readonly("qualities", &L::qualities, d::LocationResult_qualities)
      .def("all_converged", &L::all_converged, "True when every solve converged.")
      .def("index_of", &L::index_of, py::arg("force"), d::LocationResult_index_of);
  py::class_<PatchPicture>(m, "PatchPicture", d::PatchPicture)
      .def_readonly("location", &PatchPicture::location, "fem.PadLocation.")
      .def_readonly("normal_force", &PatchPicture::normal_force, "f_n (N).")
      .def_readonly("status", &PatchPicture::status, "fem.SolveStatus.")
      .def_readonly("nodes", &PatchPicture::nodes, d::PatchPicture_nodes)
      .def_readonly("pressure", &PatchPicture::pressure, d::PatchPicture_pressure)
      .def_readonly("boundary", &PatchPicture::boundary, d::PatchPicture_boundary);
  using R = PaperExperimentResult;
  py::class_<R>(m, "PaperExperimentResult", d::PaperExperimentResult)
      .def_readonly("options", &R::options, d::PaperExperimentResult_options)
      .def_readonly("torque_scale", &R::torque_scale, d::PaperExperimentResult_torque_scale)
      .def_readonly("locations", &R::locations, "LocationResult per location.")
      .def_readonly("pictures", &R::pictures, "PatchPicture per picture force.")
      .def_readonly("fem_seconds", &R::fem_seconds, d::PaperExperimentResult_fem_seconds)
      .def_readonly("quality_seconds", &R::quality_seconds,
                    d::PaperExperimentResult_quality_seconds)
      .def("all_converged", &R::all_converged, "True when every solve converged.");

  m.def(
      "run_paper_experiment",
      [](const O& options, const std::optional<py::function>& progress) {
        py::function callback = progress ? *progress : py::function();
        py::gil_scoped_release release;
        return progress ? run_paper_experiment(options, &forward_progress, &callback)
                        : run_paper_experiment(options);
      },
      py::arg("options") = O{}, py::arg("progress") = py::none(),
      (std::string(d::run_paper_experiment) +
       "\nprogress: optional callable(line: str), called after each solve. Releases the GIL.")
          .c_str());
}

}  // namespace softgrasp::python
