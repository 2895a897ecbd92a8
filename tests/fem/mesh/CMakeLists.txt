softgrasp_add_test(test_fem_mesh tet_mesh_test.cpp mesh_readers_test.cpp)
# Meshing user surfaces by running gmsh (a separate program; see gmsh_mesher.hpp).
softgrasp_add_test(test_fem_gmsh gmsh_mesher_test.cpp)
