softgrasp_add_test(test_fem
  force_sweep_test.cpp
  friction_test.cpp
  hertz_test.cpp
  linear_elasticity_test.cpp
  mesh_readers_test.cpp
  neo_hookean_test.cpp
  newton_contact_test.cpp
  pad_fingertip_test.cpp
  plane_contact_test.cpp
  rigid_surface_test.cpp
  surface_contact_test.cpp
  sphere_fingertip_test.cpp
  tet_mesh_test.cpp
  vtu_writer_test.cpp)
# Meshing user surfaces by running gmsh (a separate program; see gmsh_mesher.hpp).
softgrasp_add_test(test_fem_gmsh gmsh_mesher_test.cpp)
# Patch test, mesh convergence of the linear contact solver, limit-surface fit.
softgrasp_add_test(test_fem_verification fem_verification_test.cpp limit_surface_test.cpp
                   pvd_collection_test.cpp)

# locking-free elements (ANP), its own executable: the Hertz runs at ν → 0.5 take ~30 s
softgrasp_add_test(test_fem_locking locking_test.cpp)

# human thumb models (issue 7 item 2): parametric thumb and surface capping, meshed by gmsh
softgrasp_add_test(test_fem_thumb thumb_test.cpp)

# the press experiment of a soft fingertip, its pressure profile and the modulus fit (issue 7)
softgrasp_add_test(test_fem_human tissue_press_test.cpp pressure_profile_test.cpp
                   modulus_fit_test.cpp)

# sliding friction that deforms the finger (issue 3 item 4): the unsymmetric active set
softgrasp_add_test(test_fem_friction friction_coupled_test.cpp)
target_include_directories(test_fem_friction PRIVATE ${PROJECT_SOURCE_DIR}/src)  # pressure_mean
# the same through the Newton solver (neo-Hookean, ANP): friction as a lagged dead load
softgrasp_add_test(test_fem_friction_newton friction_coupled_newton_test.cpp)
# the same against curved rigid bodies (ball, cylinder): per-node tangent planes
softgrasp_add_test(test_fem_friction_surface friction_coupled_surface_test.cpp)
softgrasp_add_test(test_fem_layers material_field_test.cpp)  # tissue layers (issue 7 item 2)
softgrasp_add_test(test_fem_newton_hooks newton_hooks_test.cpp)
# curved rigid bodies in the Newton (neo-Hookean / ANP) solver (issue 3 items 4, 8)
softgrasp_add_test(test_fem_newton_surface newton_surface_test.cpp)
# the smoothed eq. (7) against curved rigid bodies, checked against the active set (issue 3 item 4)
softgrasp_add_test(test_fem_newton_surface_smoothed newton_surface_smoothed_test.cpp)
# prescribed approach in the condensed curved and the Newton solves (issue 3 item 4)
softgrasp_add_test(test_fem_prescribed_approach newton_prescribed_approach_test.cpp)
# the skin layer as an option of the press experiment (TissuePressOptions::skin), gmsh thumb
softgrasp_add_test(test_fem_tissue_layers tissue_layers_test.cpp)
# a two-layer column of tets against the closed form δ = F/A (h₁/E₁ + h₂/E₂) (issue 7 item 2)
softgrasp_add_test(test_fem_layered_column layered_column_test.cpp)
# Stiffness / tangent assembly through the per-mesh sparsity pattern (issue 3 item 9).
softgrasp_add_test(test_fem_assembly assembly_test.cpp)
target_include_directories(test_fem_assembly PRIVATE ${PROJECT_SOURCE_DIR}/src)  # free_lower
# Half solves of the sparse factor for contact-node flexibilities (issue 3 item 9); the private
# factorization header needs the library's CHOLMOD settings, as bench_fem does.
softgrasp_add_test(test_fem_half_solve half_solve_test.cpp)
softgrasp_use_private_factorization(test_fem_half_solve)
# Projected conjugate gradients for large contact sets (issue 3 item 9): private header
softgrasp_add_test(test_fem_projected_cg projected_cg_test.cpp)
target_include_directories(test_fem_projected_cg PRIVATE ${PROJECT_SOURCE_DIR}/src)
