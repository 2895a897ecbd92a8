# fem/mesh: the tet mesh value type, its readers (Gmsh .msh, TetGen) and meshing of user
# surfaces by running gmsh. Uses core only.
target_sources(softgrasp PRIVATE
  gmsh_mesher.cpp
  mesh_readers.cpp
  tet_mesh.cpp)
