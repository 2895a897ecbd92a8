// The extension module `softgrasp._softgrasp`: one bind_<module>.cpp per library module; the C++
// namespaces softgrasp::fem and softgrasp::grasp are the submodules `fem` and `grasp`.

#include "bind.hpp"

PYBIND11_MODULE(_softgrasp, m) {
  namespace sp = softgrasp::python;
  m.doc() = "softgrasp: grasp analysis with deformable fingers (C++ core; see the package doc).";
  sp::bind_core(m);
  sp::bind_geometry(m);
  sp::bind_contact(m);
  sp::bind_wrench(m);
  sp::bind_quality(m);
  pybind11::module_ fem = m.def_submodule("fem", softgrasp::python::doc::tet_mesh::file_);
  sp::bind_fem(fem);
  pybind11::module_ grasp = m.def_submodule("grasp", softgrasp::python::doc::paper_experiment::file_);
  sp::bind_grasp(grasp);
  sp::bind_pipeline(grasp);
  sp::bind_view(grasp);
  pybind11::module_ studies =
      m.def_submodule("studies", softgrasp::python::doc::contact_study::file_);
  sp::bind_studies(studies);
}
