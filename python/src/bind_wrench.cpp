// wrench: contact wrench sets, grasp wrench spaces (L1, L∞), epsilon, volume, grasp matrix, and
// the Grasp → GraspQuality evaluation. Long computations release the GIL.

#include <fmt/format.h>

#include "bind.hpp"
#include "softgrasp/core/error.hpp"
#include "softgrasp/wrench/contact_wrench_set.hpp"
#include "softgrasp/wrench/convex_hull.hpp"
#include "softgrasp/wrench/grasp_matrix.hpp"
#include "softgrasp/wrench/grasp_quality.hpp"
#include "softgrasp/wrench/grasp_wrench_space.hpp"

namespace softgrasp::python {
namespace {

using Release = py::call_guard<py::gil_scoped_release>;

std::vector<WrenchMatrix> to_wrench_sets(const std::vector<DoubleArray>& sets) {
  std::vector<WrenchMatrix> out;
  out.reserve(sets.size());
  for (size_t i = 0; i < sets.size(); ++i) {
    const std::string name = fmt::format("contact_sets[{}]", i);
    out.push_back(to_wrenches(sets[i], name.c_str()));
  }
  return out;
}

void bind_wrench_sets(py::module_& m) {
  namespace d = doc::contact_wrench_set;
  py::class_<WrenchSetOptions>(m, "WrenchSetOptions", d::WrenchSetOptions)
      .def(kwargs_init<WrenchSetOptions>("WrenchSetOptions"))
      .def_readwrite("cone_edges", &WrenchSetOptions::cone_edges, d::WrenchSetOptions_cone_edges)
      .def_readwrite("ellipsoid_points", &WrenchSetOptions::ellipsoid_points,
                     d::WrenchSetOptions_ellipsoid_points)
      .def_readwrite("ellipsoid_pattern", &WrenchSetOptions::ellipsoid_pattern,
                     "EllipsoidPattern of the soft-finger points.")
      .def_readwrite("linearization", &WrenchSetOptions::linearization,
                     "Linearization (inscribed or circumscribed).");
  m.def(
      "object_wrench",
      [](const DoubleArray& force, const DoubleArray& point, double torsion,
         const DoubleArray& axis, const DoubleArray& reference, double torque_scale) {
        return object_wrench(to_vec3(force, "force"), to_vec3(point, "point"), torsion,
                             to_vec3(axis, "axis"), to_vec3(reference, "reference"),
                             torque_scale);
      },
      py::arg("force"), py::arg("point"), py::arg("torsion"), py::arg("axis"),
      py::arg("reference"), py::arg("torque_scale"), d::object_wrench);
  m.def(
      "contact_wrench_set",
      [](const Contact& contact, const DoubleArray& reference, double torque_scale,
         const WrenchSetOptions& options) {
        return contact_wrench_set(contact, to_vec3(reference, "reference"), torque_scale, options);
      },
      py::arg("contact"), py::arg("reference"), py::arg("torque_scale"),
      py::arg("options") = WrenchSetOptions{}, d::contact_wrench_set);
}

void bind_hull(py::module_& m) {
  namespace d = doc::convex_hull;
  py::class_<ConvexHull>(m, "ConvexHull", "Convex hull of a point set (Qhull).")
      .def_readonly("ok", &ConvexHull::ok, d::ConvexHull_ok)
      .def_readonly("message", &ConvexHull::message, "Qhull's first error line when not ok.")
      .def_readonly("volume", &ConvexHull::volume, d::ConvexHull_volume)
      .def_readonly("vertices", &ConvexHull::vertices, d::ConvexHull_vertices)
      .def_readonly("normals", &ConvexHull::normals, d::ConvexHull_normals)
      .def_readonly("offsets", &ConvexHull::offsets, "Facet offsets (#F,), see normals.");
  m.def(
      "compute_convex_hull",
      [](const DoubleArray& points) {
        if (points.ndim() != 2) {
          throw InvalidInput(
              fmt::format("points must have shape (N, d), got {}", shape_string(points)));
        }
        const RowMatrixXd p = to_rows(points, "points", static_cast<Eigen::Index>(points.shape(1)));
        py::gil_scoped_release release;
        return compute_convex_hull(p);
      },
      py::arg("points"), d::compute_convex_hull);
}

void bind_grasp_matrix(py::module_& m) {
  namespace d = doc::grasp_matrix;
  m.def(
      "compute_grasp_matrix",
      [](const std::vector<Contact>& contacts, const DoubleArray& reference, double torque_scale) {
        return compute_grasp_matrix(contacts, to_vec3(reference, "reference"), torque_scale);
      },
      py::arg("contacts"), py::arg("reference"), py::arg("torque_scale"),
      d::compute_grasp_matrix);
  py::class_<GraspMatrixMeasures>(m, "GraspMatrixMeasures", "Singular-value measures of G.")
      .def_readonly("sigma_min", &GraspMatrixMeasures::sigma_min, d::GraspMatrixMeasures_sigma_min)
      .def_readonly("sigma_max", &GraspMatrixMeasures::sigma_max, d::GraspMatrixMeasures_sigma_max)
      .def_readonly("isotropy", &GraspMatrixMeasures::isotropy, d::GraspMatrixMeasures_isotropy)
      .def_readonly("rank", &GraspMatrixMeasures::rank, d::GraspMatrixMeasures_rank);
  m.def(
      "compute_grasp_matrix_measures",
      [](const std::vector<Contact>& contacts, const DoubleArray& reference, double torque_scale) {
        return compute_grasp_matrix_measures(contacts, to_vec3(reference, "reference"),
                                             torque_scale);
      },
      py::arg("contacts"), py::arg("reference"), py::arg("torque_scale"),
      "Singular values of the grasp matrix G of compute_grasp_matrix (same arguments).");
}

void bind_spaces(py::module_& m) {
  namespace d = doc::grasp_wrench_space;
  py::enum_<GwsType>(m, "GwsType", "Which grasp wrench space (paper eq. 4).")
      .value("kL1", GwsType::kL1, d::GwsType_kL1)
      .value("kLinf", GwsType::kLinf, d::GwsType_kLinf);
  m.def("gws_type_name", &gws_type_name, py::arg("type"), d::gws_type_name);

  py::class_<GraspWrenchSpace>(m, "GraspWrenchSpace", d::GraspWrenchSpace)
      .def(py::init([](const std::vector<DoubleArray>& sets, GwsType type) {
             return GraspWrenchSpace(to_wrench_sets(sets), type);
           }),
           py::arg("contact_sets"), py::arg("type"),
           "contact_sets: one (#W_i, 6) array per contact (unit normal force); type: GwsType.")
      .def(py::init([](const Grasp& grasp, GwsType type, const WrenchSetOptions& options) {
             // the wrench sets stay in C++: no round trip through numpy
             return GraspWrenchSpace(compute_contact_wrench_sets(grasp, options), type);
           }),
           py::arg("grasp"), py::arg("type"), py::arg("options") = WrenchSetOptions{},
           "The space of a Grasp: its contact wrench sets (compute_contact_wrench_sets with "
           "`options`) built in C++, without the numpy round trip of the list form.")
      .def_property_readonly("type", &GraspWrenchSpace::type, "The GwsType.")
      .def_property_readonly("contact_sets", &GraspWrenchSpace::contact_sets,
                             "The contacts' wrench sets, each (#W_i, 6).")
      .def(
          "support",
          [](const GraspWrenchSpace& gws, const DoubleArray& u) {
            Vec6 point;
            const double h = gws.support(to_vec6(u, "u"), point);
            return py::make_tuple(h, Vec6(point));
          },
          py::arg("u"),
          (std::string(d::GraspWrenchSpace_support) + "\n\nPython: returns (h, point).").c_str())
      .def_property_readonly("dimension", &GraspWrenchSpace::dimension,
                             d::GraspWrenchSpace_dimension)
      .def_property_readonly("span_normal", &GraspWrenchSpace::span_normal,
                             d::GraspWrenchSpace_span_normal)
      .def("generating_point_count", &GraspWrenchSpace::generating_point_count,
           d::GraspWrenchSpace_generating_point_count)
      .def("enumerate_generating_points", &GraspWrenchSpace::enumerate_generating_points,
           py::arg("max_points"), Release(), d::GraspWrenchSpace_enumerate_generating_points);

  py::enum_<QualityStatus>(m, "QualityStatus", "Status of an epsilon computation.")
      .value("kExact", QualityStatus::kExact, d::QualityStatus_kExact)
      .value("kBracketed", QualityStatus::kBracketed, d::QualityStatus_kBracketed)
      .value("kFailed", QualityStatus::kFailed, d::QualityStatus_kFailed);
  m.def("quality_status_name", &quality_status_name, py::arg("status"),
        "\"exact\", \"bracketed\" or \"failed\" (the CLI's epsilon_*_status).");

  py::class_<EpsilonResult>(m, "EpsilonResult", "Epsilon of a grasp wrench space.")
      .def_readonly("status", &EpsilonResult::status, "QualityStatus: exact, bracketed, failed.")
      .def_readonly("epsilon", &EpsilonResult::epsilon, d::EpsilonResult_epsilon)
      .def_readonly("upper_bound", &EpsilonResult::upper_bound, d::EpsilonResult_upper_bound)
      .def_readonly("worst_direction", &EpsilonResult::worst_direction,
                    d::EpsilonResult_worst_direction)
      .def_readonly("force_closure", &EpsilonResult::force_closure,
                    "True when the origin is strictly inside the space.")
      .def_readonly("reason", &EpsilonResult::reason, d::EpsilonResult_reason)
      .def_readonly("iterations", &EpsilonResult::iterations, "Expanding-polytope iterations.");
  m.def("compute_epsilon", &compute_epsilon, py::arg("gws"),
        py::arg("options") = DepthOptions{}, Release(), d::compute_epsilon);
  m.def("compute_epsilon_brute_force", &compute_epsilon_brute_force, py::arg("gws"),
        py::arg("max_points") = 2'000'000, Release(), d::compute_epsilon_brute_force);

  py::class_<VolumeOptions>(m, "VolumeOptions", "Options of compute_volume.")
      .def(kwargs_init<VolumeOptions>("VolumeOptions"))
      .def_readwrite("max_hull_points", &VolumeOptions::max_hull_points,
                     d::VolumeOptions_max_hull_points);
  py::class_<VolumeResult>(m, "VolumeResult", "Volume of a grasp wrench space.")
      .def_readonly("volume", &VolumeResult::volume, d::VolumeResult_volume)
      .def_readonly("reason", &VolumeResult::reason, "Why the volume is None or 0.")
      .def_readonly("hull_points", &VolumeResult::hull_points, d::VolumeResult_hull_points);
  m.def("compute_volume", &compute_volume, py::arg("gws"), py::arg("options") = VolumeOptions{},
        Release(), d::compute_volume);
  m.def("compute_volume_brute_force", &compute_volume_brute_force, py::arg("gws"),
        py::arg("max_points") = 2'000'000, Release(), d::compute_volume_brute_force);
}

void bind_grasp_quality(py::module_& m) {
  namespace d = doc::grasp_quality;
  py::class_<Grasp>(m, "Grasp", d::Grasp)
      .def(py::init([](std::vector<Contact> contacts, const DoubleArray& reference,
                       std::optional<double> torque_scale) {
             return Grasp(std::move(contacts), to_vec3(reference, "reference"), torque_scale);
           }),
           py::arg("contacts"), py::arg("reference") = Vec3::Zero().eval(),
           py::arg("torque_scale") = py::none(),
           "contacts: list of Contact; reference: c, shape (3,) (m); torque_scale: ρ (m) or "
           "None for the largest distance from c to a contact.")
      .def_property_readonly("contacts", &Grasp::contacts, "The contacts (a list copy).")
      .def_property_readonly("reference", &Grasp::reference, "Torque reference point c (m).")
      .def_property_readonly("torque_scale", &Grasp::torque_scale, d::Grasp_torque_scale)
      .def_property_readonly("torque_scale_given", &Grasp::torque_scale_given,
                             "True when ρ was given, False when derived from the contacts.");

  py::class_<QualityOptions>(m, "QualityOptions", "Options of compute_grasp_quality.")
      .def(kwargs_init<QualityOptions>("QualityOptions"))
      .def_readwrite("wrench_sets", &QualityOptions::wrench_sets, "WrenchSetOptions.")
      .def_readwrite("epsilon_bounds", &QualityOptions::epsilon_bounds,
                     d::QualityOptions_epsilon_bounds)
      .def_readwrite("compute_volumes", &QualityOptions::compute_volumes,
                     "Also compute both volumes.")
      .def_readwrite("depth", &QualityOptions::depth, "DepthOptions of epsilon.")
      .def_readwrite("volume", &QualityOptions::volume, "VolumeOptions.");
  py::class_<SpaceQuality>(m, "SpaceQuality", "Epsilon and volume of one space.")
      .def_readonly("epsilon", &SpaceQuality::epsilon, "EpsilonResult.")
      .def_readonly("volume", &SpaceQuality::volume, "VolumeResult.")
      .def_readonly("epsilon_inscribed", &SpaceQuality::epsilon_inscribed,
                    d::SpaceQuality_epsilon_inscribed)
      .def_readonly("epsilon_circumscribed", &SpaceQuality::epsilon_circumscribed,
                    "Epsilon with circumscribed sets (an upper bound), or None.");
  py::class_<GraspQuality>(m, "GraspQuality", "Everything compute_grasp_quality reports.")
      .def_readonly("torque_scale", &GraspQuality::torque_scale, "ρ used (m).")
      .def_readonly("torque_scale_given", &GraspQuality::torque_scale_given,
                    "Whether ρ was given.")
      .def_readonly("wrenches_per_contact", &GraspQuality::wrenches_per_contact,
                    "|W_i| per contact.")
      .def_readonly("l1", &GraspQuality::l1, "SpaceQuality of the L1 space.")
      .def_readonly("linf", &GraspQuality::linf, "SpaceQuality of the L∞ space.")
      .def_readonly("grasp_matrix", &GraspQuality::grasp_matrix, "GraspMatrixMeasures.");
  m.def("compute_contact_wrench_sets", &compute_contact_wrench_sets, py::arg("grasp"),
        py::arg("options") = WrenchSetOptions{}, d::compute_contact_wrench_sets);
  m.def("compute_grasp_quality", &compute_grasp_quality, py::arg("grasp"),
        py::arg("options") = QualityOptions{}, Release(),
        (std::string(d::file_) + "\n\nReturns GraspQuality. Releases the GIL.").c_str());
}

}  // namespace

void bind_wrench(py::module_& m) {
  bind_wrench_sets(m);
  bind_hull(m);
  bind_grasp_matrix(m);
  bind_spaces(m);
  bind_grasp_quality(m);
}

}  // namespace softgrasp::python
