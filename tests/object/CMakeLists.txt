softgrasp_add_test(test_object
  friction_table_test.cpp
  mass_properties_test.cpp
  object_test.cpp
  primitives_test.cpp
  surface_query_test.cpp
  triangle_mesh_test.cpp)
