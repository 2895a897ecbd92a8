# The Python module: pybind11 extension `_softgrasp` + the thin package `softgrasp` (python/softgrasp).
# Built for /usr/bin/python3 (Debian's numpy) unless Python_EXECUTABLE / PYTHON_EXECUTABLE is set.
# The build tree holds the importable package at <build>/python/softgrasp/, so
#   PYTHONPATH=<build>/python /usr/bin/python3 -c "import softgrasp"
# works without installing; `cmake --install` puts it in ${SOFTGRASP_PYTHON_INSTALL_DIR}.
if(NOT DEFINED Python_EXECUTABLE AND NOT DEFINED PYTHON_EXECUTABLE)
  set(Python_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python interpreter for the module")
endif()
if(DEFINED Python_EXECUTABLE AND NOT DEFINED PYTHON_EXECUTABLE)
  set(PYTHON_EXECUTABLE ${Python_EXECUTABLE} CACHE FILEPATH "Python interpreter (pybind11 classic)")
endif()
find_package(pybind11 2.10 CONFIG REQUIRED)
# lib/python3/dist-packages: Debian's own directory for prefix /usr (on sys.path there).
set(SOFTGRASP_PYTHON_INSTALL_DIR lib/python3/dist-packages CACHE STRING
    "Install directory of the softgrasp package, relative to CMAKE_INSTALL_PREFIX")

# Docstrings: generated from the `///` comments of the headers the module binds (written once).
set(_doc_headers
  core/error.hpp core/types.hpp geometry/polytope_depth.hpp contact/contact.hpp
  contact/contact_frame.hpp contact/friction_cone.hpp contact/linearization.hpp
  contact/soft_finger.hpp wrench/contact_wrench_set.hpp wrench/convex_hull.hpp
  wrench/grasp_matrix.hpp wrench/grasp_quality.hpp wrench/grasp_wrench_space.hpp
  fem/contact/force_sweep.hpp fem/friction/friction.hpp fem/contact/hertz.hpp
  fem/material/linear_elasticity.hpp fem/mesh/mesh_readers.hpp fem/material/neo_hookean.hpp
  fem/contact/newton_contact.hpp fem/fingertip/pad_fingertip.hpp fem/contact/plane_contact.hpp
  fem/contact/rigid_surface.hpp fem/fingertip/sphere_fingertip.hpp fem/mesh/tet_mesh.hpp
  fem/contact/vtu_writer.hpp grasp/paper_experiment.hpp grasp/scene.hpp
  grasp/contact_detection.hpp grasp/pad_contact.hpp grasp/grasp_analysis.hpp io/scene_file.hpp
  io/quality_file.hpp io/quality_report.hpp io/grasp_report.hpp io/view_document.hpp
  fem/material/element_kind.hpp fem/friction/friction_coupled.hpp fem/mesh/gmsh_mesher.hpp
  studies/contact_study.hpp studies/hertz_reference.hpp studies/mujoco_export.hpp
  studies/power_law_fit.hpp studies/thumb_study.hpp io/human_fingerpad_file.hpp
  fem/tissue/tissue_press.hpp fem/tissue/modulus_fit.hpp fem/tissue/thumb.hpp)
list(TRANSFORM _doc_headers PREPEND ${PROJECT_SOURCE_DIR}/include/softgrasp/)
set(_doc_out ${CMAKE_CURRENT_BINARY_DIR}/generated/softgrasp_docstrings.hpp)
add_custom_command(
  OUTPUT ${_doc_out}
  COMMAND ${Python_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/tools/gen_docstrings.py ${_doc_out}
          ${_doc_headers}
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tools/gen_docstrings.py ${_doc_headers}
  COMMENT "Generating Python docstrings from the C++ headers"
  VERBATIM)

pybind11_add_module(_softgrasp MODULE NO_EXTRAS  # no LTO: the bindings are thin; keeps CI builds short
  src/module.cpp src/arrays.cpp src/bind_core.cpp src/bind_geometry.cpp src/bind_contact.cpp
  src/bind_wrench.cpp src/bind_fem.cpp src/bind_grasp.cpp src/bind_quality.cpp
  src/bind_pipeline.cpp src/bind_studies.cpp src/bind_thumb.cpp src/bind_view.cpp ${_doc_out})
target_include_directories(_softgrasp PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src
                           ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(_softgrasp PRIVATE softgrasp softgrasp_io softgrasp_studies nlohmann_json::nlohmann_json fmt::fmt
                      softgrasp_warnings)
set(_pkg_dir ${CMAKE_CURRENT_BINARY_DIR}/softgrasp)
set_target_properties(_softgrasp PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${_pkg_dir})

# The pure-Python part of the package, copied next to the extension.
set(_py_files __init__.py fem.py grasp.py studies.py)
foreach(f ${_py_files})
  configure_file(softgrasp/${f} ${_pkg_dir}/${f} COPYONLY)
endforeach()

install(TARGETS _softgrasp LIBRARY DESTINATION ${SOFTGRASP_PYTHON_INSTALL_DIR}/softgrasp)
list(TRANSFORM _py_files PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/softgrasp/)
install(FILES ${_py_files} DESTINATION ${SOFTGRASP_PYTHON_INSTALL_DIR}/softgrasp)

if(SOFTGRASP_BUILD_TESTS)
  enable_testing()  # this directory is added before the top level's enable_testing()
  add_test(NAME python.pytest
           COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider
                   ${CMAKE_CURRENT_SOURCE_DIR}/tests)
  set_tests_properties(python.pytest PROPERTIES
    ENVIRONMENT "PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR};SOFTGRASP_CLI=$<TARGET_FILE:softgrasp_app>;SOFTGRASP_SOURCE_DIR=${PROJECT_SOURCE_DIR};MPLBACKEND=Agg;PYTHONDONTWRITEBYTECODE=1"
    TIMEOUT 300)
endif()
