softgrasp_add_test(test_fem_contact
  force_sweep_test.cpp
  hertz_test.cpp
  newton_contact_test.cpp
  plane_contact_test.cpp
  rigid_surface_test.cpp
  surface_contact_test.cpp
  vtu_writer_test.cpp)
# Patch test and mesh convergence of the linear contact solver, ParaView series.
softgrasp_add_test(test_fem_verification fem_verification_test.cpp pvd_collection_test.cpp)
softgrasp_add_test(test_fem_newton_hooks newton_hooks_test.cpp)
# curved rigid bodies in the Newton (neo-Hookean / ANP) solver (issue 3 items 4, 8)
softgrasp_add_test(test_fem_newton_surface newton_surface_test.cpp)
# the smoothed eq. (7) against curved rigid bodies, checked against the active set (issue 3 item 4)
softgrasp_add_test(test_fem_newton_surface_smoothed newton_surface_smoothed_test.cpp)
# prescribed approach in the condensed curved and the Newton solves (issue 3 item 4)
softgrasp_add_test(test_fem_prescribed_approach newton_prescribed_approach_test.cpp)
