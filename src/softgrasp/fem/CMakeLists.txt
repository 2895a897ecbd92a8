target_sources(softgrasp PRIVATE
  tet_mesh.cpp
  mesh_readers.cpp)
