# Google Benchmark targets: run them with bench/run.sh (writes bench/results.json and a table).
add_executable(bench_wrench_space wrench_space_bench.cpp)
target_include_directories(bench_wrench_space PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(bench_wrench_space PRIVATE softgrasp benchmark::benchmark softgrasp_warnings)
