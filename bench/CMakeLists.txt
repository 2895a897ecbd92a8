# Google Benchmark targets: run them with bench/run.sh (writes bench/results.json and a table).
add_executable(bench_wrench_space wrench_space_bench.cpp)
target_include_directories(bench_wrench_space PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(bench_wrench_space PRIVATE softgrasp benchmark::benchmark softgrasp_warnings)
# The C++ baseline of bench/python_bench.py (Python binding overhead).
add_executable(bench_python_overhead python_overhead_bench.cpp)
target_link_libraries(bench_python_overhead PRIVATE softgrasp benchmark::benchmark softgrasp_warnings)

# FEM contact solves as ratios to one sparse factorization of the same K_ff (fem_bench.cpp); it
# uses the library's private factorization header, so it needs the same CHOLMOD settings.
add_executable(bench_fem fem_bench.cpp)
target_link_libraries(bench_fem PRIVATE softgrasp benchmark::benchmark softgrasp_warnings)
softgrasp_use_private_factorization(bench_fem)  # src/softgrasp/fem/CMakeLists.txt
# UMFPACK (SuiteSparse, GPL; linked by this benchmark only): the sparse LU that the unsymmetric
# friction-coupled system would need, a second reference for BM_CoupledTorsionSphere.
find_library(SOFTGRASP_UMFPACK_LIBRARY umfpack)
if(SOFTGRASP_UMFPACK_LIBRARY AND SOFTGRASP_CHOLMOD_INCLUDE_DIR)
  target_compile_definitions(bench_fem PRIVATE SOFTGRASP_HAVE_UMFPACK=1)
  target_link_libraries(bench_fem PRIVATE ${SOFTGRASP_UMFPACK_LIBRARY})
endif()

# One sphere solve with the locking-free ANP element against linear tets (ν = 0.499).
add_executable(bench_fem_element fem_element_bench.cpp)
target_link_libraries(bench_fem_element PRIVATE softgrasp benchmark::benchmark softgrasp_warnings)

# The human thumb pressed by a plane at each mesh level, ANP vs linear tets (issue 7 item 6).
add_executable(bench_thumb thumb_bench.cpp)
target_link_libraries(bench_thumb PRIVATE softgrasp benchmark::benchmark softgrasp_warnings)
softgrasp_use_private_factorization(bench_thumb)  # src/softgrasp/fem/CMakeLists.txt
