softgrasp_add_test(test_fem_material linear_elasticity_test.cpp neo_hookean_test.cpp)
# locking-free elements (ANP), its own executable: the Hertz runs at ν → 0.5 take ~30 s
softgrasp_add_test(test_fem_locking locking_test.cpp)
softgrasp_add_test(test_fem_layers material_field_test.cpp)  # tissue layers (issue 7 item 2)
# a two-layer column of tets against the closed form δ = F/A (h₁/E₁ + h₂/E₂) (issue 7 item 2)
softgrasp_add_test(test_fem_layered_column layered_column_test.cpp)
# Stiffness / tangent assembly through the per-mesh sparsity pattern (issue 3 item 9).
softgrasp_add_test(test_fem_assembly assembly_test.cpp)
target_include_directories(test_fem_assembly PRIVATE ${PROJECT_SOURCE_DIR}/src)  # free_lower
