# Benchmarks (Google Benchmark). Every speed figure is a ratio against a baseline run in the same
# process; see docs/PERFORMANCE.md for the commands and the table.
find_package(benchmark REQUIRED)

add_executable(rigscope_bench
  baselines/seed_weights.cpp
  baselines/tutorial_animator.cpp
  bench_load.cpp
  bench_pose.cpp
  bench_rigs.cpp
  bench_skinning.cpp
  bench_weights.cpp
  ${PROJECT_SOURCE_DIR}/tests/io/test_models.cpp)
target_include_directories(rigscope_bench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(rigscope_bench PRIVATE rigscope_app assimp::assimp benchmark::benchmark
  benchmark::benchmark_main rigscope_warnings)
get_filename_component(bench_shared_models ${PROJECT_SOURCE_DIR}/../shared/models ABSOLUTE)
target_compile_definitions(rigscope_bench PRIVATE RIGSCOPE_SHARED_MODELS="${bench_shared_models}"
  RIGSCOPE_ASSIMP_MODELS="/usr/share/assimp/models")

# One load for instruction counting (bench/load_cost.sh runs it under callgrind).
add_executable(load_cost load_cost.cpp)
target_link_libraries(load_cost PRIVATE rigscope_io assimp::assimp rigscope_warnings)

# The suite in a short smoke mode: every case once, small sizes only (no timing is asserted).
add_test(NAME bench.smoke COMMAND rigscope_bench --benchmark_min_time=0.001
  "--benchmark_filter=(/10000/|/20$|/65$|/1$|/4$|BM_Load)")
set_tests_properties(bench.smoke PROPERTIES TIMEOUT 300)
