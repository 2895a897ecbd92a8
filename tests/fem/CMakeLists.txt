# Tests of the fingertip FEM, mirroring src/softgrasp/fem/: one folder per concept. The shared
# Kuhn-box grid and small meshes are in fem_test_meshes.hpp (this folder).
foreach(part mesh material linalg contact friction fingertip tissue)
  add_subdirectory(${part})
endforeach()
