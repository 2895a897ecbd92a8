softgrasp_add_test(test_fem
  hertz_test.cpp
  linear_elasticity_test.cpp
  mesh_readers_test.cpp
  plane_contact_test.cpp
  sphere_fingertip_test.cpp
  tet_mesh_test.cpp
  vtu_writer_test.cpp)
