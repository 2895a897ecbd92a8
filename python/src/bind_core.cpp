// core: InvalidInput → softgrasp.InvalidInput (a ValueError, same message); input checks.

#include "bind.hpp"
#include "softgrasp/core/error.hpp"

namespace softgrasp::python {

void bind_core(py::module_& m) {
  namespace d = doc::error;
  // A subclass of ValueError, so `except ValueError` catches every invalid input.
  py::register_exception<InvalidInput>(m, "InvalidInput", PyExc_ValueError)
      .doc() = d::InvalidInput;
  m.def(
      "require_finite_nonnegative",
      [](double value, const std::string& field, const std::string& unit) {
        require_finite_nonnegative(value, field.c_str(), unit.c_str());
      },
      py::arg("value"), py::arg("field"), py::arg("unit") = "", d::require_finite_nonnegative);
}

}  // namespace softgrasp::python
