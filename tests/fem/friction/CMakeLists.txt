# rotation friction of a solved patch and the limit-surface fit
softgrasp_add_test(test_fem_rotation_friction friction_test.cpp limit_surface_test.cpp)
# sliding friction that deforms the finger (issue 3 item 4): the unsymmetric active set
softgrasp_add_test(test_fem_friction friction_coupled_test.cpp)
target_include_directories(test_fem_friction PRIVATE ${PROJECT_SOURCE_DIR}/src)  # pressure_mean
# the same through the Newton solver (neo-Hookean, ANP): friction as a lagged dead load
softgrasp_add_test(test_fem_friction_newton friction_coupled_newton_test.cpp)
# the same against curved rigid bodies (ball, cylinder): per-node tangent planes
softgrasp_add_test(test_fem_friction_surface friction_coupled_surface_test.cpp)
