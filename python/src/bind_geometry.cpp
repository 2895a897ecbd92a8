// geometry: depth of the origin in a convex set given by a Python support function (D = 3, 6).

#include <fmt/format.h>

#include "bind.hpp"
#include "softgrasp/core/error.hpp"
#include "softgrasp/geometry/polytope_depth.hpp"

namespace softgrasp::python {
namespace {

const char* depth_status_name(DepthStatus s) {
  switch (s) {
    case DepthStatus::kConverged: return "converged";
    case DepthStatus::kNotFullDimensional: return "not_full_dimensional";
    case DepthStatus::kIterationLimit: return "iteration_limit";
    case DepthStatus::kNumericalFailure: return "numerical_failure";
  }
  return "unknown";
}

template <int D>
void bind_depth_result(py::module_& m, const char* name) {
  namespace d = doc::polytope_depth;
  using R = PolytopeDepth<D>;
  py::class_<R>(m, name, "Result of compute_polytope_depth in D dimensions.")
      .def_readonly("status", &R::status, "DepthStatus of the iteration.")
      .def_readonly("depth", &R::depth, d::PolytopeDepth_depth)
      .def_readonly("upper_bound", &R::upper_bound, d::PolytopeDepth_upper_bound)
      .def_readonly("direction", &R::direction, d::PolytopeDepth_direction)
      .def_readonly("rank", &R::rank, d::PolytopeDepth_rank)
      .def_readonly("iterations", &R::iterations, "Support-function evaluations added.")
      .def_readonly("vertices", &R::vertices, "Vertices of the final inner polytope.")
      .def_readonly("facets", &R::facets, "Facets of the final inner polytope.")
      .def_readonly("tolerance", &R::tolerance, d::PolytopeDepth_tolerance);
}

template <int D>
py::object depth_in(const py::function& support, const Eigen::MatrixXd& seeds,
                    const DepthOptions& options) {
  using V = Eigen::Matrix<double, D, 1>;
  std::vector<V> seed_list;
  for (Eigen::Index i = 0; i < seeds.rows(); ++i) seed_list.push_back(seeds.row(i).transpose());
  // The callback runs with the GIL held (this function never releases it).
  const SupportFunction<D> h = [&support](const V& u, V& point) {
    const py::tuple r = support(Eigen::VectorXd(u)).template cast<py::tuple>();
    if (r.size() != 2) {
      throw InvalidInput("support: must return (h, point), got a tuple of " +
                         std::to_string(r.size()));
    }
    point = to_vector(r[1].template cast<DoubleArray>(), "support point", D);
    return r[0].template cast<double>();
  };
  return py::cast(compute_polytope_depth<D>(h, seed_list, options));
}

}  // namespace

void bind_geometry(py::module_& m) {
  namespace d = doc::polytope_depth;
  py::enum_<DepthStatus>(m, "DepthStatus", "How compute_polytope_depth stopped.")
      .value("kConverged", DepthStatus::kConverged, d::DepthStatus_kConverged)
      .value("kNotFullDimensional", DepthStatus::kNotFullDimensional,
             d::DepthStatus_kNotFullDimensional)
      .value("kIterationLimit", DepthStatus::kIterationLimit, d::DepthStatus_kIterationLimit)
      .value("kNumericalFailure", DepthStatus::kNumericalFailure, d::DepthStatus_kNumericalFailure);
  m.def("depth_status_name", &depth_status_name, py::arg("status"),
        "Snake-case name of a DepthStatus (\"converged\", ...).");

  py::class_<DepthOptions>(m, "DepthOptions", "Options of the expanding-polytope iteration.")
      .def(kwargs_init<DepthOptions>("DepthOptions"))
      .def_readwrite("relative_tolerance", &DepthOptions::relative_tolerance,
                     d::DepthOptions_relative_tolerance)
      .def_readwrite("max_iterations", &DepthOptions::max_iterations,
                     d::DepthOptions_max_iterations);

  bind_depth_result<3>(m, "PolytopeDepth3");
  bind_depth_result<6>(m, "PolytopeDepth6");

  m.def(
      "compute_polytope_depth",
      [](const py::function& support, const DoubleArray& seeds, const DepthOptions& options) {
        if (seeds.ndim() != 2 || (seeds.shape(1) != 3 && seeds.shape(1) != 6)) {
          throw InvalidInput(
              fmt::format("seeds must have shape (N, 3) or (N, 6), got {}", shape_string(seeds)));
        }
        const auto dim = static_cast<Eigen::Index>(seeds.shape(1));
        const Eigen::MatrixXd s = to_rows(seeds, "seeds", dim);
        return dim == 3 ? depth_in<3>(support, s, options) : depth_in<6>(support, s, options);
      },
      py::arg("support"), py::arg("seeds"), py::arg("options") = DepthOptions{},
      (std::string(d::compute_polytope_depth) +
       "\n\nPython: support(u) -> (h, point) with u and point of shape (D,); seeds of shape "
       "(N, D), D = 3 or 6. Returns PolytopeDepth3 or PolytopeDepth6.")
          .c_str());
}

}  // namespace softgrasp::python
