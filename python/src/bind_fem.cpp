// fem (submodule softgrasp.fem): tet meshes and readers, sphere and pad fingertips, materials,
// the linear (condensed active set) and Newton contact solvers, rigid surfaces, force sweeps,
// rotation friction, Hertz and VTU output. Solves and meshing release the GIL.

#include <mutex>

#include <fmt/format.h>

#include "bind.hpp"
#include "softgrasp/core/error.hpp"
#include "softgrasp/fem/contact/force_sweep.hpp"
#include "softgrasp/fem/friction/friction.hpp"
#include "softgrasp/fem/friction/friction_coupled.hpp"
#include "softgrasp/fem/material/element_kind.hpp"
#include "softgrasp/fem/mesh/gmsh_mesher.hpp"
#include "softgrasp/fem/contact/hertz.hpp"
#include "softgrasp/fem/material/linear_elasticity.hpp"
#include "softgrasp/fem/mesh/mesh_readers.hpp"
#include "softgrasp/fem/material/neo_hookean.hpp"
#include "softgrasp/fem/contact/newton_contact.hpp"
#include "softgrasp/fem/fingertip/pad_fingertip.hpp"
#include "softgrasp/fem/contact/plane_contact.hpp"
#include "softgrasp/fem/contact/rigid_surface.hpp"
#include "softgrasp/fem/fingertip/sphere_fingertip.hpp"
#include "softgrasp/fem/mesh/tet_mesh.hpp"
#include "softgrasp/fem/contact/vtu_writer.hpp"

namespace softgrasp::python {
namespace {

using namespace softgrasp::fem;
using Release = py::call_guard<py::gil_scoped_release>;

// The solvers are not thread-safe (they cache flexibility columns), so the Python objects hold a
// mutex: two threads sharing one solver take turns instead of corrupting it. Threads with
// their own solvers run in parallel (the GIL is released during the solve).
struct LockedLinearSolver {
  LockedLinearSolver(TetMesh mesh, const ElasticMaterial& material)
      : solver(std::move(mesh), material) {}
  LinearContactSolver solver;
  std::mutex mutex;
};
struct LockedNewtonSolver {
  LockedNewtonSolver(TetMesh mesh, const ElasticMaterial& material)
      : solver(std::move(mesh), material) {}
  NewtonContactSolver solver;
  std::mutex mutex;
};

TetMesh make_mesh(const DoubleArray& nodes, const py::object& tets,
                  const std::vector<int>& fixed) {
  return TetMesh(to_points(nodes, "nodes"), to_int_rows(tets, "tets", 4),
                 fixed);
}

void bind_mesh(py::module_& m) {
  namespace d = doc::tet_mesh;
  m.def(
      "signed_tet_volume",
      [](const DoubleArray& a, const DoubleArray& b, const DoubleArray& c, const DoubleArray& e) {
        return signed_tet_volume(to_vec3(a, "a"), to_vec3(b, "b"), to_vec3(c, "c"),
                                 to_vec3(e, "d"));
      },
      py::arg("a"), py::arg("b"), py::arg("c"), py::arg("d"), d::signed_tet_volume);
  py::class_<TetMesh>(m, "TetMesh", d::TetMesh)
      .def(py::init(&make_mesh), py::arg("nodes"), py::arg("tets"),
           py::arg("fixed_nodes") = std::vector<int>{},
           (std::string(d::TetMesh_init) + "\nShapes: nodes (N, 3) float, tets (T, 4) integer.")
               .c_str())
      .def_property_readonly("nodes", &TetMesh::nodes, "Node positions (N, 3), m (read-only view).")
      .def_property_readonly("tets", &TetMesh::tets, "Tet node indices (T, 4) (read-only view).")
      .def_property_readonly("fixed_nodes", &TetMesh::fixed_nodes, d::TetMesh_fixed_nodes)
      .def_property_readonly("boundary_faces", &TetMesh::boundary_faces, d::TetMesh_boundary_faces)
      .def_property_readonly("boundary_nodes", &TetMesh::boundary_nodes, d::TetMesh_boundary_nodes)
      .def_property_readonly("num_nodes", &TetMesh::num_nodes, "#N nodes.")
      .def_property_readonly("num_tets", &TetMesh::num_tets, "#T tets.")
      .def("is_fixed", &TetMesh::is_fixed, py::arg("node"), d::TetMesh_is_fixed)
      .def("tet_volume", &TetMesh::tet_volume, py::arg("t"), d::TetMesh_tet_volume)
      .def("volume", &TetMesh::volume, d::TetMesh_volume)
      .def("__repr__", [](const TetMesh& mesh) {
        return fmt::format("TetMesh({} nodes, {} tets, {} fixed)", mesh.num_nodes(),
                           mesh.num_tets(), mesh.fixed_nodes().size());
      });

  namespace r = doc::mesh_readers;
  py::class_<TaggedTetMesh>(m, "TaggedTetMesh", r::TaggedTetMesh)
      .def_readonly("mesh", &TaggedTetMesh::mesh, "The TetMesh.")
      .def_readonly("tet_tags", &TaggedTetMesh::tet_tags, "Integer tag per tet.")
      .def_readonly("physical_names", &TaggedTetMesh::physical_names,
                    r::TaggedTetMesh_physical_names);
  py::class_<GmshReadOptions>(m, "GmshReadOptions", r::GmshReadOptions)
      .def(kwargs_init<GmshReadOptions>("GmshReadOptions"))
      .def_readwrite("fixed_group", &GmshReadOptions::fixed_group, r::GmshReadOptions_fixed_group)
      .def_readwrite("require_fixed_group", &GmshReadOptions::require_fixed_group,
                     r::GmshReadOptions_require_fixed_group)
      .def_readwrite("reorient", &GmshReadOptions::reorient, r::GmshReadOptions_reorient);
  m.def("read_gmsh", &read_gmsh, py::arg("path"), py::arg("options") = GmshReadOptions{},
        Release(), r::read_gmsh);
  py::class_<TetgenReadOptions>(m, "TetgenReadOptions", r::TetgenReadOptions)
      .def(kwargs_init<TetgenReadOptions>("TetgenReadOptions"))
      .def_readwrite("fixed_marker", &TetgenReadOptions::fixed_marker,
                     r::TetgenReadOptions_fixed_marker)
      .def_readwrite("reorient", &TetgenReadOptions::reorient, r::TetgenReadOptions_reorient);
  m.def("read_tetgen", &read_tetgen, py::arg("node_path"), py::arg("ele_path"),
        py::arg("options") = TetgenReadOptions{}, Release(), r::read_tetgen);
}

void bind_material(py::module_& m) {
  namespace d = doc::linear_elasticity;
  py::class_<ElasticMaterial>(m, "ElasticMaterial", d::ElasticMaterial)
      .def(py::init([](double e, double nu) { return ElasticMaterial{e, nu}; }),
           py::arg("youngs_modulus") = 0.8e6, py::arg("poissons_ratio") = 0.3,
           "E (Pa) and ν; not validated here (the solvers and validate() check them).")
      .def_readwrite("youngs_modulus", &ElasticMaterial::youngs_modulus,
                     d::ElasticMaterial_youngs_modulus)
      .def_readwrite("poissons_ratio", &ElasticMaterial::poissons_ratio,
                     d::ElasticMaterial_poissons_ratio)
      .def("lame_lambda", &ElasticMaterial::lame_lambda, d::ElasticMaterial_lame_lambda)
      .def("shear_modulus", &ElasticMaterial::shear_modulus, d::ElasticMaterial_shear_modulus)
      .def("plane_strain_modulus", &ElasticMaterial::plane_strain_modulus,
           d::ElasticMaterial_plane_strain_modulus)
      .def("__repr__", [](const ElasticMaterial& mat) {
        return fmt::format("ElasticMaterial(youngs_modulus={:g}, poissons_ratio={:g})",
                           mat.youngs_modulus, mat.poissons_ratio);
      });
  m.def("validate", py::overload_cast<const ElasticMaterial&, const std::string&>(&validate),
        py::arg("material"), py::arg("where") = "material", d::validate);
  m.def(
      "tet_stiffness",
      [](const DoubleArray& x, const ElasticMaterial& material) {
        if (x.ndim() != 2 || x.shape(0) != 4 || x.shape(1) != 3) {
          throw InvalidInput("x must have shape (4, 3), got " + shape_string(x));
        }
        return tet_stiffness(to_rows(x, "x", 3), material);
      },
      py::arg("x"), py::arg("material"),
      (std::string(d::tet_stiffness) + "\nx: shape (4, 3); returns (12, 12).").c_str());
  m.def(
      "tet_stresses",
      [](const TetMesh& mesh, const ElasticMaterial& material, const DoubleArray& u) {
        return tet_stresses(mesh, material, to_points(u, "displacement"));
      },
      py::arg("mesh"), py::arg("material"), py::arg("displacement"), d::tet_stresses);
  m.def(
      "von_mises",
      [](const DoubleArray& stress) { return von_mises(to_rows(stress, "stress", 6)); },
      py::arg("stress"), d::von_mises);

  namespace n = doc::neo_hookean;
  py::enum_<MaterialModel>(m, "MaterialModel", n::MaterialModel)
      .value("kLinear", MaterialModel::kLinear, n::MaterialModel_kLinear)
      .value("kNeoHookean", MaterialModel::kNeoHookean, n::MaterialModel_kNeoHookean);
  m.def("to_string", py::overload_cast<MaterialModel>(&to_string), py::arg("model"),
        n::to_string);
}

void bind_fingertips(py::module_& m) {
  namespace s = doc::sphere_fingertip;
  py::class_<SphereFingertipOptions>(m, "SphereFingertipOptions", s::SphereFingertipOptions)
      .def(kwargs_init<SphereFingertipOptions>("SphereFingertipOptions"))
      .def_readwrite("radius", &SphereFingertipOptions::radius, s::SphereFingertipOptions_radius)
      .def_readwrite("contact_radius", &SphereFingertipOptions::contact_radius,
                     s::SphereFingertipOptions_contact_radius)
      .def_readwrite("elements_across_contact", &SphereFingertipOptions::elements_across_contact,
                     s::SphereFingertipOptions_elements_across_contact)
      .def_readwrite("fine_zone_factor", &SphereFingertipOptions::fine_zone_factor,
                     s::SphereFingertipOptions_fine_zone_factor)
      .def_readwrite("growth", &SphereFingertipOptions::growth, s::SphereFingertipOptions_growth)
      .def_readwrite("max_element_size", &SphereFingertipOptions::max_element_size,
                     s::SphereFingertipOptions_max_element_size);
  m.def("make_sphere_fingertip", &make_sphere_fingertip,
        py::arg("options") = SphereFingertipOptions{}, Release(), s::make_sphere_fingertip);

  namespace d = doc::pad_fingertip;
  py::enum_<PadLocation>(m, "PadLocation", d::PadLocation)
      .value("kFlat", PadLocation::kFlat)
      .value("kIntermediate", PadLocation::kIntermediate)
      .value("kRound", PadLocation::kRound);
  m.def("to_string", py::overload_cast<PadLocation>(&to_string), py::arg("location"),
        d::to_string);
  m.def("parse_pad_location", &parse_pad_location, py::arg("name"), d::parse_pad_location);
  using O = PadFingertipOptions;
  py::class_<O>(m, "PadFingertipOptions", d::PadFingertipOptions)
      .def(kwargs_init<O>("PadFingertipOptions"))
      .def_readwrite("length", &O::length, d::PadFingertipOptions_length)
      .def_readwrite("half_width", &O::half_width, d::PadFingertipOptions_half_width)
      .def_readwrite("depth", &O::depth, d::PadFingertipOptions_depth)
      .def_readwrite("thickness", &O::thickness, d::PadFingertipOptions_thickness)
      .def_readwrite("base_angle", &O::base_angle, d::PadFingertipOptions_base_angle)
      .def_readwrite("tip_angle", &O::tip_angle, d::PadFingertipOptions_tip_angle)
      .def_readwrite("side_angle", &O::side_angle, d::PadFingertipOptions_side_angle)
      .def_readwrite("flat_angle", &O::flat_angle, d::PadFingertipOptions_flat_angle)
      .def_readwrite("intermediate_angle", &O::intermediate_angle,
                     d::PadFingertipOptions_flat_angle)
      .def_readwrite("round_angle", &O::round_angle, d::PadFingertipOptions_flat_angle)
      .def_readwrite("location", &O::location, d::PadFingertipOptions_location)
      .def_readwrite("contact_radius", &O::contact_radius, d::PadFingertipOptions_contact_radius)
      .def_readwrite("expected_force", &O::expected_force, d::PadFingertipOptions_expected_force)
      .def_readwrite("material", &O::material, d::PadFingertipOptions_material)
      .def_readwrite("elements_across_contact", &O::elements_across_contact,
                     d::PadFingertipOptions_elements_across_contact)
      .def_readwrite("fine_zone_factor", &O::fine_zone_factor,
                     d::PadFingertipOptions_fine_zone_factor)
      .def_readwrite("growth", &O::growth, d::PadFingertipOptions_growth)
      .def_readwrite("max_element_size", &O::max_element_size,
                     d::PadFingertipOptions_max_element_size);
  py::class_<PadContactSite>(m, "PadContactSite", d::PadContactSite)
      .def_readonly("location", &PadContactSite::location, "The PadLocation.")
      .def_readonly("angle", &PadContactSite::angle, d::PadContactSite_angle)
      .def_readonly("point", &PadContactSite::point, d::PadContactSite_point)
      .def_readonly("normal", &PadContactSite::normal, d::PadContactSite_normal)
      .def_readonly("radius_along", &PadContactSite::radius_along, d::PadContactSite_radius_along)
      .def_readonly("radius_across", &PadContactSite::radius_across,
                    d::PadContactSite_radius_across)
      .def_readonly("effective_radius", &PadContactSite::effective_radius,
                    d::PadContactSite_effective_radius)
      .def_readonly("plane", &PadContactSite::plane, d::PadContactSite_plane);
  m.def("pad_contact_site", &pad_contact_site, py::arg("options"), py::arg("location"),
        d::pad_contact_site);
  m.def("make_pad_fingertip", &make_pad_fingertip, py::arg("options") = PadFingertipOptions{},
        Release(), d::make_pad_fingertip);
}

void bind_surfaces(py::module_& m) {
  namespace p = doc::plane_contact;
  py::class_<RigidPlane> plane(m, "RigidPlane", p::RigidPlane);
  plane.def(py::init([](const DoubleArray& point, const DoubleArray& normal) {
              return RigidPlane{to_vec3(point, "point"), to_vec3(normal, "normal")};
            }),
            py::arg("point") = Vec3::Zero().eval(), py::arg("normal") = Vec3::UnitZ().eval(),
            "point: shape (3,) (m); normal: outward normal m, shape (3,).");
  def_vec3(plane, "point", &RigidPlane::point, p::RigidPlane_point);
  def_vec3(plane, "normal", &RigidPlane::normal, p::RigidPlane_normal);

  namespace d = doc::rigid_surface;
  py::enum_<RigidSurfaceShape>(m, "RigidSurfaceShape", d::RigidSurfaceShape)
      .value("kPlane", RigidSurfaceShape::kPlane, d::RigidSurfaceShape_kPlane)
      .value("kSphere", RigidSurfaceShape::kSphere, d::RigidSurfaceShape_kSphere)
      .value("kCylinder", RigidSurfaceShape::kCylinder, d::RigidSurfaceShape_kCylinder);
  m.def("to_string", py::overload_cast<RigidSurfaceShape>(&to_string), py::arg("shape"),
        d::to_string);
  py::class_<RigidSurface> surface(m, "RigidSurface", d::RigidSurface);
  surface.def_readwrite("shape", &RigidSurface::shape, "The RigidSurfaceShape.")
      .def_readwrite("radius", &RigidSurface::radius, d::RigidSurface_radius)
      .def_static("plane", &RigidSurface::plane, py::arg("plane"), d::RigidSurface_plane)
      .def_static(
          "sphere",
          [](const DoubleArray& c, double radius) {
            return RigidSurface::sphere(to_vec3(c, "centre"), radius);
          },
          py::arg("centre"), py::arg("radius"), d::RigidSurface_sphere)
      .def_static(
          "cylinder",
          [](const DoubleArray& p, const DoubleArray& axis, double radius) {
            return RigidSurface::cylinder(to_vec3(p, "point_on_axis"), to_vec3(axis, "axis"),
                                          radius);
          },
          py::arg("point_on_axis"), py::arg("axis"), py::arg("radius"),
          d::RigidSurface_cylinder);
  def_vec3(surface, "point", &RigidSurface::point, d::RigidSurface_point);
  def_vec3(surface, "direction", &RigidSurface::direction, d::RigidSurface_direction);
  m.def("validate", py::overload_cast<const RigidSurface&, const std::string&>(&validate),
        py::arg("surface"), py::arg("where") = "RigidSurface", d::validate);
  py::class_<SurfacePoint>(m, "SurfacePoint", d::SurfacePoint)
      .def_readonly("signed_distance", &SurfacePoint::signed_distance,
                    d::SurfacePoint_signed_distance)
      .def_readonly("point", &SurfacePoint::point, d::SurfacePoint_point)
      .def_readonly("normal", &SurfacePoint::normal, d::SurfacePoint_normal);
  m.def(
      "closest_surface_point",
      [](const RigidSurface& s, const DoubleArray& x, const DoubleArray& fallback) {
        validate(s);  // the C++ function assumes a validated surface
        return closest_surface_point(s, to_vec3(x, "x"), to_vec3(fallback, "fallback_normal"));
      },
      py::arg("surface"), py::arg("x"), py::arg("fallback_normal") = Vec3::UnitZ().eval(),
      d::closest_surface_point);
  using S = SurfaceContactOptions;
  py::class_<S> options(m, "SurfaceContactOptions", d::SurfaceContactOptions);
  options.def(kwargs_init<S>("SurfaceContactOptions"))
      .def_readwrite("normal_force", &S::normal_force, d::SurfaceContactOptions_normal_force)
      .def_readwrite("friction_coefficient", &S::friction_coefficient,
                     d::SurfaceContactOptions_friction_coefficient)
      .def_readwrite("max_iterations", &S::max_iterations,
                     d::SurfaceContactOptions_max_iterations)
      .def_readwrite("max_linearizations", &S::max_linearizations,
                     d::SurfaceContactOptions_max_linearizations)
      .def_readwrite("geometry_tolerance", &S::geometry_tolerance,
                     d::SurfaceContactOptions_geometry_tolerance)
      .def_readwrite("approach", &S::approach, d::SurfaceContactOptions_approach);
  def_vec3(options, "approach_direction", &S::approach_direction,
           d::SurfaceContactOptions_approach_direction);
}

void bind_results(py::module_& m) {
  namespace d = doc::plane_contact;
  py::enum_<SolveStatus>(m, "SolveStatus", d::SolveStatus)
      .value("kConverged", SolveStatus::kConverged, d::SolveStatus_kConverged)
      .value("kMaxIterations", SolveStatus::kMaxIterations, d::SolveStatus_kMaxIterations)
      .value("kFactorizationFailed", SolveStatus::kFactorizationFailed,
             d::SolveStatus_kFactorizationFailed)
      .value("kSingularContact", SolveStatus::kSingularContact, d::SolveStatus_kSingularContact)
      .value("kInvertedElement", SolveStatus::kInvertedElement, d::SolveStatus_kInvertedElement);
  m.def("to_string", py::overload_cast<SolveStatus>(&to_string), py::arg("status"),
        d::to_string);
  using O = PlaneContactOptions;
  py::class_<O>(m, "PlaneContactOptions", d::PlaneContactOptions)
      .def(kwargs_init<O>("PlaneContactOptions"))
      .def_readwrite("normal_force", &O::normal_force, d::PlaneContactOptions_normal_force)
      .def_readwrite("friction_coefficient", &O::friction_coefficient,
                     d::PlaneContactOptions_friction_coefficient)
      .def_readwrite("max_iterations", &O::max_iterations, d::PlaneContactOptions_max_iterations)
      .def_readwrite("approach", &O::approach, d::PlaneContactOptions_approach)
      .def_readwrite("direct_set_limit", &O::direct_set_limit,
                     d::PlaneContactOptions_direct_set_limit);
  using P = ContactPatch;
  py::class_<P>(m, "ContactPatch", d::ContactPatch)
      .def_readonly("nodes", &P::nodes, d::ContactPatch_nodes)
      .def_readonly("hull_nodes", &P::hull_nodes, d::ContactPatch_hull_nodes)
      .def_readonly("hull_world", &P::hull_world, d::ContactPatch_hull_world)
      .def_readonly("hull_plane", &P::hull_plane, d::ContactPatch_hull_plane)
      .def_readonly("pressure_center", &P::pressure_center, d::ContactPatch_pressure_center)
      .def_readonly("tangent1", &P::tangent1, d::ContactPatch_tangent1)
      .def_readonly("tangent2", &P::tangent2, d::ContactPatch_tangent2)
      .def_readonly("normal_force", &P::normal_force, d::ContactPatch_normal_force)
      .def_readonly("area", &P::area, d::ContactPatch_area)
      .def_readonly("contact_radius", &P::contact_radius, d::ContactPatch_contact_radius)
      .def_readonly("surface_area", &P::surface_area, d::ContactPatch_surface_area)
      .def_readonly("peak_pressure", &P::peak_pressure, d::ContactPatch_peak_pressure)
      .def_readonly("max_torque", &P::max_torque, d::ContactPatch_max_torque)
      .def_readonly("e_z", &P::e_z, d::ContactPatch_e_z)
      .def_readonly("torsional_friction", &P::torsional_friction,
                    d::ContactPatch_torsional_friction);
  using R = PlaneContactResult;
  py::class_<R>(m, "PlaneContactResult", d::PlaneContactResult)
      .def_readonly("status", &R::status, "SolveStatus; anything but kConverged: do not use.")
      .def_readonly("iterations", &R::iterations, d::PlaneContactResult_iterations)
      .def_readonly("residual", &R::residual, d::PlaneContactResult_residual)
      .def_readonly("equilibrium_residual", &R::equilibrium_residual,
                    d::PlaneContactResult_equilibrium_residual)
      .def_readonly("approach", &R::approach, d::PlaneContactResult_approach)
      .def_readonly("displacement", &R::displacement, d::PlaneContactResult_displacement)
      .def_readonly("traction", &R::traction, d::PlaneContactResult_traction)
      .def_readonly("gap", &R::gap, d::PlaneContactResult_gap)
      .def_property_readonly(
          "in_contact",
          [](const R& r) {
            py::array_t<bool> a(static_cast<py::ssize_t>(r.in_contact.size()));
            auto v = a.mutable_unchecked<1>();
            for (size_t i = 0; i < r.in_contact.size(); ++i) {
              v(static_cast<py::ssize_t>(i)) = r.in_contact[i] != 0;
            }
            return a;
          },
          d::PlaneContactResult_in_contact)
      .def_readonly("patch", &R::patch, d::PlaneContactResult_patch)
      .def_readonly("linear_solves", &R::linear_solves, d::PlaneContactResult_linear_solves)
      .def_readonly("solve_seconds", &R::solve_seconds, d::PlaneContactResult_solve_seconds)
      .def_readonly("contact_normal", &R::contact_normal, d::PlaneContactResult_contact_normal)
      .def_readonly("linearizations", &R::linearizations, d::PlaneContactResult_linearizations);
}

void bind_solvers(py::module_& m) {
  namespace d = doc::plane_contact;
  py::class_<LockedLinearSolver>(m, "LinearContactSolver", d::LinearContactSolver)
      .def(py::init([](const TetMesh& mesh, const ElasticMaterial& material) {
             py::gil_scoped_release release;
             return std::make_unique<LockedLinearSolver>(mesh, material);
           }),
           py::arg("mesh"), py::arg("material"), d::LinearContactSolver_init)
      .def(
          "solve",
          [](LockedLinearSolver& s, const RigidPlane& plane, const PlaneContactOptions& options) {
            py::gil_scoped_release release;
            const std::lock_guard<std::mutex> lock(s.mutex);
            return s.solver.solve(plane, options);
          },
          py::arg("plane"), py::arg("options") = PlaneContactOptions{}, d::LinearContactSolver_solve)
      .def(
          "solve",
          [](LockedLinearSolver& s, const RigidSurface& surface,
             const SurfaceContactOptions& options) {
            py::gil_scoped_release release;
            const std::lock_guard<std::mutex> lock(s.mutex);
            return s.solver.solve(surface, options);
          },
          py::arg("surface"), py::arg("options") = SurfaceContactOptions{},
          d::LinearContactSolver_solve_2)
      .def_property_readonly(
          "mesh", [](const LockedLinearSolver& s) -> const TetMesh& { return s.solver.mesh(); },
          py::return_value_policy::reference_internal, "The solver's TetMesh.")
      .def_property_readonly(
          "material", [](const LockedLinearSolver& s) { return s.solver.material(); },
          "The ElasticMaterial (a copy).")
      .def("factorization_seconds",
           [](const LockedLinearSolver& s) { return s.solver.factorization_seconds(); },
           d::LinearContactSolver_factorization_seconds)
      .def_static("sparse_solver_name", &LinearContactSolver::sparse_solver_name,
                  "Name of the sparse Cholesky in use (\"CHOLMOD ...\" or Eigen's).");

  namespace n = doc::newton_contact;
  py::enum_<ContactMethod>(m, "ContactMethod", n::ContactMethod)
      .value("kActiveSet", ContactMethod::kActiveSet, n::ContactMethod_kActiveSet)
      .value("kSmoothed", ContactMethod::kSmoothed, n::ContactMethod_kSmoothed);
  m.def("to_string", py::overload_cast<ContactMethod>(&to_string), py::arg("method"),
        n::to_string);
  using O = NewtonContactOptions;
  py::class_<O>(m, "NewtonContactOptions", n::NewtonContactOptions)
      .def(kwargs_init<O>("NewtonContactOptions"))
      .def_readwrite("normal_force", &O::normal_force, n::NewtonContactOptions_normal_force)
      .def_readwrite("friction_coefficient", &O::friction_coefficient,
                     n::NewtonContactOptions_friction_coefficient)
      .def_readwrite("material_model", &O::material_model, "MaterialModel of the solve.")
      .def_readwrite("method", &O::method, "ContactMethod (active set or smoothed eq. 7).")
      .def_readwrite("smoothing", &O::smoothing, n::NewtonContactOptions_smoothing)
      .def_readwrite("load_steps", &O::load_steps, n::NewtonContactOptions_load_steps)
      .def_readwrite("max_iterations", &O::max_iterations, n::NewtonContactOptions_max_iterations)
      .def_readwrite("tolerance", &O::tolerance, n::NewtonContactOptions_tolerance)
      .def_readwrite("approach", &O::approach, n::NewtonContactOptions_approach);
  py::class_<LockedNewtonSolver>(m, "NewtonContactSolver", n::NewtonContactSolver)
      .def(py::init([](const TetMesh& mesh, const ElasticMaterial& material) {
             py::gil_scoped_release release;
             return std::make_unique<LockedNewtonSolver>(mesh, material);
           }),
           py::arg("mesh"), py::arg("material"), n::NewtonContactSolver_init)
      .def(
          "solve",
          [](LockedNewtonSolver& s, const RigidPlane& plane, const NewtonContactOptions& options) {
            py::gil_scoped_release release;
            const std::lock_guard<std::mutex> lock(s.mutex);
            return s.solver.solve(plane, options);
          },
          py::arg("plane"), py::arg("options") = NewtonContactOptions{},
          n::NewtonContactSolver_solve)
      .def_property_readonly(
          "mesh", [](const LockedNewtonSolver& s) -> const TetMesh& { return s.solver.mesh(); },
          py::return_value_policy::reference_internal, "The solver's TetMesh.")
      .def_property_readonly(
          "material", [](const LockedNewtonSolver& s) { return s.solver.material(); },
          "The ElasticMaterial (a copy).");
}

void bind_sweeps(py::module_& m) {
  namespace d = doc::force_sweep;
  using P = ForceSweepPoint;
  py::class_<P>(m, "ForceSweepPoint", d::ForceSweepPoint)
      .def_readonly("normal_force", &P::normal_force, d::ForceSweepPoint_normal_force)
      .def_readonly("status", &P::status, "SolveStatus of this point.")
      .def_readonly("iterations", &P::iterations, "Active set iterations.")
      .def_readonly("residual", &P::residual, d::ForceSweepPoint_residual)
      .def_readonly("approach", &P::approach, d::ForceSweepPoint_approach)
      .def_readonly("contact_area", &P::contact_area, d::ForceSweepPoint_contact_area)
      .def_readonly("contact_radius", &P::contact_radius, d::ForceSweepPoint_contact_radius)
      .def_readonly("peak_pressure", &P::peak_pressure, d::ForceSweepPoint_peak_pressure)
      .def_readonly("pressure_center", &P::pressure_center, d::ForceSweepPoint_pressure_center)
      .def_readonly("max_torque", &P::max_torque, d::ForceSweepPoint_max_torque)
      .def_readonly("e_z", &P::e_z, d::ForceSweepPoint_e_z)
      .def_readonly("torsional_friction", &P::torsional_friction,
                    d::ForceSweepPoint_torsional_friction)
      .def_readonly("contact_nodes", &P::contact_nodes, "Nodes in contact.")
      .def_readonly("linear_solves", &P::linear_solves, d::ForceSweepPoint_linear_solves)
      .def_readonly("solve_seconds", &P::solve_seconds, d::ForceSweepPoint_solve_seconds);
  py::class_<ForceSweep>(m, "ForceSweep", d::ForceSweep)
      .def_readonly("points", &ForceSweep::points, d::ForceSweep_points)
      .def_readonly("factorization_seconds", &ForceSweep::factorization_seconds,
                    d::ForceSweep_factorization_seconds)
      .def("all_converged", &ForceSweep::all_converged, "True when every point converged.")
      .def(
          "column",
          [](const ForceSweep& s, const std::string& name) {
            // One measure of every point as an array: e.g. sweep.column("e_z").
            py::list values;
            for (const auto& p : s.points) values.append(py::cast(p).attr(name.c_str()));
            return py::array(values);
          },
          py::arg("name"),
          "One ForceSweepPoint field of every point as a numpy array, e.g. column(\"e_z\").");
  m.def("evenly_spaced_forces", &evenly_spaced_forces, py::arg("f0"), py::arg("f1"),
        py::arg("count"), d::evenly_spaced_forces);
  m.def(
      "sweep_forces",
      [](LockedLinearSolver& s, const RigidPlane& plane, const std::vector<double>& forces,
         const PlaneContactOptions& options) {
        py::gil_scoped_release release;
        const std::lock_guard<std::mutex> lock(s.mutex);
        return sweep_forces(s.solver, plane, forces, options);
      },
      py::arg("solver"), py::arg("plane"), py::arg("forces"),
      py::arg("options") = PlaneContactOptions{}, d::sweep_forces);
  m.def(
      "sweep_forces",
      [](LockedLinearSolver& s, const RigidSurface& surface, const std::vector<double>& forces,
         const SurfaceContactOptions& options) {
        py::gil_scoped_release release;
        const std::lock_guard<std::mutex> lock(s.mutex);
        return sweep_forces(s.solver, surface, forces, options);
      },
      py::arg("solver"), py::arg("surface"), py::arg("forces"),
      py::arg("options") = SurfaceContactOptions{}, d::sweep_forces_2);
  m.def("to_sweep_point", &to_sweep_point, py::arg("result"), py::arg("force"),
        d::to_sweep_point);
}

void bind_friction_hertz_vtu(py::module_& m) {
  namespace f = doc::friction;
  py::class_<FrictionSample>(m, "FrictionSample", f::FrictionSample)
      .def_readonly("center_of_rotation", &FrictionSample::center_of_rotation,
                    f::FrictionSample_center_of_rotation)
      .def_readonly("force", &FrictionSample::force, f::FrictionSample_force)
      .def_readonly("torque", &FrictionSample::torque, f::FrictionSample_torque)
      .def_readonly("force_t1", &FrictionSample::force_t1, f::FrictionSample_force_t1)
      .def_readonly("force_t2", &FrictionSample::force_t2, f::FrictionSample_force_t2);
  m.def(
      "compute_rotation_friction",
      [](const TetMesh& mesh, const PlaneContactResult& r, const DoubleArray& cor, double mu) {
        return compute_rotation_friction(mesh, r, to_vec3(cor, "center_of_rotation"), mu);
      },
      py::arg("mesh"), py::arg("result"), py::arg("center_of_rotation"), py::arg("mu"),
      f::compute_rotation_friction);
  m.def(
      "sample_limit_surface",
      [](const TetMesh& mesh, const PlaneContactResult& r, const DoubleArray& centers,
         double mu) {
        const PointMatrix c = to_points(centers, "centers");
        std::vector<Vec3> list;
        for (Eigen::Index i = 0; i < c.rows(); ++i) list.push_back(c.row(i).transpose());
        return sample_limit_surface(mesh, r, list, mu);
      },
      py::arg("mesh"), py::arg("result"), py::arg("centers"), py::arg("mu"),
      (std::string(f::sample_limit_surface) + "\ncenters: shape (N, 3) (m).").c_str());

  namespace h = doc::hertz;
  py::class_<HertzContact>(m, "HertzContact", h::HertzContact)
      .def_readonly("contact_radius", &HertzContact::contact_radius, h::HertzContact_contact_radius)
      .def_readonly("approach", &HertzContact::approach, h::HertzContact_approach)
      .def_readonly("peak_pressure", &HertzContact::peak_pressure, h::HertzContact_peak_pressure)
      .def_readonly("max_torque_per_mu", &HertzContact::max_torque_per_mu,
                    h::HertzContact_max_torque_per_mu)
      .def_readonly("e_z", &HertzContact::e_z, h::HertzContact_e_z);
  m.def("hertz_sphere_on_plane", &hertz_sphere_on_plane, py::arg("radius"),
        py::arg("youngs_modulus"), py::arg("poissons_ratio"), py::arg("force"),
        h::hertz_sphere_on_plane);
  using E = HertzEllipticalContact;
  py::class_<E>(m, "HertzEllipticalContact", h::HertzEllipticalContact)
      .def_readonly("semi_axis_1", &E::semi_axis_1, h::HertzEllipticalContact_semi_axis_1)
      .def_readonly("semi_axis_2", &E::semi_axis_2, h::HertzEllipticalContact_semi_axis_2)
      .def_readonly("eccentricity", &E::eccentricity, h::HertzEllipticalContact_eccentricity)
      .def_readonly("approach", &E::approach, h::HertzEllipticalContact_approach)
      .def_readonly("peak_pressure", &E::peak_pressure, h::HertzEllipticalContact_peak_pressure)
      .def_readonly("equivalent_radius", &E::equivalent_radius,
                    h::HertzEllipticalContact_equivalent_radius);
  m.def("hertz_elliptical", &hertz_elliptical, py::arg("radius_1"), py::arg("radius_2"),
        py::arg("youngs_modulus"), py::arg("poissons_ratio"), py::arg("force"),
        h::hertz_elliptical);

  namespace v = doc::vtu_writer;
  m.def("write_vtu",
        py::overload_cast<const std::string&, const TetMesh&, const ElasticMaterial&,
                          const PlaneContactResult&>(&write_vtu),
        py::arg("path"), py::arg("mesh"), py::arg("material"), py::arg("result"), Release(),
        v::write_vtu);
  m.def("write_vtu", py::overload_cast<const std::string&, const TetMesh&>(&write_vtu),
        py::arg("path"), py::arg("mesh"), Release(), v::write_vtu_2);
}

// The fem types a contact study (softgrasp.studies) takes and returns: the element kind, the
// fixed plane of a surface finger, friction-coupled torsion, the limit-surface fit.
void bind_study_types(py::module_& m) {
  namespace e = doc::element_kind;
  py::enum_<ElementKind>(m, "ElementKind", e::ElementKind)
      .value("kAuto", ElementKind::kAuto, e::ElementKind_kAuto)
      .value("kLinearTet", ElementKind::kLinearTet, e::ElementKind_kLinearTet)
      .value("kAveragedNodalPressure", ElementKind::kAveragedNodalPressure,
             e::ElementKind_kAveragedNodalPressure);
  m.def("to_string", py::overload_cast<ElementKind>(&to_string), py::arg("kind"), e::to_string);
  m.def("resolve_element_kind", &resolve_element_kind, py::arg("kind"), py::arg("poissons_ratio"),
        e::resolve_element_kind);
  m.def("locking_warning", &locking_warning, py::arg("kind"), py::arg("poissons_ratio"),
        e::locking_warning);

  namespace g = doc::gmsh_mesher;
  py::class_<FixedPlane> fixed(m, "FixedPlane", g::FixedPlane);
  fixed.def(py::init([](const DoubleArray& point, const DoubleArray& normal, double tolerance) {
              return FixedPlane{to_vec3(point, "point"), to_vec3(normal, "normal"), tolerance};
            }),
            py::arg("point") = Vec3::Zero().eval(), py::arg("normal") = Vec3::UnitZ().eval(),
            py::arg("tolerance") = 1e-9,
            "point: a point of the mounting plane, shape (3,) (m); normal: out of the body, "
            "shape (3,); tolerance (m).");
  def_vec3(fixed, "point", &FixedPlane::point, "A point of the mounting plane (m).");
  def_vec3(fixed, "normal", &FixedPlane::normal, g::FixedPlane_normal);
  fixed.def_readwrite("tolerance", &FixedPlane::tolerance, g::FixedPlane_tolerance);

  namespace c = doc::friction_coupled;
  using C = FrictionCoupledResult;
  py::class_<C>(m, "FrictionCoupledResult", c::FrictionCoupledResult)
      .def_readonly("contact", &C::contact, c::FrictionCoupledResult_contact)
      .def_readonly("center_of_rotation", &C::center_of_rotation,
                    c::FrictionCoupledResult_center_of_rotation)
      .def_readonly("force", &C::force, c::FrictionCoupledResult_force)
      .def_readonly("torque", &C::torque, c::FrictionCoupledResult_torque)
      .def_readonly("slip_direction", &C::slip_direction, c::FrictionCoupledResult_slip_direction)
      .def_readonly("pressure_center_shift", &C::pressure_center_shift,
                    c::FrictionCoupledResult_pressure_center_shift)
      .def_readonly("sticking_node", &C::sticking_node, c::FrictionCoupledResult_sticking_node)
      .def_readonly("center_residual", &C::center_residual,
                    c::FrictionCoupledResult_center_residual)
      .def_readonly("updates", &C::updates, c::FrictionCoupledResult_updates)
      .def_readonly("slip_change", &C::slip_change, c::FrictionCoupledResult_slip_change)
      .def_readonly("load_change", &C::load_change, c::FrictionCoupledResult_load_change)
      .def_readonly("frictionless_max_torque", &C::frictionless_max_torque,
                    c::FrictionCoupledResult_frictionless_max_torque)
      .def_readonly("frictionless_contact_radius", &C::frictionless_contact_radius,
                    "Frictionless contact radius at the same force (m).")
      .def("converged", &C::converged, "True when contact.status is kConverged.");

  namespace f = doc::friction;
  using E = LimitSurfaceEllipsoid;
  py::class_<E>(m, "LimitSurfaceEllipsoid", f::LimitSurfaceEllipsoid)
      .def_readonly("shape", &E::shape, f::LimitSurfaceEllipsoid_shape)
      .def_readonly("force_scale", &E::force_scale, f::LimitSurfaceEllipsoid_force_scale)
      .def_readonly("torque_scale", &E::torque_scale, f::LimitSurfaceEllipsoid_torque_scale)
      .def_readonly("positive_definite", &E::positive_definite,
                    f::LimitSurfaceEllipsoid_positive_definite)
      .def_readonly("rms_residual", &E::rms_residual, f::LimitSurfaceEllipsoid_rms_residual)
      .def_readonly("max_residual", &E::max_residual, "Largest |radial residual| of the samples.")
      .def_readonly("torque_at_zero_force", &E::torque_at_zero_force,
                    f::LimitSurfaceEllipsoid_torque_at_zero_force)
      .def_readonly("max_torque", &E::max_torque, f::LimitSurfaceEllipsoid_max_torque)
      .def_readonly("force_at_max_torque", &E::force_at_max_torque,
                    f::LimitSurfaceEllipsoid_force_at_max_torque);
  m.def("fit_limit_surface", &fit_limit_surface, py::arg("samples"), f::fit_limit_surface);
  using T = PureTorsion;
  py::class_<T>(m, "PureTorsion", f::PureTorsion)
      .def_readonly("center_of_rotation", &T::center_of_rotation,
                    f::PureTorsion_center_of_rotation)
      .def_readonly("torque", &T::torque, f::PureTorsion_torque)
      .def_readonly("force_residual", &T::force_residual, f::PureTorsion_force_residual)
      .def_readonly("iterations", &T::iterations, "Newton iterations.")
      .def_readonly("converged", &T::converged, f::PureTorsion_converged);
}

}  // namespace

void bind_fem(py::module_& m) {
  bind_mesh(m);
  bind_material(m);
  bind_fingertips(m);
  bind_surfaces(m);
  bind_results(m);
  bind_solvers(m);
  bind_sweeps(m);
  bind_friction_hertz_vtu(m);
  bind_study_types(m);
}

}  // namespace softgrasp::python
