# The fingertip FEM (paper Appendix I), one concept per folder; each folder's CMakeLists.txt says
# what it owns and what it may use. The layers, lowest first: mesh, material, linalg, contact,
# friction, fingertip, tissue (docs/architecture.md). Private headers (src/softgrasp/fem/*/) are
# included by their full path "softgrasp/fem/<folder>/<name>.hpp".
target_include_directories(softgrasp PRIVATE ${PROJECT_SOURCE_DIR}/src)
foreach(part mesh material linalg contact friction fingertip tissue)
  add_subdirectory(${part})
endforeach()
