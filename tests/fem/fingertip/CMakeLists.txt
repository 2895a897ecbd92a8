softgrasp_add_test(test_fem_fingertip sphere_fingertip_test.cpp pad_fingertip_test.cpp)
# the round-ended GraspIt! DLR link tip, meshed by gmsh (a few seconds)
softgrasp_add_test(test_fem_capsule_fingertip capsule_fingertip_test.cpp)
