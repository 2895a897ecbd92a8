# Half solves of the sparse factor for contact-node flexibilities (issue 3 item 9); the private
# factorization header needs the library's CHOLMOD settings, as bench_fem does.
softgrasp_add_test(test_fem_half_solve half_solve_test.cpp)
softgrasp_use_private_factorization(test_fem_half_solve)
# Projected conjugate gradients for large contact sets (issue 3 item 9): private header
softgrasp_add_test(test_fem_projected_cg projected_cg_test.cpp)
target_include_directories(test_fem_projected_cg PRIVATE ${PROJECT_SOURCE_DIR}/src)
