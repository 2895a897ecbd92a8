#include <limits>

#include <fmt/format.h>

#include "bind.hpp"
#include "softgrasp/core/error.hpp"

namespace softgrasp::python {

std::string shape_string(const py::array& a) {
  std::string s = "(";
  for (py::ssize_t i = 0; i < a.ndim(); ++i) {
    if (i > 0) s += ", ";
    s += std::to_string(a.shape(i));
  }
  return s + (a.ndim() == 1 ? ",)" : ")");
}

Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> to_rows(
    const DoubleArray& a, const char* name, Eigen::Index cols) {
  if (a.ndim() != 2 || a.shape(1) != cols) {
    throw InvalidInput(
        fmt::format("{} must have shape (N, {}), got {}", name, cols, shape_string(a)));
  }
  const auto rows = static_cast<Eigen::Index>(a.shape(0));
  // C order and float64 (forcecast): the buffer maps directly.
  return Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(
      a.data(), rows, cols);
}

PointMatrix to_points(const DoubleArray& a, const char* name) { return to_rows(a, name, 3); }
WrenchMatrix to_wrenches(const DoubleArray& a, const char* name) { return to_rows(a, name, 6); }

Eigen::VectorXd to_vector(const DoubleArray& a, const char* name, Eigen::Index size) {
  if (a.ndim() != 1 || a.shape(0) != size) {
    throw InvalidInput(fmt::format("{} must have shape ({},), got {}", name, size, shape_string(a)));
  }
  return Eigen::Map<const Eigen::VectorXd>(a.data(), size);
}

Vec3 to_vec3(const DoubleArray& a, const char* name) { return to_vector(a, name, 3); }
Vec6 to_vec6(const DoubleArray& a, const char* name) { return to_vector(a, name, 6); }

Eigen::Matrix<int, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> to_int_rows(
    const py::object& obj, const char* name, Eigen::Index cols) {
  const py::array a = py::array::ensure(obj);
  if (!a) throw InvalidInput(fmt::format("{} must be an integer array of shape (N, {})", name, cols));
  const char kind = a.dtype().kind();
  if (kind != 'i' && kind != 'u') {
    throw InvalidInput(fmt::format("{} must be an integer array, got dtype {}", name,
                                   py::str(a.dtype()).cast<std::string>()));
  }
  if (a.ndim() != 2 || a.shape(1) != cols) {
    throw InvalidInput(
        fmt::format("{} must have shape (N, {}), got {}", name, cols, shape_string(a)));
  }
  const auto values = py::array_t<long long, py::array::c_style | py::array::forcecast>::ensure(a);
  const auto rows = static_cast<Eigen::Index>(a.shape(0));
  Eigen::Matrix<int, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> out(rows, cols);
  const long long* data = values.data();
  for (Eigen::Index i = 0; i < rows * cols; ++i) {
    if (data[i] < 0 || data[i] > std::numeric_limits<int>::max()) {
      throw InvalidInput(fmt::format("{}[{}, {}]: must be a node index >= 0, got {}", name,
                                     i / cols, i % cols, data[i]));
    }
    out.data()[i] = static_cast<int>(data[i]);
  }
  return out;
}

void set_fields(py::object self, const py::kwargs& kwargs, const char* type_name) {
  for (const auto& [key, value] : kwargs) {
    const std::string field = py::str(key);
    if (field.empty() || field[0] == '_' || !py::hasattr(self, key)) {
      throw py::type_error(fmt::format("{}: unknown field '{}'", type_name, field));
    }
    py::setattr(self, key, value);
  }
}

}  // namespace softgrasp::python
