#pragma once
// Shared pieces of the bindings: the per-module bind functions and the shape-checked array
// conversions (numpy → Eigen) that give "points must have shape (N, 3), got (5, 4)" messages.

#include <string>
#include <vector>

#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "softgrasp/core/types.hpp"
#include "softgrasp_docstrings.hpp"

namespace softgrasp::python {

namespace py = pybind11;

/// A float64 numpy array (any input that numpy converts: lists, other dtypes), C order.
using DoubleArray = py::array_t<double, py::array::c_style | py::array::forcecast>;

void bind_core(py::module_& m);
void bind_geometry(py::module_& m);
void bind_contact(py::module_& m);
void bind_wrench(py::module_& m);
void bind_quality(py::module_& m);
void bind_fem(py::module_& fem);
void bind_grasp(py::module_& grasp);
/// Scenes and the grasp pipeline, in the `grasp` submodule.
void bind_pipeline(py::module_& grasp);
/// The view document of the browser viewer (softgrasp.view_document), in the `grasp` submodule.
void bind_view(py::module_& grasp);
/// The library calls behind the CLI commands (the contact study), submodule `studies`.
void bind_studies(py::module_& studies);
/// The human thumb experiment and the human fingerpad data reader, in the `studies` submodule
/// (called by bind_studies).
void bind_thumb(py::module_& studies);

/// "(5, 4)" for the array's shape.
std::string shape_string(const py::array& a);

/// #N by `cols` rows (N ≥ 0; a 1-D array of `cols` values is not accepted). Throws InvalidInput
/// "<name> must have shape (N, <cols>), got <shape>".
Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> to_rows(
    const DoubleArray& a, const char* name, Eigen::Index cols);
PointMatrix to_points(const DoubleArray& a, const char* name);
WrenchMatrix to_wrenches(const DoubleArray& a, const char* name);
/// A vector of exactly `size` values: shape (size,). Throws "<name> must have shape (3,), got …".
Eigen::VectorXd to_vector(const DoubleArray& a, const char* name, Eigen::Index size);
Vec3 to_vec3(const DoubleArray& a, const char* name);
Vec6 to_vec6(const DoubleArray& a, const char* name);
/// Rows of integers (any integer dtype), #N by `cols`, each in [0, 2^31). Throws InvalidInput.
Eigen::Matrix<int, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> to_int_rows(
    const py::object& obj, const char* name, Eigen::Index cols);

/// Sets the fields of `self` (a bound options struct) from keyword arguments; an unknown name
/// raises TypeError naming the struct and the field.
void set_fields(py::object self, const py::kwargs& kwargs, const char* type_name);

/// `Options(**fields)` constructor: default-constructs T, then sets the given fields.
template <typename T>
auto kwargs_init(const char* type_name) {
  return py::init([type_name](const py::kwargs& kwargs) {
    T value{};
    set_fields(py::cast(&value, py::return_value_policy::reference), kwargs, type_name);
    return value;
  });
}

/// A Vec3 field as a property whose setter checks the shape (getter returns a copy).
template <typename Class, typename T>
void def_vec3(Class& cls, const char* name, Vec3 T::*member, const char* doc) {
  cls.def_property(
      name, [member](const T& self) { return Vec3(self.*member); },
      [member, name](T& self, const DoubleArray& v) { self.*member = to_vec3(v, name); }, doc);
}

}  // namespace softgrasp::python
