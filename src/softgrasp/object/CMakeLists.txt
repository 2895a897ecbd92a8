target_sources(softgrasp PRIVATE
  friction_table.cpp
  mass_properties.cpp
  mesh_index.cpp
  object.cpp
  primitives.cpp
  surface_query.cpp
  triangle_mesh.cpp)
