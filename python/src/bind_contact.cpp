// contact: contact frame, models, friction cone and soft-finger ellipsoid linearisations.

#include <fmt/format.h>

#include "bind.hpp"
#include "softgrasp/contact/contact.hpp"
#include "softgrasp/contact/contact_frame.hpp"
#include "softgrasp/contact/friction_cone.hpp"
#include "softgrasp/contact/linearization.hpp"
#include "softgrasp/contact/soft_finger.hpp"

namespace softgrasp::python {

void bind_contact(py::module_& m) {
  {
    namespace d = doc::linearization;
    py::enum_<Linearization>(m, "Linearization", d::Linearization)
        .value("kInscribed", Linearization::kInscribed, "Inner set: a lower bound on epsilon.")
        .value("kCircumscribed", Linearization::kCircumscribed,
               "Outer set: an upper bound on epsilon.");
    py::enum_<EllipsoidPattern>(m, "EllipsoidPattern", d::EllipsoidPattern)
        .value("kEven", EllipsoidPattern::kEven, d::EllipsoidPattern_kEven)
        .value("kGraspIt20", EllipsoidPattern::kGraspIt20, d::EllipsoidPattern_kGraspIt20);
  }
  {
    namespace d = doc::contact_frame;
    py::class_<ContactFrame>(m, "ContactFrame", d::ContactFrame)
        .def_static(
            "from_normal",
            [](const DoubleArray& n) { return ContactFrame::from_normal(to_vec3(n, "normal")); },
            py::arg("normal"), d::ContactFrame_from_normal)
        .def_property_readonly("normal", &ContactFrame::normal, "Unit normal n, into the object.")
        .def_property_readonly("t1", &ContactFrame::t1, "First canonical tangent t1.")
        .def_property_readonly("t2", &ContactFrame::t2, "Second tangent t2 = n × t1.")
        .def("tangent", &ContactFrame::tangent, py::arg("theta"), d::ContactFrame_tangent);
  }
  {
    namespace d = doc::contact;
    py::enum_<ContactModel>(m, "ContactModel", "The contact model of a Contact (paper §III).")
        .value("kPointWithFriction", ContactModel::kPointWithFriction,
               d::ContactModel_kPointWithFriction)
        .value("kSoftFinger", ContactModel::kSoftFinger, d::ContactModel_kSoftFinger)
        .value("kFiniteArea", ContactModel::kFiniteArea, d::ContactModel_kFiniteArea);
    m.def("contact_model_name", &contact_model_name, py::arg("model"), d::contact_model_name);
    m.def(
        "parse_contact_model", [](const std::string& name) { return parse_contact_model(name); },
        py::arg("name"), d::parse_contact_model);

    py::class_<Contact>(m, "Contact", d::Contact)
        .def_static(
            "point_with_friction",
            [](const DoubleArray& p, const DoubleArray& n, double mu) {
              return Contact::point_with_friction(to_vec3(p, "position"), to_vec3(n, "normal"),
                                                  mu);
            },
            py::arg("position"), py::arg("normal"), py::arg("mu"), d::Contact_point_with_friction)
        .def_static(
            "soft_finger",
            [](const DoubleArray& p, const DoubleArray& n, double mu, double e_z) {
              return Contact::soft_finger(to_vec3(p, "position"), to_vec3(n, "normal"), mu, e_z);
            },
            py::arg("position"), py::arg("normal"), py::arg("mu"), py::arg("e_z"),
            d::Contact_soft_finger)
        .def_static(
            "finite_area",
            [](const DoubleArray& p, const DoubleArray& n, double mu, double e_z,
               const DoubleArray& patch) {
              return Contact::finite_area(to_vec3(p, "position"), to_vec3(n, "normal"), mu, e_z,
                                          to_points(patch, "patch"));
            },
            py::arg("position"), py::arg("normal"), py::arg("mu"), py::arg("e_z"),
            py::arg("patch"), d::Contact_finite_area)
        .def_property_readonly("model", &Contact::model, "The ContactModel.")
        .def_property_readonly("position", &Contact::position,
                               "Contact point (finite area: pressure centre), shape (3,), m.")
        .def_property_readonly("frame", &Contact::frame, "The ContactFrame (n, t1, t2).")
        .def_property_readonly("mu", &Contact::mu, "Friction coefficient μ ≥ 0.")
        .def_property_readonly("e_z", &Contact::e_z, "Soft-finger parameter e_z (m); 0 for pcwf.")
        .def_property_readonly("boundary", &Contact::boundary, d::Contact_boundary)
        .def("__repr__", [](const Contact& c) {
          return fmt::format("Contact({}, position=[{:g}, {:g}, {:g}], normal=[{:g}, {:g}, {:g}], "
                             "mu={:g}, e_z={:g})",
                             contact_model_name(c.model()), c.position()[0], c.position()[1],
                             c.position()[2], c.frame().normal()[0], c.frame().normal()[1],
                             c.frame().normal()[2], c.mu(), c.e_z());
        });
    m.def(
        "convex_boundary_in_plane",
        [](const DoubleArray& points, const ContactFrame& frame) {
          return convex_boundary_in_plane(to_points(points, "points"), frame);
        },
        py::arg("points"), py::arg("frame"), d::convex_boundary_in_plane);
  }
  {
    namespace d = doc::friction_cone;
    m.attr("kDefaultConeEdges") = kDefaultConeEdges;
    m.def("friction_cone_edges", &friction_cone_edges, py::arg("frame"), py::arg("mu"),
          py::arg("edges") = kDefaultConeEdges,
          py::arg("linearization") = Linearization::kInscribed, d::friction_cone_edges);
  }
  {
    namespace d = doc::soft_finger;
    m.attr("kDefaultEllipsoidPoints") = kDefaultEllipsoidPoints;
    m.def("ellipsoid_directions", &ellipsoid_directions,
          py::arg("points") = kDefaultEllipsoidPoints,
          py::arg("pattern") = EllipsoidPattern::kEven, d::ellipsoid_directions);
    m.def(
        "circumscription_scale",
        [](const DoubleArray& directions) {
          return circumscription_scale(to_points(directions, "directions"));
        },
        py::arg("directions"), d::circumscription_scale);
    m.def("soft_finger_loads", &soft_finger_loads, py::arg("frame"), py::arg("mu"),
          py::arg("e_z"), py::arg("points") = kDefaultEllipsoidPoints,
          py::arg("pattern") = EllipsoidPattern::kEven,
          py::arg("linearization") = Linearization::kInscribed,
          (std::string(d::soft_finger_loads) + "\n\nReturns shape (k, 4): [f_x f_y f_z τ_z].")
              .c_str());
  }
}

}  // namespace softgrasp::python
