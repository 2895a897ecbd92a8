# human thumb models (issue 7 item 2): parametric thumb and surface capping, meshed by gmsh
softgrasp_add_test(test_fem_thumb thumb_test.cpp)
# the press experiment of a soft fingertip, its pressure profile and the modulus fit (issue 7)
softgrasp_add_test(test_fem_human tissue_press_test.cpp pressure_profile_test.cpp
                   modulus_fit_test.cpp)
# the skin layer as an option of the press experiment (TissuePressOptions::skin), gmsh thumb
softgrasp_add_test(test_fem_tissue_layers tissue_layers_test.cpp)
